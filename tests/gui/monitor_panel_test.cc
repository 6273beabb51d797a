// Live monitors and the channel browser (widgets/monitor_panel.h, widgets/channel_browser.h):
// rows written by another thread reach the curves while the run goes on, the drifts are the
// io:: formulas, the decimated envelope equals brute force, the channel filter and selection,
// the time cursor, and exports/screenshots (saved in FLEXDYN_GUI_SCRATCH_DIR for a look).
#include <QDir>
#include <QImage>
#include <QSignalSpy>
#include <QTreeWidget>
#include <QtTest>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <set>
#include <thread>

#include <qwt_plot_canvas.h>
#include <qwt_scale_map.h>

#include "core/io/results_csv.h"
#include "widgets/channel_browser.h"
#include "widgets/decimation.h"
#include "widgets/monitor_panel.h"
#include "widgets/monitor_plot.h"
#include "widgets/run_series_set.h"

using namespace flexdyn;
using namespace flexdyn::widgets;

namespace {

const std::vector<std::string> kColumns = {
    "t",     "hinge.h1.theta1", "hinge.h1.theta2", "hinge.h2.theta1", "body.b1.xi1",
    "H_x",   "H_y",             "H_z",             "L_x",             "L_y",
    "L_z",   "energy",          "closure_error",   "lambda.h2.x",     "sensor.gyro.w_x",
    "wheel.rw1.torque", "wheel.rw1.momentum"};

// A made-up run: slowly drifting momenta and energy, oscillating coordinates.
Eigen::VectorXd MakeRow(double t, double phase) {
  Eigen::VectorXd r(kColumns.size());
  r << t, std::sin(t + phase), 0.5 * std::cos(2 * t), -std::sin(0.5 * t), 0.01 * std::sin(7 * t),
      1.0 + 1e-8 * std::sin(t), 2.0 - 3e-9 * t, 0.5 + phase * 1e-7 * t, 0.0, 1e-3, 0.0,
      10.0 + 2e-9 * t * t, 0.0, 0.1 * std::cos(t), 0.02 * std::sin(3 * t), 0.0, 0.1 * t;
  return r;
}

std::shared_ptr<integration::TimeHistory> MakeHistory(int rows, double phase) {
  auto history = std::make_shared<integration::TimeHistory>(kColumns);
  for (int i = 0; i < rows; ++i) history->AppendRow(MakeRow(0.01 * i, phase));
  return history;
}

QString ScratchPath(const QString& name) {
  QDir().mkpath(QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR));
  return QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR) + QLatin1Char('/') + name;
}

// Fraction of pixels that are not (nearly) white.
double InkFraction(const QImage& image) {
  long ink = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (qGray(image.pixel(x, y)) < 200) ++ink;
  return static_cast<double>(ink) / (static_cast<double>(image.width()) * image.height());
}

DecimatedCurve* CurveOf(MonitorPlot* plot, int run_id, const std::string& column) {
  for (DecimatedCurve* c : plot->curves()) {
    const RunColumnData& d = c->columnData();
    if (c->runId() == run_id && d.series().columns()[d.yColumn()] == column) return c;
  }
  return nullptr;
}

}  // namespace

class MonitorPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void decimatedEnvelopeEqualsBruteForce();
  void unsortedFallbackKeepsExtremes();
  void liveRowsReachTheCurvesWhileTheRunGoes();
  void driftsEqualTheIoFormulas();
  void drawnCurveKeepsPixelMinMax();
  void channelFilterGlob();
  void checkedChannelPlotsEveryRunAndSurvivesReRun();
  void timeCursorAndClicks();
  void exportAndScreenshots();
};

