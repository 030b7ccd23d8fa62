#include "window/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QShowEvent>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>

#include "window/equations_window.h"
#include "window/library_panel.h"
#include "window/messages_panel.h"
#include "window/model_builder.h"
#include "window/model_tree.h"
#include "window/outputs_panel.h"
#include "window/plot_area.h"
#include "window/properties_panel.h"
#include "window/variables_panel.h"

namespace ergon::editor {

MainWindow::MainWindow(WindowOptions options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)), recovery_(options_.recoveryDirectory) {
  // Run results cross threads in queued signals.
  qRegisterMetaType<std::shared_ptr<const ergon::sim::SimulationResult>>(
      "std::shared_ptr<const ergon::sim::SimulationResult>");
  qRegisterMetaType<std::shared_ptr<const ergon::dae::BuiltModel>>(
      "std::shared_ptr<const ergon::dae::BuiltModel>");

  // The tabs of documents in the centre.
  tabs_ = new QTabWidget(this);
  tabs_->setTabsClosable(true);
  tabs_->setMovable(true);
  tabs_->setDocumentMode(true);
  setCentralWidget(tabs_);
  connect(tabs_, &QTabWidget::currentChanged, this, &MainWindow::onCurrentTabChanged);
  connect(tabs_, &QTabWidget::tabCloseRequested, this, [this](int index) { closeTab(index); });

  // Workers: builds and runs.
  builder_ = new ModelBuilder(this);
  connect(builder_, &ModelBuilder::built, this, &MainWindow::onBuilt);
  // The variables of a definition's tab: that definition built on its own.
  definitionBuilder_ = new ModelBuilder(this);
  connect(definitionBuilder_, &ModelBuilder::built, this,
          [this](std::shared_ptr<const dae::BuiltModel> model) {
            onDefinitionBuilt(std::move(model), {});
          });
  connect(definitionBuilder_, &ModelBuilder::failed, this,
          [this](const QString& error) { onDefinitionBuilt(nullptr, error); });
  connect(builder_, &ModelBuilder::failed, this, [this](const QString& error) {
    OpenDocument* failed = buildDocument_ ? buildDocument_ : currentDocument();
    messages_->addMessageTo(failed, error, MessagesPanel::Severity::Error);
    if (failed == currentDocument()) showMessagesDock();
    status_->setText(tr("Build failed"));
    buildDocument_ = nullptr;
    equationsAfterBuild_ = false;
    Q_EMIT buildFinished(false);
  });
  // Docks, actions, menus, status bar.
  createDocks();
  createActions();
  createMenus();
  createStatusBar();

  // Autosave.
  autosave_ = new QTimer(this);
  connect(autosave_, &QTimer::timeout, this, &MainWindow::autosaveNow);
  setAutosaveInterval(options_.autosaveSeconds);

  resize(1280, 860);
  newDocument();
}

MainWindow::~MainWindow() {
  // Workers end first; the views go before their sessions; autosaves stay (not a clean exit).
  for (auto& document : documents_)
    document->run->cancel();
  for (auto& document : documents_)
    document->run->wait();
  builder_->wait();
  definitionBuilder_->wait();
  autosave_->stop();
  while (tabs_->count() > 0) {
    QWidget* w = tabs_->widget(0);
    tabs_->removeTab(0);
    delete w;
  }
  for (auto& document : documents_) {
    document->session->unsubscribe(document->listener);
    recovery_.release(document->recoverySlot);
  }
}

void MainWindow::connectRun(OpenDocument* d) {
  // The document's own runs: their messages, progress (while it is shown) and results.
  d->run = new RunController(this);
  RunController* run = d->run;
  connect(run, &RunController::built, this, [this, d](const QStringList& lines) {
    for (const QString& line : lines)
      messages_->addMessageTo(d, line);
  });
  connect(run, &RunController::started, this,
          [d](std::shared_ptr<const sim::ResultTable> table, const QString& runName) {
            d->plots->addRun({runName, std::move(table)});
          });
  connect(run, &RunController::rowsAdded, this,
          [d](std::size_t first, const QString& runName) { d->plots->appendRows(runName, first); });
  connect(run, &RunController::modelBuilt, this,
          [this, d](std::shared_ptr<const dae::BuiltModel> model) {
            d->build = std::move(model);
            if (d == currentDocument()) showVariablesOfCurrentTab();
          });
  connect(run, &RunController::message, this, [this, d](const QString& text, bool warning) {
    messages_->addMessageTo(
        d, text, warning ? MessagesPanel::Severity::Warning : MessagesPanel::Severity::Info);
  });
  connect(run, &RunController::progress, this, [this, d](double t, double tEnd) {
    if (d != currentDocument()) return;
    progress_->setValue(tEnd > 0 ? static_cast<int>(1000.0 * t / tEnd) : 0);
    status_->setText(tr("Running: t = %1 s of %2 s").arg(t, 0, 'g', 4).arg(tEnd, 0, 'g', 4));
  });
  connect(run, &RunController::finished, this,
          [this, d](std::shared_ptr<const sim::SimulationResult> result, const QString& runName) {
            onRunFinished(d, std::move(result), runName);
          });
  connect(run, &RunController::failed, this, [this, d](const QString& error) {
    messages_->addMessageTo(d, error, MessagesPanel::Severity::Error);
    if (d == currentDocument()) showMessagesDock();
    status_->setText(tr("Run failed"));
    updateRunActions();
    Q_EMIT runFailed(error);
  });
}

