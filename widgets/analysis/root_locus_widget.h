#pragma once
// RootLocusWidget: the interactive root locus panel (issue 12 sections 2 and 5). A RootLocusPlot
// of the locus of a SISO loop L under u = r - k y, a log-scale gain slider with a typed gain, a
// table of the closed-loop poles (zeta, wn) at k, an optional design region readout, and the
// closed-loop unit step response at k below.
// Interaction: dragging a closed-loop pole moves the gain along its branch; the poles follow from
// the precomputed branch samples (no eigensolve per mouse event). After a 50 ms pause, on release,
// or on a typed/slid gain, RootLocusWorker computes the exact poles and then the step response,
// which replace the interpolated markers. The locus itself is computed on the worker too.

#include <Eigen/Core>
#include <QSizeF>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <memory>

#include "core/linear/root_locus.h"
#include "core/linear/state_space.h"
#include "widgets/analysis/pole_design_spec.h"
#include "widgets/analysis/root_locus_worker.h"

class QLabel;
class QLineEdit;
class QSlider;
class QTableView;
class QTimer;

namespace flexdyn::widgets {

class LocusDragController;
class LocusInterpolation;
class PoleTableModel;
class RootLocusPlot;
class TimeHistoryPlot;

class RootLocusWidget : public QWidget {
  Q_OBJECT

 public:
  explicit RootLocusWidget(QWidget* parent = nullptr);
  ~RootLocusWidget() override;

  /// The loop L (1 input, 1 output; throws std::invalid_argument otherwise). Starts the locus
  /// computation on the worker; locusShown() when it is drawn.
  void setLoop(const linear::StateSpace& loop, const linear::RootLocusOptions& options = {});
  /// Drops the locus computation in flight (the core cannot stop it; its result is ignored).
  void cancelLocus();
  bool isLocusComputing() const;

  /// Sets the gain as if typed: interpolated poles now, exact poles and step response later.
  void setGain(double k);
  double gain() const { return gain_; }

  void setDesignSpec(const PoleDesignSpec& spec);
  const PoleDesignSpec& designSpec() const { return design_spec_; }
  /// All shown closed-loop poles inside the design region (true when no region is set).
  bool closedLoopMeetsDesignSpec() const;

  /// Step response length, s (0 = from the closed-loop poles, CalcStepDuration_s) and samples.
  void setStepResponseDuration(double t_final_s, int num_samples = 1001);

  // What is shown (for tests and benchmarks).
  const Eigen::VectorXcd& shownClosedLoopPoles() const;  ///< branch order
  /// The gain that slider position `position` (0..1000) stands for.
  double sliderGainAt(int position) const;
  bool shownPolesExact() const;
  /// Gain of the exact poles/step shown; NaN before the first exact result.
  double exactGain() const { return exact_gain_; }
  QPoint closedLoopPoleCanvasPosition(int index) const;
  const linear::RootLocus* locus() const;
  const StepResponseResult* stepResponse() const { return step_.get(); }
  std::shared_ptr<const linear::StateSpace> loop() const { return loop_; }

  RootLocusPlot* locusPlot() const { return locus_plot_; }
  TimeHistoryPlot* stepPlot() const { return step_plot_; }
  QSlider* gainSlider() const { return gain_slider_; }
  QLineEdit* gainEdit() const { return gain_edit_; }
  PoleTableModel* poleTable() const { return pole_table_; }
  QTableView* poleView() const { return pole_view_; }
  QLabel* readoutLabel() const { return readout_label_; }
  RootLocusWorker* worker() const { return worker_; }

  // Exports without a dialog.
  bool exportLocusCsv(const QString& path, QString* error) const;
  bool exportLocusPlot(const QString& path, QSizeF size_mm, int dpi, QString* error);
  bool exportStepPlot(const QString& path, QSizeF size_mm, int dpi, QString* error);

 signals:
  void gainChanged(double k);
  void locusShown();
  void exactPolesShown();
  void stepResponseShown();
  void computeFailed(const QString& message);
  /// A closed-loop pole was picked in the pole table (index in shownClosedLoopPoles()), e.g. to
  /// animate its closed-loop mode.
  void closedLoopPoleSelected(int index);

 private:
  enum class GainSource { kProgram, kSlider, kEdit, kDrag };

  QWidget* makeControls();
  void showGain(double k, GainSource source);  // interpolated poles and readouts
  void requestExact();
  void updateReadout();
  void onLocusReady(std::shared_ptr<const LocusResult> result);
  void onClosedLoopPolesReady(std::shared_ptr<const ClosedLoopPolesResult> result);
  void onStepResponseReady(std::shared_ptr<const StepResponseResult> result);
  void onSliderMoved(int position);
  void onGainEdited();
  int sliderPosition(double abs_k) const;
  double sliderGain(int position) const;

  RootLocusPlot* locus_plot_ = nullptr;
  TimeHistoryPlot* step_plot_ = nullptr;
  QSlider* gain_slider_ = nullptr;
  QLineEdit* gain_edit_ = nullptr;
  QLabel* readout_label_ = nullptr;
  QTableView* pole_view_ = nullptr;
  PoleTableModel* pole_table_ = nullptr;
  LocusDragController* drag_ = nullptr;
  QTimer* pause_timer_ = nullptr;
  RootLocusWorker* worker_ = nullptr;

  std::shared_ptr<const linear::StateSpace> loop_;
  std::shared_ptr<const LocusResult> locus_;
  std::shared_ptr<const StepResponseResult> step_;
  std::uint64_t locus_generation_ = 0;
  std::uint64_t exact_generation_ = 0;
  double gain_ = 0.0;
  double gain_sign_ = 1.0;
  double exact_gain_ = 0.0;
  double slider_log_min_ = -2.0, slider_log_max_ = 2.0;  // log10 |k| at the slider ends
  PoleDesignSpec design_spec_;
  double step_duration_s_ = 0.0;
  int step_samples_ = 1001;
  bool updating_controls_ = false;  // re-entrancy guard for slider/edit updates
};

}  // namespace flexdyn::widgets