// For every pixel column, the min and max of the kept samples equal those of all samples.
void MonitorPanelTest::decimatedEnvelopeEqualsBruteForce() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.0, 2e-3), noise(-1.0, 1.0);
  const int n = 200000;
  std::vector<double> x(n), y(n);
  double t = 0.0, v = 0.0;
  for (int i = 0; i < n; ++i) {
    t += step(rng);  // irregular, ascending, with repeats possible at 0 steps
    v += noise(rng);
    x[i] = t;
    y[i] = (i % 9973 == 0) ? std::nan("") : v;  // a few gaps
  }
  for (int k = n / 2; k < n / 2 + 5000; ++k) x[k] += 0.5;  // a gap of empty columns, a jump
  for (int k = n / 2 + 5000; k < n; ++k) x[k] += 1.0;
  for (const bool positive_only : {false, true})
  for (const bool with_blocks : {false, true}) {  // the block summaries give the same samples
    const double x_lo = x[n / 5] + 1e-4, x_hi = x[4 * n / 5];
    const int columns = 731;
    std::vector<int> kept;
    MinMaxBlocks blocks;
    blocks.Update(y.data(), n, positive_only);
    DecimateSortedMinMax(x.data(), y.data(), n, x_lo, x_hi, columns, positive_only, &kept,
                         with_blocks ? &blocks : nullptr);
    QVERIFY(kept.size() < 4 * columns + 2);
    QVERIFY(std::is_sorted(kept.begin(), kept.end()));
    std::vector<double> raw_min(columns, HUGE_VAL), raw_max(columns, -HUGE_VAL);
    std::vector<double> kept_min(columns, HUGE_VAL), kept_max(columns, -HUGE_VAL);
    auto drawable = [&](int i) { return std::isfinite(y[i]) && (!positive_only || y[i] > 0.0); };
    for (int i = 0; i < n; ++i) {
      const int k = PixelColumnOf(x[i], x_lo, x_hi, columns);
      if (k < 0 || k >= columns || !drawable(i)) continue;
      raw_min[k] = std::min(raw_min[k], y[i]);
      raw_max[k] = std::max(raw_max[k], y[i]);
    }
    for (int i : kept) {
      QVERIFY(drawable(i));
      const int k = PixelColumnOf(x[i], x_lo, x_hi, columns);
      if (k < 0 || k >= columns) continue;  // the edge samples outside the view
      kept_min[k] = std::min(kept_min[k], y[i]);
      kept_max[k] = std::max(kept_max[k], y[i]);
    }
    for (int k = 0; k < columns; ++k) {
      QCOMPARE(kept_min[k], raw_min[k]);
      QCOMPARE(kept_max[k], raw_max[k]);
    }
    // The line runs on to both edges.
    QVERIFY(x[kept.front()] < x_lo);
    QVERIFY(x[kept.back()] > x_hi);
  }
}

void MonitorPanelTest::unsortedFallbackKeepsExtremes() {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  const int n = 100000;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = std::cos(1e-3 * i) + 0.01 * g(rng), y[i] = std::sin(1e-3 * i) + 0.01 * g(rng);
  std::vector<int> kept;
  DecimateByIndexMinMax(x.data(), y.data(), n, 1000, false, &kept);
  QVERIFY(kept.size() <= 6000u);
  auto extreme = [&](const std::vector<double>& v, const std::vector<int>& idx, bool max) {
    double e = max ? -HUGE_VAL : HUGE_VAL;
    for (int i : idx) e = max ? std::max(e, v[i]) : std::min(e, v[i]);
    return e;
  };
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  for (const auto* v : {&x, &y}) {
    QCOMPARE(extreme(*v, kept, true), extreme(*v, all, true));
    QCOMPARE(extreme(*v, kept, false), extreme(*v, all, false));
  }
}

