#pragma once
// Commands on a component's own data: parameters, outputs, plots, run settings, name and
// description. Each replaces one part whole and keeps the old value.

#include <functional>
#include <string>
#include <vector>

#include "ergon/edit/session.h"

namespace ergon::edit {

/// Replaces the part of a component that `get` reads and `set` writes with `value`, after
/// `check`.
template <typename T>
class SetComponentDataCommand : public Command {
 public:
  using Get = std::function<T(const model::Component&)>;
  using Set = std::function<void(model::Component&, const T&)>;
  using Check = std::function<void(const T&, const ComponentPath&)>;
  SetComponentDataCommand(ComponentPath path, std::string text, T value, Get get, Set set,
                          Check check)
      : path_(std::move(path)),
        text_(std::move(text)),
        after_(std::move(value)),
        get_(std::move(get)),
        set_(std::move(set)),
        check_(std::move(check)) {}
  std::string text() const override { return text_; }
  void apply(model::Component& top) override {
    model::Component& component = componentAt(top, path_);
    if (check_) check_(after_, path_);
    before_ = get_(component);
    set_(component, after_);
  }
  void revert(model::Component& top) override { set_(componentAt(top, path_), before_); }
  std::vector<Change> changes() const override {
    return {Change{Change::Kind::Component, path_, {}}};
  }

 private:
  ComponentPath path_;
  std::string text_;
  T before_, after_;
  Get get_;
  Set set_;
  Check check_;
};

/// The checks of the parts (names are identifiers, used once; values of the file's shapes).
void checkParameters(const std::vector<model::Parameter>& parameters, const ComponentPath& path);
void checkOutputs(const std::vector<model::Output>& outputs, const ComponentPath& path);
void checkPlots(const std::vector<model::PlotSpec>& plots, const ComponentPath& path);
void checkRunSettings(const model::RunSettings& run, const ComponentPath& path);

/// Name and description together (the component's title and text).
struct Title {
  std::string name;
  std::string description;
};

}  // namespace ergon::edit
