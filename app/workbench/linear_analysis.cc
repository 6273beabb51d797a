#include "app/workbench/linear_analysis.h"

#include <QElapsedTimer>
#include <QSaveFile>
#include <QtConcurrent/QtConcurrentRun>
#include <sstream>

#include "core/io/state_space_file.h"

namespace flexdyn::workbench {

// One linearization on the worker: inputs copied in, the result written before the future ends.
struct LinearAnalysis::Job {
  int generation = 0;
  LinearizationRequest request;
  std::shared_ptr<const Model> model;
  QString source_name;
  std::shared_ptr<LinearModel> result;
  QString error;

  void Run() {
    QElapsedTimer clock;
    clock.start();
    linear::OperatingPointRequest op;
    op.model = model;
    op.kind = request.kind;
    op.at_time_s = request.at_time_s;
    op.state = request.state;
    op.state_time_s = request.state_time_s;
    op.source_name = source_name.toStdString();
    linear::LinearizationOptions options;
    options.method = request.method;
    options.significant_digits = request.significant_digits;
    auto out = std::make_shared<LinearModel>();
    out->description = request.description;
    out->method_name = request.method == linear::LinearizationOptions::Method::kReportQuadratic
                           ? QStringLiteral("report")
                           : QStringLiteral("richardson");
    out->model = model;
    Diagnostics diagnostics;
    try {
      if (!linear::LinearizeModel(op, &options, &out->sys, &out->report, &diagnostics) ||
          diagnostics.has_errors()) {
        error = QString::fromStdString(diagnostics.FormatAll()).trimmed();
        return;
      }
      out->modes = linear::CalcModes(out->sys, true);
      if (model->control() != nullptr) {
        linear::PlantControllerLoop loop;
        linear::LinearizationReport loop_report;
        Diagnostics loop_diagnostics;
        if (linear::LinearizeModelPlantController(op, &options, &loop, &loop_report, &loop_diagnostics) &&
            !loop_diagnostics.has_errors())
          out->loop = std::move(loop);
        else
          out->loop_message = QString::fromStdString(loop_diagnostics.FormatAll()).trimmed();
      } else {
        out->loop_message = QObject::tr("the model has no controllers: typed transfer functions "
                                        "(I-VII) need the plant/controller partition");
      }
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
      return;
    }
    out->elapsed_s = clock.nsecsElapsed() * 1e-9;
    result = std::move(out);
  }
};

LinearAnalysis::LinearAnalysis(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &LinearAnalysis::onFinished);
}

LinearAnalysis::~LinearAnalysis() { waitForIdle(); }

void LinearAnalysis::linearize(const LinearizationRequest& request,
                               std::shared_ptr<const Model> model, const QString& source_name) {
  if (!model) {
    emit finished(false, tr("the model has errors: nothing to linearize"));
    return;
  }
  if (isBusy()) {
    // The core's linearization cannot be interrupted: the newest request waits for the running
    // one to end, and the running one's result is dropped (older requests are replaced).
    queued_.emplace(request, std::make_pair(std::move(model), source_name));
    return;
  }
  job_ = std::make_unique<Job>();
  job_->generation = next_generation_++;
  job_->request = request;
  job_->model = std::move(model);
  job_->source_name = source_name;
  running_generation_ = job_->generation;
  Job* job = job_.get();
  watcher_.setFuture(QtConcurrent::run([job]() { job->Run(); }));
  emit started();
}

void LinearAnalysis::onFinished() {
  std::unique_ptr<Job> job = std::move(job_);
  running_generation_ = 0;
  if (queued_) {
    auto [request, source] = std::move(*queued_);
    queued_.reset();
    linearize(request, std::move(source.first), source.second);
    return;  // the finished job's result is stale
  }
  if (!job) return;
  if (!job->result) {
    emit finished(false, job->error);
    return;
  }
  current_ = std::move(job->result);
  if (stale_) {
    stale_ = false;
    emit staleChanged(false);
  }
  emit finished(true, QString());
}

void LinearAnalysis::markStale() {
  if (!current_ || stale_) return;
  stale_ = true;
  emit staleChanged(true);
}

void LinearAnalysis::waitForIdle() {
  while (isBusy()) {
    watcher_.waitForFinished();
    onFinished();
  }
}

std::optional<linear::StateSpace> LinearAnalysis::selectChannel(const QString& input,
                                                                const QString& output,
                                                                QString* error) const {
  if (!current_) {
    if (error) *error = tr("linearize the model first");
    return std::nullopt;
  }
  try {
    const linear::StateSpace& sys = current_->sys;
    const int in = linear::ResolveChannel(sys.input_names, input.toStdString(), "input");
    const int out = linear::ResolveChannel(sys.output_names, output.toStdString(), "output");
    return linear::SelectChannel(sys, in, out);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return std::nullopt;
  }
}

std::optional<linear::StateSpace> LinearAnalysis::selectTyped(linear::TransferFunctionType type,
                                                              const QString& input,
                                                              const QString& output,
                                                              QString* error) const {
  if (!current_) {
    if (error) *error = tr("linearize the model first");
    return std::nullopt;
  }
  if (!current_->loop) {
    if (error) *error = current_->loop_message;
    return std::nullopt;
  }
  try {
    return linear::MakeTypedTransferFunction(*current_->loop, type, input.toStdString(),
                                             output.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return std::nullopt;
  }
}

bool LinearAnalysis::exportTo(const QString& path, QString* error) const {
  if (!current_) {
    if (error) *error = tr("linearize the model first");
    return false;
  }
  try {
    if (path.endsWith(QLatin1String(".mat"), Qt::CaseInsensitive)) {
      io::WriteStateSpaceMat(path.toStdString(), current_->sys);
      return true;
    }
    if (path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) {
      // The same members as flexdyn-cli linearize --out FILE.json.
      std::map<std::string, std::string> extra;
      extra["linearization"] = "{\"method\": " + io::JsonString(current_->method_name.toStdString()) +
                               ", \"converged\": " + (current_->report.converged ? "true" : "false") +
                               ", \"evaluations\": " +
                               std::to_string(current_->report.num_evaluations) + "}";
      std::ostringstream text;
      io::WriteStateSpaceJson(text, current_->sys, extra);
      QSaveFile file(path);
      const std::string bytes = text.str();
      if (!file.open(QIODevice::WriteOnly) ||
          file.write(bytes.data(), static_cast<qint64>(bytes.size())) != static_cast<qint64>(bytes.size()) ||
          !file.commit()) {
        if (error) *error = tr("cannot write %1: %2").arg(path, file.errorString());
        return false;
      }
      return true;
    }
    io::WriteStateSpaceText(path.toStdString(), current_->sys);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

}  // namespace flexdyn::workbench