void MonitorPanelTest::liveRowsReachTheCurvesWhileTheRunGoes() {
  RunSeriesSet runs;
  runs.setPollInterval_ms(30);
  MonitorPanel panel(&runs);
  panel.resize(900, 1200);
  panel.show();
  auto history = std::make_shared<integration::TimeHistory>(kColumns);
  const int total_rows = 800;
  std::atomic<bool> done{false};
  runs.addRun(1, QStringLiteral("live"), history);
  runs.setRunLive(1, true);
  std::thread writer([&] {
    for (int i = 0; i < total_rows; ++i) {
      history->AppendRow(MakeRow(0.01 * i, 0.0));
      std::this_thread::sleep_for(std::chrono::microseconds(1500));
    }
    done = true;
  });
  DecimatedCurve* hx = CurveOf(panel.plot(MonitorPanel::Monitor::kAngularMomentum), 1, "H_x");
  QVERIFY(hx != nullptr);
  std::vector<size_t> sizes_while_running;
  while (!done) {
    QTest::qWait(60);
    if (!done) sizes_while_running.push_back(hx->dataSize());
  }
  writer.join();
  // Several distinct, growing sizes before the writer finished.
  QVERIFY2(sizes_while_running.size() >= 3, "the writer finished too fast to observe");
  QVERIFY(std::is_sorted(sizes_while_running.begin(), sizes_while_running.end()));
  const size_t distinct = std::set<size_t>(sizes_while_running.begin(), sizes_while_running.end()).size();
  QVERIFY2(distinct >= 3, qPrintable(QStringLiteral("only %1 distinct sizes").arg(distinct)));
  QVERIFY(sizes_while_running.back() < static_cast<size_t>(total_rows));
  runs.setRunLive(1, false);  // the final update
  QCOMPARE(hx->dataSize(), static_cast<size_t>(total_rows));
  DecimatedCurve* drift = CurveOf(panel.plot(MonitorPanel::Monitor::kEnergyDrift), 1, kEnergyDriftColumn);
  QCOMPARE(drift->dataSize(), static_cast<size_t>(total_rows));
  // The axes followed the data: the time axis ends at the last row.
  MonitorPlot* h_plot = panel.plot(MonitorPanel::Monitor::kAngularMomentum);
  QCOMPARE(h_plot->axisScaleDiv(QwtPlot::xBottom).upperBound(), 0.01 * (total_rows - 1));
  // No loops (closure error 0): no closure plot; a wheel: a wheel plot.
  QVERIFY(panel.plot(MonitorPanel::Monitor::kClosureError)->isHidden());
  QVERIFY(!panel.plot(MonitorPanel::Monitor::kWheelMomenta)->isHidden());
}

// The plotted drifts are the magnitudes of io::CalcChangeFromInitial / CalcVectorDriftFromInitial,
// which flexdyn-plot draws.
void MonitorPanelTest::driftsEqualTheIoFormulas() {
  RunSeriesSet runs;
  MonitorPanel panel(&runs);
  auto history = MakeHistory(500, 0.3);
  runs.addRun(4, QStringLiteral("r4"), history);
  const std::vector<double> hx = history->Column("H_x"), hy = history->Column("H_y"),
                            hz = history->Column("H_z"), e = history->Column("energy");
  const io::ChangeFromInitial e_change = io::CalcChangeFromInitial(e);
  const io::ChangeFromInitial h_norm_change = io::CalcChangeFromInitial(io::CalcRowNorm(hx, hy, hz));
  const io::ChangeFromInitial h_vector = io::CalcVectorDriftFromInitial(hx, hy, hz);
  struct Check {
    MonitorPanel::Monitor monitor;
    const char* column;
    const std::vector<double>* expected;
  } checks[] = {{MonitorPanel::Monitor::kEnergyDrift, kEnergyDriftColumn, &e_change.values},
                {MonitorPanel::Monitor::kMomentumDrift, kHNormDriftColumn, &h_norm_change.values},
                {MonitorPanel::Monitor::kMomentumDrift, kHDriftColumn, &h_vector.values}};
  for (const Check& c : checks) {
    DecimatedCurve* curve = CurveOf(panel.plot(c.monitor), 4, c.column);
    QVERIFY(curve != nullptr);
    QCOMPARE(curve->dataSize(), c.expected->size());
    for (size_t i = 0; i < curve->dataSize(); ++i) {
      const double expected = std::abs((*c.expected)[i]);
      QVERIFY(std::abs(curve->sample(i).y() - expected) <= 1e-15 + 1e-12 * expected);
      QCOMPARE(curve->sample(i).x(), 0.01 * static_cast<double>(i));
    }
  }
  QVERIFY(panel.plot(MonitorPanel::Monitor::kEnergyDrift)->isLogValueAxis());
  // The tolerance note says whether the run stays inside.
  panel.setMomentumTolerance(1e-12);
  QVERIFY(panel.plot(MonitorPanel::Monitor::kMomentumDrift)->note().contains(QStringLiteral("EXCEEDS")));
  panel.setMomentumTolerance(1e-3);
  QVERIFY(panel.plot(MonitorPanel::Monitor::kMomentumDrift)->note().contains(QStringLiteral("inside")));
}

