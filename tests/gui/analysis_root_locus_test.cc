// Tests widgets/analysis (root locus and s-plane widgets). Independent references: the core's
// linear::CalcClosedLoopPoles and linear::CalcTimeResponse on a closed loop the test builds itself,
// `flexdyn-cli rlocus` for the CSV, and the pixel size a PNG must have. The loop is
//   L(s) = (s + 3) / (s (s + 1) (s^2 + 0.4 s + 9)),
// relative degree 3 (three asymptotes) with a break-away point between 0 and -1.
// Screenshots are left in the scratch directory for a look.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QProcess>
#include <QSlider>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>

#include "core/io/state_space_file.h"
#include "core/linear/root_locus.h"
#include "core/linear/time_response.h"
#include "widgets/analysis/locus_interpolation.h"
#include "widgets/analysis/pole_table_model.h"
#include "widgets/analysis/root_locus_plot.h"
#include "widgets/analysis/root_locus_widget.h"
#include "widgets/analysis/root_locus_worker.h"
#include "widgets/analysis/s_plane_grid.h"
#include "widgets/analysis/s_plane_plot.h"
#include "widgets/time_history_plot.h"

namespace lin = flexdyn::linear;
using flexdyn::widgets::RootLocusWidget;

namespace {

QString ScratchFile(const QString& name) {
  QDir().mkpath(QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR));
  const QString path = QDir(QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR)).filePath(name);
  QFile::remove(path);
  return path;
}

// Product of polynomials with ascending coefficients.
std::vector<double> Multiply(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i) {
    for (size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  }
  return c;
}

// Controllable canonical form of num/den (ascending coefficients, den monic of degree n).
lin::StateSpace CompanionLoop(const std::vector<double>& num, const std::vector<double>& den) {
  const int n = static_cast<int>(den.size()) - 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 1);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, n), D = Eigen::MatrixXd::Zero(1, 1);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) A(n - 1, j) = -den[static_cast<size_t>(j)];
  B(n - 1, 0) = 1.0;
  for (size_t j = 0; j < num.size(); ++j) C(0, static_cast<Eigen::Index>(j)) = num[j];
  return lin::MakeStateSpace(A, B, C, D);
}

lin::StateSpace TestLoop() {
  const std::vector<double> den = Multiply(Multiply({0.0, 1.0}, {1.0, 1.0}), {9.0, 0.4, 1.0});
  return CompanionLoop({3.0, 1.0}, den);
}

// The closed loop u = r - k y built here from the block diagram (D = 0 in TestLoop).
lin::StateSpace ClosedLoop(const lin::StateSpace& loop, double k) {
  lin::StateSpace cl = loop;
  cl.A = loop.A - k * loop.B * loop.C;
  return cl;
}

std::vector<std::complex<double>> Sorted(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return s;
}

void SendMouse(QWidget* canvas, QEvent::Type type, const QPoint& pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(pos), QPointF(canvas->mapToGlobal(pos)), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(canvas, &event);
}

void SaveScreenshot(QWidget* w, const QString& name) {
  QVERIFY(w->grab().save(ScratchFile(name)));
}

}  // namespace

class AnalysisRootLocusTest : public QObject {
  Q_OBJECT

 private:
  // A shown widget with the locus drawn and the exact poles at the initial gain.
  void ShowReady(RootLocusWidget* w) {
    w->resize(1200, 800);
    w->setStepResponseDuration(20.0, 1001);
    QSignalSpy shown(w, &RootLocusWidget::locusShown);
    w->setLoop(TestLoop());
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(shown.count() > 0 || shown.wait(3000));
    QTRY_VERIFY_WITH_TIMEOUT(w->shownPolesExact(), 3000);
  }

 private slots:
  void locusAndGridAreDrawn() {
    RootLocusWidget w;
    ShowReady(&w);
    const lin::RootLocus* locus = w.locus();
    QVERIFY(locus != nullptr);
    QCOMPARE(w.locusPlot()->branchCount(), 4);
    QCOMPARE(w.locusPlot()->asymptoteCount(), 3);
    QVERIFY(w.locusPlot()->breakawayCount() >= 1);
    // Break-away between the poles at 0 and -1 on the real axis.
    bool real_breakaway = false;
    for (const lin::BreakawayPoint& p : locus->breakaway_points) {
      real_breakaway |= std::abs(p.s.imag()) < 1e-9 && p.s.real() < 0.0 && p.s.real() > -1.0;
    }
    QVERIFY(real_breakaway);
    // The grid: zeta rays and wn arcs for the visible range.
    w.locusPlot()->replot();
    QApplication::processEvents();
    w.locusPlot()->grab();
    QCOMPARE(static_cast<int>(w.locusPlot()->grid()->zetaValues().size()), 9);
    QVERIFY(w.locusPlot()->grid()->drawnWn_rad_s().size() >= 2);
    // Open-loop poles x and zeros o.
    QCOMPARE(w.locusPlot()->poles().size(), 4);
    QCOMPARE(w.locusPlot()->zeros().size(), 1);
    QVERIFY(std::abs(w.locusPlot()->zeros()(0) - std::complex<double>(-3.0, 0.0)) < 1e-9);
    SaveScreenshot(&w, QStringLiteral("analysis_root_locus_widget.png"));
  }

