// Runs from the workbench (app/workbench/run_manager.h, run_panel.h): rows arrive while the run
// goes, cancel keeps a prefix of the uncancelled run, a failing model shows the core's message,
// two documents run at once, edits never reach a running snapshot, and a run exported as CSV
// equals flexdyn-cli simulate's file and reads back.
#include <QAction>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QProgressBar>
#include <QTableWidget>

#include "app/workbench/run_docks.h"
#include "app/workbench/run_panel.h"
#include "app/workbench/spec_commands.h"
#include "widgets/decimated_curve.h"
#include "widgets/monitor_panel.h"
#include "widgets/monitor_plot.h"
#include "core/integration/simulator.h"
#include "workbench_test_util.h"

namespace t = flexdyn::workbench::test;
using flexdyn::workbench::MainWindow;
using flexdyn::workbench::RunManager;
using flexdyn::workbench::RunOptions;
using flexdyn::workbench::RunPanel;
using flexdyn::workbench::RunState;

namespace {

RunPanel* PanelOf(MainWindow* w) { return w->runDocks()->runPanel(); }
RunManager* RunsOf(MainWindow* w) { return w->runDocks()->runs(); }

// Options making `sample` run for a while (t_end s) so that it can be watched and cancelled.
void SetEndTime(MainWindow* w, double t_end) {
  RunOptions options = PanelOf(w)->options();
  options.simulation.t_end = t_end;
  PanelOf(w)->setOptions(options);
}

bool WaitFinished(RunManager* runs, int id, int timeout_ms = 60000) {
  return QTest::qWaitFor([runs, id] { return !runs->isRunning(id); }, timeout_ms);
}

}  // namespace

class WorkbenchRunTest : public QObject {
  Q_OBJECT

 private slots:
  // Run from the toolbar action: rows reach the history (the plots' source) while the worker
  // is still integrating, and the progress bar moves.
  void rowsArriveWhileRunning() {
    auto w = t::OpenSampleWindow("spinning_beam.yaml");
    QVERIFY(w);
    SetEndTime(w.get(), 2000.0);
    PanelOf(w.get())->runAction()->trigger();
    const int id = PanelOf(w.get())->currentRun();
    QVERIFY(id != 0);
    RunManager* runs = RunsOf(w.get());
    const auto history = runs->run(id)->history;
    QVERIFY(QTest::qWaitFor([&] { return history->num_rows() >= 3; }, 20000));
    QVERIFY(runs->isRunning(id));
    const int seen = history->num_rows();
    QVERIFY(QTest::qWaitFor([&] { return history->num_rows() > seen; }, 20000));
    QVERIFY(runs->isRunning(id));
    // The monitors plot the rows while the run goes: the H curve grows across polls.
    flexdyn::widgets::MonitorPlot* h_plot =
        w->runDocks()->monitors()->plot(flexdyn::widgets::MonitorPanel::Monitor::kAngularMomentum);
    QVERIFY(h_plot);
    auto h_samples = [&]() -> size_t {
      for (auto* curve : h_plot->curves())
        if (curve->runId() == id) return curve->dataSize();
      return 0;
    };
    QVERIFY(QTest::qWaitFor([&] { return h_samples() >= 2; }, 20000));
    const size_t plotted = h_samples();
    QVERIFY(QTest::qWaitFor([&] { return h_samples() > plotted; }, 20000));
    QVERIFY(runs->isRunning(id));
    QVERIFY(QTest::qWaitFor([&] { return PanelOf(w.get())->progressBar()->value() > 0 ||
                                         runs->progressTime(id) > 0; }, 5000));
    QVERIFY(PanelOf(w.get())->progressBar()->format().contains("left"));
    PanelOf(w.get())->cancelAction()->trigger();
    QVERIFY(WaitFinished(runs, id));
    QCOMPARE(runs->run(id)->state, RunState::kCancelled);
  }