// What a repaint draws: per pixel column the min/max of the raw samples.
void MonitorPanelTest::drawnCurveKeepsPixelMinMax() {
  const int n = 100000;
  auto history = std::make_shared<integration::TimeHistory>(std::vector<std::string>{"t", "y"});
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < n; ++i) history->AppendRow(Eigen::Vector2d(1e-3 * i, std::sin(1e-3 * i) + 0.1 * g(rng)));
  auto series = std::make_shared<RunSeries>(history);
  MonitorPlot plot;
  plot.resize(800, 300);
  DecimatedCurve* curve = plot.addCurve(0, series, "t", "y", QStringLiteral("y"), QPen(Qt::blue));
  plot.show();
  plot.rescale();
  QVERIFY(QTest::qWaitForWindowExposed(&plot));
  plot.canvas()->repaint();
  const std::vector<int>& drawn = curve->lastDrawnIndices();
  const int width = plot.canvas()->contentsRect().width();
  QVERIFY2(!drawn.empty() && drawn.size() <= static_cast<size_t>(4 * plot.canvas()->width() + 2),
           qPrintable(QString::number(drawn.size())));
  // Per pixel column of the view the repaint decimated for, kept extremes equal the raw ones.
  const DecimatedCurve::DrawnView view = curve->lastDrawnView();
  QVERIFY(view.num_columns >= width - 2 && view.num_columns <= plot.canvas()->width());
  const double x_lo = view.x_lo, x_hi = view.x_hi;
  const int used_columns = view.num_columns;
  const std::vector<double>& t = series->values(0);
  const std::vector<double>& y = series->values(1);
  std::vector<double> raw_min(used_columns, HUGE_VAL), raw_max(used_columns, -HUGE_VAL),
      kept_min(used_columns, HUGE_VAL), kept_max(used_columns, -HUGE_VAL);
  for (int i = 0; i < n; ++i) {
    const int k = PixelColumnOf(t[i], x_lo, x_hi, used_columns);
    if (k < 0 || k >= used_columns) continue;
    raw_min[k] = std::min(raw_min[k], y[i]);
    raw_max[k] = std::max(raw_max[k], y[i]);
  }
  for (int i : drawn) {
    const int k = PixelColumnOf(t[i], x_lo, x_hi, used_columns);
    if (k < 0 || k >= used_columns) continue;
    kept_min[k] = std::min(kept_min[k], y[i]);
    kept_max[k] = std::max(kept_max[k], y[i]);
  }
  for (int k = 0; k < used_columns; ++k) {
    QCOMPARE(kept_min[k], raw_min[k]);
    QCOMPARE(kept_max[k], raw_max[k]);
  }
}

