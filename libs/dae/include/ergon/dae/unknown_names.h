#pragma once
// The names of a model's unknowns, made on demand from their parts: the unknowns themselves
// hold no strings, only indices into one table of element paths and variable names that
// every system made from the same flat model shares.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ergon::dae {

struct Unknown;

/// The element paths ("cell1.spring"; "cell1.j0-j1" for a bond between two junctions) and
/// the variable names ("q", "e1", "out") of a model's unknowns. Appended to while the model
/// is made, read only afterwards (runs on several threads share it).
class UnknownNames {
 public:
  /// The index of `path`: the last path added when it is the same (an element's unknowns
  /// come together), otherwise a new entry. Paths are stored end to end in one buffer.
  std::uint32_t addPath(std::string_view path);
  /// The index of `variable`, looked up among the few distinct variable names.
  std::uint32_t addVariable(std::string_view variable);

  /// An unknown (a signal, no start) with these parts entered: the one way unknowns are made.
  Unknown unknown(std::string_view element, std::string_view variable, std::uint32_t component = 0);

  std::string_view path(std::uint32_t index) const;
  std::string_view variable(std::uint32_t index) const { return variables_[index]; }
  std::size_t pathCount() const { return pathEnds_.size(); }

  /// The one way an unknown's name is made: "path.variable", "path.variable[k]" for entry k
  /// of a vector, the variable alone when the path is empty, and "der(...)", "derN(...)" for
  /// a derivative that index reduction made an unknown.
  std::string name(const Unknown& unknown) const;
  /// The path of the element the unknown belongs to.
  std::string_view element(const Unknown& unknown) const;

 private:
  std::string pathText_;                 ///< every path, end to end
  std::vector<std::uint32_t> pathEnds_;  ///< path i is pathText_[pathEnds_[i-1], pathEnds_[i])
  std::vector<std::string> variables_;
};

}  // namespace ergon::dae
