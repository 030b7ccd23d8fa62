#include "window/model_builder.h"

#include <utility>

#include <QThread>

#include "canvas/instance_ports.h"
#include "run/document_copy.h"

namespace ergon::editor {

/// What the worker leaves for the GUI thread.
struct ModelBuilder::Outcome {
  std::shared_ptr<const dae::BuiltModel> model;
  QString error;
};

ModelBuilder::ModelBuilder(QObject* parent) : QObject(parent) {}

ModelBuilder::~ModelBuilder() {
  if (thread_) {
    thread_->wait();
    delete thread_;
  }
}

bool ModelBuilder::start(const model::Component& document, const QString& file) {
  if (thread_) return false;

  // The worker builds its own deep copy of the document (the editor goes on changing the
  // original); errors become the outcome's message.
  auto outcome = std::make_shared<Outcome>();
  outcome_ = outcome;
  // "library:" references resolve where the canvas finds them (for an unsaved document too).
  const std::string path = file.toStdString();
  dae::BuildOptions options;
  options.libraryDirs = canvasLibraryDirs(path);
  thread_ = QThread::create([outcome, copy = deepCopy(document), path, options]() mutable {
    try {
      outcome->model =
          std::make_shared<const dae::BuiltModel>(dae::buildModel(std::move(copy), path, options));
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    }
  });

  // Back on the GUI thread (the thread object lives here): report and clean up.
  connect(thread_, &QThread::finished, this, [this, outcome] {
    if (thread_) {
      thread_->deleteLater();
      thread_ = nullptr;
    }
    if (outcome->model)
      Q_EMIT built(outcome->model);
    else
      Q_EMIT failed(outcome->error.isEmpty() ? tr("the build failed") : outcome->error);
  });
  thread_->start();
  return true;
}

void ModelBuilder::wait() {
  if (thread_) thread_->wait();
}

}  // namespace ergon::editor
