// MainWindow: documents, tabs, files, autosave and recovery.

#include <algorithm>
#include <string>

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTimer>

#include "canvas/diagram_scene.h"
#include "canvas/instance_ports.h"
#include "ergon/base/error.h"
#include "ergon/edit/commands.h"
#include "ergon/model/bgm_file.h"
#include "window/component_target.h"
#include "window/element_drop_filter.h"
#include "window/main_window.h"
#include "window/messages_panel.h"
#include "window/model_tree.h"
#include "window/output_block_warning.h"
#include "window/outputs_panel.h"
#include "window/plot_area.h"
#include "window/plot_columns.h"
#include "window/properties_panel.h"
#include "window/recent_files.h"
#include "window/run_values.h"
#include "window/variables_panel.h"

namespace ergon::editor {

namespace {

// A key that changes when the document's plot specifications do.
std::string plotsKeyOf(const model::Component& c) {
  std::string key;
  for (const auto& p : c.plots) {
    key += p.name + "\x1f" + p.title + "\x1f" + p.xLabel + "\x1f" + p.yLabel;
    for (const auto& s : p.series)
      key += "\x1e" + s.x + "\x1f" + s.y + "\x1f" + s.label;
    key += "\x1d";
  }
  return key;
}

QString pathText(const edit::ComponentPath& path) {
  QStringList parts;
  for (const auto& p : path)
    parts << QString::fromStdString(p);
  return parts.join('/');
}

}  // namespace

// Documents ---------------------------------------------------------------------------

OpenDocument* MainWindow::addDocument(std::unique_ptr<edit::Session> session,
                                      const QString& untitled) {
  // The document, its plots, and the window's subscription to its changes.
  auto document = std::make_unique<OpenDocument>();
  OpenDocument* d = document.get();
  d->session = std::move(session);
  d->untitledName = untitled;
  d->plots = new PlotArea(plotStack_);
  plotStack_->addWidget(d->plots);
  d->plotsKey = plotsKeyOf(d->session->document());
  connectRun(d);
  d->plots->setUnits(columnUnits(d->session->document()));
  d->plots->setOutputNames(outputNames(d->session->document()));
  d->plots->setModelPlots(d->session->document().plots);
  // A plot made with "New plot" is kept in the document's plots (saved with it).
  connect(d->plots, &PlotArea::plotMade, this,
          [this, d](const model::PlotSpec& spec) { keepPlot(d, spec); });
  d->listener = d->session->subscribe(
      [this, d](const edit::Change& change) { onDocumentChanged(d, change); });
  documents_.push_back(std::move(document));
  addTab(d, {});
  return d;
}

OpenDocument* MainWindow::documentOf(const edit::Session* session) const {
  for (const auto& d : documents_)
    if (d->session.get() == session) return d.get();
  return nullptr;
}

OpenDocument* MainWindow::currentDocument() const {
  DiagramView* v = currentView();
  return v ? documentOf(&v->session()) : nullptr;
}

int MainWindow::tabCount() const {
  return tabs_->count();
}

DiagramView* MainWindow::view(int index) const {
  return qobject_cast<DiagramView*>(tabs_->widget(index));
}

DiagramView* MainWindow::currentView() const {
  return qobject_cast<DiagramView*>(tabs_->currentWidget());
}

edit::Session* MainWindow::currentSession() const {
  DiagramView* v = currentView();
  return v ? &v->session() : nullptr;
}

PlotArea* MainWindow::plotArea() const {
  OpenDocument* d = currentDocument();
  return d ? d->plots : nullptr;
}

DiagramView* MainWindow::addTab(OpenDocument* document, const edit::ComponentPath& path) {
  // A view over the component, with the window's view settings and drops from the library.
  auto* v = new DiagramView(*document->session, path, tabs_);
  v->setGridVisible(grid_->isChecked());
  v->setSnapToGrid(snap_->isChecked());
  v->setOrthogonalRouting(document->orthogonal());
  auto* drops = new ElementDropFilter(v);
  connect(drops, &ElementDropFilter::message, this, [this](const QString& text) {
    messages_->addMessage(text, MessagesPanel::Severity::Error);
  });
  connect(v, &DiagramView::message, this,
          [this](const QString& text) { messages_->addMessage(text); });
  connect(v, &DiagramView::selectionChanged, this, [this, v] {
    if (v == currentView())
      properties_->showSelection(&v->session(), v->component(), v->selection());
  });
  connect(v, &DiagramView::plotVariableRequested, this, &MainWindow::plotVariable);
  connect(v, &DiagramView::outputRequested, this, &MainWindow::makeOutput);
  connect(v, &DiagramView::openComponentRequested, this,
          [this, v](const QString& id, const QString&) { showInstance(v, id); });
  connect(v, &DiagramView::editDefinitionRequested, this,
          [this, v](const QString& id, const QString& ref) { openComponent(v, id, ref); });
  // The top tab's tooltips give the variables' values in the document's last run.
  if (path.empty() && document->insideOf == nullptr) {
    v->diagramScene().setValueLookup([document](const QString& variable) -> QString {
      if (document->plots->runs().empty()) return {};
      const NamedRun& last = document->plots->runs().back();
      if (!last.table) return {};
      const std::string column =
          columnOfVariable(*last.table, document->session->document(), variable.toStdString());
      const std::optional<double> value =
          column.empty() ? std::nullopt : columnValue(*last.table, column);
      if (!value) return {};
      return QStringLiteral("%1 (%2, t = %3 s)")
          .arg(QString::number(*value, 'g', 6), last.name)
          .arg(last.table->rows.back().front(), 0, 'g', 6);
    });
  }
  markProblems(document, v);
  const int index = tabs_->addTab(v, document->displayName());
  tabs_->setCurrentIndex(index);
  updateTitles();
  return v;
}

DiagramView* MainWindow::showComponent(edit::Session& session, const edit::ComponentPath& path) {
  // An open tab of that component, or a new one.
  for (int i = 0; i < tabCount(); ++i) {
    DiagramView* v = view(i);
    if (&v->session() == &session && v->component() == path) {
      tabs_->setCurrentIndex(i);
      return v;
    }
  }
  OpenDocument* d = documentOf(&session);
  if (!d || !componentAtPath(session.document(), path)) return nullptr;
  return addTab(d, path);
}

bool MainWindow::openComponent(DiagramView* from, const QString& elementId, const QString& ref) {
  if (!from) return false;
  // Resolve the reference as seen from the component the instance sits in.
  model::ComponentLibrary library(canvasLibraryDirs(from->session().file()));
  std::string error;
  auto target = resolveComponentTarget(from->session().document(), from->component(),
                                       ref.toStdString(), from->session().file(), library, &error);
  if (!target) {
    messages_->addMessage(tr("%1: %2").arg(elementId, QString::fromStdString(error)),
                          MessagesPanel::Severity::Error);
    return false;
  }
  if (target->local) return showComponent(from->session(), target->path) != nullptr;
  return openFile(QString::fromStdString(target->file));
}

DiagramView* MainWindow::showInstance(DiagramView* from, const QString& elementId) {
  // Its inside as this instance has it (the overrides are the parameters' values).
  if (!from) return nullptr;
  const edit::Session& session = from->session();
  std::string error;
  std::string file;  // where its references resolve from (never saved to: read-only)
  std::optional<model::Component> inside =
      instanceInside(session.document(), from->component(), elementId.toStdString(), session.file(),
                     &error, &file);
  if (!inside) {
    messages_->addMessage(tr("%1: %2").arg(elementId, QString::fromStdString(error)),
                          MessagesPanel::Severity::Error);
    return nullptr;
  }

  // A tab of its own, over a session that refuses edits; it follows the instance (below).
  OpenDocument* owner = documentOf(&session);
  const QString title = tr("%1 \u203a %2").arg(owner ? owner->displayName() : QString(), elementId);
  auto view = std::make_unique<edit::Session>(std::move(*inside), file);
  view->setReadOnly(tr("%1 is the inside of instance %2, shown read-only: use Edit definition "
                       "(context menu) to change the component it refers to")
                        .arg(title, elementId)
                        .toStdString());
  OpenDocument* d = addDocument(std::move(view), title);
  if (d) {
    d->insideOf = owner;
    d->insidePath = from->component();
    d->insideInstance = elementId.toStdString();
    if (owner != nullptr) applyRouting(documentOf(d->layoutOwner().session.get()));
  }
  messages_->addMessage(tr("Showing the inside of %1 (read-only)").arg(title));
  return d ? currentView() : nullptr;
}

void MainWindow::refreshInsidesOf(OpenDocument* document) {
  // Each read-only inside shown from `document` takes the instance as it is now; one whose
  // instance is gone (or no longer resolves) closes, with a message.
  std::vector<OpenDocument*> insides;
  for (const auto& d : documents_)
    if (d->insideOf == document) insides.push_back(d.get());
  for (OpenDocument* d : insides) {
    std::string error;
    std::optional<model::Component> inside =
        instanceInside(document->session->document(), d->insidePath, d->insideInstance,
                       document->session->file(), &error);
    if (!inside) {
      messages_->addMessageTo(
          document, tr("Closed %1: %2").arg(d->displayName(), QString::fromStdString(error)));
      removeDocument(d);
      continue;
    }
    if (model::serializeComponent(*inside) != model::serializeComponent(d->session->document()))
      d->session->replaceDocument(std::move(*inside));
  }
}

void MainWindow::newDocument() {
  // An empty model named untitled, untitled-2, ...
  ++untitledCount_;
  const QString name = untitledCount_ == 1 ? QStringLiteral("untitled")
                                           : QStringLiteral("untitled-%1").arg(untitledCount_);
  model::Component document;
  document.name = name.toStdString();
  addDocument(std::make_unique<edit::Session>(std::move(document)), name);
}

bool MainWindow::openFile(const QString& file) {
  // An open document of that file (not an instance's inside shown from it): show it.
  const QString path = QFileInfo(file).absoluteFilePath();
  for (const auto& d : documents_) {
    if (!d->session->file().empty() && !d->session->readOnly() &&
        QFileInfo(QString::fromStdString(d->session->file())).absoluteFilePath() == path) {
      showComponent(*d->session, {});
      return true;
    }
  }

  // Load; a failure shows the loader's message and leaves the window as it was.
  model::Component document;
  try {
    document = model::loadComponentFile(path.toStdString());
  } catch (const std::exception& e) {
    showError(QString::fromStdString(e.what()));
    return false;
  }

  // An untouched empty new document gives its place to the opened one.
  OpenDocument* replaced = nullptr;
  if (documents_.size() == 1 && documents_.front()->session->file().empty() &&
      !documents_.front()->session->modified() && documents_.front()->session->historySize() == 0)
    replaced = documents_.front().get();
  OpenDocument* opened =
      addDocument(std::make_unique<edit::Session>(std::move(document), path.toStdString()));
  warnOutputBlocks(opened, nullptr);
  if (replaced) removeDocument(replaced);
  RecentFiles::add(path);
  messages_->addMessage(tr("Opened %1").arg(path));
  return true;
}

bool MainWindow::save() {
  OpenDocument* d = currentDocument();
  if (!d) return false;
  if (d->session->file().empty()) return saveAs();
  return saveDocument(d, QString::fromStdString(d->session->file()));
}

bool MainWindow::saveAs(const QString& file) {
  OpenDocument* d = currentDocument();
  if (!d) return false;
  QString target = file;
  if (target.isEmpty()) {
    target = QFileDialog::getSaveFileName(this, tr("Save model as"), d->displayName(),
                                          tr("Ergon models (*.bgm)"));
    if (target.isEmpty()) return false;
    if (QFileInfo(target).suffix().isEmpty()) target += ".bgm";
  }
  return saveDocument(d, QFileInfo(target).absoluteFilePath());
}

bool MainWindow::saveDocument(OpenDocument* document, const QString& file) {
  // An instance's inside is never saved (its file is the shared definition's).
  if (document->session->readOnly()) {
    showError(tr("%1 is read-only (the inside of an instance): it is not saved")
                  .arg(document->displayName()));
    return false;
  }
  // Atomic save by the session; the recovery file is no longer needed.
  try {
    document->session->save(file.toStdString());
  } catch (const std::exception& e) {
    showError(QString::fromStdString(e.what()));
    return false;
  }
  recovery_.remove(document->recoverySlot);
  document->recoverySlot.clear();
  document->autosavedChanges = document->changes;
  RecentFiles::add(file);
  messages_->addMessage(tr("Saved %1").arg(file));
  updateTitles();
  return true;
}

bool MainWindow::confirmClose(OpenDocument* document) {
  // Ask about unsaved changes: save, discard or keep the document open.
  // A read-only inside has nothing to save (its changes are the instance's, shown again).
  if (!document->session->modified() || document->session->readOnly()) return true;
  SaveChoice choice = SaveChoice::Cancel;
  if (options_.askSave) {
    choice = options_.askSave(document->displayName());
  } else {
    const auto answer = QMessageBox::question(
        this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    choice = answer == QMessageBox::Save      ? SaveChoice::Save
             : answer == QMessageBox::Discard ? SaveChoice::Discard
                                              : SaveChoice::Cancel;
  }
  if (choice == SaveChoice::Cancel) return false;
  if (choice == SaveChoice::Discard) return true;
  if (!document->session->file().empty())
    return saveDocument(document, QString::fromStdString(document->session->file()));
  const QString target = QFileDialog::getSaveFileName(
      this, tr("Save model as"), document->displayName(), tr("Ergon models (*.bgm)"));
  return !target.isEmpty() && saveDocument(document, QFileInfo(target).absoluteFilePath());
}

bool MainWindow::closeTab(int index) {
  DiagramView* v = view(index);
  if (!v) return false;
  OpenDocument* d = documentOf(&v->session());
  // Other tabs of the same document: only this view goes.
  int tabsOfDocument = 0;
  for (int i = 0; i < tabCount(); ++i)
    tabsOfDocument += &view(i)->session() == &v->session();
  if (tabsOfDocument > 1) {
    tabs_->removeTab(index);
    delete v;
    return true;
  }
  // The document's last tab: ask, then close the document; keep one tab open.
  if (!confirmClose(d)) return false;
  recovery_.remove(d->recoverySlot);
  d->recoverySlot.clear();
  removeDocument(d);
  if (tabCount() == 0) newDocument();
  return true;
}

void MainWindow::removeDocument(OpenDocument* document) {
  // The read-only insides shown from it go first.
  for (;;) {
    auto inside = std::find_if(documents_.begin(), documents_.end(),
                               [&](const auto& d) { return d->insideOf == document; });
    if (inside == documents_.end()) break;
    removeDocument(inside->get());
  }
  // Its views first (they refer to the session), then its plots and the session.
  // Its runs are cancelled and their worker joined; what they computed goes with the
  // plots and the controller.
  document->run->cancel();
  document->run->wait();
  delete document->run;
  document->run = nullptr;
  if (replayDocument_ == document) lastRun_.reset();
  if (lastBuild_ && lastBuild_ == document->build) lastBuild_.reset();
  document->build.reset();
  messages_->forgetDocument(document);
  if (replayDocument_ == document) {
    replayDocument_ = nullptr;
    replayAction_->setEnabled(false);
  }
  if (buildDocument_ == document) buildDocument_ = nullptr;
  for (int i = tabCount(); i-- > 0;) {
    DiagramView* v = view(i);
    if (&v->session() != document->session.get()) continue;
    tabs_->removeTab(i);
    delete v;
  }
  document->session->unsubscribe(document->listener);
  recovery_.release(document->recoverySlot);
  plotStack_->removeWidget(document->plots);
  document->plots->deleteLater();
  for (auto it = documents_.begin(); it != documents_.end(); ++it) {
    if (it->get() == document) {
      documents_.erase(it);
      break;
    }
  }
  onCurrentTabChanged();
}

// Changes and titles ------------------------------------------------------------------

void MainWindow::onDocumentChanged(OpenDocument* document, const edit::Change& change) {
  ++document->changes;
  // Its tabs (and its insides') draw as its layout says, after an undo or a reload too.
  if (change.kind == edit::Change::Kind::Component || change.kind == edit::Change::Kind::Document)
    applyRouting(document);
  // The read-only insides shown from it follow their instances, once the command returned.
  if (std::any_of(documents_.begin(), documents_.end(),
                  [&](const auto& d) { return d->insideOf == document; }))
    QTimer::singleShot(0, this, [this, document] {
      // Only while the document is still open (the pointer is compared, not followed).
      for (const auto& d : documents_)
        if (d.get() == document) return refreshInsidesOf(document);
    });
  updateTitles();
  warnOutputBlocks(document, &change);

  // Tabs of definitions that are gone (an undone "make component") close, once the
  // command that removed them has returned.
  using Kind = edit::Change::Kind;
  if (change.kind == Kind::Definitions || change.kind == Kind::Document) {
    QTimer::singleShot(0, this, [this, session = document->session.get()] {
      for (int i = tabCount(); i-- > 0;) {
        DiagramView* v = view(i);
        if (&v->session() == session && !componentAtPath(session->document(), v->component())) {
          tabs_->removeTab(i);
          v->deleteLater();
        }
      }
    });
  }
  if (document != currentDocument()) return;
  updateEditActions();

  // The hierarchy and the properties shown follow the document.
  if (change.kind == Kind::Elements || change.kind == Kind::Definitions ||
      change.kind == Kind::Document)
    modelTree_->refresh();
  properties_->refresh();
  if (change.kind == Kind::Component || change.kind == Kind::Document) outputs_->refresh();

  // The document's plots: one y axis per unit of the outputs; rebuilt when their
  // specifications changed.
  document->plots->setUnits(columnUnits(document->session->document()));
  document->plots->setOutputNames(outputNames(document->session->document()));
  const std::string key = plotsKeyOf(document->session->document());
  if (key != document->plotsKey) {
    document->plotsKey = key;
    document->plots->setModelPlots(document->session->document().plots);
  }
}

void MainWindow::warnOutputBlocks(OpenDocument* document, const edit::Change* change) {
  // Output blocks of the top component placed (pasted, renamed, loaded) since the messages
  // were last cleared: one warning each. Without a change: every one (after a clear). An
  // instance's inside shows a component, whose output blocks are its ports.
  if (document->insideOf != nullptr) return;
  const std::set<std::string> blocks = topLevelOutputBlocks(document->session->document());
  std::set<std::string>& warned = document->warnedOutputBlocks;
  for (auto it = warned.begin(); it != warned.end();)
    it = blocks.count(*it) != 0 ? std::next(it) : warned.erase(it);
  using Kind = edit::Change::Kind;
  const bool concerned = change == nullptr || change->kind == Kind::Document ||
                         (change->kind == Kind::Elements && change->component.empty());
  if (!concerned) return;
  for (const std::string& id : blocks) {
    const bool named = change == nullptr || change->kind == Kind::Document ||
                       std::find(change->ids.begin(), change->ids.end(), id) != change->ids.end();
    if (!named || !warned.insert(id).second) continue;
    messages_->addMessageTo(document, outputBlockWarning(id), MessagesPanel::Severity::Warning);
  }
}

bool MainWindow::setOrthogonalRouting(bool orthogonal) {
  // One command on the document that holds the layout (an inside's: the one it is shown
  // from); its change notification redraws the tabs (applyRouting).
  OpenDocument* d = currentDocument();
  if (d == nullptr) return false;
  OpenDocument* owner = documentOf(d->layoutOwner().session.get());
  if (owner == nullptr) return false;
  if (owner->orthogonal() == orthogonal) {
    applyRouting(owner);
    return true;
  }
  model::Layout layout = owner->session->document().layout;
  layout.routing = orthogonal ? model::Routing::Orthogonal : model::Routing::Straight;
  try {
    owner->session->execute(edit::setLayout(layout));
  } catch (const Error& error) {
    messages_->addMessage(QString::fromStdString(error.what()), MessagesPanel::Severity::Error);
    applyRouting(owner);
    return false;
  }
  return true;
}

void MainWindow::applyRouting(OpenDocument* document) {
  // Every tab whose document takes its layout from `document`, and the check mark.
  for (int i = 0; i < tabCount(); ++i) {
    const OpenDocument* d = documentOf(&view(i)->session());
    if (d != nullptr && &d->layoutOwner() == document)
      view(i)->setOrthogonalRouting(document->orthogonal());
  }
  const OpenDocument* current = currentDocument();
  if (orthogonal_ && current != nullptr && orthogonal_->isChecked() != current->orthogonal()) {
    const QSignalBlocker block(orthogonal_);
    orthogonal_->setChecked(current->orthogonal());
  }
}

void MainWindow::onCurrentTabChanged() {
  // Title, history actions, docks and plots follow the current tab.
  updateTitles();
  updateEditActions();
  OpenDocument* d = currentDocument();
  if (orthogonal_) {
    const QSignalBlocker block(orthogonal_);
    orthogonal_->setChecked(d != nullptr && d->orthogonal());
  }
  DiagramView* v = currentView();
  modelTree_->showDocument(d ? d->session.get() : nullptr, d ? d->displayName() : QString());
  if (v) {
    properties_->showSelection(&v->session(), v->component(), v->selection());
    if (QAction* checked = tools_->checkedAction())
      v->setTool(static_cast<DiagramView::Tool>(checked->data().toInt()));
  } else {
    properties_->showSelection(nullptr, {}, {});
  }
  if (d) plotStack_->setCurrentWidget(d->plots);
  updateRunActions();
  // Its messages, the variables of its last build, and its outputs.
  messages_->showDocument(d);
  showVariablesOfCurrentTab();
  outputs_->showDocument(d ? d->session.get() : nullptr);
}

void MainWindow::updateTitles() {
  // Tabs: "name.bgm", "name.bgm #Cell", with "*" while modified; the window: the current.
  for (int i = 0; i < tabCount(); ++i) {
    DiagramView* v = view(i);
    OpenDocument* d = documentOf(&v->session());
    if (!d) continue;
    QString text = d->displayName();
    if (!v->component().empty()) text += " #" + pathText(v->component());
    if (d->session->modified()) text += "*";
    tabs_->setTabText(i, text);
    tabs_->setTabToolTip(i, QString::fromStdString(d->session->file()));
  }
  OpenDocument* d = currentDocument();
  if (!d) {
    setWindowTitle(tr("Ergon"));
    return;
  }
  setWindowTitle(
      QStringLiteral("%1%2 — Ergon").arg(d->displayName(), d->session->modified() ? "*" : ""));
}

void MainWindow::updateEditActions() {
  edit::Session* s = currentSession();
  undo_->setEnabled(s && s->canUndo());
  redo_->setEnabled(s && s->canRedo());
  undo_->setText(s && s->canUndo() ? tr("&Undo %1").arg(QString::fromStdString(s->undoText()))
                                   : tr("&Undo"));
  redo_->setText(s && s->canRedo() ? tr("&Redo %1").arg(QString::fromStdString(s->redoText()))
                                   : tr("&Redo"));
  undo_->setToolTip(QString(undo_->text()).remove('&'));
  redo_->setToolTip(QString(redo_->text()).remove('&'));
}

void MainWindow::showError(const QString& text) {
  // In the messages dock always; in a box (not blocking) unless the options say no.
  lastError_ = text;
  messages_->addMessage(text, MessagesPanel::Severity::Error);
  status_->setText(text.left(160));
  if (!options_.errorDialogs) return;
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Ergon"), text, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::fillRecentMenu() {
  recentMenu_->clear();
  const QStringList files = RecentFiles::list();
  for (const QString& f : files)
    recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); })
        ->setToolTip(f);
  if (files.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
  recentMenu_->addSeparator();
  recentMenu_->addAction(tr("Clear list"), this, [] { RecentFiles::clear(); });
}