  // Cancel mid-run: the rows kept are exactly the first rows of the same run left to finish.
  void cancelKeepsThePrefix() {
    auto w = t::OpenSampleWindow("spinning_beam.yaml");
    QVERIFY(w);
    SetEndTime(w.get(), 20.0);
    const int id = PanelOf(w.get())->startRun();
    QVERIFY(id != 0);
    RunManager* runs = RunsOf(w.get());
    const auto history = runs->run(id)->history;
    QVERIFY(QTest::qWaitFor([&] { return history->num_rows() >= 20; }, 30000));
    QVERIFY(runs->isRunning(id));
    QElapsedTimer cancel_wall;
    cancel_wall.start();
    runs->cancel(id);
    QVERIFY(WaitFinished(runs, id));
    // The benchmark measures the latency (target 200 ms); here only a hang would fail.
    QVERIFY2(cancel_wall.elapsed() < 5000, qPrintable(QString::number(cancel_wall.elapsed())));
    const flexdyn::workbench::RunRecord* record = runs->run(id);
    QCOMPARE(record->state, RunState::kCancelled);
    QVERIFY(PanelOf(w.get())->statusLabel()->text().contains("cancelled"));
    const int kept = history->num_rows();
    QVERIFY(kept >= 20);
    QVERIFY(history->Row(kept - 1)(0) < 20.0);

    flexdyn::integration::TimeHistory full;
    const auto result = flexdyn::integration::Simulate(record->model, record->options.simulation, &full);
    QCOMPARE(result.status, flexdyn::integration::RunStatus::kCompleted);
    QVERIFY(full.num_rows() > kept);
    for (int i = 0; i < kept; ++i)
      QVERIFY2(full.Row(i) == history->Row(i), qPrintable(QString("row %1").arg(i)));
  }

  // A model the integrator cannot advance: the run fails with the core's message (when and
  // why), shown in the panel, and keeps the rows it had.
  void failureShowsTheMessage() {
    auto w = std::make_unique<MainWindow>(QString(), 0);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    flexdyn::Diagnostics diagnostics;
    QVERIFY(w->document()->load(QStringLiteral(FLEXDYN_SOURCE_DIR) +
                                    "/tests/validation/bad_input/data/stiff_spring_1e23.yaml",
                                &diagnostics));
    QVERIFY(t::WaitCompiled(w->document()));
    const int id = PanelOf(w.get())->startRun();
    QVERIFY(id != 0);
    RunManager* runs = RunsOf(w.get());
    QVERIFY(WaitFinished(runs, id));
    const flexdyn::workbench::RunRecord* record = runs->run(id);
    QCOMPARE(record->state, RunState::kFailed);
    QVERIFY(record->message.contains("at t = "));
    QCOMPARE(record->history->num_rows(), 1);
    const QString shown = PanelOf(w.get())->statusLabel()->text();
    QVERIFY2(shown.contains("failed") && shown.contains(record->message), qPrintable(shown));
    QCOMPARE(PanelOf(w.get())->runTable()->item(0, 1)->text(), QString("failed"));
  }

  // A model with errors does not run; the panel says why.
  void modelWithErrorsDoesNotRun() {
    auto w = t::OpenSampleWindow("rigid_tumbler.yaml");
    QVERIFY(w);
    const auto* mass = flexdyn::io::FindField(flexdyn::io::SpecSection::kBody, "mass");
    QVERIFY(mass);
    flexdyn::workbench::PushFieldEdit(w->document(), {flexdyn::io::SpecSection::kBody, 0}, *mass, -1.0, 0);
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY(w->document()->hasErrors());
    QCOMPARE(PanelOf(w.get())->startRun(), 0);
    QVERIFY(PanelOf(w.get())->statusLabel()->text().contains("errors"));
  }

  // Two documents (windows) run at the same time; each gives the rows of its own model.
  void twoDocumentsRunAtOnce() {
    auto a = t::OpenSampleWindow("spinning_beam.yaml");
    auto b = t::OpenSampleWindow("hub_appendage.yaml");
    QVERIFY(a && b);
    // Long runs first: both histories grow during the same wait, i.e. both workers integrate.
    SetEndTime(a.get(), 2000.0);
    SetEndTime(b.get(), 2000.0);
    const int long_a = PanelOf(a.get())->startRun();
    const int long_b = PanelOf(b.get())->startRun();
    const auto ha = RunsOf(a.get())->run(long_a)->history, hb = RunsOf(b.get())->run(long_b)->history;
    QVERIFY(QTest::qWaitFor([&] { return ha->num_rows() >= 3 && hb->num_rows() >= 3; }, 30000));
    const int na = ha->num_rows(), nb = hb->num_rows();
    QVERIFY(QTest::qWaitFor([&] { return ha->num_rows() > na && hb->num_rows() > nb; }, 30000));
    QVERIFY(RunsOf(a.get())->isRunning(long_a) && RunsOf(b.get())->isRunning(long_b));
    RunsOf(a.get())->cancel(long_a);
    RunsOf(b.get())->cancel(long_b);
    QVERIFY(WaitFinished(RunsOf(a.get()), long_a));
    QVERIFY(WaitFinished(RunsOf(b.get()), long_b));
    // Then complete ones, checked against the same runs alone.
    SetEndTime(a.get(), 5.0);
    SetEndTime(b.get(), 5.0);
    const int id_a = PanelOf(a.get())->startRun();
    const int id_b = PanelOf(b.get())->startRun();
    QVERIFY(WaitFinished(RunsOf(a.get()), id_a));
    QVERIFY(WaitFinished(RunsOf(b.get()), id_b));
    for (auto [w, id] : {std::pair{a.get(), id_a}, std::pair{b.get(), id_b}}) {
      const flexdyn::workbench::RunRecord* record = RunsOf(w)->run(id);
      QCOMPARE(record->state, RunState::kCompleted);
      // The run shared the document's compiled model (no copy per run).
      QCOMPARE(record->model.get(), w->document()->model().get());
      flexdyn::integration::TimeHistory alone;
      flexdyn::integration::Simulate(record->model, record->options.simulation, &alone);
      QCOMPARE(alone.num_rows(), record->history->num_rows());
      QVERIFY(alone.Row(alone.num_rows() - 1) == record->history->Row(alone.num_rows() - 1));
    }
  }

