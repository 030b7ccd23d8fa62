#pragma once
// Builds a document (dae::buildModel) on a worker thread; the window stays responsive and
// gets the built model, or the loader's message, back on the GUI thread.

#include <QObject>
#include <QString>
#include <memory>

#include "ergon/dae/model_build.h"

class QThread;

namespace ergon::editor {

class ModelBuilder : public QObject {
  Q_OBJECT
 public:
  explicit ModelBuilder(QObject* parent = nullptr);
  ~ModelBuilder() override;

  /// Starts building a copy of `document` (located at `file` for its references).
  /// Returns false when a build is already going.
  bool start(const model::Component& document, const QString& file);
  bool running() const { return thread_ != nullptr; }
  /// Blocks until the worker ends (its result is still delivered through the signals).
  void wait();

 Q_SIGNALS:
  /// Emitted on the GUI thread when the build succeeded.
  void built(std::shared_ptr<const ergon::dae::BuiltModel> model);
  /// Emitted on the GUI thread with the error's message (file, component, element).
  void failed(const QString& error);

 private:
  struct Outcome;
  QThread* thread_ = nullptr;
  std::shared_ptr<Outcome> outcome_;
};

}  // namespace ergon::editor