void MainWindow::createDocks() {
  // Model tree, library (left); properties (right); messages and plots (bottom).
  auto dock = [this](const QString& title, const QString& name, QWidget* widget,
                     Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(widget);
    addDockWidget(area, d);
    return d;
  };
  modelTree_ = new ModelTree(this);
  dock(tr("Model"), "modelDock", modelTree_, Qt::LeftDockWidgetArea);
  library_ = new LibraryPanel(this);
  dock(tr("Library"), "libraryDock", library_, Qt::LeftDockWidgetArea);
  properties_ = new PropertiesPanel(this);
  properties_->setMinimumWidth(240);
  auto* propertiesDock =
      dock(tr("Properties"), "propertiesDock", properties_, Qt::RightDockWidgetArea);
  variables_ = new VariablesPanel(this);
  auto* variablesDock = dock(tr("Variables"), "variablesDock", variables_, Qt::RightDockWidgetArea);
  outputs_ = new OutputsPanel(this);
  dock(tr("Outputs"), "outputsDock", outputs_, Qt::RightDockWidgetArea);
  tabifyDockWidget(propertiesDock, variablesDock);
  propertiesDock->raise();
  messages_ = new MessagesPanel(this);
  auto* messagesDock = dock(tr("Messages"), "messagesDock", messages_, Qt::BottomDockWidgetArea);
  plotStack_ = new QStackedWidget(this);
  auto* plotsDock = dock(tr("Plots"), "plotsDock", plotStack_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(messagesDock, plotsDock);
  messagesDock->raise();

  // What the docks ask of the window.
  connect(modelTree_, &ModelTree::openDefinitionRequested, this, [this](const QStringList& path) {
    if (auto* s = currentSession()) {
      edit::ComponentPath p;
      for (const QString& name : path)
        p.push_back(name.toStdString());
      showComponent(*s, p);
    }
  });
  connect(modelTree_, &ModelTree::openFileRequested, this, &MainWindow::openFile);
  connect(library_, &LibraryPanel::placeRequested, this, [this](const model::Element& prototype) {
    forCurrentView([&](DiagramView& v) {
      v.setPlacementPrototype(prototype);
      v.setTool(DiagramView::Tool::PlaceElement);
      for (QAction* a : tools_->actions())
        a->setChecked(false);
    });
  });
  connect(properties_, &PropertiesPanel::message, this, [this](const QString& text) {
    messages_->addMessage(text, MessagesPanel::Severity::Error);
  });
  connect(properties_, &PropertiesPanel::elementRenamed, this, [this](const QString& id) {
    forCurrentView([&](DiagramView& v) { v.selectElement(id); });
  });
  connect(messages_, &MessagesPanel::messageActivated, this, &MainWindow::selectNamedElement);
  connect(messages_, &MessagesPanel::problemsChanged, this,
          [this](const void* key) { markProblems(static_cast<const OpenDocument*>(key)); });
  connect(variables_, &VariablesPanel::plotRequested, this, &MainWindow::plotVariable);
  connect(variables_, &VariablesPanel::outputRequested, this, &MainWindow::makeOutput);
  connect(variables_, &VariablesPanel::buildRequested, this, [this] {
    // In a definition's tab the definition on its own, else the document.
    DiagramView* v = currentView();
    if (v && !v->component().empty())
      buildDefinitionVariables();
    else
      buildModel();
  });
  connect(variables_, &VariablesPanel::watchedChanged, this, [this](const QStringList& columns) {
    if (OpenDocument* d = currentDocument()) d->watched = columns;
  });
  connect(outputs_, &OutputsPanel::message, this, [this](const QString& text) {
    messages_->addMessage(text, MessagesPanel::Severity::Error);
  });
}

void MainWindow::createActions() {
  // Undo and redo of the current document.
  // The tool bar's buttons say "Undo" and "Redo" (their width never changes); the menu entries
  // and the tooltips name the step (updateEditActions).
  undo_ = new QAction(tr("&Undo"), this);
  undo_->setIconText(tr("Undo"));
  undo_->setShortcut(QKeySequence::Undo);
  connect(undo_, &QAction::triggered, this, [this] {
    if (auto* s = currentSession(); s && s->canUndo()) {
      try {
        s->undo();
      } catch (const std::exception& e) {
        messages_->addMessage(QString::fromStdString(e.what()), MessagesPanel::Severity::Error);
      }
    }
  });
  redo_ = new QAction(tr("&Redo"), this);
  redo_->setIconText(tr("Redo"));
  redo_->setShortcut(QKeySequence::Redo);
  connect(redo_, &QAction::triggered, this, [this] {
    if (auto* s = currentSession(); s && s->canRedo()) {
      try {
        s->redo();
      } catch (const std::exception& e) {
        messages_->addMessage(QString::fromStdString(e.what()), MessagesPanel::Severity::Error);
      }
    }
  });

  // Editing tools: one checked at a time (none while placing from the library).
  tools_ = new QActionGroup(this);
  tools_->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  auto tool = [this](const QString& text, const QString& key, DiagramView::Tool t) {
    auto* a = new QAction(text, tools_);
    a->setCheckable(true);
    a->setData(static_cast<int>(t));
    a->setShortcut(QKeySequence(key));
    connect(a, &QAction::triggered, this, [this, a, t] {
      a->setChecked(true);
      forCurrentView([t](DiagramView& v) { v.setTool(t); });
    });
    return a;
  };
  selectTool_ = tool(tr("&Select"), "S", DiagramView::Tool::Select);
  bondTool_ = tool(tr("&Bond"), "B", DiagramView::Tool::DrawBond);
  signalTool_ = tool(tr("Si&gnal"), "G", DiagramView::Tool::DrawSignal);
  panTool_ = tool(tr("&Pan"), "H", DiagramView::Tool::Pan);
  selectTool_->setChecked(true);

  // View settings shared by every tab.
  grid_ = new QAction(tr("Show &grid"), this);
  grid_->setCheckable(true);
  grid_->setChecked(true);
  connect(grid_, &QAction::toggled, this, [this](bool on) {
    for (int i = 0; i < tabCount(); ++i)
      view(i)->setGridVisible(on);
  });
  snap_ = new QAction(tr("S&nap to grid"), this);
  snap_->setObjectName("snapAction");
  snap_->setCheckable(true);
  snap_->setChecked(true);
  connect(snap_, &QAction::toggled, this, [this](bool on) {
    for (int i = 0; i < tabCount(); ++i)
      view(i)->setSnapToGrid(on);
  });
  // The current document's routing.
  orthogonal_ = new QAction(tr("&Orthogonal lines"), this);
  orthogonal_->setCheckable(true);
  orthogonal_->setStatusTip(
      tr("Route bonds, signal links and connections with horizontal and "
         "vertical segments round the elements"));
  connect(orthogonal_, &QAction::toggled, this, [this](bool on) { setOrthogonalRouting(on); });

  // Runs.
  runAction_ = new QAction(tr("&Run…"), this);
  runAction_->setObjectName("runAction");
  runAction_->setShortcut(QKeySequence("F5"));
  connect(runAction_, &QAction::triggered, this, [this] { runWithDialog(false); });
  run3dAction_ = new QAction(tr("Run with &3D view…"), this);
  run3dAction_->setShortcut(QKeySequence("Shift+F5"));
  connect(run3dAction_, &QAction::triggered, this, [this] { runWithDialog(true); });
  cancelAction_ = new QAction(tr("&Cancel run"), this);
  cancelAction_->setEnabled(false);
  connect(cancelAction_, &QAction::triggered, this, &MainWindow::cancelRun);
}

void MainWindow::createMenus() {
  // File.
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), this, &MainWindow::newDocument, QKeySequence::New);
  file->addAction(
      tr("&Open…"), this,
      [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Open model"), {},
                                                       tr("Ergon models (*.bgm);;All files (*)"));
        if (!f.isEmpty()) openFile(f);
      },
      QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  file->addAction(tr("&Import URDF…"), this, &MainWindow::importUrdfWithDialog);
  file->addAction(tr("Open s&weep…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(
        this, tr("Open sweep (the directory ergon sweep --out wrote)"));
    if (!dir.isEmpty()) openSweep(dir);
  });
  file->addSeparator();
  file->addAction(tr("&Save"), this, &MainWindow::save, QKeySequence::Save);
  file->addAction(
      tr("Save &as…"), this, [this] { saveAs(); }, QKeySequence::SaveAs);
  file->addSeparator();
  file->addAction(tr("A&utosave interval…"), this, [this] {
    bool ok = false;
    const int seconds =
        QInputDialog::getInt(this, tr("Autosave"), tr("Seconds between autosaves (0: never):"),
                             options_.autosaveSeconds, 0, 3600, 1, &ok);
    if (!ok) return;
    setAutosaveInterval(seconds);
    QSettings().setValue(kAutosaveSetting, seconds);
  });
  file->addSeparator();
  file->addAction(tr("Export diagram as &SVG…"), this, [this] { exportDiagram(true); });
  file->addAction(tr("Export diagram as &PNG…"), this, [this] { exportDiagram(false); });
  file->addSeparator();
  file->addAction(
      tr("&Close tab"), this,
      [this] {
        if (tabs_->currentIndex() >= 0) closeTab(tabs_->currentIndex());
      },
      QKeySequence::Close);
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  // Edit: history, clipboard and selection actions forwarded to the current diagram.
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(undo_);
  edit->addAction(redo_);
  edit->addSeparator();
  auto forward = [this, edit](const QString& text, QKeySequence key,
                              std::function<void(DiagramView&)> action) {
    QAction* a = edit->addAction(text, this, [this, action] { forCurrentView(action); });
    a->setShortcut(key);
    return a;
  };
  forward(tr("Cu&t"), QKeySequence::Cut, [](DiagramView& v) { v.cutSelection(); });
  forward(tr("&Copy"), QKeySequence::Copy, [](DiagramView& v) { v.copySelection(); });
  forward(tr("&Paste"), QKeySequence::Paste, [](DiagramView& v) { v.paste(); });
  forward(tr("&Duplicate"), QKeySequence("Ctrl+D"), [](DiagramView& v) { v.duplicateSelection(); });
  forward(tr("Select &all"), QKeySequence::SelectAll, [](DiagramView& v) { v.selectAll(); });
  forward(tr("De&lete"), QKeySequence::Delete, [](DiagramView& v) { v.deleteSelection(); });
  forward(tr("&Rotate"), QKeySequence("R"), [](DiagramView& v) { v.rotateSelection(90.0); });
  forward(tr("Re&verse bond"), QKeySequence("Ctrl+R"),
          [](DiagramView& v) { v.reverseSelectedBonds(); });
  edit->addAction(tr("&Make component from selection…"), this, [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Make component"), tr("Component name:"),
                                               QLineEdit::Normal, tr("Component1"), &ok);
    if (ok && !name.isEmpty()) makeComponentFromSelection(name);
  });
  edit->addSeparator();
  // Align and distribute the selected elements (on their centres), one command each.
  QMenu* align = edit->addMenu(tr("A&lign"));
  align->setObjectName("alignMenu");
  const std::pair<QString, edit::Alignment> alignments[] = {
      {tr("Align &left"), edit::Alignment::Left},
      {tr("Align &centres"), edit::Alignment::Centre},
      {tr("Align &right"), edit::Alignment::Right},
      {tr("Align &top"), edit::Alignment::Top},
      {tr("Align &middles"), edit::Alignment::Middle},
      {tr("Align &bottom"), edit::Alignment::Bottom},
      {tr("Distribute &horizontally"), edit::Alignment::DistributeHorizontally},
      {tr("Distribute &vertically"), edit::Alignment::DistributeVertically}};
  for (const auto& [text, alignment] : alignments) {
    const edit::Alignment a = alignment;
    if (a == edit::Alignment::Top || a == edit::Alignment::DistributeHorizontally)
      align->addSeparator();
    align->addAction(text, this,
                     [this, a] { forCurrentView([a](DiagramView& v) { v.alignSelection(a); }); });
  }
  edit->addAction(
      tr("&Find element…"), this,
      [this] {
        find_->setFocus(Qt::ShortcutFocusReason);
        find_->selectAll();
      },
      QKeySequence::Find);
  edit->addSeparator();
  QMenu* toolsMenu = edit->addMenu(tr("&Tools"));
  toolsMenu->addActions(tools_->actions());

  // View: zoom, grid, docks.
  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  viewMenu->addAction(
      tr("Zoom &in"), this, [this] { forCurrentView([](DiagramView& v) { v.zoomIn(); }); },
      QKeySequence::ZoomIn);
  viewMenu->addAction(
      tr("Zoom &out"), this, [this] { forCurrentView([](DiagramView& v) { v.zoomOut(); }); },
      QKeySequence::ZoomOut);
  viewMenu->addAction(
      tr("Zoom to &fit"), this, [this] { forCurrentView([](DiagramView& v) { v.zoomToFit(); }); },
      QKeySequence("Ctrl+0"));
  viewMenu->addAction(
      tr("Zoom to &selection"), this,
      [this] { forCurrentView([](DiagramView& v) { v.zoomToSelection(); }); },
      QKeySequence("Ctrl+9"));
  viewMenu->addAction(grid_);
  viewMenu->addAction(snap_);
  viewMenu->addAction(orthogonal_);
  viewMenu->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>())
    viewMenu->addAction(d->toggleViewAction());

  // Model: parameters, build, equations, runs, plots.
  QMenu* modelMenu = menuBar()->addMenu(tr("&Model"));
  modelMenu
      ->addAction(tr("&Parameters…"), this, &MainWindow::editParameters, QKeySequence("Ctrl+P"))
      ->setObjectName("parametersAction");
  modelMenu->addSeparator();
  modelMenu->addAction(
      tr("&Build"), this, [this] { buildModel(); }, QKeySequence("Ctrl+B"));
  modelMenu->addAction(tr("&Equations"), this, &MainWindow::showEquations, QKeySequence("Ctrl+E"));
  modelMenu->addSeparator();
  modelMenu->addAction(runAction_);
  modelMenu->addAction(run3dAction_);
  modelMenu->addAction(cancelAction_);
  replayAction_ =
      modelMenu->addAction(tr("Re&play last run in 3D view"), this, &MainWindow::replayLastRun);
  replayAction_->setObjectName("replayAction");
  replayAction_->setEnabled(false);
  modelMenu->addSeparator();
  modelMenu->addAction(tr("&New plot…"), this, [this] {
    if (PlotArea* p = plotArea()) p->newPlotDialog();
  });

  // A tool bar with the tools and the run.
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("toolsBar");
  bar->addAction(undo_);
  bar->addAction(redo_);
  bar->addSeparator();
  bar->addActions(tools_->actions());
  bar->addSeparator();
  bar->addAction(runAction_);
  bar->addAction(cancelAction_);
  bar->addSeparator();
  // Find element (Ctrl+F): an id or label, Enter selects and centres it.
  find_ = new QLineEdit(bar);
  find_->setObjectName("findField");
  find_->setPlaceholderText(tr("Find element (Ctrl+F)"));
  find_->setClearButtonEnabled(true);
  find_->setMaximumWidth(220);
  connect(find_, &QLineEdit::returnPressed, this, [this] { findElement(find_->text()); });
  bar->addWidget(find_);
}

