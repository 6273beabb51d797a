// Tests app/plot/figures.cc and the flexdyn-plot program end to end. Independent references:
// closed forms for synthetic histories (a momentum vector turning about z at a known rate keeps
// |H| but drifts by 2 |H_xy| sin(a/2); energy decaying linearly), and the pixel size a PNG must
// have (size_mm / 25.4 * dpi). The linear-analysis figures (flexdyn-plot bode .. step) are checked
// for written, non-blank files and, through --data, for plotting exactly what flexdyn-cli computes.
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTextStream>
#include <QtTest>
#include <cmath>

#include <qwt_plot_curve.h>

#include "app/plot/figures.h"

using flexdyn::io::ResultsTable;
using flexdyn::plot::Figure;

namespace {

constexpr int kSamples = 101;
constexpr double kTurnRate = 1e-3;  // rad/s, rotation of H about z
constexpr double kEnergyDecay = 1e-5;

// H = Rz(kTurnRate t) (3, 4, 12) N m s, L = (0, 0, 2) N s, E = 2 (1 - kEnergyDecay t) J.
ResultsTable SyntheticTable(bool with_linear_momentum = true, double h_scale = 1.0) {
  std::vector<std::string> names = {"t", "H_x", "H_y", "H_z", "energy", "hinge.boom.theta1"};
  std::vector<std::vector<double>> cols(names.size());
  for (int i = 0; i < kSamples; ++i) {
    const double t = 0.5 * i, a = kTurnRate * t;
    cols[0].push_back(t);
    cols[1].push_back(h_scale * (3.0 * std::cos(a) - 4.0 * std::sin(a)));
    cols[2].push_back(h_scale * (3.0 * std::sin(a) + 4.0 * std::cos(a)));
    cols[3].push_back(h_scale * 12.0);
    cols[4].push_back(2.0 * (1.0 - kEnergyDecay * t));
    cols[5].push_back(0.1 * std::sin(t));
  }
  if (with_linear_momentum) {
    for (const char* n : {"L_x", "L_y", "L_z"}) {
      names.push_back(n);
      cols.emplace_back(kSamples, n[2] == 'z' ? 2.0 : 0.0);
    }
  }
  return ResultsTable(names, cols);
}

const Figure* FindFigure(const std::vector<Figure>& figures, const QString& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

QString Scratch(const QString& name) {
  const QString dir = QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR "/plot_figures");
  QDir().mkpath(dir);
  return QDir(dir).filePath(name);
}

int RunPlot(const QStringList& args, QString* output) {
  QProcess process;
  process.setProcessChannelMode(QProcess::MergedChannels);
  process.start(QStringLiteral(FLEXDYN_PLOT_PATH), args);
  if (!process.waitForFinished(60000)) return -1;
  *output = QString::fromLocal8Bit(process.readAll());
  return process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
}

// The repository root, from this file's path (tests/gui/plot_figures_test.cc).
QString SourceDir() {
  return QFileInfo(QStringLiteral(__FILE__)).absoluteDir().filePath(QStringLiteral("../.."));
}

// flexdyn-cli, built next to flexdyn-plot (build/app/flexdyn-cli, build/app/plot/flexdyn-plot).
QString CliPath() {
  return QFileInfo(QStringLiteral(FLEXDYN_PLOT_PATH)).absoluteDir().filePath(QStringLiteral("../flexdyn-cli"));
}

// The validation loop of docs/linear-analysis.md: Type III of the PD-controlled hub + appendage.
QStringList LoopSource() {
  return {QDir(SourceDir()).filePath(QStringLiteral("tests/validation/linear/data/hub_flex_pd.yaml")),
          QStringLiteral("--type"), QStringLiteral("III"), QStringLiteral("--input"), QStringLiteral("1"),
          QStringLiteral("--output"), QStringLiteral("1")};
}

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// Share of pixels that are neither white nor transparent.
double InkedFraction(const QImage& image) {
  qint64 inked = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (qAlpha(p) > 0 && (qRed(p) < 240 || qGreen(p) < 240 || qBlue(p) < 240)) ++inked;
    }
  }
  return static_cast<double>(inked) / (static_cast<double>(image.width()) * image.height());
}

}  // namespace

class PlotFiguresTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void defaultFiguresPlotMomentumDriftAndEnergyChange() {
    QStringList notes;
    const std::vector<Figure> figures = flexdyn::plot::BuildDefaultFigures(SyntheticTable(), &notes);
    QVERIFY2(notes.isEmpty(), qPrintable(notes.join(QLatin1Char('\n'))));
    QCOMPARE(static_cast<int>(figures.size()), 2);

    const Figure* momentum = FindFigure(figures, QStringLiteral("momentum"));
    QVERIFY(momentum != nullptr);
    QCOMPARE(static_cast<int>(momentum->panels.size()), 3);
    QCOMPARE(momentum->panels[0]->seriesCount(), 4);  // H_x, H_y, H_z, |H|
    QCOMPARE(momentum->panels[0]->valueLabel(), QStringLiteral("H [N m s]"));
    QCOMPARE(momentum->panels[2]->valueLabel(), QStringLiteral("L [N s]"));

    // |H| = 13 throughout; drift of |H| ~ 0, vector drift = 2 * 5 * sin(a / 2) / 13.
    QCOMPARE(momentum->panels[0]->seriesCurve(3)->sample(50).y(), 13.0);
    QCOMPARE(momentum->panels[0]->seriesCurve(3)->pen().style(), Qt::CustomDashLine);
    const auto* drift = momentum->panels[1].get();
    QCOMPARE(drift->valueLabel(), QStringLiteral("Relative change [-]"));
    QCOMPARE(drift->seriesCount(), 2);
    const int k = kSamples - 1;
    const double a = kTurnRate * 0.5 * k;
    QVERIFY(std::abs(drift->seriesCurve(0)->sample(k).y()) < 1e-14);
    QVERIFY(std::abs(drift->seriesCurve(1)->sample(k).y() - 10.0 * std::sin(0.5 * a) / 13.0) <
            1e-14);

