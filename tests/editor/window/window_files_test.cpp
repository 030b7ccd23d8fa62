// The main window's files: a file that fails to load shows the loader's message and the
// window stays usable; autosave writes a recovery file that a new window offers and
// restores; saving and a clean exit remove it; closing asks about unsaved changes.

#include "window_test_support.h"

#include <QDir>
#include <QMessageBox>
#include <QTextStream>
#include <QtTest>

#include "window/figures_command.h"
#include "window/messages_panel.h"
#include "window/recent_files.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// Writes `text` to `path`.
void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

// The recovery files (*.bgm) in a directory.
QStringList recoveryFiles(const QString& dir) {
  return QDir(dir).entryList({"*.bgm"}, QDir::Files);
}

}  // namespace

class WindowFilesTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // Malformed JSON and an unknown kind: the loader's message (file, element) in a box and
  // in the messages dock; no crash, the window goes on editing and opening.
  void brokenFiles() {
    QTemporaryDir dir;
    WindowOptions options = test::quietOptions(dir.filePath("recovery"));
    options.errorDialogs = true;
    MainWindow window(options);
    window.show();

    const QString malformed = dir.filePath("malformed.bgm");
    writeText(malformed, R"({"format": "ergon-bgm", "version": 1, "elements": [ {"id": )");
    QVERIFY(!window.openFile(malformed));
    QVERIFY(window.lastError().contains("malformed.bgm"));
    QVERIFY(window.lastError().contains("JSON"));
    bool boxShown = false;
    for (QMessageBox* box : window.findChildren<QMessageBox*>())
      boxShown = boxShown || box->text() == window.lastError();
    QVERIFY(boxShown);
    QVERIFY(window.messages()->messages().contains(window.lastError()));

    const QString unknownKind = dir.filePath("unknown-kind.bgm");
    writeText(unknownKind, R"({"format": "ergon-bgm", "version": 1, "name": "x",
      "elements": [{"id": "gizmo", "kind": "Q", "position": [0.0, 0.0]}]})");
    QVERIFY(!window.openFile(unknownKind));
    QVERIFY(window.lastError().contains("unknown-kind.bgm"));
    QVERIFY(window.lastError().contains("gizmo"));
    QVERIFY(window.messages()->messages().contains(window.lastError()));

    // Still usable: the empty document takes edits, a good file opens.
    for (QMessageBox* box : window.findChildren<QMessageBox*>())
      box->close();
    QCOMPARE(window.tabCount(), 1);
    window.currentView()->placeElement(test::libraryElement(window, "C"), QPointF(0, 0));
    QCOMPARE(window.currentSession()->document().elements.size(), size_t(1));
    const QString good = QString(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";
    QVERIFY(window.openFile(good));
    QCOMPARE(window.tabCount(), 2);
    QVERIFY(RecentFiles::list().contains(QFileInfo(good).absoluteFilePath()));
  }

  // Autosave: a recovery file beside the original path's record; a new window after a
  // crash offers it and restores the modified document; saving and clean exits remove it.
  void autosaveAndRecovery() {
    QTemporaryDir dir;
    const QString recoveryDir = dir.filePath("recovery");
    const QString file = dir.filePath("msd.bgm");
    QVERIFY(QFile::copy(QString(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm", file));

    // A window autosaving every second, its document modified.
    WindowOptions options = test::quietOptions(recoveryDir);
    options.autosaveSeconds = 1;
    auto* crashed = new MainWindow(options);
    QVERIFY(crashed->openFile(file));
    crashed->currentView()->placeElement(test::libraryElement(*crashed, "R"), QPointF(300, 300));
    const std::string modified = model::serializeComponent(crashed->currentSession()->document());
    QTRY_VERIFY_WITH_TIMEOUT(!crashed->currentRecoveryFile().isEmpty(), 5000);
    const QString slot = crashed->currentRecoveryFile();
    QVERIFY(QFile::exists(slot));
    QCOMPARE(model::serializeComponent(model::loadComponentFile(slot.toStdString())), modified);
    QVERIFY(fileTextContains(slot + ".origin.json", QFileInfo(file).fileName()));

    // Another window while it lives: nothing to recover.
    {
      MainWindow bystander(test::quietOptions(recoveryDir));
      QCOMPARE(bystander.recoverCrashedDocuments(), 0);
    }

    // The window goes without a clean exit (as in a crash): the file stays.
    delete crashed;
    QVERIFY(QFile::exists(slot));

    // A new window offers it; accepted, the document comes back modified, under its file.
    WindowOptions again = test::quietOptions(recoveryDir);
    std::vector<RecoveryEntry> offered;
    again.acceptRecovery = [&offered](const RecoveryEntry& e) {
      offered.push_back(e);
      return true;
    };
    MainWindow restored(again);
    QCOMPARE(restored.recoverCrashedDocuments(), 1);
    QCOMPARE(offered.size(), size_t(1));
    QCOMPARE(QFileInfo(offered.front().originalFile).absoluteFilePath(),
             QFileInfo(file).absoluteFilePath());
    QCOMPARE(model::serializeComponent(restored.currentSession()->document()), modified);
    QVERIFY(restored.currentSession()->modified());
    QCOMPARE(QString::fromStdString(restored.currentSession()->file()),
             QFileInfo(file).absoluteFilePath());
    QCOMPARE(restored.windowTitle(), QString("msd.bgm* — Ergon"));
    QCOMPARE(restored.tabCount(), 1);
    QVERIFY(!QFile::exists(slot));                   // the crashed window's file is gone
    QCOMPARE(recoveryFiles(recoveryDir).size(), 1);  // the restored window's own

    // Saving removes the recovery file; the file holds the recovered document.
    QVERIFY(restored.save());
    QVERIFY(recoveryFiles(recoveryDir).isEmpty());
    QCOMPARE(model::serializeComponent(model::loadComponentFile(file.toStdString())), modified);

    // A clean exit removes it too.
    restored.currentView()->placeElement(test::libraryElement(restored, "C"), QPointF(0, 300));
    restored.autosaveNow();
    QCOMPARE(recoveryFiles(recoveryDir).size(), 1);
    QVERIFY(restored.close());
    QVERIFY(recoveryFiles(recoveryDir).isEmpty());
  }

  // --figures: the model's plots written offscreen, their files listed; a model without
  // plots gets one of its outputs; a broken file gives its message and exit code 1.
  void figuresCommand() {
    QTemporaryDir dir;
    QString out, err;
    QTextStream outStream(&out), errStream(&err);
    const QString robot = QString(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm";
    const int plots = static_cast<int>(model::loadComponentFile(robot.toStdString()).plots.size());
    QVERIFY(plots >= 3);
    QCOMPARE(runFiguresCommand(dir.filePath("robot"), robot, false, outStream, errStream), 0);
    const QStringList written = out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(written.size(), plots);
    for (const QString& f : written)
      QVERIFY(QFileInfo(f).size() > 1000);

    out.clear();
    QCOMPARE(runFiguresCommand(dir.filePath("msd"), test::massSpringDamperExample(), false,
                               outStream, errStream),
             0);
    QCOMPARE(out.split('\n', Qt::SkipEmptyParts),
             QStringList{QDir(dir.filePath("msd")).filePath("outputs.png")});

    const QString broken = dir.filePath("broken.bgm");
    writeText(broken, "{");
    err.clear();
    QCOMPARE(runFiguresCommand(dir.filePath("broken"), broken, false, outStream, errStream), 1);
    QVERIFY(err.contains("broken.bgm"));
  }

  // Declined recoveries are dropped; closing with unsaved changes asks and may cancel.
  void declineAndCloseQuestions() {
    QTemporaryDir dir;
    const QString recoveryDir = dir.filePath("recovery");
    auto* crashed = new MainWindow(test::quietOptions(recoveryDir));
    crashed->currentView()->placeElement(test::libraryElement(*crashed, "I"), QPointF(0, 0));
    crashed->autosaveNow();
    QCOMPARE(recoveryFiles(recoveryDir).size(), 1);
    delete crashed;

    WindowOptions options = test::quietOptions(recoveryDir);
    int asked = 0;
    options.acceptRecovery = [&asked](const RecoveryEntry&) {
      ++asked;
      return false;
    };
    QStringList questions;
    SaveChoice answer = SaveChoice::Cancel;
    options.askSave = [&](const QString& name) {
      questions << name;
      return answer;
    };
    MainWindow window(options);
    QCOMPARE(window.recoverCrashedDocuments(), 0);
    QCOMPARE(asked, 1);
    QVERIFY(recoveryFiles(recoveryDir).isEmpty());

    // Modified: Cancel keeps the window open, Discard closes it.
    window.show();
    window.currentView()->placeElement(test::libraryElement(window, "I"), QPointF(0, 0));
    QVERIFY(!window.close());
    QCOMPARE(questions, QStringList{"untitled"});
    answer = SaveChoice::Discard;
    QVERIFY(window.close());
  }

 private:
  static bool fileTextContains(const QString& path, const QString& text) {
    return QString::fromUtf8(test::fileText(path)).contains(text);
  }
};

QTEST_MAIN(WindowFilesTest)
#include "window_files_test.moc"
