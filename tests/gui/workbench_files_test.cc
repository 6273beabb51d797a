// The workbench's files: every sample opened and saved without edits reads back to the same
// spec (FormatModelText, which covers every field), an edited model saved and reopened keeps
// the edit and the graph layout, autosave survives a real SIGKILL of the process and the next
// start restores it, and a screenshot of the window on a sample (left in the scratch directory
// to look at) is not blank.
#include <QImage>
#include <QMimeData>
#include <QProcess>
#include <QUndoStack>
#include <csignal>

#include "app/workbench/autosave.h"
#include "app/workbench/cli_commands.h"
#include "app/workbench/file_controller.h"
#include "app/workbench/graph_edit_controller.h"
#include "app/workbench/main_window.h"
#include "app/workbench/spec_commands.h"
#include "core/io/model_file.h"
#include "tests/gui/workbench_test_util.h"

using flexdyn::workbench::Autosaver;
using flexdyn::workbench::MainWindow;
namespace t = flexdyn::workbench::test;

namespace {

std::string ReadAsText(const QString& path) {
  flexdyn::Diagnostics diagnostics;
  const flexdyn::ModelSpec spec = flexdyn::io::ReadModelFile(path.toStdString(), &diagnostics);
  if (diagnostics.has_errors()) return "errors: " + diagnostics.FormatAll();
  return flexdyn::io::FormatModelText(spec);
}

// The crash child: opens a sample, edits it, autosaves into `dir` and kills itself.
int CrashChild(const QString& dir) {
  MainWindow window(QString(), 0);
  flexdyn::Diagnostics diagnostics;
  window.document()->load(t::SamplePath("dual_spin_damper.yaml"), &diagnostics);
  const auto* mass = flexdyn::io::FindField(flexdyn::io::SpecSection::kBody, "mass");
  flexdyn::workbench::PushFieldEdit(window.document(), {flexdyn::io::SpecSection::kBody, 1}, *mass, 3.25, 0);
  Autosaver autosaver(window.document(), 3600 * 1000, dir);
  if (!autosaver.autosaveNow()) return 2;
  std::raise(SIGKILL);  // no destructor runs: the recovery file stays, as after a crash
  return 3;
}

}  // namespace

class WorkbenchFilesTest : public QObject {
  Q_OBJECT

 private slots:
  void everySampleSavesToAnIdenticalSpec() {
    const QString dir = t::ScratchDir("roundtrip");
    for (const QString& path : t::SampleFiles()) {
      MainWindow w(QString(), 0);
      QVERIFY(w.files()->open(path));
      const QString copy = dir + "/" + QFileInfo(path).fileName();
      QVERIFY(w.files()->saveTo(copy));
      QVERIFY(!w.document()->isDirty());
      QCOMPARE(QString::fromStdString(ReadAsText(copy)), QString::fromStdString(ReadAsText(path)));
    }
  }

  void editedModelReopensWithEditAndLayout() {
    const QString dir = t::ScratchDir("edited");
    MainWindow w(QString(), 0);
    QVERIFY(w.files()->open(t::SamplePath("dual_spin_damper.yaml")));
    const auto* mass = flexdyn::io::FindField(flexdyn::io::SpecSection::kBody, "mass");
    flexdyn::workbench::PushFieldEdit(w.document(), {flexdyn::io::SpecSection::kBody, 0}, *mass, 420.0, 0);
    w.graphEdits()->tidy();
    QVERIFY(w.document()->isDirty());
    QVERIFY(w.files()->saveTo(dir + "/edited.yaml"));
    MainWindow reopened(QString(), 0);
    QVERIFY(reopened.files()->open(dir + "/edited.yaml"));
    QCOMPARE(reopened.document()->spec().bodies[0].mass, 420.0);
    QCOMPARE(reopened.document()->spec().layout.node_positions.size(), size_t(3));
    QCOMPARE(QString::fromStdString(flexdyn::io::FormatModelText(reopened.document()->spec())),
             QString::fromStdString(flexdyn::io::FormatModelText(w.document()->spec())));
  }

