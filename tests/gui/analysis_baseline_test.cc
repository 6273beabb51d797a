// Rendered plots of the workbench's panels (analysis plots, monitors, channels, time response)
// against committed baseline images (tests/gui/baselines/*.png): each
// plot is exported headless at a fixed size and resolution from a fixed loop and compared with
// a structural-similarity error (1 - mean SSIM over 8x8 windows of the grey image, as image
// tests of viewers such as F3D do) that must stay <= 0.04. A missing baseline is written and the
// case fails, so a new plot is looked at before its picture is committed; set
// FLEXDYN_UPDATE_BASELINES=1 to rewrite them after an intended change (and look at the diff).
#include <QDir>
#include <QFile>
#include <QImage>
#include <QtTest>
#include <cmath>

#include "core/linear/eigen_analysis.h"
#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"
#include "core/linear/root_locus.h"
#include "core/linear/time_response.h"
#include "widgets/analysis/bode_plot.h"
#include "widgets/analysis/nichols_plot.h"
#include "widgets/analysis/nyquist_plot.h"
#include "widgets/analysis/root_locus_plot.h"
#include "widgets/analysis/s_plane_plot.h"
#include "widgets/channel_browser.h"
#include "widgets/monitor_panel.h"
#include "widgets/monitor_plot.h"
#include "widgets/plot_export.h"
#include "widgets/run_series_set.h"
#include "widgets/time_history_plot.h"

namespace {

using flexdyn::linear::StateSpace;

// A rigid body with two lightly damped bending modes under PD attitude control, written as
// L(s) = k (s + 0.5) / s^2 * (w1^2 / (s^2 + 2 z w1 s + w1^2)) ... in state space (controllable
// canonical form of the product), a loop with finite margins.
// A fixed run history: the monitor columns of a slowly drifting spinning body and one hinge angle.
std::shared_ptr<flexdyn::integration::TimeHistory> TestHistory() {
  auto history = std::make_shared<flexdyn::integration::TimeHistory>(std::vector<std::string>{
      "t", "hinge.h1.theta1", "H_x", "H_y", "H_z", "L_x", "L_y", "L_z", "energy", "closure_error"});
  Eigen::VectorXd row(10);
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.05 * i;
    row << t, 0.3 * std::sin(0.8 * t), 10.0 + 1e-7 * t, 2.0 * std::cos(0.1 * t), 2.0 * std::sin(0.1 * t),
        0.0, 0.0, 0.0, 50.0 * (1.0 + 2e-9 * t * t), 0.0;
    history->AppendRow(row);
  }
  return history;
}

StateSpace TestLoop() {
  // Denominator s^2 (s^2 + 0.04 s + 4) (s^2 + 0.1 s + 25), numerator 100 * 0.3 (s + 0.5).
  const Eigen::VectorXd den = [] {
    Eigen::VectorXd a(3), b(3), c(3);  // low-to-high coefficients
    a << 0, 0, 1;
    b << 4, 0.04, 1;
    c << 25, 0.1, 1;
    auto mul = [](const Eigen::VectorXd& p, const Eigen::VectorXd& q) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(p.size() + q.size() - 1);
      for (int i = 0; i < p.size(); ++i)
        for (int j = 0; j < q.size(); ++j) r(i + j) += p(i) * q(j);
      return r;
    };
    return mul(mul(a, b), c);
  }();
  const int n = static_cast<int>(den.size()) - 1;  // 6
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) A(n - 1, j) = -den(j) / den(n);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 1);
  B(n - 1, 0) = 1.0;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, n);
  C(0, 0) = 30.0 * 0.5;
  C(0, 1) = 30.0;
  return flexdyn::linear::MakeStateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1));
}

// 1 - mean SSIM of the grey images (same size), 8x8 windows, standard constants.
double SsimError(const QImage& a_in, const QImage& b_in) {
  const QImage a = a_in.convertToFormat(QImage::Format_Grayscale8);
  const QImage b = b_in.convertToFormat(QImage::Format_Grayscale8);
  const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  double sum = 0.0;
  int windows = 0;
  for (int y = 0; y + 8 <= a.height(); y += 8) {
    for (int x = 0; x + 8 <= a.width(); x += 8) {
      double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
      for (int j = 0; j < 8; ++j) {
        const uchar* ra = a.constScanLine(y + j) + x;
        const uchar* rb = b.constScanLine(y + j) + x;
        for (int i = 0; i < 8; ++i) {
          ma += ra[i];
          mb += rb[i];
        }
      }
      ma /= 64;
      mb /= 64;
      for (int j = 0; j < 8; ++j) {
        const uchar* ra = a.constScanLine(y + j) + x;
        const uchar* rb = b.constScanLine(y + j) + x;
        for (int i = 0; i < 8; ++i) {
          va += (ra[i] - ma) * (ra[i] - ma);
          vb += (rb[i] - mb) * (rb[i] - mb);
          cov += (ra[i] - ma) * (rb[i] - mb);
        }
      }
      va /= 63;
      vb /= 63;
      cov /= 63;
      sum += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  }
  return 1.0 - sum / windows;
}

constexpr double kMaxSsimError = 0.04;
const QSizeF kSize_mm(120.0, 90.0);
constexpr int kDpi = 100;

}  // namespace

class AnalysisBaselineTest : public QObject {
  Q_OBJECT