  // Editing the document while a run goes changes the document, never the running snapshot;
  // re-running then runs the snapshot again and keeps the old run in the list.
  void editsDoNotReachARunningSnapshot() {
    auto w = t::OpenSampleWindow("spinning_beam.yaml");
    QVERIFY(w);
    SetEndTime(w.get(), 3.0);
    const int id = PanelOf(w.get())->startRun();
    RunManager* runs = RunsOf(w.get());
    const auto model_before = runs->run(id)->model;
    const double mass_before = runs->run(id)->spec->bodies[0].mass;
    const auto* mass = flexdyn::io::FindField(flexdyn::io::SpecSection::kBody, "mass");
    flexdyn::workbench::PushFieldEdit(w->document(), {flexdyn::io::SpecSection::kBody, 0}, *mass,
                                      mass_before * 2.0, 0);
    QCOMPARE(w->document()->spec().bodies[0].mass, mass_before * 2.0);
    QCOMPARE(runs->run(id)->spec->bodies[0].mass, mass_before);
    QCOMPARE(runs->run(id)->model.get(), model_before.get());
    QVERIFY(WaitFinished(runs, id));
    QCOMPARE(runs->run(id)->state, RunState::kCompleted);
    PanelOf(w.get())->setCurrentRun(id);
    PanelOf(w.get())->rerunAction()->trigger();
    const int again = PanelOf(w.get())->currentRun();
    QVERIFY(again != id);
    QVERIFY(WaitFinished(runs, again));
    QCOMPARE(runs->run(again)->spec->bodies[0].mass, mass_before);
    QCOMPARE(PanelOf(w.get())->runTable()->rowCount(), 2);
    QVERIFY(runs->run(again)->history->Row(5) == runs->run(id)->history->Row(5));
  }

  // Export equals flexdyn-cli simulate's CSV for the same options, and reads back as a run.
  void exportMatchesTheCliAndReadsBack() {
    const QString dir = t::ScratchDir("runs");
    auto w = t::OpenSampleWindow("rigid_tumbler.yaml");
    QVERIFY(w);
    SetEndTime(w.get(), 4.0);
    const int id = PanelOf(w.get())->startRun();
    RunManager* runs = RunsOf(w.get());
    QVERIFY(WaitFinished(runs, id));
    QString error;
    QVERIFY2(runs->exportCsv(id, dir + "/gui.csv", &error), qPrintable(error));
    QProcess cli;
    const QString options = runs->run(id)->options.commandLineOptions();
    cli.start(QStringLiteral(FLEXDYN_CLI_PATH),
              QStringList{"simulate", t::SamplePath("rigid_tumbler.yaml"), "--out", dir + "/cli.csv"} +
                  options.split(' ', Qt::SkipEmptyParts));
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    QFile gui_file(dir + "/gui.csv"), cli_file(dir + "/cli.csv");
    QVERIFY(gui_file.open(QIODevice::ReadOnly) && cli_file.open(QIODevice::ReadOnly));
    QCOMPARE(gui_file.readAll(), cli_file.readAll());

    QString warning;
    const int loaded = runs->openResults(dir + "/cli.csv", runs->run(id)->spec, runs->run(id)->model,
                                         &warning, &error);
    QVERIFY2(loaded != 0, qPrintable(error));
    QVERIFY2(warning.isEmpty(), qPrintable(warning));
    QCOMPARE(runs->run(loaded)->state, RunState::kLoaded);
    QVERIFY(runs->run(loaded)->rows_match_model);
    const auto& a = *runs->run(id)->history;
    const auto& b = *runs->run(loaded)->history;
    QCOMPARE(b.num_rows(), a.num_rows());
    QVERIFY((a.Row(a.num_rows() - 1) - b.Row(b.num_rows() - 1)).norm() <=
            1e-15 * a.Row(a.num_rows() - 1).norm());
  }
};

FLEXDYN_WORKBENCH_TEST_MAIN(WorkbenchRunTest)
#include "workbench_run_test.moc"
