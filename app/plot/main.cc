// flexdyn-plot: report figures (PNG/SVG/PDF), headless.
//   flexdyn-plot RESULTS.csv --out-dir DIR [--columns NAME,...] [--format png,svg]
// Without --columns it writes momentum.<fmt> and energy.<fmt>; with it, columns.<fmt>.
//   flexdyn-plot bode|nichols|nyquist|rlocus|eig|step SOURCE... --out FILE.png [--data FILE.csv]
// draws a linear-analysis figure (analysis_command.h) from flexdyn-cli's source options.
// Exit status: 0 written, 1 input or output problem, 2 bad command line.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cstdio>
#include <exception>

#include "app/plot/analysis_command.h"
#include "app/plot/figures.h"
#include "core/io/results_csv.h"
#include "widgets/plot_export.h"

namespace {

// Line-buffered output: stdout and stderr lines stay in order when both go to one log.
class Printer {
 public:
  explicit Printer(FILE* file) : file_(file) {}
  Printer& operator<<(const QString& text) {
    std::fputs(text.toLocal8Bit().constData(), file_);
    std::fflush(file_);
    return *this;
  }
  Printer& operator<<(const char* text) { return *this << QString::fromUtf8(text); }

 private:
  FILE* file_;
};
Printer& Out() {
  static Printer printer(stdout);
  return printer;
}
Printer& Err() {
  static Printer printer(stderr);
  return printer;
}

QStringList SplitList(const QStringList& values) {
  QStringList items;
  for (const QString& v : values) {
    for (const QString& item : v.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      items.append(item.trimmed());
    }
  }
  return items;
}

struct Options {
  QString results_path;
  QString out_dir;
  QStringList columns;
  QStringList formats;
  int dpi = 200;
  double width_mm = 170.0;
  double panel_height_mm = 62.0;         // per panel of a stacked figure
  double single_panel_height_mm = 85.0;  // a figure with one panel
};

// Returns 0 and fills *options, or the exit status for a bad command line (message printed).
int ParseCommandLine(const QApplication& app, Options* options) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Writes report figures from a flexdyn-cli simulate results CSV.\n"
      "Default figures: momentum (H, change of H, L) and energy (E, relative change).\n"
      "Linear-analysis figures: flexdyn-plot bode|nichols|nyquist|rlocus|eig|step --help."));
  parser.addHelpOption();
  parser.addPositionalArgument(QStringLiteral("results"), QStringLiteral("Results CSV file."));
  const QCommandLineOption out_dir({QStringLiteral("o"), QStringLiteral("out-dir")},
                                   QStringLiteral("Directory for the figures (created)."),
                                   QStringLiteral("dir"));
  const QCommandLineOption columns(QStringLiteral("columns"),
                                   QStringLiteral("Plot these columns (comma-separated names or "
                                                  "wildcards, e.g. 'hinge.*.theta1') into "
                                                  "columns.<fmt> instead of the default figures."),
                                   QStringLiteral("list"));
  const QCommandLineOption format(QStringLiteral("format"),
                                  QStringLiteral("Comma-separated formats: png, svg, pdf (default png,svg)."),
                                  QStringLiteral("list"), QStringLiteral("png,svg"));
  const QCommandLineOption dpi(QStringLiteral("dpi"), QStringLiteral("PNG resolution (default 200)."),
                               QStringLiteral("dpi"), QStringLiteral("200"));
  const QCommandLineOption width(QStringLiteral("width-mm"),
                                 QStringLiteral("Figure width in millimetres (default 170)."),
                                 QStringLiteral("mm"), QStringLiteral("170"));
  parser.addOptions({out_dir, columns, format, dpi, width});
  parser.process(app);  // exits for --help and unknown options

  const QStringList positional = parser.positionalArguments();
  if (positional.size() != 1 || !parser.isSet(out_dir)) {
    Err() << "flexdyn-plot: error: need one RESULTS.csv and --out-dir DIR (see --help)\n";
    return 2;
  }
  options->results_path = positional.front();
  options->out_dir = parser.value(out_dir);
  options->columns = SplitList(parser.values(columns));
  options->formats = SplitList({parser.value(format).toLower()});
  for (const QString& f : options->formats) {
    if (f != QLatin1String("png") && f != QLatin1String("svg") && f != QLatin1String("pdf")) {
      Err() << "flexdyn-plot: error: unknown format '" << f << "' (use png, svg, pdf)\n";
      return 2;
    }
  }
  bool ok_dpi = false, ok_width = false;
  options->dpi = parser.value(dpi).toInt(&ok_dpi);
  options->width_mm = parser.value(width).toDouble(&ok_width);
  if (!ok_dpi || !ok_width || options->dpi <= 0 || options->width_mm <= 0.0 ||
      options->formats.isEmpty()) {
    Err() << "flexdyn-plot: error: --dpi, --width-mm must be positive numbers, --format non-empty\n";
    return 2;
  }
  return 0;
}

