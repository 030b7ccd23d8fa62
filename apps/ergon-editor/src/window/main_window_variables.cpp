// The variables dock as the current tab has it: the document's build or a definition's own,
// and the watched values of the document's last run.

#include "window/component_target.h"
#include "window/element_catalog.h"
#include "window/main_window.h"
#include "window/model_builder.h"
#include "window/plot_area.h"
#include "window/variables_panel.h"

namespace ergon::editor {

void MainWindow::showVariablesOfCurrentTab() {
  // The document's watched columns, then its build or the definition's own.
  OpenDocument* d = currentDocument();
  DiagramView* v = currentView();
  variables_->setWatched(d ? d->watched : QStringList());
  if (d && v && !v->component().empty()) {
    variables_->showMessage(tr("Building %1 on its own…").arg(v->component().back().c_str()));
    buildDefinitionVariables();
  } else {
    // The document's catalog gives the kinds of its signal blocks and its parameters' units.
    ElementCatalog catalog;
    if (d && d->build) catalog = catalogOf(d->session->document(), d->session->file());
    variables_->showModel(d ? d->build : nullptr, d ? d->displayName() : QString(),
                          std::move(catalog));
  }
  showWatchedRun(d);
}

void MainWindow::buildDefinitionVariables() {
  // The definition as a model of its own, with the definitions its instances may name; one
  // build at a time (a tab asking meanwhile is built next).
  OpenDocument* d = currentDocument();
  DiagramView* v = currentView();
  if (!d || !v || v->component().empty()) return;
  if (definitionBuilder_->running()) {
    definitionAgain_ = true;
    return;
  }
  const model::Component* definition = componentAtPath(d->session->document(), v->component());
  if (definition == nullptr) return;
  model::Component alone = *definition;
  addReachableDefinitions(alone, d->session->document(), v->component());
  definitionView_ = v;
  definitionBuilder_->start(alone, QString::fromStdString(d->session->file()));
}

void MainWindow::onDefinitionBuilt(std::shared_ptr<const dae::BuiltModel> model,
                                   const QString& error) {
  // Shown when its tab is still the current one; then the tab that asked meanwhile.
  DiagramView* v = currentView();
  const bool current = v != nullptr && v == definitionView_.data();
  if (current) {
    const QString name = QString::fromStdString(v->component().back());
    const model::Component* definition =
        currentDocument() ? componentAtPath(currentDocument()->session->document(), v->component())
                          : nullptr;
    if (model)
      variables_->showModel(std::move(model), tr("#%1 (on its own)").arg(name),
                            definition ? catalogOf(*definition, currentDocument()->session->file())
                                       : ElementCatalog{});
    else
      variables_->showMessage(tr("#%1 does not build on its own: %2\nIts variables exist once "
                                 "per instance: the model's top tab lists them.")
                                  .arg(name, error));
  }
  definitionView_.clear();
  if (definitionAgain_) {
    definitionAgain_ = false;
    if (v && !v->component().empty()) buildDefinitionVariables();
  }
}

void MainWindow::showWatchedRun(OpenDocument* document) {
  // The document's last run (one going on shows its rows so far).
  if (document == nullptr || document->plots->runs().empty()) {
    variables_->showRun({}, nullptr);
    return;
  }
  const NamedRun& last = document->plots->runs().back();
  variables_->showRun(last.name, last.table);
}

}  // namespace ergon::editor