  void dragMovesGainAlongBranch() {
    RootLocusWidget w;
    ShowReady(&w);
    const lin::RootLocus& locus = *w.locus();
    // Start at a small gain: the closed-loop poles near the open-loop ones.
    const int rows = static_cast<int>(locus.roots.rows());
    int i0 = 0;
    while (i0 + 1 < rows && locus.gains[static_cast<size_t>(i0)] < 0.05) ++i0;
    w.setGain(locus.gains[static_cast<size_t>(i0)]);
    QTRY_VERIFY_WITH_TIMEOUT(w.shownPolesExact() && w.exactGain() == w.gain(), 3000);
    // The upper complex pole's branch.
    const Eigen::VectorXcd start = w.shownClosedLoopPoles();
    int b = 0;
    for (int i = 1; i < start.size(); ++i) {
      if (start(i).imag() > start(b).imag()) b = i;
    }
    QVERIFY(start(b).imag() > 2.0);
    // Targets: later samples of branch b that are on the canvas.
    QWidget* canvas = w.locusPlot()->canvas();
    // Targets at least 6 px apart (pixel rounding must not step back along the dense samples).
    const QPoint grab = w.closedLoopPoleCanvasPosition(b);
    std::vector<QPoint> targets;
    for (int i = i0 + 1; i < rows && targets.size() < 40; ++i) {
      const QPoint p = w.locusPlot()->toCanvas(locus.roots(i, b)).toPoint();
      if (!canvas->rect().adjusted(5, 5, -5, -5).contains(p)) break;
      if ((p - (targets.empty() ? grab : targets.back())).manhattanLength() >= 6) targets.push_back(p);
    }
    QVERIFY2(targets.size() >= 5, "too few branch points on the canvas");

    SendMouse(canvas, QEvent::MouseButtonPress, grab, Qt::LeftButton, Qt::LeftButton);
    double last_k = w.gain();
    for (const QPoint& p : targets) {
      SendMouse(canvas, QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton);
      QVERIFY2(w.gain() >= last_k, qPrintable(QStringLiteral("gain fell from %1 to %2").arg(last_k).arg(w.gain())));
      last_k = w.gain();
      QVERIFY(!w.shownPolesExact());  // interpolated during the drag
      // The dragged pole sits under the mouse.
      const QPoint shown = w.closedLoopPoleCanvasPosition(b);
      QVERIFY2((shown - p).manhattanLength() <= 3, "dragged pole not under the mouse");
    }
    QVERIFY(w.gain() > locus.gains[static_cast<size_t>(i0)]);
    SaveScreenshot(&w, QStringLiteral("analysis_root_locus_dragging.png"));
    SendMouse(canvas, QEvent::MouseButtonRelease, targets.back(), Qt::LeftButton, Qt::NoButton);
    const double k = w.gain();
    QTRY_VERIFY_WITH_TIMEOUT(w.shownPolesExact() && w.exactGain() == k, 3000);

    const auto shown = Sorted(w.shownClosedLoopPoles());
    const auto expected = Sorted(lin::CalcClosedLoopPoles(TestLoop(), k));
    QCOMPARE(shown.size(), expected.size());
    for (size_t i = 0; i < shown.size(); ++i) {
      QVERIFY2(std::abs(shown[i] - expected[i]) <= 1e-8 * std::max(1.0, std::abs(expected[i])),
               qPrintable(QStringLiteral("pole %1").arg(i)));
    }
    // The table shows the same poles.
    QCOMPARE(w.poleTable()->rowCount(), 4);
    QCOMPARE(w.poleTable()->poles(), w.shownClosedLoopPoles());
    SaveScreenshot(&w, QStringLiteral("analysis_root_locus_after_drag.png"));
  }