 private:
  // Compares `rendered` (a PNG just written) with the baseline `name`.png.
  void compareWithBaseline(const QString& rendered, const QString& name) {
    const QString baseline = QStringLiteral(FLEXDYN_SOURCE_DIR) + "/tests/gui/baselines/" + name + ".png";
    const QImage image(rendered);
    QVERIFY2(!image.isNull(), qPrintable(rendered));
    if (qEnvironmentVariableIsSet("FLEXDYN_UPDATE_BASELINES") || !QFile::exists(baseline)) {
      QDir().mkpath(QFileInfo(baseline).absolutePath());
      const bool existed = QFile::exists(baseline);
      QFile::remove(baseline);
      QVERIFY(QFile::copy(rendered, baseline));
      if (!existed) QFAIL(qPrintable("no baseline: wrote " + baseline + " (look at it, then commit it)"));
      return;
    }
    const QImage expected(baseline);
    QCOMPARE(image.size(), expected.size());
    const double error = SsimError(image, expected);
    QVERIFY2(error <= kMaxSsimError,
             qPrintable(QString("%1: SSIM error %2 > %3 (rendered: %4)").arg(name).arg(error).arg(kMaxSsimError).arg(rendered)));
  }

  QString scratch(const QString& name) {
    const QString dir = QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR) + "/baseline";
    QDir().mkpath(dir);
    return dir + "/" + name + ".png";
  }

 private slots:
  void initTestCase() { loop_ = TestLoop(); }

  void bode() {
    flexdyn::widgets::BodePlot plot;
    plot.resize(800, 600);
    plot.addResponse(flexdyn::linear::CalcFrequencyResponseAuto(loop_, {}), "u1 → y1");
    plot.setMargins(flexdyn::linear::CalcMargins(loop_), 0);
    QString error;
    QVERIFY2(plot.exportFigure(scratch("bode"), QSizeF(120.0, 110.0), kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("bode"), "bode");
  }

  void nichols() {
    flexdyn::widgets::NicholsPlot plot;
    plot.resize(800, 600);
    plot.addResponse(flexdyn::linear::CalcFrequencyResponseAuto(loop_, {}), "u1 → y1");
    plot.setMargins(flexdyn::linear::CalcMargins(loop_), 0);
    QString error;
    QVERIFY2(plot.exportFigure(scratch("nichols"), kSize_mm, kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("nichols"), "nichols");
  }

  void nyquist() {
    flexdyn::widgets::NyquistPlot plot;
    plot.resize(700, 700);
    plot.addResponse(flexdyn::linear::CalcFrequencyResponseAuto(loop_, {}), "u1 → y1");
    plot.setMargins(flexdyn::linear::CalcMargins(loop_), 0);
    QString error;
    QVERIFY2(plot.exportFigure(scratch("nyquist"), QSizeF(100.0, 100.0), kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("nyquist"), "nyquist");
  }

  void sPlane() {
    flexdyn::widgets::SPlanePlot plot;
    plot.resize(700, 600);
    Eigen::VectorXcd poles(loop_.num_states());
    const std::vector<flexdyn::linear::Mode> modes = flexdyn::linear::CalcModes(loop_, false);
    for (size_t i = 0; i < modes.size(); ++i) poles(static_cast<Eigen::Index>(i)) = modes[i].eigenvalue;
    plot.setPoles(poles);
    plot.fitView();
    QString error;
    QVERIFY2(flexdyn::widgets::ExportPlot(&plot, scratch("s_plane"), kSize_mm, kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("s_plane"), "s_plane");
  }

  void monitors() {
    flexdyn::widgets::RunSeriesSet runs;
    runs.addRun(1, "run", TestHistory());
    runs.setRunLive(1, false);
    flexdyn::widgets::MonitorPanel panel(&runs);
    panel.resize(700, 1200);
    QString error;
    QVERIFY2(panel.exportPlots(scratch("monitors"), QSizeF(120.0, 180.0), kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("monitors"), "monitors");
  }

  void channels() {
    flexdyn::widgets::RunSeriesSet runs;
    runs.addRun(1, "run", TestHistory());
    runs.setRunLive(1, false);
    flexdyn::widgets::ChannelBrowser browser(&runs);
    browser.resize(800, 600);
    browser.setChannelChecked("hinge.h1.theta1", true);
    QString error;
    QVERIFY2(flexdyn::widgets::ExportPlot(browser.plot(), scratch("channels"), kSize_mm, kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("channels"), "channels");
  }

  void timeResponse() {
    flexdyn::linear::TimeResponseOptions options;
    options.t_final_s = 20.0;
    options.dt_s = 0.05;
    const flexdyn::linear::StateSpace closed = flexdyn::linear::MakeClosedLoop(loop_, 0.05);
    const flexdyn::linear::TimeResponse r =
        flexdyn::linear::CalcTimeResponse(closed, {0}, flexdyn::linear::InputSignal{}, options);
    flexdyn::widgets::TimeHistoryPlot plot;
    plot.resize(800, 500);
    plot.setAxisLabels("Time t [s]", "Output y [-]");
    QVector<double> t(r.t_s.begin(), r.t_s.end());
    flexdyn::widgets::PlotSeries y{"y1 (linear, step)", {}, false};
    for (int k = 0; k < r.y.rows(); ++k) y.values << r.y(k, 0);
    plot.setSeries(t, {y});
    QString error;
    QVERIFY2(flexdyn::widgets::ExportPlot(&plot, scratch("time_response"), kSize_mm, kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("time_response"), "time_response");
  }

  void rootLocus() {
    flexdyn::widgets::RootLocusPlot plot;
    plot.resize(700, 600);
    plot.setLocus(flexdyn::linear::CalcRootLocus(loop_));
    plot.setClosedLoopPoles(flexdyn::linear::CalcClosedLoopPoles(loop_, 0.5), true);
    QString error;
    QVERIFY2(plot.exportTo(scratch("root_locus"), kSize_mm, kDpi, &error), qPrintable(error));
    compareWithBaseline(scratch("root_locus"), "root_locus");
  }

 private:
  StateSpace loop_;
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  AnalysisBaselineTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "analysis_baseline_test.moc"
