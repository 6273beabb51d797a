#include "app/workbench/headless_tour.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QTabWidget>

#include "app/workbench/analysis_docks.h"
#include "app/workbench/frequency_panel.h"
#include "app/workbench/linearization_panel.h"
#include "app/workbench/main_window.h"
#include "app/workbench/run_docks.h"
#include "app/workbench/run_panel.h"
#include "app/workbench/transfer_function_panel.h"
#include "widgets/analysis/bode_plot.h"
#include "widgets/analysis/nichols_plot.h"
#include "widgets/analysis/nyquist_plot.h"
#include "widgets/analysis/root_locus_widget.h"
#include "widgets/monitor_panel.h"
#include "widgets/view3d/view3d_panel.h"

namespace flexdyn::workbench {
namespace {

constexpr int kPollMs = 50;
constexpr int kStepTimeoutMs = 10 * 60 * 1000;  // a long run is the user's choice

}  // namespace

HeadlessTour::HeadlessTour(MainWindow* window, const HeadlessOptions& options, QObject* parent)
    : QObject(parent), window_(window), options_(options) {
  poll_.setInterval(kPollMs);
  connect(&poll_, &QTimer::timeout, this, [this]() {
    waited_ms_ += kPollMs;
    if (current_ >= steps_.size()) return;
    if (steps_[current_].second()) {
      ++current_;
      waited_ms_ = 0;
      next();
    } else if (waited_ms_ > kStepTimeoutMs) {
      fail(tr("step '%1' did not finish in %2 s").arg(steps_[current_].first).arg(kStepTimeoutMs / 1000));
    }
  });

  Document* document = window_->document();
  RunDocks* runs = window_->runDocks();
  AnalysisDocks* analysis = window_->analysisDocks();
  auto run_id = std::make_shared<int>(0);

  addStep(tr("compile"), [document]() { return !document->isCompiling(); });
  addStep(tr("check the model"), [this, document]() {
    if (document->hasErrors() || !document->model()) fail(tr("the model has errors"));
    return true;
  });
  if (options_.run) {
    addStep(tr("start the run"), [this, runs, run_id]() {
      if (options_.t_end_s > 0) {
        RunOptions o = runs->runPanel()->options();
        o.simulation.t_end = options_.t_end_s;
        runs->runPanel()->setOptions(o);
      }
      *run_id = runs->runPanel()->startRun();
      if (*run_id == 0) fail(tr("the run did not start"));
      return true;
    });
    addStep(tr("run"), [runs, run_id]() { return !runs->runs()->isRunning(*run_id); });
  }
  addStep(tr("linearize"), [this, analysis]() {
    if (!analysis->linearizationPanel()->linearize()) fail(tr("linearization did not start"));
    return true;
  });
  addStep(tr("linearization"), [this, analysis]() {
    if (analysis->analysis()->isBusy()) return false;
    if (analysis->analysis()->current() == nullptr) fail(tr("linearization failed"));
    return true;
  });
  addStep(tr("transfer function"), [this, analysis]() {
    QString spec = options_.transfer_function;
    if (spec.isEmpty())
      spec = analysis->analysis()->current()->loop ? QStringLiteral("III:1:1") : QStringLiteral("channel:1:1");
    const QStringList parts = spec.split(':');
    if (parts.size() != 3) {
      fail(tr("--tf wants TYPE:INPUT:OUTPUT, got '%1'").arg(spec));
      return true;
    }
    TransferFunctionPanel* tf = analysis->transferFunctionPanel();
    tf->typeBox()->setCurrentIndex(std::max(0, tf->typeBox()->findData(parts[0])));
    if (!tf->compute(parts[0], parts[1], parts[2])) fail(tf->statusLabel()->text());
    return true;
  });
  addStep(tr("frequency response"), [analysis]() {
    return !analysis->frequencyPanel()->isBusy() && !analysis->frequencyPanel()->result().responses.empty();
  });
  addStep(tr("root locus"), [analysis]() {
    return !analysis->rootLocus()->isLocusComputing() && analysis->rootLocus()->shownPolesExact();
  });
  addStep(tr("screenshots and figures"), [this]() {
    if (!QDir().mkpath(options_.output_dir)) {
      fail(tr("cannot create %1").arg(options_.output_dir));
      return true;
    }
    grab(window_, QStringLiteral("window"));
    window_->centralTabs()->setCurrentIndex(0);
    grab(window_->centralTabs()->currentWidget(), QStringLiteral("topology"));
    window_->centralTabs()->setCurrentIndex(1);
    QApplication::processEvents();
    const QString view = QDir(options_.output_dir).filePath(QStringLiteral("view3d.png"));
    if (window_->view3dPanel()->saveScreenshot(view)) written_ << view;
    else problems_ << tr("3-D view screenshot");
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>()) {
      dock->show();
      dock->raise();
      QApplication::processEvents();
      QString name = dock->objectName();
      name.chop(QStringLiteral("Dock").size());
      grab(dock->widget(), QStringLiteral("dock_") + name);
    }
    exportFigures();
    return true;
  });
}

