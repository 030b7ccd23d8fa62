// MainWindow: parameters, builds, equations, runs, plots, and the messages' elements.

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include "canvas/instance_ports.h"
#include "ergon/base/error.h"
#include "ergon/dae/equation_listing.h"
#include "ergon/edit/commands.h"
#include "run/build_summary.h"
#include "run/run_dialog.h"
#include "run/visual_coupling.h"
#include "window/component_target.h"
#include "window/equations_window.h"
#include "window/main_window.h"
#include "window/message_targets.h"
#include "window/messages_panel.h"
#include "window/model_builder.h"
#include "window/parameters_dialog.h"
#include "window/plot_area.h"
#include "window/plot_columns.h"
#include "window/problem_marks.h"
#include "window/replay_command.h"
#include "window/sweep_window.h"
#include "window/value_text.h"
#include "window/variables_panel.h"

namespace ergon::editor {

void MainWindow::forCurrentView(const std::function<void(DiagramView&)>& action) {
  // Edit actions go to the current diagram; a refused command becomes a message.
  DiagramView* v = currentView();
  if (!v) return;
  try {
    action(*v);
  } catch (const std::exception& e) {
    messages_->addMessage(QString::fromStdString(e.what()), MessagesPanel::Severity::Error);
  }
}

// Parameters ------------------------------------------------------------------------------

bool MainWindow::applyParameters(std::vector<model::Parameter> parameters) {
  DiagramView* v = currentView();
  if (!v) return false;
  try {
    v->session().execute(edit::setParameters(v->component(), std::move(parameters)));
    return true;
  } catch (const std::exception& e) {
    messages_->addMessage(QString::fromStdString(e.what()), MessagesPanel::Severity::Error);
    return false;
  }
}

void MainWindow::editParameters() {
  // The current component's parameters; OK applies them as one command.
  DiagramView* v = currentView();
  if (!v) return;
  const model::Component* c = componentAtPath(v->session().document(), v->component());
  if (!c) return;
  ParametersDialog dialog(c->parameters, this);
  if (dialog.exec() == QDialog::Accepted) applyParameters(dialog.parameters());
}

// Variables: plots and outputs -----------------------------------------------------------

QString MainWindow::keepPlot(OpenDocument* document, model::PlotSpec spec) {
  // A name no plot of the document has yet.
  std::vector<model::PlotSpec> plots = document->session->document().plots;
  auto taken = [&plots](const std::string& name) {
    return std::any_of(plots.begin(), plots.end(),
                       [&](const model::PlotSpec& p) { return p.name == name; });
  };
  const std::string base = spec.name;
  for (int n = 2; taken(spec.name); ++n)
    spec.name = base + "_" + std::to_string(n);
  plots.push_back(std::move(spec));
  try {
    document->session->execute(edit::setPlots({}, plots));
  } catch (const Error& e) {
    messages_->addMessage(QString::fromStdString(e.what()), MessagesPanel::Severity::Error);
    return {};
  }
  return QString::fromStdString(plots.back().name);
}

bool MainWindow::plotVariable(const QString& column) {
  OpenDocument* d = currentDocument();
  if (!d || column.isEmpty()) return false;
  // One series against t, named after the column; shown at once.
  model::PlotSpec spec;
  spec.name = edit::freshOutputName(model::Component{}, "plot_" + column.toStdString());
  spec.title = column.toStdString();
  spec.xLabel = "t [s]";
  spec.series.push_back({column.toStdString(), "t", ""});
  const QString name = keepPlot(d, spec);
  if (name.isEmpty()) return false;
  if (PlotWidget* p = d->plots->plot(name)) d->plots->showPlot(p);
  if (auto* plotsDock = findChild<QDockWidget*>("plotsDock")) plotsDock->raise();
  return true;
}

bool MainWindow::makeOutput(const QString& variable) {
  OpenDocument* d = currentDocument();
  if (!d || variable.isEmpty()) return false;
  // Named after the variable, with the unit the variables dock shows for it (from the dock,
  // the canvas's context menu alike; none when the dock shows none).
  const model::Component& top = d->session->document();
  model::Output output{edit::freshOutputName(top, variable.toStdString()), variable.toStdString(),
                       variables_->unitOf(variable).toStdString()};
  try {
    d->session->execute(edit::addOutput({}, output));
  } catch (const Error& e) {
    messages_->addMessage(tr("Make output: %1").arg(QString::fromStdString(e.what())),
                          MessagesPanel::Severity::Error);
    return false;
  }
  messages_->addMessage(tr("Output %1 = %2%3 declared (a column of every run, and of ergon run)")
                            .arg(QString::fromStdString(output.name), variable,
                                 output.unit.empty()
                                     ? QString()
                                     : QString(" [%1]").arg(QString::fromStdString(output.unit))));
  return true;
}

// Build and equations ------------------------------------------------------------------------

bool MainWindow::buildModel() {
  OpenDocument* d = currentDocument();
  if (!d) return false;
  if (builder_->running()) {
    messages_->addMessage(tr("A build is already running"));
    return false;
  }
  // The whole document is built, whichever of its components the tab shows.
  // Its messages start afresh (what an earlier build said may no longer hold).
  buildDocument_ = d;
  messages_->clearDocument(d);
  d->warnedOutputBlocks.clear();
  warnOutputBlocks(d, nullptr);
  messages_->addMessage(tr("Building %1…").arg(d->displayName()));
  status_->setText(tr("Building %1…").arg(d->displayName()));
  return builder_->start(d->session->document(), QString::fromStdString(d->session->file()));
}

void MainWindow::showEquations() {
  equationsAfterBuild_ = true;
  if (!buildModel()) equationsAfterBuild_ = builder_->running();
}

void MainWindow::onBuilt(std::shared_ptr<const dae::BuiltModel> model) {
  // Counts and diagnostics to the messages; the equations window when asked for.
  lastBuild_ = model;
  if (buildDocument_) {
    buildDocument_->build = model;
    if (buildDocument_ == currentDocument()) showVariablesOfCurrentTab();
  }
  const QString title =
      buildDocument_ ? buildDocument_->displayName() : QString::fromStdString(model->name);
  for (const QString& line : buildSummary(*model))
    messages_->addMessageTo(buildDocument_ ? buildDocument_ : currentDocument(), line);
  status_->setText(tr("Built %1").arg(title));
  if (equationsAfterBuild_) {
    equationsAfterBuild_ = false;
    if (equations_) equations_->close();
    equations_ = new EquationsWindow(
        title, QString::fromStdString(dae::equationListing(*model, title.toStdString())), this);
    connect(equations_, &QObject::destroyed, this, [this](QObject* o) {
      if (o == equations_) equations_ = nullptr;
    });
    equations_->show();
  }
  buildDocument_ = nullptr;
  Q_EMIT buildFinished(true);
}

// Runs -----------------------------------------------------------------------------------

bool MainWindow::startRun(const RunParameters& parameters) {
  OpenDocument* d = currentDocument();
  if (!d) return false;
  // Its messages start afresh; variables the open plots show are recorded with the outputs
  // (and named in the messages).
  messages_->clearDocument(d);
  d->warnedOutputBlocks.clear();
  warnOutputBlocks(d, nullptr);
  RunParameters run = parameters;
  if (run.libraryDirs.empty()) run.libraryDirs = canvasLibraryDirs(d->session->file());
  std::vector<model::PlotSpec> shown;
  for (PlotWidget* p : d->plots->plots())
    shown.push_back(p->spec());
  // The watched columns count as one more plot's.
  model::PlotSpec watchedColumns;
  for (const QString& column : d->watched) {
    model::PlotSeries series;
    series.y = column.toStdString();
    watchedColumns.series.push_back(std::move(series));
  }
  shown.push_back(std::move(watchedColumns));
  const std::vector<std::string> needed = variableColumns(d->session->document(), shown);
  if (!needed.empty() && !run.variables) {
    run.variables = true;
    QStringList names;
    for (const auto& n : needed)
      names << QString::fromStdString(n);
    messages_->addMessage(tr("Recording every variable for the plots of %1").arg(names.join(", ")));
  }

  // Named by what changed since the document's last run: "run 2 (k = 9, rtol 1e-09)".
  auto text = [](const model::Value& v) {
    // Numbers in the shortest text that reads back ("9", "1e-09"), the rest as written.
    if (!v.is_number()) return valueToText(v);
    std::array<char, 32> digits{};
    const auto end =
        std::to_chars(digits.data(), digits.data() + digits.size(), v.get<double>()).ptr;
    return QString::fromLatin1(digits.data(), static_cast<int>(end - digits.data()));
  };
  std::map<std::string, QString> inputs;
  for (const model::Parameter& p : d->session->document().parameters)
    inputs[p.name] = text(p.value);
  const std::pair<const char*, double> settings[] = {
      {" t_end", run.tEnd}, {" step", run.step}, {" rtol", run.rtol}, {" atol", run.atol}};
  for (const auto& [name, value] : settings)
    inputs[name] = text(model::Value(value));
  QStringList changed;
  if (!d->lastRunInputs.empty())
    for (const auto& [name, now] : inputs) {
      auto before = d->lastRunInputs.find(name);
      if (before != d->lastRunInputs.end() && before->second == now) continue;
      const bool setting = name.front() == ' ';
      changed << (setting ? QString::fromStdString(name.substr(1)) + " " + now
                          : QString::fromStdString(name) + " = " + now);
    }
  if (run.label.isEmpty()) run.label = changed.join(", ");

  // The run builds and integrates on its worker; the window shows progress meanwhile.
  QString error;
  if (!d->run->start(d->session->document(), QString::fromStdString(d->session->file()), run,
                     &error)) {
    messages_->addMessage(error, MessagesPanel::Severity::Error);
    return false;
  }
  d->lastRunInputs = std::move(inputs);
  messages_->addMessage(tr("Running %1 to t = %2 s%3…")
                            .arg(d->displayName())
                            .arg(parameters.tEnd)
                            .arg(parameters.visual ? tr(" with the 3D view") : QString()));
  updateRunActions();
  progress_->setValue(0);
  return true;
}

void MainWindow::runWithDialog(bool visual) {
  // The run dialog, defaulting to the model's run settings.
  OpenDocument* d = currentDocument();
  if (!d) return;
  RunParameters defaults = defaultRunParameters(d->session->document());
  defaults.visual = visual;
  RunDialog dialog(defaults, this);
  dialog.setPowerChoices(visualInputsOf(d->session->document()));
  if (dialog.exec() != QDialog::Accepted) return;
  const RunParameters parameters = dialog.parameters();
  // Kept: the settings become the model's (its other settings, such as max_step, stay).
  if (parameters.keep) {
    model::RunSettings settings = d->session->document().run;
    settings.tEnd = parameters.tEnd;
    settings.step = parameters.step;
    settings.rtol = parameters.rtol;
    settings.atol = parameters.atol;
    settings.present = true;
    try {
      d->session->execute(edit::setRunSettings({}, settings));
    } catch (const Error& e) {
      messages_->addMessage(QString::fromStdString(e.what()), MessagesPanel::Severity::Error);
    }
  }
  startRun(parameters);
}

void MainWindow::cancelRun() {
  OpenDocument* d = currentDocument();
  if (d && d->run && d->run->running()) {
    d->run->cancel();
    status_->setText(tr("Cancelling…"));
  }
}

RunController* MainWindow::runController() const {
  OpenDocument* d = currentDocument();
  return d ? d->run : nullptr;
}

void MainWindow::onRunFinished(OpenDocument* d, std::shared_ptr<const sim::SimulationResult> result,
                               const QString& runName) {
  // The table goes to the plots of the document that ran.
  updateRunActions();
  lastRun_ = result;
  if (!result) {
    Q_EMIT runFinished(runName);
    return;
  }
  const auto& table = result->table;
  const double tLast = table.rows.empty() || table.rows.back().empty() ? 0.0 : table.rows.back()[0];
  const bool ok = result->run.status == solver::RunStatus::Finished;
  messages_->addMessageTo(d,
                          tr("%1: %2 samples to t = %3 s in %4 s")
                              .arg(runName)
                              .arg(table.rows.size())
                              .arg(tLast, 0, 'g', 6)
                              .arg(result->solveSeconds, 0, 'g', 3),
                          ok ? MessagesPanel::Severity::Info : MessagesPanel::Severity::Warning);
  if (!result->run.message.empty())
    messages_->addMessageTo(d, QString::fromStdString(result->run.message),
                            ok ? MessagesPanel::Severity::Info : MessagesPanel::Severity::Error);
  // (the run's notes came as its messages, "run N: note: ...")
  // Streamed runs are on the plots already; a run that ended before its rows is added now.
  if (!d->plots->finishRun(runName))
    d->plots->addRun({runName, std::shared_ptr<const sim::ResultTable>(result, &result->table)});
  status_->setText(ok ? tr("%1 finished").arg(runName) : tr("%1 ended early").arg(runName));
  if (d == currentDocument()) showWatchedRun(d);
  replayDocument_ = d;
  replayAction_->setEnabled(
      !table.rows.empty() &&
      !visualScriptOf(d->session->document(), QString::fromStdString(d->session->file()))
           .isEmpty());
  Q_EMIT runFinished(runName);
}

void MainWindow::replayLastRun() {
  // The run's table goes to a file of this window's (replaced by the next replay).
  if (!lastRun_ || !replayDocument_) return;
  const QString csv =
      QDir(QDir::tempPath())
          .filePath(QString("ergon-replay-%1.csv").arg(QCoreApplication::applicationPid()));
  QString error;
  if (replayInVisualizer(replayDocument_->session->document(),
                         QString::fromStdString(replayDocument_->session->file()), lastRun_->table,
                         csv, &error))
    messages_->addMessage(tr("3D view: replaying the last run (%1)").arg(csv));
  else
    messages_->addMessage(tr("3D view: %1").arg(error), MessagesPanel::Severity::Warning);
}

SweepWindow* MainWindow::openSweep(const QString& dir) {
  // The summary (the run files are read as they are plotted); replays with the current
  // document's visual script.
  sweep::SweepSummary summary;
  try {
    summary = sweep::readSweepSummary(dir.toStdString());
  } catch (const Error& e) {
    lastError_ = QString::fromStdString(e.what());
    messages_->addMessage(tr("Open sweep: %1").arg(lastError_), MessagesPanel::Severity::Error);
    return nullptr;
  }
  const OpenDocument* d = currentDocument();
  const QString script =
      d ? visualScriptOf(d->session->document(), QString::fromStdString(d->session->file()))
        : QString();
  const std::size_t runs = summary.rows.size();
  auto* window = new SweepWindow(std::move(summary), script, this);
  window->setWindowFlag(Qt::Window);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->resize(1100, 650);
  window->show();
  messages_->addMessage(tr("Opened the sweep %1 (%2 runs)").arg(dir).arg(runs));
  return window;
}

void MainWindow::updateRunActions() {
  OpenDocument* d = currentDocument();
  const bool running = d && d->run && d->run->running();
  progress_->setVisible(running);
  cancelButton_->setVisible(running);
  cancelAction_->setEnabled(running);
  runAction_->setEnabled(!running);
  run3dAction_->setEnabled(!running);
}

// Diagram export -----------------------------------------------------------------------

void MainWindow::exportDiagram(bool svg) {
  DiagramView* v = currentView();
  OpenDocument* d = currentDocument();
  if (!v || !d) return;
  const QString suggested =
      QFileInfo(d->displayName()).completeBaseName() + (svg ? ".svg" : ".png");
  const QString file = QFileDialog::getSaveFileName(this, tr("Export diagram"), suggested,
                                                    svg ? tr("SVG (*.svg)") : tr("PNG (*.png)"));
  if (file.isEmpty()) return;
  QString error;
  const bool ok = svg ? v->exportSvg(file, &error) : v->exportPng(file, &error);
  if (ok)
    messages_->addMessage(tr("Exported %1").arg(file));
  else
    showError(error.isEmpty() ? tr("cannot write %1").arg(file) : error);
}

// Elements named by messages ---------------------------------------------------------------

bool MainWindow::makeComponentFromSelection(const QString& name) {
  DiagramView* v = currentView();
  if (!v) return false;
  const edit::Selection selection = v->selection();
  if (selection.elements.empty()) {
    messages_->addMessage(tr("Make component: select the elements it should hold first"),
                          MessagesPanel::Severity::Warning);
    return false;
  }
  // The instance: the name with a lower-case first letter and the first free number.
  const model::Component& here = v->session().component(v->component());
  std::string base = name.toStdString();
  if (!base.empty()) base[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(base[0])));
  std::string instance;
  for (int n = 1; instance.empty() || here.findElement(instance); ++n)
    instance = base + std::to_string(n);
  try {
    v->session().execute(
        edit::makeComponent(v->component(), selection, name.toStdString(), instance));
  } catch (const Error& e) {
    messages_->addMessage(tr("Make component: %1").arg(QString::fromStdString(e.what())),
                          MessagesPanel::Severity::Error);
    return false;
  }
  messages_->addMessage(
      tr("Made component %1 (instance %2)").arg(name, QString::fromStdString(instance)));
  return true;
}

