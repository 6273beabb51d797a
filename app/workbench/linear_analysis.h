#pragma once
// LinearAnalysis: the linear model of a document (issue 12 §1). Linearizes the compiled model at
// an operating point on a worker thread (core/linear/model_linearization.h, what `flexdyn-cli
// linearize` does), keeps the result (A, B, C, D with names, accuracy report, modes) and says
// when the document changed since (stale). The newest request wins; older results are dropped.
// Models with controllers also get the plant/controller loop of the report's typed transfer
// functions (types I-VII, CR-144020 ch. III).
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "core/linear/eigen_analysis.h"
#include "core/linear/linearize.h"
#include "core/linear/model_linearization.h"
#include "core/linear/plant_controller.h"
#include "core/linear/state_space.h"
#include "core/model/model.h"

namespace flexdyn::workbench {

/// Where and how to linearize.
struct LinearizationRequest {
  linear::OperatingPointRequest::Kind kind = linear::OperatingPointRequest::Kind::kInitialState;
  double at_time_s = 0.0;      ///< kAtTime
  Eigen::VectorXd state;       ///< kGivenState (a run's row or a state file)
  double state_time_s = 0.0;   ///< kGivenState
  QString description;         ///< e.g. "t = 12.5 s of run hub #2", shown with the result
  linear::LinearizationOptions::Method method = linear::LinearizationOptions::Method::kRichardson;
  int significant_digits = 5;  ///< report method
};

/// A finished linearization.
struct LinearModel {
  QString description;
  QString method_name;  ///< "richardson" or "report", as flexdyn-cli linearize --method
  std::shared_ptr<const Model> model;
  linear::StateSpace sys;
  linear::LinearizationReport report;
  std::vector<linear::Mode> modes;  ///< of sys.A, with eigenvectors
  /// Models with controllers: the plant/controller loop for typed transfer functions.
  std::optional<linear::PlantControllerLoop> loop;
  QString loop_message;  ///< why there is no loop (no controllers, or the error)
  double elapsed_s = 0.0;
};

class LinearAnalysis : public QObject {
  Q_OBJECT
 public:
  explicit LinearAnalysis(QObject* parent = nullptr);
  ~LinearAnalysis() override;

  /// Starts linearizing `model` (the document's compiled model; named `source_name` in
  /// messages). A request made while another runs replaces it: the older result is dropped.
  void linearize(const LinearizationRequest& request, std::shared_ptr<const Model> model,
                 const QString& source_name);
  bool isBusy() const { return running_generation_ != 0; }
  /// The newest finished linear model, or nullptr.
  const LinearModel* current() const { return current_.get(); }
  std::shared_ptr<const LinearModel> currentShared() const { return current_; }
  /// The document changed after the current linear model was made.
  bool isStale() const { return stale_; }
  void markStale();
  /// Waits for the worker (tests and shutdown only).
  void waitForIdle();

  /// The SISO system between one input and one output channel of the current model (names or
  /// 1-based indices, as flexdyn-cli --input/--output); nullopt with *error otherwise.
  std::optional<linear::StateSpace> selectChannel(const QString& input, const QString& output,
                                                  QString* error) const;
  /// The typed transfer function (type I..VII) of the current model's plant/controller loop.
  std::optional<linear::StateSpace> selectTyped(linear::TransferFunctionType type, const QString& input,
                                                const QString& output, QString* error) const;

  /// Writes the current linear model like flexdyn-cli linearize: .mat, .json, or text files
  /// PREFIX_A.txt .. PREFIX_D.txt for any other name. False with *error.
  bool exportTo(const QString& path, QString* error) const;

 signals:
  void started();
  /// A linearization ended: ok with current() replaced, or !ok with the reasons.
  void finished(bool ok, const QString& message);
  void staleChanged(bool stale);

 private:
  struct Job;
  void onFinished();

  std::shared_ptr<const LinearModel> current_;
  bool stale_ = false;
  int next_generation_ = 1;
  int running_generation_ = 0;  // 0 = idle
  std::unique_ptr<Job> job_;
  QFutureWatcher<void> watcher_;
  std::optional<std::pair<LinearizationRequest, std::pair<std::shared_ptr<const Model>, QString>>> queued_;
};

}  // namespace flexdyn::workbench
