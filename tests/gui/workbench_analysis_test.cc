// The analysis docks (app/workbench/linearization_panel.h, eigen_panel.h): linearizing from the
// GUI gives what flexdyn-cli gives (eigenvalue table = `eig`, export = `linearize --out`), at the
// initial state and at the state of a run, and the result goes stale when the model changes.
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QTableView>
#include <QTableWidget>
#include <cmath>
#include <limits>

#include "app/workbench/analysis_docks.h"
#include "app/workbench/eigen_panel.h"
#include "app/workbench/linearization_panel.h"
#include "app/workbench/run_docks.h"
#include "app/workbench/run_panel.h"
#include "app/workbench/frequency_panel.h"
#include "app/workbench/spec_commands.h"
#include "app/workbench/time_response_panel.h"
#include "app/workbench/view3d_link.h"
#include "widgets/view3d/mode_animator.h"
#include "widgets/view3d/view3d_panel.h"
#include <QTabWidget>
#include "widgets/time_history_plot.h"
#include "core/linear/root_locus.h"
#include "widgets/analysis/bode_plot.h"
#include "widgets/analysis/root_locus_widget.h"
#include "widgets/analysis/s_plane_plot.h"
#include <qwt_plot_curve.h>
#include "app/workbench/transfer_function_panel.h"
#include "core/io/state_space_file.h"
#include "workbench_test_util.h"

namespace t = flexdyn::workbench::test;
using flexdyn::workbench::EigenPanel;
using flexdyn::workbench::LinearAnalysis;
using flexdyn::workbench::LinearizationPanel;
using flexdyn::workbench::MainWindow;

namespace {

QString RunCli(const QStringList& args, int* exit_code = nullptr) {
  QProcess cli;
  cli.start(QStringLiteral(FLEXDYN_CLI_PATH), args);
  cli.waitForFinished(120000);
  if (exit_code) *exit_code = cli.exitCode();
  return QString::fromUtf8(cli.readAllStandardOutput());
}

// CSV rows of numbers after the header.
QVector<QVector<double>> ParseCsv(const QString& text) {
  QVector<QVector<double>> rows;
  const QStringList lines = text.trimmed().split('\n');
  for (int i = 1; i < lines.size(); ++i) {
    QVector<double> row;
    for (const QString& cell : lines[i].split(','))  // an empty cell (undefined zeta, tau): NaN
      row << (cell.isEmpty() ? std::numeric_limits<double>::quiet_NaN() : cell.toDouble());
    rows << row;
  }
  return rows;
}

bool WaitLinearized(LinearAnalysis* analysis, int timeout_ms = 60000) {
  return QTest::qWaitFor([analysis] { return !analysis->isBusy(); }, timeout_ms) &&
         analysis->current() != nullptr;
}

bool Near(double a, double b, double rel = 1e-9, double abs_floor = 1e-9) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + abs_floor;
}

}  // namespace

class WorkbenchAnalysisTest : public QObject {
  Q_OBJECT

 private slots:
  // Linearize at the initial state: the eigenvalue table lists flexdyn-cli eig's values, in
  // its order, and the export is flexdyn-cli linearize's JSON.
  void eigenTableEqualsTheCli() {
    auto w = t::OpenSampleWindow("hub_appendage.yaml");
    QVERIFY(w);
    LinearizationPanel* panel = w->analysisDocks()->linearizationPanel();
    LinearAnalysis* analysis = w->analysisDocks()->analysis();
    QTest::mouseClick(panel->linearizeButton(), Qt::LeftButton);
    QVERIFY(WaitLinearized(analysis));
    QVERIFY2(panel->summaryLabel()->text().contains("states"), qPrintable(panel->summaryLabel()->text()));

    const QVector<QVector<double>> cli = ParseCsv(RunCli({"eig", t::SamplePath("hub_appendage.yaml")}));
    EigenPanel* eigen = w->analysisDocks()->eigenPanel();
    QStandardItemModel* table = eigen->tableModel();
    QCOMPARE(table->rowCount(), cli.size());
    for (int r = 0; r < cli.size(); ++r) {
      const int columns[] = {EigenPanel::kRe, EigenPanel::kIm, EigenPanel::kWn, EigenPanel::kFreq, EigenPanel::kZeta};
      for (int k = 0; k < 5; ++k) {
        if (std::isnan(cli[r][k])) {  // undefined: an empty cell in both
          QVERIFY2(table->item(r, columns[k])->text().isEmpty(), qPrintable(QString("row %1 column %2").arg(r).arg(k)));
          continue;
        }
        const double shown = table->item(r, columns[k])->data(Qt::UserRole + 1).toDouble();
        QVERIFY2(Near(shown, cli[r][k]), qPrintable(QString("row %1 column %2: %3 vs %4")
                                                        .arg(r).arg(k).arg(shown).arg(cli[r][k])));
      }
    }

    const QString dir = t::ScratchDir("analysis");
    QString error;
    QVERIFY2(analysis->exportTo(dir + "/gui.json", &error), qPrintable(error));
    int code = -1;
    RunCli({"linearize", t::SamplePath("hub_appendage.yaml"), "--out", dir + "/cli.json"}, &code);
    QCOMPARE(code, 0);
    QFile a(dir + "/gui.json"), b(dir + "/cli.json");
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QCOMPARE(a.readAll(), b.readAll());
  }