void MonitorPanelTest::channelFilterGlob() {
  RunSeriesSet runs;
  ChannelBrowser browser(&runs);
  runs.addRun(1, QStringLiteral("a"), MakeHistory(50, 0.0));
  browser.setFilter(QStringLiteral("hinge.*.theta1"));
  QCOMPARE(browser.shownChannels(),
           (QStringList{QStringLiteral("hinge.h1.theta1"), QStringLiteral("hinge.h2.theta1")}));
  browser.setFilter(QStringLiteral("wheel.*"));
  QCOMPARE(browser.shownChannels(),
           (QStringList{QStringLiteral("wheel.rw1.torque"), QStringLiteral("wheel.rw1.momentum")}));
  browser.setFilter(QStringLiteral("ENERGY"));  // no wildcard: case-insensitive substring
  QCOMPARE(browser.shownChannels(),
           (QStringList{QStringLiteral("energy"), QString::fromLatin1(kEnergyDriftColumn)}));
  browser.setFilter(QString());
  QCOMPARE(browser.shownChannels().size(), static_cast<int>(runs.run(1)->series->columns().size()) - 1);
}

void MonitorPanelTest::checkedChannelPlotsEveryRunAndSurvivesReRun() {
  RunSeriesSet runs;
  ChannelBrowser browser(&runs);
  runs.addRun(1, QStringLiteral("a"), MakeHistory(100, 0.0));
  runs.addRun(2, QStringLiteral("b"), MakeHistory(100, 0.5));
  QCOMPARE(runs.run(1)->color == runs.run(2)->color, false);
  browser.setChannelChecked(QStringLiteral("hinge.h1.theta1"), true);
  QCOMPARE(browser.plot()->curves().size(), 2);
  QVERIFY(browser.plot()->hasRunCurves(1) && browser.plot()->hasRunCurves(2));
  QCOMPARE(browser.plot()->curves()[0]->pen().color(), runs.run(1)->color);
  QCOMPARE(browser.plot()->curves()[1]->pen().color(), runs.run(2)->color);
  // Checking through the tree does the same.
  QTreeWidgetItem* theta2 = nullptr;
  for (QTreeWidgetItemIterator it(browser.tree()); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toString() == QLatin1String("hinge.h1.theta2")) theta2 = *it;
  QVERIFY(theta2 != nullptr);
  theta2->setCheckState(0, Qt::Checked);
  QCOMPARE(browser.plot()->curves().size(), 4);
  // Re-run: run 2 replaced by run 3 with the same columns keeps the selection.
  runs.removeRun(2);
  QCoreApplication::processEvents();
  QCOMPARE(browser.plot()->curves().size(), 2);
  runs.addRun(3, QStringLiteral("b again"), MakeHistory(100, 0.7));
  QCOMPARE(browser.checkedChannels(),
           (QStringList{QStringLiteral("hinge.h1.theta1"), QStringLiteral("hinge.h1.theta2")}));
  QCOMPARE(browser.plot()->curves().size(), 4);
  QVERIFY(browser.plot()->hasRunCurves(3));
  // Hide a run.
  runs.setRunVisible(1, false);
  for (DecimatedCurve* c : browser.plot()->curves()) QCOMPARE(c->isVisible(), c->runId() != 1);
  // Column against column.
  browser.setXColumn(QStringLiteral("hinge.h2.theta1"));
  QVERIFY(!browser.plot()->isTimeAxis());
  QCOMPARE(browser.plot()->curves().size(), 4);
  QVERIFY(!browser.plot()->curves()[0]->xSorted());
}

