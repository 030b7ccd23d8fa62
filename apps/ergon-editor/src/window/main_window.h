#pragma once
// The editor's main window: model documents in tabs (a DiagramView per component shown),
// docks for the model tree, the library, the selection's properties, messages and plots;
// the File, Edit, View and Model menus; autosave and crash recovery; builds and runs on
// worker threads with progress and Cancel in the status bar.

#include <QMainWindow>
#include <QPointer>
#include <memory>
#include <vector>

#include "canvas/diagram_view.h"
#include "ergon/edit/commands.h"
#include "run/run_controller.h"
#include "window/open_document.h"
#include "window/recovery_store.h"
#include "window/window_options.h"

class QAction;
class QActionGroup;
class QLabel;
class QLineEdit;
class QMenu;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTabWidget;
class QTimer;

namespace ergon::editor {

class EquationsWindow;
class LibraryPanel;
class MessagesPanel;
class ModelBuilder;
class ModelTree;
class OutputsPanel;
class PlotArea;
class PropertiesPanel;
class SweepWindow;
class VariablesPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(WindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Documents ------------------------------------------------------------------------

  /// Opens a .bgm file in a new tab (or shows it when open). A file that fails to load
  /// shows the loader's message (box and messages dock); returns false then.
  bool openFile(const QString& file);
  void newDocument();
  /// Saves the current document (asks for a name when it has none).
  bool save();
  /// Saves the current document as `file` (empty: asks with a file dialog).
  bool saveAs(const QString& file = {});
  /// Closes a tab; the document's last tab asks to save its changes. False: cancelled.
  bool closeTab(int index);

  /// Imports the URDF robot `urdf` into `dir` (libs/urdf, as ergon import-urdf with its
  /// defaults: DIR/NAME.bgm, NAME.visual, meshes/) and opens the model in a new tab. A URDF
  /// that is refused writes nothing and shows the importer's message (file and line; box and
  /// messages dock); returns false then. File > Import URDF… asks for both with file dialogs.
  bool importUrdf(const QString& urdf, const QString& dir);
  void importUrdfWithDialog();

  /// Opens the sweep directory `dir` that ergon sweep wrote (File > Open sweep…) in a window
  /// of its own; its runs replay with the current document's visual script. Returns the
  /// window; null, with the reason in the messages and lastError(), when DIR holds no sweep.
  SweepWindow* openSweep(const QString& dir);

  int tabCount() const;
  DiagramView* view(int index) const;
  DiagramView* currentView() const;
  edit::Session* currentSession() const;
  /// The tab showing `path` of `session` (opened when needed), made current.
  DiagramView* showComponent(edit::Session& session, const edit::ComponentPath& path);
  /// Opens the component an instance refers to: a definition in a tab on the same session,
  /// another file as a document of its own.
  bool openComponent(DiagramView* from, const QString& elementId, const QString& ref);
  /// Goes down into instance `elementId` of `from`'s component: a read-only tab of THIS
  /// instance's inside (its component with the instance's overrides as its parameter
  /// values), titled "file › instance"; editing it is refused with a message ("Edit
  /// definition", openComponent, is the explicit way to change the shared definition).
  /// Double-click on an instance does this. Returns the tab, null (message) when the
  /// instance does not resolve.
  DiagramView* showInstance(DiagramView* from, const QString& elementId);
  /// Selects the element a message names ("comp.path.elem"); false when none is found.
  bool selectNamedElement(const QString& message);
  /// Find element: selects and centres, in the current tab, the element whose id or label is
  /// `text` (DiagramView::findElement), or the element a dotted path names from the top
  /// ("cell2.spring"); false, with a message, when none matches.
  bool findElement(const QString& text);
  /// The tool bar's find field (Ctrl+F puts the focus there).
  QLineEdit* findField() const { return find_; }
  /// Makes a component `name` (a definition of this document) from the current view's
  /// selection, replaced by an instance of it; one command. False (message in the dock) when
  /// refused. The menu entry asks for the name.
  bool makeComponentFromSelection(const QString& name);

  /// Orthogonal routes (or straight lines) in every tab of the current document (View >
  /// Orthogonal lines): the document's layout, saved in its file, set by one undo step
  /// (edit::setLayout). An instance's inside follows, and sets, the document it is shown
  /// from. False (message) when refused.
  bool setOrthogonalRouting(bool orthogonal);

  // Docks ----------------------------------------------------------------------------

  MessagesPanel* messages() const { return messages_; }
  PropertiesPanel* properties() const { return properties_; }
  LibraryPanel* library() const { return library_; }
  ModelTree* modelTree() const { return modelTree_; }
  VariablesPanel* variables() const { return variables_; }
  OutputsPanel* outputs() const { return outputs_; }
  /// The current document's results.
  PlotArea* plotArea() const;

  // Model ----------------------------------------------------------------------------

  /// Replaces the current component's parameters (one command); false when refused.
  bool applyParameters(std::vector<model::Parameter> parameters);
  /// Plots result column `column` (an output's name or a variable's hierarchical name)
  /// against t in a new plot of the current document (kept in it: one undo step). A column
  /// the last run did not record shows as missing until the next run, which records it.
  bool plotVariable(const QString& column);
  /// Declares `variable` (hierarchical name) as an output of the current document, named
  /// after it ("mass.f" -> "mass_f"); one undo step. False (message) when refused.
  bool makeOutput(const QString& variable);
  /// The Parameters… dialog on the current component.
  void editParameters();
  /// Builds the current document on a worker thread; the result goes to the messages.
  bool buildModel();
  /// Builds, then shows the equations window.
  void showEquations();
  /// Runs the current document; its results are added to its plots when it finishes.
  bool startRun(const RunParameters& parameters);
  /// The run dialog, then the run (`visual`: with the 3D view).
  void runWithDialog(bool visual = false);
  void cancelRun();
  /// The current document's runs (each document has its own, counted "run 1", "run 2", ...).
  RunController* runController() const;
  ModelBuilder* builder() const { return builder_; }
  EquationsWindow* equationsWindow() const { return equations_; }
  /// The last successful build (null before).
  std::shared_ptr<const dae::BuiltModel> lastBuild() const { return lastBuild_; }
  /// The last run's result (null before).
  std::shared_ptr<const sim::SimulationResult> lastRun() const { return lastRun_; }

  // Autosave and recovery -------------------------------------------------------------

  void setAutosaveInterval(int seconds);
  /// Writes every modified document's recovery file now.
  void autosaveNow();
  /// Offers the recovery files left by a crash; opens those accepted. Returns how many.
  int recoverCrashedDocuments();
  RecoveryStore& recoveryStore() { return recovery_; }
  /// The recovery file of the current document ("" when not autosaved).
  QString currentRecoveryFile() const;
  /// The last error shown (load or save).
  QString lastError() const { return lastError_; }

 Q_SIGNALS:
  void buildFinished(bool ok);
  void runFinished(const QString& runName);
  void runFailed(const QString& error);

 protected:
  void closeEvent(QCloseEvent* event) override;
  /// The first show gives the bottom docks (messages, plots) two fifths of the height.
  void showEvent(QShowEvent* event) override;

 public Q_SLOTS:
  /// Opens ergon-visual on the last run's table (play, pause, time slider).
  void replayLastRun();

 private:
  // Construction (main_window.cpp).
  void createDocks();
  void createActions();
  void createMenus();
  void createStatusBar();
  /// Brings the messages dock to the front (a build or run of the current document failed:
  /// its message must not hide behind the plots).
  void showMessagesDock();

  // Documents and tabs (main_window_documents.cpp).
  OpenDocument* addDocument(std::unique_ptr<edit::Session> session, const QString& untitled = {});
  OpenDocument* documentOf(const edit::Session* session) const;
  OpenDocument* currentDocument() const;
  DiagramView* addTab(OpenDocument* document, const edit::ComponentPath& path);
  void removeDocument(OpenDocument* document);
  /// The read-only insides shown from `document` take its instances' overrides again.
  void refreshInsidesOf(OpenDocument* document);
  bool saveDocument(OpenDocument* document, const QString& file);
  bool confirmClose(OpenDocument* document);
  void onDocumentChanged(OpenDocument* document, const edit::Change& change);
  /// Warns in `document`'s messages of each `output` block of its top component that `change`
  /// placed (nullptr: of every one not warned of since the messages were cleared).
  void warnOutputBlocks(OpenDocument* document, const edit::Change* change);
  void onCurrentTabChanged();
  /// The tabs of `document` and of the insides shown from it draw as its layout says; the
  /// View menu's check mark follows the current document's.
  void applyRouting(OpenDocument* document);
  void updateTitles();
  void updateEditActions();
  void showError(const QString& text);
  void fillRecentMenu();

  // Model, runs and messages (main_window_model.cpp).
  void onBuilt(std::shared_ptr<const dae::BuiltModel> model);
  void connectRun(OpenDocument* document);
  void onRunFinished(OpenDocument* document, std::shared_ptr<const sim::SimulationResult> result,
                     const QString& runName);
  /// Keeps `spec` in `document`'s plots (a fresh name when taken): one command. Returns
  /// the name kept ("" when refused, with a message).
  QString keepPlot(OpenDocument* document, model::PlotSpec spec);
  /// Run, Cancel and the progress bar follow the current document's runs.
  void updateRunActions();
  void forCurrentView(const std::function<void(DiagramView&)>& action);
  bool selectPath(const QStringList& segments);
  /// Marks on `document`'s tabs (or on `only`, a tab being made) the elements its errors and
  /// warnings name.
  void markProblems(const OpenDocument* document, DiagramView* only = nullptr);

  // The variables dock (main_window_variables.cpp).
  /// The dock for the current tab: in a document's top tab (or an instance's inside) its last
  /// build; in a definition's tab the definition built on its own (buildDefinitionVariables),
  /// or why it does not build alone; the watched values of the document's last run.
  void showVariablesOfCurrentTab();
  /// Builds the current tab's definition on its own (as a model of its own, with the
  /// definitions it can reach) for the variables dock.
  void buildDefinitionVariables();
  void onDefinitionBuilt(std::shared_ptr<const dae::BuiltModel> model, const QString& error);
  /// The watched values from `document`'s last run.
  void showWatchedRun(OpenDocument* document);
  void exportDiagram(bool svg);

  WindowOptions options_;
  RecoveryStore recovery_;
  std::vector<std::unique_ptr<OpenDocument>> documents_;
  int untitledCount_ = 0;
  QString lastError_;

  QTabWidget* tabs_ = nullptr;
  MessagesPanel* messages_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  LibraryPanel* library_ = nullptr;
  ModelTree* modelTree_ = nullptr;
  VariablesPanel* variables_ = nullptr;
  OutputsPanel* outputs_ = nullptr;
  QStackedWidget* plotStack_ = nullptr;
  EquationsWindow* equations_ = nullptr;

  QTimer* autosave_ = nullptr;
  ModelBuilder* builder_ = nullptr;
  ModelBuilder* definitionBuilder_ = nullptr;  ///< a definition's own build (variables dock)
  QPointer<DiagramView> definitionView_;       ///< the tab that build is for
  bool definitionAgain_ = false;               ///< another tab asked while it was going
  OpenDocument* replayDocument_ = nullptr;     ///< the document whose run lastRun_ is
  OpenDocument* buildDocument_ = nullptr;
  bool equationsAfterBuild_ = false;
  bool shownOnce_ = false;  ///< the docks were given their first sizes
  std::shared_ptr<const dae::BuiltModel> lastBuild_;
  std::shared_ptr<const sim::SimulationResult> lastRun_;

  QMenu* recentMenu_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QAction* grid_ = nullptr;
  QAction* snap_ = nullptr;
  QAction* orthogonal_ = nullptr;  ///< the current document's routing (its tabs follow it)
  QActionGroup* tools_ = nullptr;
  QAction* selectTool_ = nullptr;
  QAction* bondTool_ = nullptr;
  QAction* signalTool_ = nullptr;
  QAction* panTool_ = nullptr;
  QAction* runAction_ = nullptr;
  QAction* run3dAction_ = nullptr;
  QAction* replayAction_ = nullptr;  ///< the last run in ergon-visual's replay window
  QAction* cancelAction_ = nullptr;
  QLineEdit* find_ = nullptr;
  QLabel* status_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
};

}  // namespace ergon::editor