bool MainWindow::findElement(const QString& text) {
  DiagramView* v = currentView();
  if (!v || text.trimmed().isEmpty()) return false;
  if (!v->findElement(text).isEmpty()) return true;
  if (text.contains('.') && selectPath(text.trimmed().split('.'))) return true;
  messages_->addMessage(tr("Find: no element matches \"%1\"").arg(text.trimmed()));
  return false;
}

bool MainWindow::selectNamedElement(const QString& message) {
  for (const QString& target : messageTargets(message))
    if (selectPath(target.split('.'))) return true;
  return false;
}

void MainWindow::markProblems(const OpenDocument* document, DiagramView* only) {
  // Only a document still open (a message may name one that was closed meanwhile).
  if (std::none_of(documents_.begin(), documents_.end(),
                   [document](const auto& d) { return d.get() == document; }))
    return;
  const QStringList problems = messages_->problems(document);
  const edit::Session& session = *document->session;
  auto mark = [&](DiagramView* v) {
    v->setProblems(problemMarks(session.document(), session.file(), v->component(), problems));
  };
  if (only) {
    mark(only);
    return;
  }
  for (int i = 0; i < tabCount(); ++i)
    if (&view(i)->session() == &session) mark(view(i));
}

bool MainWindow::selectPath(const QStringList& segments) {
  OpenDocument* d = currentDocument();
  if (!d || segments.isEmpty()) return false;

  // Walk the instances from the top: into definitions of this document, or into other
  // files; the first segment that is not an instance with more to follow is the element.
  const model::Component* top = &d->session->document();
  std::shared_ptr<const model::Component> held;  // a referenced file's component
  std::string file = d->session->file();
  bool inDocument = true;
  edit::ComponentPath path;
  const model::Component* component = top;
  model::ComponentLibrary library(canvasLibraryDirs(file));
  for (int i = 0; i < segments.size(); ++i) {
    const model::Element* element = component->findElement(segments[i].toStdString());
    if (!element) return false;
    const bool more = i + 1 < segments.size();
    if (element->kind == model::ElementKind::Component && more) {
      auto ref = element->properties.find("ref");
      if (ref != element->properties.end() && ref->second.is_string()) {
        auto target =
            resolveComponentTarget(*top, path, ref->second.get<std::string>(), file, library);
        const model::Component* next = nullptr;
        std::shared_ptr<const model::Component> nextHeld;
        if (target && target->local) {
          next = componentAtPath(*top, target->path);
        } else if (target) {
          try {
            nextHeld = library.resolve(ref->second.get<std::string>(), *component, file).component;
            next = nextHeld.get();
          } catch (const std::exception&) {
            next = nullptr;
          }
        }
        if (next && next->findElement(segments[i + 1].toStdString())) {
          if (target->local) {
            path = target->path;
          } else {
            held = nextHeld;
            top = held.get();
            file = target->file;
            path.clear();
            inDocument = false;
          }
          component = next;
          continue;
        }
      }
    }

    // The element: its component's tab (the referenced file opened when needed).
    edit::Session* session = d->session.get();
    if (!inDocument) {
      if (!openFile(QString::fromStdString(file))) return false;
      session = currentSession();
    }
    DiagramView* v = session ? showComponent(*session, path) : nullptr;
    if (!v) return false;
    v->selectElement(segments[i]);
    return true;
  }
  return false;
}

}  // namespace ergon::editor