// Autosave and recovery ---------------------------------------------------------------

void MainWindow::setAutosaveInterval(int seconds) {
  options_.autosaveSeconds = seconds;
  autosave_->stop();
  if (seconds > 0) autosave_->start(seconds * 1000);
}

QString MainWindow::currentRecoveryFile() const {
  OpenDocument* d = currentDocument();
  return d ? d->recoverySlot : QString();
}

void MainWindow::autosaveNow() {
  // Modified documents changed since their last autosave; saved ones need none.
  for (auto& d : documents_) {
    if (!d->session->modified() || d->session->readOnly()) {
      recovery_.remove(d->recoverySlot);
      d->recoverySlot.clear();
      continue;
    }
    if (!d->recoverySlot.isEmpty() && d->changes == d->autosavedChanges) continue;
    if (d->recoverySlot.isEmpty()) d->recoverySlot = recovery_.newSlot();
    try {
      recovery_.write(d->recoverySlot, d->session->document(),
                      QString::fromStdString(d->session->file()));
      d->autosavedChanges = d->changes;
    } catch (const std::exception& e) {
      messages_->addMessage(tr("autosave failed: %1").arg(e.what()),
                            MessagesPanel::Severity::Warning);
    }
  }
}

int MainWindow::recoverCrashedDocuments() {
  int recovered = 0;
  for (const RecoveryEntry& entry : recovery_.orphans()) {
    // Ask (or let the test's decision answer).
    const QString what = entry.originalFile.isEmpty() ? entry.name : entry.originalFile;
    bool accept = false;
    if (options_.acceptRecovery) {
      accept = options_.acceptRecovery(entry);
    } else {
      accept = QMessageBox::question(
                   this, tr("Recover unsaved changes"),
                   tr("Ergon did not exit cleanly. Recover the unsaved changes of %1, "
                      "autosaved %2?")
                       .arg(what, entry.saved.toLocalTime().toString()),
                   QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    }

    // Accepted: open it as a modified document of its original file, autosaved anew.
    if (accept) {
      try {
        model::Component document = model::loadComponentFile(entry.recoveryFile.toStdString());
        auto session =
            std::make_unique<edit::Session>(model::Component{}, entry.originalFile.toStdString());
        session->replaceDocument(std::move(document));
        OpenDocument* d =
            addDocument(std::move(session), entry.name.isEmpty() ? tr("recovered") : entry.name);
        d->changes = 1;
        messages_->addMessage(tr("Recovered %1 from %2").arg(what, entry.recoveryFile));
        ++recovered;
      } catch (const std::exception& e) {
        showError(tr("cannot recover %1: %2").arg(entry.recoveryFile, e.what()));
        continue;
      }
    }
    recovery_.discard(entry);
  }
  if (recovered > 0) {
    // Keep the recovered state safe at once, and drop an untouched empty first document.
    autosaveNow();
    for (auto& d : documents_) {
      if (d->session->file().empty() && !d->session->modified() && d->session->historySize() == 0 &&
          documents_.size() > 1) {
        removeDocument(d.get());
        break;
      }
    }
  }
  return recovered;
}

}  // namespace ergon::editor
