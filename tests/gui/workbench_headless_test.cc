// `flexdyn MODEL --headless DIR` (app/workbench/headless_tour.h), the mode CI uses: the real
// program runs a controlled flexible model, linearizes it, opens every panel and writes each
// panel's screenshot and each plot's figures. The files are checked for content, and the data
// file equals what flexdyn-cli prints for the same transfer function.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QtTest>
#include <cmath>

namespace {

// Grey-level variance of an image: ~0 for a blank picture.
double Variance(const QImage& image) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      const double g = qGray(image.pixel(x, y));
      sum += g;
      sum2 += g * g;
      ++n;
    }
  const double mean = sum / n;
  return sum2 / n - mean * mean;
}

QByteArray ReadAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class WorkbenchHeadlessTest : public QObject {
  Q_OBJECT

 private slots:
  void headlessTourWritesEveryPanelAndFigure() {
    const QString model = QStringLiteral(FLEXDYN_SOURCE_DIR) + "/tests/validation/linear/data/hub_flex_pd.yaml";
    const QString dir = QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR) + "/headless";
    QDir(dir).removeRecursively();
    QProcess flexdyn;
    flexdyn.setProcessChannelMode(QProcess::MergedChannels);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR) + "/headless_config");
    flexdyn.setProcessEnvironment(env);
    flexdyn.start(QStringLiteral(FLEXDYN_WORKBENCH_PATH),
                  {model, "--headless", dir, "--tf", "III:1:1", "--size", "1500x950", "--autosave-interval", "0"});
    QVERIFY(flexdyn.waitForFinished(120000));
    const QString log = QString::fromUtf8(flexdyn.readAll());
    QVERIFY2(flexdyn.exitStatus() == QProcess::NormalExit && flexdyn.exitCode() == 0, qPrintable(log));

    for (const char* png : {"window", "topology", "view3d", "dock_monitors", "dock_eigen", "dock_frequency",
                            "dock_rootLocus", "dock_transferFunction", "dock_linearization", "dock_runs",
                            "bode", "nichols", "nyquist", "root_locus", "step", "monitors"}) {
      const QImage image(dir + "/" + png + ".png");
      QVERIFY2(!image.isNull(), png);
      QVERIFY2(Variance(image) > 20.0, png);
    }
    for (const char* figure : {"bode", "nichols", "nyquist", "root_locus", "step", "monitors"}) {
      QVERIFY2(ReadAll(dir + "/" + figure + ".svg").contains("<path"), figure);
      QVERIFY2(ReadAll(dir + "/" + figure + ".pdf").startsWith("%PDF"), figure);
    }
    // The plotted data are the CLI's.
    QProcess cli;
    cli.start(QStringLiteral(FLEXDYN_CLI_PATH), {"freqresp", model, "--type", "III", "--input", "1", "--output", "1"});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    QCOMPARE(ReadAll(dir + "/freqresp.csv"), cli.readAllStandardOutput());
  }
};

QTEST_GUILESS_MAIN(WorkbenchHeadlessTest)
#include "workbench_headless_test.moc"