void HeadlessTour::addStep(const QString& name, Step step) { steps_.append({name, std::move(step)}); }

void HeadlessTour::start() {
  current_ = 0;
  waited_ms_ = 0;
  next();
}

void HeadlessTour::next() {
  if (current_ >= steps_.size()) {
    poll_.stop();
    emit finished(problems_.isEmpty(), problems_.join(QStringLiteral("; ")));
    return;
  }
  poll_.start();
}

void HeadlessTour::fail(const QString& message) {
  poll_.stop();
  current_ = steps_.size();
  emit finished(false, message);
}

bool HeadlessTour::grab(QWidget* widget, const QString& name) {
  const QString path = QDir(options_.output_dir).filePath(name + QStringLiteral(".png"));
  if (!widget->grab().save(path)) {
    problems_ << tr("could not write %1").arg(path);
    return false;
  }
  written_ << path;
  return true;
}

bool HeadlessTour::exportFigures() {
  AnalysisDocks* analysis = window_->analysisDocks();
  FrequencyPanel* frequency = analysis->frequencyPanel();
  const QDir dir(options_.output_dir);
  struct Figure {
    QString name;
    std::function<bool(const QString&, QString*)> write;
  };
  const QSizeF page(160.0, 120.0);
  const QList<Figure> figures = {
      {QStringLiteral("bode"), [&](const QString& p, QString* e) { return frequency->bode()->exportFigure(p, QSizeF(160.0, 150.0), 300, e); }},
      {QStringLiteral("nichols"), [&](const QString& p, QString* e) { return frequency->nichols()->exportFigure(p, page, 300, e); }},
      {QStringLiteral("nyquist"), [&](const QString& p, QString* e) { return frequency->nyquist()->exportFigure(p, QSizeF(140.0, 140.0), 300, e); }},
      {QStringLiteral("root_locus"), [&](const QString& p, QString* e) { return analysis->rootLocus()->exportLocusPlot(p, page, 300, e); }},
      {QStringLiteral("step"), [&](const QString& p, QString* e) { return analysis->rootLocus()->exportStepPlot(p, page, 300, e); }},
      {QStringLiteral("monitors"), [&](const QString& p, QString* e) { return window_->runDocks()->monitors()->exportPlots(p, QSizeF(160.0, 240.0), 200, e); }},
  };
  bool ok = true;
  for (const Figure& figure : figures) {
    if (figure.name == QLatin1String("monitors") && !options_.run) continue;
    for (const char* ext : {".pdf", ".svg", ".png"}) {
      const QString path = dir.filePath(figure.name + QLatin1String(ext));
      QString error;
      if (figure.write(path, &error)) {
        written_ << path;
      } else {
        problems_ << tr("%1: %2").arg(path, error);
        ok = false;
      }
    }
  }
  const QString csv = dir.filePath(QStringLiteral("freqresp.csv"));
  QString error;
  if (frequency->bode()->exportCsv(csv, &error, 0)) written_ << csv;
  else problems_ << error;
  return ok;
}

}  // namespace flexdyn::workbench