void MainWindow::createStatusBar() {
  // A message, and while running a progress bar with Cancel.
  status_ = new QLabel(tr("Ready"), this);
  statusBar()->addWidget(status_, 1);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(240);
  progress_->setTextVisible(false);
  statusBar()->addPermanentWidget(progress_);
  cancelButton_ = new QPushButton(tr("Cancel"), this);
  connect(cancelButton_, &QPushButton::clicked, this, &MainWindow::cancelRun);
  statusBar()->addPermanentWidget(cancelButton_);
  updateRunActions();
}

void MainWindow::showMessagesDock() {
  // In front of the plots it shares the bottom with, shown when it was closed.
  if (auto* dock = findChild<QDockWidget*>("messagesDock")) {
    dock->show();
    dock->raise();
  }
}

void MainWindow::showEvent(QShowEvent* event) {
  // Plots get real room: the bottom docks two fifths of the window's height at first.
  QMainWindow::showEvent(event);
  if (shownOnce_) return;
  shownOnce_ = true;
  // (once the window is laid out: the next turn of the event loop).
  QTimer::singleShot(0, this, [this] {
    if (auto* bottom = findChild<QDockWidget*>("messagesDock"))  // the tab shown of the two
      resizeDocks({bottom}, {height() * 2 / 5}, Qt::Vertical);
  });
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Every modified document may be saved, or the close cancelled.
  for (auto& document : documents_) {
    if (!confirmClose(document.get())) {
      event->ignore();
      return;
    }
  }
  // A clean exit: runs are cancelled, workers stop and the recovery files go.
  for (auto& document : documents_)
    document->run->cancel();
  for (auto& document : documents_)
    document->run->wait();
  builder_->wait();
  definitionBuilder_->wait();
  autosave_->stop();
  for (auto& document : documents_) {
    recovery_.remove(document->recoverySlot);
    document->recoverySlot.clear();
  }
  event->accept();
}

}  // namespace ergon::editor