int Run(const Options& options) {
  flexdyn::Diagnostics diagnostics;
  const std::optional<flexdyn::io::ResultsTable> table =
      flexdyn::io::ReadResultsCsv(options.results_path.toStdString(), &diagnostics);
  if (!diagnostics.items().empty()) Err() << QString::fromStdString(diagnostics.FormatAll());
  if (!table) return 1;
  if (table->num_rows() == 0) {
    Err() << options.results_path << ": error: no data rows\n";
    return 1;
  }

  QStringList notes;
  std::vector<flexdyn::plot::Figure> figures;
  if (options.columns.isEmpty()) {
    figures = flexdyn::plot::BuildDefaultFigures(*table, &notes);
  } else {
    flexdyn::plot::Figure f = flexdyn::plot::BuildColumnsFigure(*table, options.columns, &notes);
    if (!f.panels.empty()) figures.push_back(std::move(f));
  }
  for (const QString& note : notes) Err() << "flexdyn-plot: note: " << note << "\n";
  if (figures.empty()) {
    Err() << "flexdyn-plot: error: nothing to plot in " << options.results_path << "\n";
    return 1;
  }

  if (!QDir().mkpath(options.out_dir)) {
    Err() << "flexdyn-plot: error: cannot create " << options.out_dir << "\n";
    return 1;
  }
  int status = 0;
  for (const flexdyn::plot::Figure& figure : figures) {
    QVector<QwtPlot*> panels;
    for (const auto& p : figure.panels) panels.append(p.get());
    // A lone panel gets more height than one of a stack, so it does not look squashed.
    const double height_mm = panels.size() == 1 ? options.single_panel_height_mm
                                                : options.panel_height_mm * panels.size();
    const QSizeF size_mm(options.width_mm, height_mm);
    for (const QString& format : options.formats) {
      const QString path = QDir(options.out_dir).filePath(figure.name + QLatin1Char('.') + format);
      QString error;
      if (flexdyn::widgets::ExportStackedPlots(panels, path, size_mm, options.dpi, &error)) {
        Out() << "wrote " << path << "\n";
      } else {
        Err() << "flexdyn-plot: error: " << error << "\n";
        status = 1;
      }
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // A batch tool: never needs a display, so render off-screen unless the caller chose a platform.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  // Qt warns on every run when XDG_RUNTIME_DIR is unset (CI, cron); give it a private one.
  QTemporaryDir runtime_dir;
  if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR") && runtime_dir.isValid()) {
    qputenv("XDG_RUNTIME_DIR", QFile::encodeName(runtime_dir.path()));
  }
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("flexdyn-plot"));
  if (flexdyn::plot::IsAnalysisCommand(argc, argv)) return flexdyn::plot::RunAnalysisCommand(argc, argv);
  Options options;
  if (const int status = ParseCommandLine(app, &options); status != 0) return status;
  try {
    return Run(options);
  } catch (const std::exception& e) {
    Err() << "flexdyn-plot: error: " << e.what() << "\n";
    return 1;
  }
}