  void typedGainSetsSliderAndStepResponse() {
    RootLocusWidget w;
    ShowReady(&w);
    w.gainEdit()->setText(QStringLiteral("2.5"));
    QTest::keyClick(w.gainEdit(), Qt::Key_Return);
    QCOMPARE(w.gain(), 2.5);
    // The slider stands at 2.5 to within one step of its log scale.
    const int v = w.gainSlider()->value();
    QVERIFY(v > 0 && v < 1000);
    const double lo = std::log10(w.sliderGainAt(v - 1)), hi = std::log10(w.sliderGainAt(v + 1));
    QVERIFY(std::log10(2.5) > lo && std::log10(2.5) < hi);
    // Moving the slider moves the gain.
    w.gainSlider()->setValue(v + 50);
    QCOMPARE(w.gain(), w.sliderGainAt(v + 50));
    w.setGain(2.5);

    QTRY_VERIFY_WITH_TIMEOUT(w.stepResponse() != nullptr && w.stepResponse()->k == 2.5, 3000);
    lin::InputSignal step;
    lin::TimeResponseOptions options;
    options.t_final_s = 20.0;
    options.dt_s = 20.0 / 1000;
    const lin::TimeResponse ref = lin::CalcTimeResponse(ClosedLoop(TestLoop(), 2.5), {0}, step, options);
    const lin::TimeResponse& got = w.stepResponse()->response;
    QCOMPARE(got.t_s.size(), ref.t_s.size());
    QVERIFY(ref.t_s.size() > 900);
    for (size_t i = 0; i < ref.t_s.size(); ++i) {
      const Eigen::Index r = static_cast<Eigen::Index>(i);
      QVERIFY(std::abs(got.y(r, 0) - ref.y(r, 0)) <= 1e-10 * std::max(1.0, std::abs(ref.y(r, 0))));
    }
    // ... and that is what the step plot draws. y = L / (1 + k L) r with L's pole at 0: y -> 1/k.
    const QwtPlotCurve* curve = w.stepPlot()->seriesCurve(0);
    QVERIFY(curve != nullptr);
    QCOMPARE(static_cast<size_t>(curve->dataSize()), ref.t_s.size());
    QCOMPARE(curve->sample(500).y(), ref.y(500, 0));
    QCOMPARE(ref.y(0, 0), 0.0);
    SaveScreenshot(&w, QStringLiteral("analysis_root_locus_k2.5.png"));
  }

