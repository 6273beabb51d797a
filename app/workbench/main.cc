// flexdyn: the desktop workbench. `flexdyn [MODEL.yaml] [--run [--t-end S]] [--select PATH]
// [--screenshot FILE]`.
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QScrollArea>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QVTKOpenGLNativeWidget.h>
#include <memory>
#include <QDir>
#include <QElapsedTimer>
#include <QIcon>
#include <QMessageBox>
#include <QTimer>
#include <cstdio>

#include "app/workbench/autosave.h"
#include "app/workbench/file_controller.h"
#include "app/workbench/headless_tour.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_docks.h"
#include "app/workbench/run_panel.h"
#include "widgets/property_form.h"
#include "widgets/topology_scene.h"

#ifndef FLEXDYN_SAMPLES_DIR
#define FLEXDYN_SAMPLES_DIR ""
#endif

namespace {

using flexdyn::workbench::Autosaver;
using flexdyn::workbench::HeadlessOptions;
using flexdyn::workbench::HeadlessTour;
using flexdyn::workbench::MainWindow;
using flexdyn::workbench::RunOptions;
using flexdyn::workbench::RunPanel;

// Samples next to the installed program, else the source tree's.
QString FindSamplesDir() {
  const QString beside = QCoreApplication::applicationDirPath() + "/../share/flexdyn/samples";
  if (QDir(beside).exists()) return beside;
  return QString(FLEXDYN_SAMPLES_DIR);
}

// Offers the recovery files a crashed session left; `policy` "ask", "yes" or "no".
void OfferRecovery(MainWindow* window, const QString& policy) {
  const auto files = Autosaver::FindRecoveryFiles();
  if (files.isEmpty() || policy == "no") return;
  const auto& newest = files.front();
  bool restore = policy == "yes";
  if (policy == "ask") {
    restore = QMessageBox::question(
                  window, "Recover unsaved work",
                  QString("FlexDyn did not close normally. Restore the unsaved changes of %1 "
                          "(autosaved %2)?")
                      .arg(newest.original_path.isEmpty() ? "an untitled model" : newest.original_path,
                           newest.saved_at.toString()),
                  QMessageBox::Yes | QMessageBox::No) == QMessageBox::Yes;
  }
  if (!restore) return;
  flexdyn::Diagnostics diagnostics;
  if (window->document()->loadRecovered(newest.recovery_path, newest.original_path, &diagnostics)) {
    Autosaver::Discard(newest);
    window->showStartPage(false);
  }
}

}  // namespace