void MonitorPanelTest::timeCursorAndClicks() {
  RunSeriesSet runs;
  MonitorPanel panel(&runs);
  ChannelBrowser browser(&runs);
  runs.addRun(1, QStringLiteral("a"), MakeHistory(300, 0.0));
  browser.setChannelChecked(QStringLiteral("hinge.h1.theta1"), true);
  panel.resize(900, 1400);
  panel.show();
  browser.resize(900, 500);
  browser.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setTimeCursor(1.5);
  browser.setTimeCursor(1.5);
  for (MonitorPlot* p : panel.shownPlots()) {
    QVERIFY(p->isTimeCursorShown());
    QCOMPARE(p->timeCursor(), 1.5);
  }
  QVERIFY(browser.plot()->isTimeCursorShown());

  QSignalSpy panel_spy(&panel, &MonitorPanel::timeClicked);
  MonitorPlot* energy = panel.plot(MonitorPanel::Monitor::kEnergy);
  QWidget* canvas = energy->canvas();
  const QPoint at(canvas->width() / 3, canvas->height() / 2);
  QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, at);
  QCOMPARE(panel_spy.count(), 1);
  const double t_clicked = panel_spy.at(0).at(0).toDouble();
  QVERIFY(std::abs(t_clicked - energy->invTransform(QwtPlot::xBottom, at.x())) < 1e-12);
  QVERIFY(t_clicked > 0.0 && t_clicked < 3.0);

  QSignalSpy browser_spy(&browser, &ChannelBrowser::timeClicked);
  QTest::mouseClick(browser.plot()->canvas(), Qt::LeftButton, Qt::NoModifier,
                    QPoint(browser.plot()->canvas()->width() / 2, 20));
  QCOMPARE(browser_spy.count(), 1);
  // A drag zooms and is not a click; the zoomed plot stops following the data.
  MonitorPlot* h = panel.plot(MonitorPanel::Monitor::kAngularMomentum);
  QTest::mousePress(h->canvas(), Qt::LeftButton, Qt::NoModifier, QPoint(50, 40));
  // QTest::mouseMove sends no buttons; the zoomer needs a drag.
  QMouseEvent drag(QEvent::MouseMove, QPointF(150, 80), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(h->canvas(), &drag);
  QMouseEvent drag2(QEvent::MouseMove, QPointF(250, 120), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(h->canvas(), &drag2);
  QTest::mouseRelease(h->canvas(), Qt::LeftButton, Qt::NoModifier, QPoint(250, 120));
  QCOMPARE(panel_spy.count(), 1);
  h->refresh();
  QVERIFY(h->isZoomed());
  h->rescale();
  QVERIFY(!h->isZoomed());
}

void MonitorPanelTest::exportAndScreenshots() {
  RunSeriesSet runs;
  MonitorPanel panel(&runs);
  ChannelBrowser browser(&runs);
  runs.addRun(1, QStringLiteral("run 1"), MakeHistory(2000, 0.0));
  runs.addRun(2, QStringLiteral("run 2"), MakeHistory(1500, 1.0));
  browser.setChannelChecked(QStringLiteral("hinge.h1.theta1"), true);
  browser.setChannelChecked(QStringLiteral("hinge.h2.theta1"), true);
  panel.setTimeCursor(7.5);
  browser.setTimeCursor(7.5);
  panel.resize(1000, 1500);
  browser.resize(1100, 550);
  panel.show();
  browser.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  QVERIFY(QTest::qWaitForWindowExposed(&browser));
  QTest::qWait(50);

  const QString png = ScratchPath(QStringLiteral("monitor_panel_export.png"));
  QString error;
  QVERIFY2(panel.exportPlots(png, QSizeF(180.0, 55.0 * panel.shownPlots().size()), 120, &error),
           qPrintable(error));
  const QImage exported(png);
  QVERIFY(!exported.isNull());
  QVERIFY2(InkFraction(exported) > 0.01, qPrintable(QString::number(InkFraction(exported))));
  QVERIFY(panel.exportPlots(ScratchPath(QStringLiteral("monitor_panel_export.svg")), QSizeF(180, 300), 96, &error));
  QVERIFY(panel.exportPlots(ScratchPath(QStringLiteral("monitor_panel_export.pdf")), QSizeF(180, 300), 96, &error));

  const QImage panel_shot = panel.grab().toImage();
  QVERIFY(panel_shot.save(ScratchPath(QStringLiteral("monitor_panel_screen.png"))));
  QVERIFY(InkFraction(panel_shot) > 0.01);
  const QImage browser_shot = browser.grab().toImage();
  QVERIFY(browser_shot.save(ScratchPath(QStringLiteral("channel_browser_screen.png"))));
  QVERIFY(InkFraction(browser_shot) > 0.01);
}

QTEST_MAIN(MonitorPanelTest)
#include "monitor_panel_test.moc"