  void designRegionReadout() {
    RootLocusWidget w;
    ShowReady(&w);
    w.setGain(0.5);
    QTRY_VERIFY_WITH_TIMEOUT(w.shownPolesExact() && w.exactGain() == 0.5, 3000);
    flexdyn::widgets::PoleDesignSpec spec;
    spec.min_zeta = 0.3;
    spec.max_settling_time_s = 40.0;
    w.setDesignSpec(spec);
    bool expected = true;
    const Eigen::VectorXcd p = lin::CalcClosedLoopPoles(TestLoop(), 0.5);
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      const double zeta = -p(i).real() / std::abs(p(i));
      expected &= zeta >= 0.3 && p(i).real() <= -4.0 / 40.0;
    }
    QCOMPARE(w.closedLoopMeetsDesignSpec(), expected);
    QVERIFY(w.readoutLabel()->text().contains(QStringLiteral("design region")));
    SaveScreenshot(&w, QStringLiteral("analysis_root_locus_design_region.png"));
  }

  void exportsPlotsAndCsv() {
    RootLocusWidget w;
    ShowReady(&w);
    QTRY_VERIFY_WITH_TIMEOUT(w.stepResponse() != nullptr, 3000);
    for (const char* ext : {"png", "svg", "pdf"}) {
      for (int which = 0; which < 2; ++which) {
        const QString path = ScratchFile(QStringLiteral("analysis_root_locus_%1.%2").arg(which ? "step" : "locus", ext));
        QString error;
        const bool ok = which ? w.exportStepPlot(path, QSizeF(160, 120), 100, &error)
                              : w.exportLocusPlot(path, QSizeF(160, 120), 100, &error);
        QVERIFY2(ok, qPrintable(error));
        QVERIFY(QFileInfo(path).size() > 1000);
      }
    }
    const QImage png(QDir(QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR)).filePath(QStringLiteral("analysis_root_locus_locus.png")));
    QCOMPARE(png.width(), static_cast<int>(std::lround(160 / 25.4 * 100)));

    // CSV: byte for byte what `flexdyn-cli rlocus` writes for the same loop.
    const QString csv = ScratchFile(QStringLiteral("analysis_root_locus.csv"));
    QString error;
    QVERIFY2(w.exportLocusCsv(csv, &error), qPrintable(error));
    const QString json = ScratchFile(QStringLiteral("analysis_root_locus_loop.json"));
    {
      std::ofstream out(json.toStdString());
      flexdyn::io::WriteStateSpaceJson(out, TestLoop());
    }
    QProcess cli;
    cli.start(QStringLiteral(FLEXDYN_CLI_PATH), {QStringLiteral("rlocus"), QStringLiteral("--json"), json});
    QVERIFY(cli.waitForFinished(5000));
    QCOMPARE(cli.exitCode(), 0);
    const QByteArray expected = cli.readAllStandardOutput();
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray got = f.readAll();
    QVERIFY(got.startsWith("k,branch,re,im\n"));
    QCOMPARE(got, expected);
  }

  void sPlanePlotSelectsPoles() {
    flexdyn::widgets::SPlanePlot plot;
    plot.resize(600, 500);
    Eigen::VectorXcd poles(4);
    poles << std::complex<double>(-0.5, 2.0), std::complex<double>(-0.5, -2.0), std::complex<double>(-2.0, 0.0),
        std::complex<double>(-0.1, 5.0);
    plot.setPoles(poles);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    // Equal scales on both axes.
    const double per_px_x = plot.canvasMap(QwtPlot::xBottom).sDist() / plot.canvasMap(QwtPlot::xBottom).pDist();
    const double per_px_y = plot.canvasMap(QwtPlot::yLeft).sDist() / plot.canvasMap(QwtPlot::yLeft).pDist();
    QVERIFY2(std::abs(std::abs(per_px_x) - std::abs(per_px_y)) < 1e-3 * std::abs(per_px_x),
             qPrintable(QStringLiteral("%1 per px in x, %2 in y; canvas %3 x %4").arg(per_px_x).arg(per_px_y)
                            .arg(plot.canvas()->width()).arg(plot.canvas()->height())));
    QSignalSpy selected(&plot, &flexdyn::widgets::SPlanePlot::poleSelected);
    QTest::mouseClick(plot.canvas(), Qt::LeftButton, Qt::NoModifier, plot.poleCanvasPosition(3));
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).toInt(), 3);
    QCOMPARE(plot.selected(), 3);
    plot.setSelected(2);
    QCOMPARE(plot.selected(), 2);
    // Zooming keeps the aspect.
    QWheelEvent wheel(QPointF(200, 200), QPointF(plot.canvas()->mapToGlobal(QPoint(200, 200))), QPoint(0, 0),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot.canvas(), &wheel);
    plot.replot();
    const double zx = plot.canvasMap(QwtPlot::xBottom).sDist() / plot.canvasMap(QwtPlot::xBottom).pDist();
    const double zy = plot.canvasMap(QwtPlot::yLeft).sDist() / plot.canvasMap(QwtPlot::yLeft).pDist();
    QVERIFY(std::abs(zx) < std::abs(per_px_x));
    QVERIFY(std::abs(std::abs(zx) - std::abs(zy)) < 1e-3 * std::abs(zx));
    SaveScreenshot(&plot, QStringLiteral("analysis_s_plane_plot.png"));
  }

  void workerDropsStaleRequests() {
    flexdyn::widgets::RootLocusWorker worker;
    auto loop = std::make_shared<const lin::StateSpace>(TestLoop());
    QSignalSpy poles(&worker, &flexdyn::widgets::RootLocusWorker::closedLoopPolesReady);
    std::uint64_t last = 0;
    for (int i = 1; i <= 50; ++i) last = worker.requestClosedLoop(loop, 0.1 * i, Eigen::VectorXcd(), 1.0, 11);
    QTRY_VERIFY_WITH_TIMEOUT(!poles.isEmpty() &&
        poles.last().at(0).value<std::shared_ptr<const flexdyn::widgets::ClosedLoopPolesResult>>()->generation == last, 3000);
    QVERIFY(poles.count() < 50);  // stale requests were dropped
    const auto result = poles.last().at(0).value<std::shared_ptr<const flexdyn::widgets::ClosedLoopPolesResult>>();
    QCOMPARE(result->k, 5.0);
  }

  // zeta is undefined for a pole exactly at s = 0: an empty cell (as `flexdyn-cli eig` leaves it),
  // not -1 or "nan"; a pole just off the origin keeps its number.
  void poleTableLeavesZetaOfAPoleAtTheOriginEmpty() {
    flexdyn::widgets::PoleTableModel table;
    Eigen::VectorXcd poles(2);
    poles << std::complex<double>(0.0, 0.0), std::complex<double>(-1e-13, 0.0);
    table.setPoles(poles);
    const int zeta = flexdyn::widgets::PoleTableModel::kZeta;
    QCOMPARE(table.data(table.index(0, zeta), Qt::DisplayRole).toString(), QString());
    QCOMPARE(table.data(table.index(1, zeta), Qt::DisplayRole).toString(), QStringLiteral("1.0000"));
  }
};

int main(int argc, char** argv) {
  // Without a display (plain ctest on a server) render off-screen; under xvfb-run use X.
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  AnalysisRootLocusTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "analysis_root_locus_test.moc"
