#pragma once
// Animates mode shapes on the FE meshes: each body's nodes at r0 + a Re(u e^{i phase}), the
// phase advancing with a QTimer (one cycle per cycle_period). The bodies stay at the last pose
// shown; stop() hands the view back (signal stopped) so that the run pose is shown again.

#include <Eigen/Core>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <vector>

#include "core/linear/mode_deformation.h"

namespace flexdyn::view3d {

class View3d;

/// Node positions of one body in a mode at `phase_rad`: r0 + amplitude Re(u e^{i phase}) with
/// r0 = d.node_positions_B and u the translation columns of d.node_displacements (n x 3, m).
Eigen::MatrixXd ModeNodePositions_B(const linear::BodyModeDeformation& d, double amplitude, double phase_rad);

class ModeAnimator : public QObject {
  Q_OBJECT

 public:
  explicit ModeAnimator(View3d* view, QObject* parent = nullptr);

  /// Starts animating `deformations` (one mode, all its FE bodies) scaled by `amplitude`.
  void start(const std::vector<linear::BodyModeDeformation>& deformations, double amplitude);
  void stop();
  bool isRunning() const { return running_; }
  /// Shows one phase (rad) of the current mode without the timer (stills, tests).
  void showPhase(double phase_rad);
  void setCyclePeriod(double period_s) { period_s_ = period_s > 0.0 ? period_s : 2.0; }
  double amplitude() const { return amplitude_; }

 signals:
  void stopped();

 private:
  void tick();

  View3d* view_;
  std::vector<linear::BodyModeDeformation> deformations_;
  double amplitude_ = 1.0, period_s_ = 2.0;
  QTimer timer_;
  QElapsedTimer clock_;
  bool running_ = false;
};

}  // namespace flexdyn::view3d