  // A model file dropped on the window opens; Revert throws the edits away.
  void dropOpensAndRevertDiscards() {
    MainWindow w(QString(), 0);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(t::SamplePath("four_bar.yaml"))});
    QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &drop);
    QCOMPARE(w.document()->path(), t::SamplePath("four_bar.yaml"));
    const std::string original = flexdyn::io::FormatModelText(w.document()->spec());
    w.graphEdits()->addBody(QPointF(0, 0));
    QVERIFY(w.document()->isDirty());
    w.files()->revert();
    QVERIFY(!w.document()->isDirty());
    QCOMPARE(QString::fromStdString(flexdyn::io::FormatModelText(w.document()->spec())),
             QString::fromStdString(original));
    QVERIFY(w.files()->recentFiles().contains(t::SamplePath("four_bar.yaml")));
  }

  void autosaveSurvivesSigkill() {
    const QString dir = t::ScratchDir("recovery");
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedChannels);
    child.start(QCoreApplication::applicationFilePath(), {"--crash-child", dir});
    QVERIFY(child.waitForFinished(20000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    const auto files = Autosaver::FindRecoveryFiles(dir);
    QCOMPARE(files.size(), 1);
    QCOMPARE(files.front().original_path, t::SamplePath("dual_spin_damper.yaml"));
    MainWindow w(QString(), 0);
    flexdyn::Diagnostics diagnostics;
    QVERIFY(w.document()->loadRecovered(files.front().recovery_path, files.front().original_path, &diagnostics));
    QVERIFY(!diagnostics.has_errors());
    QCOMPARE(w.document()->spec().bodies[1].mass, 3.25);
    QVERIFY(w.document()->isDirty());
    QCOMPARE(w.document()->path(), t::SamplePath("dual_spin_damper.yaml"));
    Autosaver::Discard(files.front());
    QCOMPARE(Autosaver::FindRecoveryFiles(dir).size(), 0);
  }

  void cleanDocumentLeavesNoRecoveryFile() {
    const QString dir = t::ScratchDir("recovery-clean");
    MainWindow w(QString(), 0);
    QVERIFY(w.files()->open(t::SamplePath("rigid_tumbler.yaml")));
    {
      Autosaver autosaver(w.document(), 3600 * 1000, dir);
      const auto* t_end = flexdyn::io::FindField(flexdyn::io::SpecSection::kSimulation, "t_end");
      flexdyn::workbench::PushFieldEdit(w.document(), {flexdyn::io::SpecSection::kSimulation, -1}, *t_end, 5.0, 0);
      QVERIFY(autosaver.autosaveNow());
      QCOMPARE(Autosaver::FindRecoveryFiles(dir).size(), 1);
      w.document()->undoStack()->undo();  // clean again
      QCOMPARE(Autosaver::FindRecoveryFiles(dir).size(), 0);
    }
  }

  // The exported command lines run: the simulate line of an edited, saved model produces the
  // CSV with the edited end time.
  void commandLinesRunTheModel() {
    const QString dir = t::ScratchDir("commands");
    MainWindow w(QString(), 0);
    QVERIFY(w.files()->open(t::SamplePath("rigid_tumbler.yaml")));
    const auto* t_end = flexdyn::io::FindField(flexdyn::io::SpecSection::kSimulation, "t_end");
    flexdyn::workbench::PushFieldEdit(w.document(), {flexdyn::io::SpecSection::kSimulation, -1}, *t_end, 1.5, 0);
    QVERIFY(w.files()->saveTo(dir + "/tumbler.yaml"));
    const QStringList lines = flexdyn::workbench::CliCommandLines(w.document()->spec(), w.document()->path()).split('\n');
    QString simulate;
    for (const QString& line : lines)
      if (line.startsWith("flexdyn-cli simulate")) simulate = line;
    QVERIFY(simulate.contains("--t-end 1.5"));
    simulate.replace(0, QString("flexdyn-cli").size(), QStringLiteral(FLEXDYN_CLI_PATH));
    QProcess shell;
    shell.setWorkingDirectory(dir);
    shell.start("/bin/sh", {"-c", simulate});
    QVERIFY(shell.waitForFinished(60000));
    QCOMPARE(shell.exitCode(), 0);
    QFile csv(dir + "/tumbler.csv");
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> rows = csv.readAll().trimmed().split('\n');
    QCOMPARE(rows.last().split(',').first().toDouble(), 1.5);
  }

  void screenshotOfASample() {
    MainWindow w(QString(), 0);
    w.resize(1500, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.files()->open(t::SamplePath("hub_appendage.yaml")));
    w.showStartPage(false);
    QVERIFY(t::WaitCompiled(w.document()));
    QApplication::processEvents();
    const QImage image = w.grab().toImage();
    const QString file = t::ScratchDir("screenshots") + "/workbench_hub_appendage.png";
    QVERIFY(image.save(file));
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
      for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 20, qPrintable(QString("%1 colours only").arg(colours.size())));
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  if (argc == 3 && QString(argv[1]) == "--crash-child") return CrashChild(argv[2]);
  WorkbenchFilesTest test;
  return flexdyn::workbench::test::RunTest(&test, argc, argv);
}

#include "workbench_files_test.moc"
