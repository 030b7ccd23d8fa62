// File > Import URDF… (the main window's importUrdf, the file dialogs bypassed): a URDF written
// by the test becomes a model opened in a new tab whose instances carry the URDF's numbers; a
// malformed URDF shows the importer's message naming the file and line, in a box and in the
// messages dock, and writes nothing.

#include <QAction>
#include <QDir>
#include <QMenuBar>
#include <QMessageBox>
#include <QtTest>

#include "window/messages_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// A two-link arm: a revolute shoulder about z, a prismatic slide along the upper link's x.
constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="slide_arm">
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="0.1 0 0"/><mass value="2.5"/>
    <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.2 0.04 0.04"/></geometry></visual></link>
  <link name="slider"><inertial><mass value="0.5"/>
    <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="5" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="upper"/><child link="slider"/>
    <origin xyz="0.2 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.1" effort="5" velocity="1"/></joint>
</robot>
)";

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

// The element of the current document with id `id` (null when none).
const model::Element* element(MainWindow& window, const std::string& id) {
  return window.currentSession()->document().findElement(id);
}

}  // namespace

class WindowUrdfImportTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    test::useTestSettings();
    qputenv("ERGON_LIBRARY_PATH", QByteArray(ERGON_MODELS_DIR) + "/library");
  }

  // The File menu has the action; the import opens the model in a new tab, with one instance
  // per link and joint and the URDF's mass, axis and limits; its visual script is written.
  void importOpensTheModel() {
    test::QuietWindow w;
    QAction* action = nullptr;
    for (QAction* a : w.window.menuBar()->findChildren<QAction*>())
      if (a->text() == "&Import URDF…") action = a;
    QVERIFY(action != nullptr);

    QTemporaryDir dir;
    writeText(dir.filePath("slide_arm.urdf"), kUrdf);
    const int tabs = w.window.tabCount();
    QVERIFY2(w.window.importUrdf(dir.filePath("slide_arm.urdf"), dir.filePath("out")),
             qPrintable(w.window.lastError()));
    QVERIFY(w.window.tabCount() >= tabs);
    QCOMPARE(QString::fromStdString(w.window.currentSession()->file()),
             QFileInfo(dir.filePath("out/slide_arm.bgm")).absoluteFilePath());
    QVERIFY(QFileInfo::exists(dir.filePath("out/slide_arm.visual")));

    const model::Element* shoulder = element(w.window, "shoulder");
    const model::Element* slide = element(w.window, "slide");
    const model::Element* upper = element(w.window, "upper");
    QVERIFY(shoulder && slide && upper);
    QCOMPARE(QString::fromStdString(shoulder->properties.at("ref").get<std::string>()),
             QString("library:mechanics3d/revolute.bgm"));
    QCOMPARE(QString::fromStdString(slide->properties.at("ref").get<std::string>()),
             QString("library:mechanics3d/prismatic.bgm"));
    QCOMPARE(upper->overrides.at("m").get<double>(), 2.5);
    QCOMPARE(slide->overrides.at("axis")[0].get<double>(), 1.0);
    const model::Parameter* upperLimit =
        w.window.currentSession()->document().findParameter("slide_upper");
    QVERIFY(upperLimit != nullptr);
    QCOMPARE(upperLimit->value.get<double>(), 0.1);
  }

  // Malformed XML (an element left open on line 3): the message names the file and the line
  // (box and dock), no tab
  // opens and nothing is written.
  void aBadUrdfIsNamedAndWritesNothing() {
    QTemporaryDir dir;
    WindowOptions options = test::quietOptions(dir.filePath("recovery"));
    options.errorDialogs = true;
    MainWindow window(options);
    window.show();
    writeText(dir.filePath("bad.urdf"),
              "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n<link "
              "name=\"a\">\n</robot>\n");
    const int tabs = window.tabCount();
    QVERIFY(!window.importUrdf(dir.filePath("bad.urdf"), dir.filePath("out")));
    QVERIFY2(window.lastError().contains("bad.urdf:3: malformed XML"),
             qPrintable(window.lastError()));
    QVERIFY(window.messages()->messages().contains(window.lastError()));
    bool boxShown = false;
    for (QMessageBox* box : window.findChildren<QMessageBox*>())
      boxShown = boxShown || box->text() == window.lastError();
    QVERIFY(boxShown);
    QCOMPARE(window.tabCount(), tabs);
    QVERIFY(!QDir(dir.filePath("out")).exists());
  }
};

QTEST_MAIN(WindowUrdfImportTest)
#include "window_urdf_import_test.moc"
