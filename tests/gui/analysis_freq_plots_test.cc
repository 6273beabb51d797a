// Frequency-response plots (widgets/analysis/bode_*, nichols_*, nyquist_*, freq_*).
// Reference: the real `flexdyn-cli freqresp` / `margins` on a committed model (the Type III loop
// of tests/validation/linear/data/hub_flex_pd.yaml, flexible appendage with a PD controller). The
// widgets get the same loop computed in-process by the core on the CLI's grid; their curves and
// margin marks must equal the CLI's numbers (17-digit text: 1e-12 relative). The readout helper
// is checked against the closed form of a 2nd-order system.

#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>
#include <cmath>

#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_rescaler.h>

#include "core/io/model_file.h"
#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"
#include "core/linear/model_linearization.h"
#include "core/linear/plant_controller.h"
#include "core/model/model.h"
#include "widgets/analysis/bode_plot.h"
#include "widgets/analysis/freq_csv.h"
#include "widgets/analysis/freq_readouts.h"
#include "widgets/analysis/nichols_grid.h"
#include "widgets/analysis/nichols_plot.h"
#include "widgets/analysis/nyquist_arrows.h"
#include "widgets/analysis/nyquist_plot.h"

using namespace flexdyn;
using widgets::BodePlot;
using widgets::FreqMarginMark;
using widgets::NicholsPlot;
using widgets::NyquistPlot;

namespace {

QString ModelPath() {
  return QStringLiteral(FLEXDYN_SOURCE_DIR "/tests/validation/linear/data/hub_flex_pd.yaml");
}
QStringList LoopArgs() {
  return {ModelPath(), QStringLiteral("--equilibrium"), QStringLiteral("--type"), QStringLiteral("III"),
          QStringLiteral("--input"), QStringLiteral("1"), QStringLiteral("--output"), QStringLiteral("1")};
}
QString Scratch(const QString& name) {
  QDir().mkpath(QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR));
  return QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR "/") + name;
}

QByteArray RunCli(const QString& command, const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(FLEXDYN_CLI_PATH), QStringList{command} + args);
  if (!p.waitForFinished(20000) || p.exitCode() != 0) {
    qWarning() << "flexdyn-cli" << command << "failed:" << p.readAllStandardError();
    return {};
  }
  return p.readAllStandardOutput();
}

// "inf"/"-inf"/"nan" are strings in the CLI's JSON.
double JsonDouble(const QJsonValue& v) {
  if (v.isString()) {
    const QString s = v.toString();
    if (s == QLatin1String("inf")) return HUGE_VAL;
    if (s == QLatin1String("-inf")) return -HUGE_VAL;
    return std::nan("");
  }
  return v.toDouble();
}

bool Near(double a, double b, double rel = 1e-12, double abs_tol = 1e-12) {
  return std::abs(a - b) <= abs_tol + rel * std::max(std::abs(a), std::abs(b));
}

// Pixel variance of a gray-level image: 0 for a blank page.
double PixelVariance(const QImage& image) {
  double sum = 0.0, sum2 = 0.0;
  const int step = 3;
  int n = 0;
  for (int y = 0; y < image.height(); y += step) {
    for (int x = 0; x < image.width(); x += step) {
      const double g = qGray(image.pixel(x, y));
      sum += g;
      sum2 += g * g;
      ++n;
    }
  }
  return n > 0 ? sum2 / n - (sum / n) * (sum / n) : 0.0;
}

// G = wn^2 / (s^2 + 2 zeta wn s + wn^2).
linear::StateSpace SecondOrder(double wn, double zeta) {
  linear::StateSpace sys;
  sys.A = Eigen::MatrixXd(2, 2);
  sys.A << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn;
  sys.B = Eigen::MatrixXd(2, 1);
  sys.B << 0.0, wn * wn;
  sys.C = Eigen::MatrixXd(1, 2);
  sys.C << 1.0, 0.0;
  sys.D = Eigen::MatrixXd::Zero(1, 1);
  sys.state_names = {"x", "x_dot"};
  sys.input_names = {"u"};
  sys.output_names = {"y"};
  return sys;
}

}  // namespace

class AnalysisFreqPlotsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void bodeCurvesEqualCliFreqresp();
  void bodeMarginMarksEqualCliMargins();
  void nicholsCurveIsPhaseAndGain();
  void nyquistCurveIsReImAndMirror();
  void exportsFiguresAndCsv();
  void readoutsOfSecondOrderEqualClosedForm();
  void phaseAxisTicksAreMultiplesOf45();
  void screenshots();

 private:
  linear::FrequencyResponse cli_;     // the CLI's table
  QJsonObject cli_margins_;
  linear::FrequencyResponse loop_fr_;  // in-process, on the CLI's grid
  linear::Margins loop_margins_;
};

void AnalysisFreqPlotsTest::initTestCase() {
  const QByteArray csv = RunCli(QStringLiteral("freqresp"), LoopArgs());
  QVERIFY(!csv.isEmpty());
  {
    QFile f(Scratch(QStringLiteral("cli_freqresp.csv")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(csv);
  }
  QString error;
  QVERIFY2(widgets::ReadFreqResponseCsv(Scratch(QStringLiteral("cli_freqresp.csv")), &cli_, &error),
           qPrintable(error));
  QVERIFY(cli_.w_rad_s.size() > 100);
  const QByteArray json = RunCli(QStringLiteral("margins"), LoopArgs());
  cli_margins_ = QJsonDocument::fromJson(json).object();
  QVERIFY(cli_margins_.contains(QStringLiteral("gain_margin_dB")));

  // The same loop in-process, as the workbench's analysis panel would compute it.
  Diagnostics diagnostics;
  const ModelSpec spec = io::ReadModelFile(ModelPath().toStdString(), &diagnostics);
  linear::OperatingPointRequest request;
  request.model = Compile(spec, CompileOptions{}, &diagnostics);
  QVERIFY2(request.model && !diagnostics.has_errors(), diagnostics.FormatAll().c_str());
  request.kind = linear::OperatingPointRequest::Kind::kEquilibrium;
  request.source_name = ModelPath().toStdString();
  const linear::LinearizationOptions options;
  linear::LinearizationReport report;
  linear::PlantControllerLoop loop;
  QVERIFY2(linear::LinearizeModelPlantController(request, &options, &loop, &report, &diagnostics),
           diagnostics.FormatAll().c_str());
  const linear::StateSpace siso =
      linear::MakeTypedTransferFunction(loop, linear::TransferFunctionType::kIII, "1", "1");
  loop_fr_ = linear::CalcFrequencyResponse(siso, cli_.w_rad_s);
  loop_margins_ = linear::CalcMargins(siso);
}

void AnalysisFreqPlotsTest::bodeCurvesEqualCliFreqresp() {
  BodePlot bode;
  bode.addResponse(loop_fr_);
  QCOMPARE(bode.responseCount(), 1);
  QVERIFY(bode.responseLabel(0).contains(QStringLiteral("→")));
  QwtPlotCurve* mag = bode.magnitudeCurve(0);
  QwtPlotCurve* phase = bode.phaseCurve(0);
  QVERIFY(mag && phase);
  QCOMPARE(static_cast<size_t>(mag->dataSize()), cli_.w_rad_s.size());
  for (size_t i = 0; i < cli_.w_rad_s.size(); ++i) {
    const QPointF m = mag->sample(static_cast<int>(i)), p = phase->sample(static_cast<int>(i));
    QVERIFY2(Near(m.x(), cli_.w_rad_s[i]) && Near(m.y(), cli_.mag_dB[i], 1e-12, 1e-10),
             qPrintable(QStringLiteral("row %1: %2 %3 vs %4 %5").arg(i).arg(m.x()).arg(m.y())
                            .arg(cli_.w_rad_s[i]).arg(cli_.mag_dB[i])));
    QVERIFY2(Near(p.x(), cli_.w_rad_s[i]) && Near(p.y(), cli_.phase_deg[i], 1e-12, 1e-9),
             qPrintable(QStringLiteral("row %1 phase %2 vs %3").arg(i).arg(p.y()).arg(cli_.phase_deg[i])));
  }
  // Hz option: the same samples at w / 2 pi.
  bode.setFrequencyUnit(widgets::FrequencyUnit::kHertz);
  QVERIFY(Near(bode.magnitudeCurve(0)->sample(0).x(), cli_.w_rad_s[0] / (2.0 * M_PI)));
  QVERIFY(bode.phasePlot()->axisTitle(QwtPlot::xBottom).text().contains(QStringLiteral("[Hz]")));
  // Linked frequency axes.
  bode.magnitudePlot()->setAxisScale(QwtPlot::xBottom, 0.01, 0.1);
  bode.magnitudePlot()->replot();
  QCOMPARE(bode.phasePlot()->axisScaleDiv(QwtPlot::xBottom).lowerBound(), 0.01);
  QCOMPARE(bode.phasePlot()->axisScaleDiv(QwtPlot::xBottom).upperBound(), 0.1);
  // Cursor readout of the sample nearest to a frequency.
  bode.setFrequencyUnit(widgets::FrequencyUnit::kRadPerSecond);
  QVERIFY(bode.cursorReadout(cli_.w_rad_s[10]).contains(QStringLiteral("rad/s")));
  bode.clear();
  QCOMPARE(bode.responseCount(), 0);
}

void AnalysisFreqPlotsTest::bodeMarginMarksEqualCliMargins() {
  BodePlot bode;
  bode.addResponse(loop_fr_);
  bode.setMargins(loop_margins_);
  const double gm_dB = JsonDouble(cli_margins_[QStringLiteral("gain_margin_dB")]);
  const double w_gm = JsonDouble(cli_margins_[QStringLiteral("gain_margin_w_rad_s")]);
  const double pm_deg = JsonDouble(cli_margins_[QStringLiteral("phase_margin_deg")]);
  const double w_pm = JsonDouble(cli_margins_[QStringLiteral("phase_margin_w_rad_s")]);
  const double dm_s = JsonDouble(cli_margins_[QStringLiteral("delay_margin_s")]);
  int headline_gm = 0, headline_pm = 0;
  for (const FreqMarginMark& m : bode.marginMarks()) {
    if (!m.headline) continue;
    if (m.kind == FreqMarginMark::Kind::kPhaseCrossover) {
      ++headline_gm;
      QVERIFY(Near(m.w_rad_s, w_gm, 1e-10));
      QVERIFY(Near(m.margin, gm_dB, 1e-10));
      QVERIFY(Near(m.mag_dB, -gm_dB, 1e-10));
      QVERIFY(m.label.contains(widgets::FormatFreqValue(gm_dB) + QStringLiteral(" dB")));
    } else {
      ++headline_pm;
      QVERIFY(Near(m.w_rad_s, w_pm, 1e-10));
      QVERIFY(Near(m.margin, pm_deg, 1e-10));
      QVERIFY(Near(m.delay_margin_s, dm_s, 1e-10));
      // The mark sits on the plotted phase branch: PM above the -180 + k 360 level.
      QVERIFY(Near(m.phase_deg - m.critical_phase_deg, pm_deg, 1e-10));
      QVERIFY(std::abs(std::fmod(m.critical_phase_deg + 180.0, 360.0)) < 1e-9);
    }
  }
  QCOMPARE(headline_gm, 1);
  QCOMPARE(headline_pm, 1);
  // The magnitude panel carries a GM label marker at w_pc; the phase panel a PM label at w_gc.
  bool gm_label = false, pm_label = false;
  for (QwtPlotItem* item : bode.magnitudePlot()->itemList(QwtPlotItem::Rtti_PlotMarker)) {
    auto* marker = static_cast<QwtPlotMarker*>(item);
    if (marker->label().text().startsWith(QStringLiteral("GM")) && Near(marker->xValue(), w_gm, 1e-10) &&
        Near(marker->yValue(), -gm_dB, 1e-10)) {
      gm_label = true;
    }
  }
  for (QwtPlotItem* item : bode.phasePlot()->itemList(QwtPlotItem::Rtti_PlotMarker)) {
    auto* marker = static_cast<QwtPlotMarker*>(item);
    if (marker->label().text().startsWith(QStringLiteral("PM")) && Near(marker->xValue(), w_pm, 1e-10) &&
        marker->label().text().contains(QStringLiteral("DM"))) {
      pm_label = true;
    }
  }
  QVERIFY(gm_label);
  QVERIFY(pm_label);
  QVERIFY(bode.magnitudePlot()->title().text().contains(QStringLiteral("closed loop stable")));
}

void AnalysisFreqPlotsTest::nicholsCurveIsPhaseAndGain() {
  NicholsPlot nichols;
  nichols.addResponse(loop_fr_);
  nichols.setMargins(loop_margins_);
  QwtPlotCurve* c = nichols.responseCurve(0);
  QVERIFY(c);
  QCOMPARE(static_cast<size_t>(c->dataSize()), cli_.w_rad_s.size());
  for (size_t i = 0; i < cli_.w_rad_s.size(); ++i) {
    const QPointF p = c->sample(static_cast<int>(i));
    QVERIFY(Near(p.x(), cli_.phase_deg[i], 1e-12, 1e-9));
    QVERIFY(Near(p.y(), cli_.mag_dB[i], 1e-12, 1e-10));
  }
  // Critical point at -180 deg (the loop's phase runs from -175 to -275 deg).
  QVERIFY(nichols.criticalPhases_deg().contains(-180.0));
  // M-circles: every point of the "6 dB" locus has |L / (1 + L)| = 10^(6/20).
  int checked = 0;
  for (QwtPlotCurve* m : nichols.mCircleCurves()) {
    if (m->title().text() != QStringLiteral("6 dB")) continue;
    for (size_t i = 0; i < m->dataSize(); i += 17) {
      const QPointF p = m->sample(static_cast<int>(i));
      const std::complex<double> L = std::polar(std::pow(10.0, p.y() / 20.0), p.x() * M_PI / 180.0);
      QVERIFY(Near(std::abs(L / (1.0 + L)), std::pow(10.0, 6.0 / 20.0), 1e-9));
      ++checked;
    }
  }
  QVERIFY(checked > 5);
  // N-locus of -30 deg: arg(L / (1 + L)) = -30 deg.
  const widgets::NicholsGridLocus n = widgets::CalcNicholsNLocus(-30.0);
  QVERIFY(!n.segments.isEmpty());
  for (const QPointF& p : n.segments.front()) {
    const std::complex<double> L = std::polar(std::pow(10.0, p.y() / 20.0), p.x() * M_PI / 180.0);
    QVERIFY(Near(std::arg(L / (1.0 + L)) * 180.0 / M_PI, -30.0, 1e-9, 1e-9));
  }
  // Margin marks: GM on the critical phase at -GM dB, PM on 0 dB.
  const double gm_dB = JsonDouble(cli_margins_[QStringLiteral("gain_margin_dB")]);
  bool gm = false;
  for (const FreqMarginMark& m : nichols.marginMarks()) {
    if (m.headline && m.kind == FreqMarginMark::Kind::kPhaseCrossover) gm = Near(m.mag_dB, -gm_dB, 1e-10);
  }
  QVERIFY(gm);
}

void AnalysisFreqPlotsTest::nyquistCurveIsReImAndMirror() {
  NyquistPlot nyquist;
  nyquist.resize(600, 600);
  nyquist.addResponse(loop_fr_);
  nyquist.setMargins(loop_margins_);
  QwtPlotCurve* c = nyquist.responseCurve(0);
  QwtPlotCurve* mirror = nyquist.mirrorCurve(0);
  QVERIFY(c && mirror);
  QCOMPARE(static_cast<size_t>(c->dataSize()), cli_.w_rad_s.size());
  for (size_t i = 0; i < cli_.w_rad_s.size(); ++i) {
    const QPointF p = c->sample(static_cast<int>(i)), q = mirror->sample(static_cast<int>(i));
    QVERIFY(Near(p.x(), cli_.response[i].real(), 1e-12, 1e-14));
    QVERIFY(Near(p.y(), cli_.response[i].imag(), 1e-12, 1e-14));
    QVERIFY(Near(q.x(), p.x(), 0.0, 0.0) && Near(q.y(), -p.y(), 0.0, 0.0));
  }
  QVERIFY(nyquist.mirrorCurve(0)->pen().style() != Qt::SolidLine || !nyquist.mirrorCurve(0)->pen().dashPattern().isEmpty());
  QVERIFY(nyquist.rescaler() && nyquist.rescaler()->aspectRatio(QwtPlot::yLeft) == 1.0);
  QVERIFY(nyquist.arrows(0) && nyquist.arrows(0)->arrows().size() >= 2);
  // GM on the real axis at -1/GM; PM on the unit circle.
  const double gm = JsonDouble(cli_margins_[QStringLiteral("gain_margin")]);
  bool gm_point = false, pm_point = false;
  for (const QPointF& p : nyquist.marginPoints()) {
    if (Near(p.x(), -1.0 / gm, 1e-9) && p.y() == 0.0) gm_point = true;
    if (Near(std::hypot(p.x(), p.y()), 1.0, 1e-12)) pm_point = true;
  }
  QVERIFY(gm_point);
  QVERIFY(pm_point);
}

void AnalysisFreqPlotsTest::exportsFiguresAndCsv() {
  BodePlot bode;
  bode.addResponse(loop_fr_);
  bode.setMargins(loop_margins_);
  NicholsPlot nichols;
  nichols.addResponse(loop_fr_);
  nichols.setMargins(loop_margins_);
  NyquistPlot nyquist;
  nyquist.addResponse(loop_fr_);
  nyquist.setMargins(loop_margins_);
  const QSizeF size_mm(160.0, 120.0);
  struct Target {
    QString name;
    std::function<bool(const QString&, QString*)> write;
  };
  const QVector<Target> targets = {
      {QStringLiteral("bode"), [&](const QString& p, QString* e) { return bode.exportFigure(p, size_mm, 100, e); }},
      {QStringLiteral("nichols"), [&](const QString& p, QString* e) { return nichols.exportFigure(p, size_mm, 100, e); }},
      {QStringLiteral("nyquist"), [&](const QString& p, QString* e) { return nyquist.exportFigure(p, size_mm, 100, e); }},
  };
  for (const Target& t : targets) {
    QString error;
    const QString png = Scratch(QStringLiteral("export_%1.png").arg(t.name));
    QVERIFY2(t.write(png, &error), qPrintable(error));
    const QImage image(png);
    QCOMPARE(image.width(), static_cast<int>(std::lround(160.0 / 25.4 * 100)));
    QVERIFY2(PixelVariance(image) > 50.0, qPrintable(t.name));
    const QString svg = Scratch(QStringLiteral("export_%1.svg").arg(t.name));
    QVERIFY2(t.write(svg, &error), qPrintable(error));
    QFile svg_file(svg);
    QVERIFY(svg_file.open(QIODevice::ReadOnly));
    QVERIFY(svg_file.readAll().contains("<path"));
    const QString pdf = Scratch(QStringLiteral("export_%1.pdf").arg(t.name));
    QVERIFY2(t.write(pdf, &error), qPrintable(error));
    QFile pdf_file(pdf);
    QVERIFY(pdf_file.open(QIODevice::ReadOnly));
    QVERIFY(pdf_file.read(4) == "%PDF");
  }
  // CSV: the CLI's columns; the numbers read back equal the CLI's table.
  QString error;
  const QString csv = Scratch(QStringLiteral("export_bode.csv"));
  QVERIFY2(bode.exportCsv(csv, &error), qPrintable(error));
  QFile csv_file(csv);
  QVERIFY(csv_file.open(QIODevice::ReadOnly));
  QCOMPARE(csv_file.readLine().trimmed(), QByteArray("w_rad_s,re,im,mag_dB,phase_deg"));
  linear::FrequencyResponse back;
  QVERIFY(widgets::ReadFreqResponseCsv(csv, &back, &error));
  QCOMPARE(back.w_rad_s.size(), cli_.w_rad_s.size());
  for (size_t i = 0; i < back.w_rad_s.size(); ++i) {
    QVERIFY(Near(back.mag_dB[i], cli_.mag_dB[i], 1e-12, 1e-10));
    QVERIFY(Near(back.response[i].imag(), cli_.response[i].imag(), 1e-12, 1e-14));
  }
  QVERIFY(nichols.exportCsv(Scratch(QStringLiteral("export_nichols.csv")), &error));
  QVERIFY(nyquist.exportCsv(Scratch(QStringLiteral("export_nyquist.csv")), &error));
  QVERIFY(!nyquist.exportCsv(Scratch(QStringLiteral("none.csv")), &error, 3));
}

void AnalysisFreqPlotsTest::readoutsOfSecondOrderEqualClosedForm() {
  // Closed form: peak |G| = 1 / (2 zeta sqrt(1 - zeta^2)) at w_n sqrt(1 - 2 zeta^2); the -3 dB
  // bandwidth (|G| = 1/sqrt 2) w_n sqrt(1 - 2 zeta^2 + sqrt(4 zeta^4 - 4 zeta^2 + 2)). On 10000
  // log points a decade (ratio 1.00023) the data-point peak is within 1e-6 relative of the closed
  // form (|G| is flat to second order there), its frequency within half a grid step.
  const double wn = 3.0, zeta = 0.2;
  std::vector<double> w;
  // From 1e-4 rad/s, where |G| = 1 to 1e-9: the readout's low-frequency gain is the DC gain.
  const int n = 60000;
  for (int i = 0; i < n; ++i) w.push_back(1e-4 * std::pow(1e6, static_cast<double>(i) / (n - 1)));
  const linear::FrequencyResponse fr = linear::CalcFrequencyResponse(SecondOrder(wn, zeta), w);
  const widgets::FreqReadouts r = widgets::CalcFreqReadouts(fr);
  QVERIFY(r.low_frequency_flat);
  const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
  const double w_peak = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
  const double w_bw = wn * std::sqrt(1.0 - 2.0 * zeta * zeta + std::sqrt(4.0 * std::pow(zeta, 4) - 4.0 * zeta * zeta + 2.0));
  QVERIFY2(Near(std::pow(10.0, r.peak_dB / 20.0), peak, 1e-6), qPrintable(QString::number(r.peak_dB)));
  QVERIFY2(Near(r.peak_w_rad_s, w_peak, 5e-4), qPrintable(QString::number(r.peak_w_rad_s)));
  QVERIFY2(Near(r.bandwidth_rad_s, w_bw, 1e-6), qPrintable(QString::number(r.bandwidth_rad_s)));
  QVERIFY(Near(r.low_frequency_gain_dB, 0.0, 0.0, 1e-6));
  QVERIFY(Near(r.resonance_peak_dB, 20.0 * std::log10(peak), 1e-5));
  // A loop with an integrator has no flat low end: no bandwidth.
  QVERIFY(!widgets::CalcFreqReadouts(loop_fr_).low_frequency_flat);
  QVERIFY(std::isnan(widgets::CalcFreqReadouts(loop_fr_).bandwidth_rad_s));
  QVERIFY(std::isnan(widgets::CalcFreqReadouts(linear::FrequencyResponse{}).peak_dB));
}

void AnalysisFreqPlotsTest::phaseAxisTicksAreMultiplesOf45() {
  BodePlot bode;
  bode.addResponse(loop_fr_);
  const QList<double> ticks = bode.phasePlot()->axisScaleDiv(QwtPlot::yLeft).ticks(QwtScaleDiv::MajorTick);
  QVERIFY(ticks.size() >= 2);
  for (const double t : ticks) QVERIFY2(std::abs(std::fmod(t, 45.0)) < 1e-9, qPrintable(QString::number(t)));
  widgets::PhaseScaleEngine engine;
  const QwtScaleDiv div = engine.divideScale(-720.0, 0.0, 8, 3);
  for (const double t : div.ticks(QwtScaleDiv::MajorTick)) QVERIFY(std::abs(std::fmod(t, 90.0)) < 1e-9);
}

void AnalysisFreqPlotsTest::screenshots() {
  const linear::FrequencyResponse second =
      linear::CalcFrequencyResponseAuto(SecondOrder(3.0, 0.2));
  BodePlot bode;
  bode.setTitle(QStringLiteral("Type III loop, hub_flex_pd"));
  bode.addResponse(loop_fr_);
  bode.addResponse(second, QStringLiteral("2nd order ωn = 3 rad/s, ζ = 0.2"));
  bode.setMargins(loop_margins_);
  bode.resize(900, 700);
  bode.show();
  QVERIFY(QTest::qWaitForWindowExposed(&bode));
  QVERIFY(bode.grab().save(Scratch(QStringLiteral("bode.png"))));
  QVERIFY(bode.exportFigure(Scratch(QStringLiteral("bode_report.png")), QSizeF(170, 150), 150, nullptr));

  NicholsPlot nichols;
  nichols.setFigureTitle(QStringLiteral("Nichols chart"));
  nichols.addResponse(loop_fr_);
  nichols.setMargins(loop_margins_);
  nichols.resize(800, 650);
  nichols.show();
  QVERIFY(QTest::qWaitForWindowExposed(&nichols));
  QVERIFY(nichols.grab().save(Scratch(QStringLiteral("nichols.png"))));

  NyquistPlot nyquist;
  nyquist.setFigureTitle(QStringLiteral("Nyquist diagram"));
  nyquist.addResponse(loop_fr_);
  nyquist.addResponse(second, QStringLiteral("2nd order"));
  nyquist.setMargins(loop_margins_);
  nyquist.resize(750, 700);
  nyquist.show();
  QVERIFY(QTest::qWaitForWindowExposed(&nyquist));
  QVERIFY(nyquist.grab().save(Scratch(QStringLiteral("nyquist.png"))));
}

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  AnalysisFreqPlotsTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "analysis_freq_plots_test.moc"