  // Selecting a mode lists its participation; the filter keeps matching dominant states.
  void selectionAndFilter() {
    auto w = t::OpenSampleWindow("hub_appendage.yaml");
    QVERIFY(w);
    LinearAnalysis* analysis = w->analysisDocks()->analysis();
    w->analysisDocks()->linearizationPanel()->linearize();
    QVERIFY(WaitLinearized(analysis));
    EigenPanel* eigen = w->analysisDocks()->eigenPanel();
    QSignalSpy picked(w->analysisDocks(), &flexdyn::workbench::AnalysisDocks::modeSelected);
    const int last = eigen->tableModel()->rowCount() - 1;
    eigen->selectMode(last);
    QCOMPARE(eigen->selectedMode(), last);
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.first().first().toInt(), last);
    QVERIFY(eigen->participation()->rowCount() > 0);
    // The s-plane labels the boom's lightly damped modes with their body.
    QVERIFY(eigen->sPlane()->poleLabelCount() >= 1);
    bool boom = false;
    for (int i = 0; i < eigen->sPlane()->poleLabelCount(); ++i) boom = boom || eigen->sPlane()->poleLabel(i).startsWith("boom mode");
    QVERIFY(boom);
    eigen->filterEdit()->setText("body.boom.*");
    QVERIFY(eigen->proxy()->rowCount() > 0);
    QVERIFY(eigen->proxy()->rowCount() < eigen->tableModel()->rowCount());
    for (int r = 0; r < eigen->proxy()->rowCount(); ++r)
      QVERIFY(eigen->proxy()->index(r, EigenPanel::kDominant).data().toString().contains("body.boom."));
  }

  // "Linearize here" at a time of a run equals flexdyn-cli linearize --at-time (the same run to
  // that time), and an edit marks the result stale.
  void linearizeAtARunTime() {
    auto w = t::OpenSampleWindow("spinning_beam.yaml");
    QVERIFY(w);
    flexdyn::workbench::RunPanel* runs_panel = w->runDocks()->runPanel();
    const int id = runs_panel->startRun();
    flexdyn::workbench::RunManager* runs = w->runDocks()->runs();
    QVERIFY(QTest::qWaitFor([&] { return !runs->isRunning(id); }, 60000));
    const double t_s = 2.0;  // on the output grid of the model's own simulation settings
    QVERIFY(w->analysisDocks()->linearizationPanel()->linearizeAtRun(id, t_s));
    LinearAnalysis* analysis = w->analysisDocks()->analysis();
    QVERIFY(WaitLinearized(analysis));
    QVERIFY(w->analysisDocks()->linearizationPanel()->summaryLabel()->text().contains("t = 2 s of"));

    const QString dir = t::ScratchDir("analysis_at_time");
    int code = -1;
    RunCli({"linearize", t::SamplePath("spinning_beam.yaml"), "--at-time", "2", "--out", dir + "/cli.json"}, &code);
    QCOMPARE(code, 0);
    flexdyn::linear::StateSpace cli;
    flexdyn::Diagnostics diagnostics;
    QVERIFY(flexdyn::io::ReadStateSpaceJson((dir + "/cli.json").toStdString(), &cli, &diagnostics));
    const auto& gui = analysis->current()->sys;
    QCOMPARE(gui.state_names, cli.state_names);
    const double scale = cli.A.cwiseAbs().maxCoeff();
    QVERIFY2((gui.A - cli.A).cwiseAbs().maxCoeff() <= 1e-8 * scale,
             qPrintable(QString::number((gui.A - cli.A).cwiseAbs().maxCoeff())));

    QVERIFY(!analysis->isStale());
    const auto* mass = flexdyn::io::FindField(flexdyn::io::SpecSection::kBody, "mass");
    const double m = w->document()->spec().bodies[0].mass;
    flexdyn::workbench::PushFieldEdit(w->document(), {flexdyn::io::SpecSection::kBody, 0}, *mass, m + 1.0, 0);
    QVERIFY(analysis->isStale());
    QVERIFY(w->analysisDocks()->linearizationPanel()->summaryLabel()->text().contains("changed"));
  }

  // A report type-III transfer function of a controlled model equals flexdyn-cli tf's.
  void typedTransferFunctionEqualsTheCli() {
    auto w = t::OpenSampleWindow("three_axis_slew.yaml");
    QVERIFY(w);
    LinearAnalysis* analysis = w->analysisDocks()->analysis();
    w->analysisDocks()->linearizationPanel()->linearize();
    QVERIFY(WaitLinearized(analysis));
    QVERIFY(analysis->current()->loop.has_value());
    flexdyn::workbench::TransferFunctionPanel* panel = w->analysisDocks()->transferFunctionPanel();
    panel->typeBox()->setCurrentIndex(panel->typeBox()->findData("III"));
    QVERIFY(panel->inputBox()->count() > 0 && panel->outputBox()->count() > 0);
    const QString input = panel->inputBox()->itemText(0), output = panel->outputBox()->itemText(0);
    QVERIFY2(panel->compute("III", input, output), qPrintable(panel->statusLabel()->text()));
    QCOMPARE(panel->keepCurrent(), 0);
    QCOMPARE(panel->checked().size(), size_t{1});

    int code = -1;
    const QString json = RunCli({"tf", t::SamplePath("three_axis_slew.yaml"), "--type", "III",
                                 "--input", input, "--output", output}, &code);
    QCOMPARE(code, 0);
    const QJsonObject cli = QJsonDocument::fromJson(json.toUtf8()).object();
    const flexdyn::linear::TransferFunction& tf = panel->current()->tf;
    QCOMPARE(QString::fromStdString(tf.input_name), cli["input"].toString());
    QCOMPARE(tf.relative_degree, cli["relative_degree"].toInt());
    QVERIFY(Near(tf.root_gain, cli["root_gain"].toDouble()));
    QVERIFY(Near(tf.bode_gain, cli["bode_gain"].toDouble()));
    const QJsonArray poles = cli["poles"].toArray(), zeros = cli["zeros"].toArray();
    QCOMPARE(tf.poles.size(), poles.size());
    QCOMPARE(tf.zeros.size(), zeros.size());
    for (int i = 0; i < poles.size(); ++i) {
      QVERIFY(Near(tf.poles(i).real(), poles[i].toObject()["re"].toDouble()));
      QVERIFY(Near(tf.poles(i).imag(), poles[i].toObject()["im"].toDouble()));
    }
  }

  // The whole analysis flow on a controlled flexible spacecraft: linearize, a type-III loop,
  // Bode data = flexdyn-cli freqresp, margins = flexdyn-cli margins, root locus poles at a
  // gain = eig(A - k B C) from the core.
  void frequencyResponseAndRootLocusEqualTheCli() {
    const QString model = QStringLiteral(FLEXDYN_SOURCE_DIR) + "/tests/validation/linear/data/hub_flex_pd.yaml";
    auto w = std::make_unique<MainWindow>(QString(), 0);
    w->resize(1500, 950);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    flexdyn::Diagnostics diagnostics;
    QVERIFY(w->document()->load(model, &diagnostics));
    w->showStartPage(false);
    QVERIFY(t::WaitCompiled(w->document()));
    LinearAnalysis* analysis = w->analysisDocks()->analysis();
    w->analysisDocks()->linearizationPanel()->linearize();
    QVERIFY(WaitLinearized(analysis));
    flexdyn::workbench::TransferFunctionPanel* tf = w->analysisDocks()->transferFunctionPanel();
    QVERIFY2(tf->compute("III", "1", "1"), qPrintable(tf->statusLabel()->text()));
    flexdyn::workbench::FrequencyPanel* frequency = w->analysisDocks()->frequencyPanel();
    QVERIFY(QTest::qWaitFor([&] { return !frequency->isBusy() && !frequency->result().responses.empty(); }, 30000));

    int code = -1;
    const QVector<QVector<double>> cli = ParseCsv(RunCli({"freqresp", model, "--type", "III", "--input", "1", "--output", "1"}, &code));
    QCOMPARE(code, 0);
    QwtPlotCurve* mag = frequency->bode()->magnitudeCurve(0);
    QwtPlotCurve* phase = frequency->bode()->phaseCurve(0);
    QCOMPARE(static_cast<int>(mag->dataSize()), cli.size());
    for (int i = 0; i < cli.size(); i += 7) {
      QVERIFY(Near(mag->sample(i).x(), cli[i][0], 1e-12, 0.0));
      QVERIFY(Near(mag->sample(i).y(), cli[i][3], 1e-9, 1e-9));
      QVERIFY(Near(phase->sample(i).y(), cli[i][4], 1e-9, 1e-9));
    }
    const QJsonObject margins = QJsonDocument::fromJson(
        RunCli({"margins", model, "--type", "III", "--input", "1", "--output", "1"}).toUtf8()).object();
    QVERIFY(frequency->result().margins.has_value());
    // The boom's bending resonance (~3.87 rad/s) is labelled with its body.
    QVERIFY(frequency->bode()->peakLabelCount() >= 1);
    QVERIFY2(frequency->bode()->peakLabel(0).contains("boom"), qPrintable(frequency->bode()->peakLabel(0)));
    QVERIFY(Near(frequency->result().margins->gain_margin_dB, margins["gain_margin_dB"].toDouble()));
    QVERIFY(Near(frequency->result().margins->phase_margin_deg, margins["phase_margin_deg"].toDouble()));

    flexdyn::widgets::RootLocusWidget* locus = w->analysisDocks()->rootLocus();
    QSignalSpy exact(locus, &flexdyn::widgets::RootLocusWidget::exactPolesShown);
    locus->setGain(0.7);
    QVERIFY(exact.wait(10000) || locus->shownPolesExact());
    QVERIFY(QTest::qWaitFor([&] { return locus->shownPolesExact(); }, 10000));
    Eigen::VectorXcd shown = locus->shownClosedLoopPoles();
    Eigen::VectorXcd expected = flexdyn::linear::CalcClosedLoopPoles(tf->current()->siso, 0.7);
    QCOMPARE(shown.size(), expected.size());
    auto by_value = [](const std::complex<double>& a, const std::complex<double>& b) {
      return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
    };
    std::sort(shown.data(), shown.data() + shown.size(), by_value);
    std::sort(expected.data(), expected.data() + expected.size(), by_value);
    for (int i = 0; i < shown.size(); ++i)
      QVERIFY(std::abs(shown(i) - expected(i)) <= 1e-8 * std::max(1.0, std::abs(expected(i))));
  }

  // A step response from the Time response dock is flexdyn-cli lsim's, byte for byte, and a
  // run's channel can be overlaid.
  void stepResponseEqualsLsim() {
    const QString model = QStringLiteral(FLEXDYN_SOURCE_DIR) + "/tests/validation/linear/data/hub_flex_pd.yaml";
    auto w = std::make_unique<MainWindow>(QString(), 0);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    flexdyn::Diagnostics diagnostics;
    QVERIFY(w->document()->load(model, &diagnostics));
    QVERIFY(t::WaitCompiled(w->document()));
    LinearAnalysis* analysis = w->analysisDocks()->analysis();
    w->analysisDocks()->linearizationPanel()->linearize();
    QVERIFY(WaitLinearized(analysis));
    flexdyn::workbench::TimeResponsePanel* panel = w->analysisDocks()->timeResponsePanel();
    flexdyn::workbench::TimeResponsePanel::Setup setup;
    setup.input = "1";
    setup.t_final_s = 5.0;
    setup.dt_s = 0.05;
    QVERIFY2(panel->compute(setup), qPrintable(panel->statusLabel()->text()));
    QVERIFY(QTest::qWaitFor([&] { return !panel->isBusy() && panel->response().has_value(); }, 30000));
    QVERIFY(panel->plot()->seriesCount() >= 1);
    const QString dir = t::ScratchDir("time_response");
    QString error;
    QVERIFY2(panel->exportCsv(dir + "/gui.csv", &error), qPrintable(error));
    int code = -1;
    const QString cli = RunCli({"lsim", model, "--input", "1", "--input-signal", "step", "--t-final", "5", "--dt", "0.05"}, &code);
    QCOMPARE(code, 0);
    QFile gui(dir + "/gui.csv");
    QVERIFY(gui.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(gui.readAll()), cli);

    // A tabulated input: the same as lsim --input-signal FILE.
    QFile table(dir + "/input.txt");
    QVERIFY(table.open(QIODevice::WriteOnly));
    table.write("0 0\n1 0.5\n2 0.5\n3 -0.2\n5 0\n");
    table.close();
    setup.kind = flexdyn::linear::InputSignal::Kind::kTable;
    setup.table_file = dir + "/input.txt";
    QVERIFY2(panel->compute(setup), qPrintable(panel->statusLabel()->text()));
    QVERIFY(QTest::qWaitFor([&] { return !panel->isBusy(); }, 30000));
    QVERIFY(panel->exportCsv(dir + "/gui_table.csv", &error));
    const QString cli_table = RunCli({"lsim", model, "--input", "1", "--input-signal", dir + "/input.txt",
                                      "--t-final", "5", "--dt", "0.05"}, &code);
    QCOMPARE(code, 0);
    QFile gui_table(dir + "/gui_table.csv");
    QVERIFY(gui_table.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(gui_table.readAll()), cli_table);

    // The free response from a mode's shape is Re(v e^(lambda t)) (exact discretization).
    const auto& modes = analysis->current()->modes;
    int oscillatory = -1;
    for (size_t m = 0; m < modes.size(); ++m)
      if (modes[m].eigenvalue.imag() > 1.0) oscillatory = static_cast<int>(m);
    QVERIFY(oscillatory >= 0);
    setup = {};
    setup.input = "1";
    setup.initial_mode = oscillatory;
    setup.amplitude = 1.0;
    setup.t_final_s = 2.0;
    setup.dt_s = 0.01;
    QVERIFY2(panel->compute(setup), qPrintable(panel->statusLabel()->text()));
    QVERIFY(QTest::qWaitFor([&] { return !panel->isBusy(); }, 30000));
    const auto& r = *panel->response();
    const int last = static_cast<int>(r.t_s.size()) - 1;
    const Eigen::VectorXd expected =
        (modes[oscillatory].eigenvector * std::exp(modes[oscillatory].eigenvalue * r.t_s[last])).real();
    QVERIFY2((r.x.row(last).transpose() - expected).norm() <= 1e-8 * std::max(1.0, expected.norm()),
             qPrintable(QString::number((r.x.row(last).transpose() - expected).norm())));

    const int run = w->runDocks()->runPanel()->startRun();
    QVERIFY(QTest::qWaitFor([&] { return !w->runDocks()->runs()->isRunning(run); }, 30000));
    QVERIFY(panel->setRunOverlay(run, "H_z"));
    QVERIFY(!panel->setRunOverlay(run, "no_such_column"));
  }

  // Picking a closed-loop pole in the root-locus table animates its closed-loop mode (A - k B C)
  // on the FE solar arrays in the 3-D view.
  void closedLoopPoleAnimatesItsMode() {
    auto w = t::OpenSampleWindow("three_axis_slew.yaml");
    QVERIFY(w);
    LinearAnalysis* analysis = w->analysisDocks()->analysis();
    w->analysisDocks()->linearizationPanel()->linearize();
    QVERIFY(WaitLinearized(analysis));
    QVERIFY(w->analysisDocks()->transferFunctionPanel()->compute("III", "1", "1"));
    flexdyn::widgets::RootLocusWidget* locus = w->analysisDocks()->rootLocus();
    locus->setGain(1.0);
    QVERIFY(QTest::qWaitFor([&] { return !locus->isLocusComputing() && locus->shownPolesExact(); }, 30000));
    int bending = -1;
    for (int r = 0; r < locus->shownClosedLoopPoles().size(); ++r)
      if (locus->shownClosedLoopPoles()(r).imag() > 1.0) bending = r;  // an array bending mode
    QVERIFY(bending >= 0);
    QVERIFY(!w->view3dPanel()->modeAnimator()->isRunning());
    QTableView* poles = locus->poleView();
    poles->setCurrentIndex(poles->model()->index(bending, 0));  // the user's pick
    QVERIFY(w->view3dPanel()->modeAnimator()->isRunning());
    QCOMPARE(w->centralTabs()->currentWidget(), static_cast<QWidget*>(w->view3dPanel()));
  }
};

FLEXDYN_WORKBENCH_TEST_MAIN(WorkbenchAnalysisTest)
#include "workbench_analysis_test.moc"