    const Figure* energy = FindFigure(figures, QStringLiteral("energy"));
    QVERIFY(energy != nullptr);
    QCOMPARE(static_cast<int>(energy->panels.size()), 2);
    QCOMPARE(energy->panels[0]->valueLabel(), QStringLiteral("E [J]"));
    QVERIFY(std::abs(energy->panels[1]->seriesCurve(0)->sample(k).y() -
                     (-kEnergyDecay * 0.5 * k)) < 1e-15);
  }

  void missingColumnsAndZeroMomentumAreReported() {
    QStringList notes;
    const std::vector<Figure> figures =
        flexdyn::plot::BuildDefaultFigures(SyntheticTable(false, 0.0), &notes);
    const Figure* momentum = FindFigure(figures, QStringLiteral("momentum"));
    QVERIFY(momentum != nullptr);
    QCOMPARE(static_cast<int>(momentum->panels.size()), 2);  // no L panel
    QCOMPARE(momentum->panels[1]->valueLabel(), QStringLiteral("Change [N m s]"));
    QCOMPARE(notes.size(), 2);  // L missing; H zero at start
    QVERIFY_EXCEPTION_THROWN(flexdyn::plot::BuildDefaultFigures(ResultsTable({"x"}, {{1.0}}), &notes),
                             std::invalid_argument);
  }

  void columnsFigureMatchesWildcardsAndSharedUnits() {
    QStringList notes;
    const Figure f = flexdyn::plot::BuildColumnsFigure(
        SyntheticTable(), {QStringLiteral("H_*"), QStringLiteral("nothing*")}, &notes);
    QCOMPARE(static_cast<int>(f.panels.size()), 1);
    QCOMPARE(f.panels[0]->seriesCount(), 3);
    QCOMPARE(f.panels[0]->valueLabel(), QStringLiteral("Value [N m s]"));
    QCOMPARE(notes, QStringList{QStringLiteral("no column matches 'nothing*'")});

    const Figure mixed = flexdyn::plot::BuildColumnsFigure(
        SyntheticTable(), {QStringLiteral("energy"), QStringLiteral("hinge.*")}, &notes);
    QCOMPARE(mixed.panels[0]->seriesCount(), 2);
    QCOMPARE(mixed.panels[0]->valueLabel(), QStringLiteral("Value [SI, mixed]"));
  }

  void unitsFollowColumnNames() {
    using flexdyn::plot::UnitOfColumn;
    QCOMPARE(UnitOfColumn("H_y"), QStringLiteral("N m s"));
    QCOMPARE(UnitOfColumn("L_z"), QStringLiteral("N s"));
    QCOMPARE(UnitOfColumn("hinge.boom.theta2"), QStringLiteral("rad"));
    QCOMPARE(UnitOfColumn("hinge.boom.theta2_dot"), QStringLiteral("rad/s"));
    QCOMPARE(UnitOfColumn("hinge.slider.x"), QStringLiteral("m"));
    QCOMPARE(UnitOfColumn("hinge.base.w_x"), QStringLiteral("rad/s"));
    QCOMPARE(UnitOfColumn("closure_error"), QString());
  }

  void toolWritesFiguresOfTheRequestedSize() {
    const QString csv = Scratch(QStringLiteral("synthetic.csv"));
    {
      QFile file(csv);
      QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
      QTextStream out(&file);
      const ResultsTable table = SyntheticTable();
      for (int j = 0; j < table.num_columns(); ++j) {
        out << (j ? "," : "") << QString::fromStdString(table.names()[j]);
      }
      out << "\n";
      for (int i = 0; i < table.num_rows(); ++i) {
        for (int j = 0; j < table.num_columns(); ++j) {
          out << (j ? "," : "") << QString::number(table.column(j)[i], 'g', 17);
        }
        out << "\n";
      }
    }
    const QString out_dir = Scratch(QStringLiteral("figures"));
    QDir(out_dir).removeRecursively();
    QString output;
    QCOMPARE(RunPlot({csv, QStringLiteral("--out-dir"), out_dir, QStringLiteral("--format"),
                      QStringLiteral("png,svg,pdf")},
                     &output),
             0);
    for (const char* file : {"momentum.png", "momentum.svg", "momentum.pdf", "energy.png",
                             "energy.svg", "energy.pdf"}) {
      const QFileInfo info(QDir(out_dir).filePath(QLatin1String(file)));
      QVERIFY2(info.exists() && info.size() > 5000, file);
    }
    // Default 170 mm wide at 200 dpi; 3 panels of 62 mm and 2 panels of 62 mm.
    QCOMPARE(QImage(QDir(out_dir).filePath(QStringLiteral("momentum.png"))).size(),
             QSize(1339, 1465));
    QCOMPARE(QImage(QDir(out_dir).filePath(QStringLiteral("energy.png"))).size(),
             QSize(1339, 976));

    QCOMPARE(RunPlot({csv}, &output), 2);  // no --out-dir
    QCOMPARE(RunPlot({csv + QStringLiteral(".missing"), QStringLiteral("--out-dir"), out_dir},
                     &output),
             1);
    QVERIFY(output.contains(QStringLiteral("cannot open")));
  }

  void analysisFigureIsWritten_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QSize>("png_size");  // 170 mm wide at 200 dpi; default height by kind
    QTest::newRow("bode") << QStringLiteral("bode") << QSize(1339, 976);
    QTest::newRow("nichols") << QStringLiteral("nichols") << QSize(1339, 945);
    QTest::newRow("nyquist") << QStringLiteral("nyquist") << QSize(1339, 945);
    QTest::newRow("rlocus") << QStringLiteral("rlocus") << QSize(1339, 945);
    QTest::newRow("eig") << QStringLiteral("eig") << QSize(1339, 945);
    QTest::newRow("step") << QStringLiteral("step") << QSize(1339, 669);
  }

  void analysisFigureIsWritten() {
    QFETCH(QString, kind);
    QFETCH(QSize, png_size);
    const QString base = Scratch(QStringLiteral("analysis_") + kind);
    for (const char* ext : {".png", ".svg", ".pdf", ".csv"}) QFile::remove(base + QLatin1String(ext));
    QString output;
    QElapsedTimer timer;
    timer.start();
    const int status = RunPlot(QStringList{kind} + LoopSource() +
                                   QStringList{QStringLiteral("--out"), base + QStringLiteral(".png"),
                                               QStringLiteral("--out"), base + QStringLiteral(".svg"),
                                               QStringLiteral("--out"), base + QStringLiteral(".pdf"),
                                               QStringLiteral("--data"), base + QStringLiteral(".csv")},
                               &output);
    QVERIFY2(status == 0, qPrintable(output));
    qInfo("%s: %lld ms", qPrintable(kind), static_cast<long long>(timer.elapsed()));

    const QImage png(base + QStringLiteral(".png"));
    QCOMPARE(png.size(), png_size);
    const double inked = InkedFraction(png);
    QVERIFY2(inked > 0.01 && inked < 0.5, qPrintable(QString::number(inked)));  // drawn, not a blot
    // Vector output: Qt writes curves as <path>, and the s-plane's grid and pole crosses (eig has
    // no other curve) as <polyline>.
    const QByteArray svg = ReadAll(base + QStringLiteral(".svg"));
    QVERIFY(svg.contains("<path") || (kind == QLatin1String("eig") && svg.contains("<polyline")));
    QVERIFY(ReadAll(base + QStringLiteral(".pdf")).startsWith("%PDF"));
    QVERIFY(ReadAll(base + QStringLiteral(".csv")).count('\n') > 2);  // header and data rows
  }

  // What the Bode plot draws is flexdyn-cli freqresp's response of the same source, to the byte.
  void bodeDataIsTheCliFrequencyResponse() {
    if (!QFileInfo::exists(CliPath())) QSKIP("flexdyn-cli is not built");
    const QString data = Scratch(QStringLiteral("bode_data.csv"));
    const QString cli = Scratch(QStringLiteral("cli_freqresp.csv"));
    QString output;
    QCOMPARE(RunPlot(QStringList{QStringLiteral("bode")} + LoopSource() +
                         QStringList{QStringLiteral("--out"), Scratch(QStringLiteral("bode_data.svg")),
                                     QStringLiteral("--data"), data},
                     &output),
             0);
    QProcess process;
    process.start(CliPath(), QStringList{QStringLiteral("freqresp")} + LoopSource() +
                                 QStringList{QStringLiteral("--out"), cli});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 0);
    const QByteArray expected = ReadAll(cli);
    QVERIFY(expected.startsWith("w_rad_s,re,im,mag_dB,phase_deg\n"));
    QCOMPARE(ReadAll(data), expected);
  }

  void analysisCommandLineProblemsAreReported() {
    QString output;
    QCOMPARE(RunPlot(QStringList{QStringLiteral("bode")} + LoopSource(), &output), 2);  // no --out
    QCOMPARE(RunPlot({QStringLiteral("nyquist"), QStringLiteral("missing.yaml"), QStringLiteral("--out"),
                      Scratch(QStringLiteral("missing.png"))},
                     &output),
             1);
    QVERIFY2(output.contains(QStringLiteral("flexdyn-plot nyquist: error: cannot read the model")),
             qPrintable(output));
    QCOMPARE(RunPlot(QStringList{QStringLiteral("step")} + LoopSource() +
                         QStringList{QStringLiteral("--out"), Scratch(QStringLiteral("step.gif"))},
                     &output),
             1);  // unknown extension
    // --at-time is read and checked as flexdyn-cli's (app/linear_source/option_values.h).
    for (const char* bad : {"nan", "-1", "inf", "3 furlongs"}) {
      QCOMPARE(RunPlot(QStringList{QStringLiteral("bode")} + LoopSource() +
                           QStringList{QStringLiteral("--at-time"), QString::fromLatin1(bad),
                                       QStringLiteral("--out"), Scratch(QStringLiteral("at_time.png"))},
                       &output),
               2);
      QVERIFY2(output.contains(QStringLiteral("--at-time")), qPrintable(output));
    }
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  PlotFiguresTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "plot_figures_test.moc"