int main(int argc, char** argv) {
  QElapsedTimer clock;
  clock.start();
  // The 3-D view's QVTKOpenGLNativeWidget needs its surface format before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FlexDyn");
  QApplication::setApplicationName("flexdyn");
  QApplication::setApplicationVersion("0.1.0");
  QApplication::setWindowIcon(QIcon(":/icons/flexdyn.svg"));

  QCommandLineParser parser;
  parser.setApplicationDescription("FlexDyn workbench: flexible spacecraft dynamics and control");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("model", "model file to open (.yaml)");
  QCommandLineOption screenshot("screenshot", "save a PNG of the window to FILE and quit", "FILE");
  QCommandLineOption autosave("autosave-interval", "seconds between autosaves (0 = off)", "S", "60");
  QCommandLineOption recover("recover", "recovery of unsaved work: ask, yes or no", "POLICY", "ask");
  QCommandLineOption size("size", "window size WIDTHxHEIGHT", "WxH", "1500x900");
  QCommandLineOption run("run", "run the model once it is compiled (Runs dock)");
  QCommandLineOption t_end("t-end", "end time of that run, s (default: the model's)", "S");
  QCommandLineOption show("show", "central view: topology or 3d", "VIEW", "topology");
  QCommandLineOption raise("raise", "bring these docks to front (comma-separated: runs, monitors, "
                           "channels, linearization, eigen, transferFunction, properties, ...)", "DOCKS");
  QCommandLineOption headless("headless", "run the model, linearize it, and save every panel's "
                              "screenshot and every plot's figures into DIR, then quit", "DIR");
  QCommandLineOption tf("tf", "--headless: transfer function TYPE:INPUT:OUTPUT (TYPE channel or "
                        "I..VII; default III:1:1 with controllers, else channel:1:1)", "SPEC");
  QCommandLineOption select("select", "select this item and field in the property editor, as a "
                            "diagnostics path (hinges[float].initial_attitude, bodies[hub])", "PATH");
  parser.addOptions({screenshot, autosave, recover, size, run, t_end, show, raise, headless, tf, select});
  parser.process(app);

  const QStringList wh = parser.value(size).split('x');
  MainWindow window(FindSamplesDir(), parser.value(autosave).toInt() * 1000);
  window.showStartPage(true);
  if (!parser.positionalArguments().isEmpty()) {
    if (window.files()->open(parser.positionalArguments().front())) window.showStartPage(false);
  }
  QString select_key;  // the selected field, scrolled into view for the screenshot
  if (parser.isSet(select)) {
    flexdyn::io::SpecItem item;
    std::string key;
    if (flexdyn::io::ResolveFieldPath(window.document()->spec(), parser.value(select).toStdString(), &item, &key)) {
      window.select(item, key);
      select_key = QString::fromStdString(key);
    } else {
      std::fprintf(stderr, "flexdyn: --select %s names no item of the model\n", qPrintable(parser.value(select)));
    }
  }
  if (parser.value(show) == QLatin1String("3d")) window.centralTabs()->setCurrentIndex(1);
  for (const QString& name : parser.value(raise).split(',', Qt::SkipEmptyParts)) {
    if (auto* dock = window.findChild<QDockWidget*>(name.trimmed() + QStringLiteral("Dock"))) {
      dock->show();
      dock->raise();
    }
  }
  window.show();
  // After show(): the docks' size hints would otherwise grow the window past the given size. A
  // saved window geometry (QSettings) wins unless --size is given.
  if (wh.size() == 2 && (parser.isSet(size) || !QSettings().contains("window/geometry")))
    window.resize(wh[0].toInt(), wh[1].toInt());
  OfferRecovery(&window, parser.isSet(screenshot) || parser.isSet(headless) ? "no" : parser.value(recover));

  if (parser.isSet(headless)) {
    HeadlessOptions options;
    options.output_dir = parser.value(headless);
    options.t_end_s = parser.isSet(t_end) ? parser.value(t_end).toDouble() : -1.0;
    options.transfer_function = parser.value(tf);
    auto* tour = new HeadlessTour(&window, options, &window);
    const QString dir = options.output_dir;
    QObject::connect(tour, &HeadlessTour::finished, &window, [tour, &clock, dir](bool ok, const QString& message) {
      std::fprintf(stderr, "flexdyn --headless: %d files written to %s after %lld ms%s%s\n",
                   static_cast<int>(tour->written().size()), qPrintable(dir),
                   static_cast<long long>(clock.elapsed()), ok ? "" : "; failed: ", qPrintable(message));
      QApplication::exit(ok ? 0 : 1);
    });
    tour->start();
    return app.exec();
  }
  auto run_started = std::make_shared<bool>(false);
  if (parser.isSet(run)) {
    RunPanel* panel = window.runDocks()->runPanel();
    if (parser.isSet(t_end)) {
      RunOptions options = panel->options();
      options.simulation.t_end = parser.value(t_end).toDouble();
      panel->setOptions(options);
    }
    auto* start = new QTimer(&window);
    QObject::connect(start, &QTimer::timeout, &window, [&window, panel, start, run_started] {
      if (window.document()->isCompiling()) return;
      start->stop();
      panel->startRun();
      *run_started = true;
    });
    start->start(20);
  }
  if (parser.isSet(screenshot)) {
    const QString file = parser.value(screenshot);
    const bool wait_for_run = parser.isSet(run);
    // Wait for the first compile (diagnostics, status bar) and the run, then grab the window.
    auto* poll = new QTimer(&window);
    QObject::connect(poll, &QTimer::timeout, &window,
                     [&window, &clock, file, poll, wait_for_run, run_started, select_key] {
      if (window.document()->isCompiling()) return;
      if (wait_for_run && (!*run_started || window.runDocks()->runs()->numRunning() > 0)) return;
      poll->stop();
      window.topologyView()->fitGraph();
      if (QWidget* editor = window.propertyForm()->editorFor(select_key.toStdString())) {
        for (QWidget* p = editor->parentWidget(); p; p = p->parentWidget())
          if (auto* area = qobject_cast<QScrollArea*>(p)) {
            area->ensureWidgetVisible(editor, 10, 10);
            break;
          }
      }
      const bool ok = window.grab().save(file);
      std::fprintf(stderr, "flexdyn: %s %s after %lld ms\n", ok ? "wrote" : "could not write",
                   qPrintable(file), static_cast<long long>(clock.elapsed()));
      QApplication::exit(ok ? 0 : 1);
    });
    poll->start(50);
  }
  return app.exec();
}
