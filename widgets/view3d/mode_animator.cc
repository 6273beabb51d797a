#include "widgets/view3d/mode_animator.h"

#include <cmath>

#include "widgets/view3d/view3d.h"

namespace flexdyn::view3d {

Eigen::MatrixXd ModeNodePositions_B(const linear::BodyModeDeformation& d, double amplitude, double phase_rad) {
  const int n = static_cast<int>(d.node_positions_B.rows());
  if (d.node_displacements.rows() != n || d.node_displacements.cols() < 3) return d.node_positions_B;
  // Re(u e^{i phase}) = Re(u) cos(phase) - Im(u) sin(phase)
  const Eigen::MatrixXcd u = d.node_displacements.leftCols<3>();
  return d.node_positions_B + amplitude * (u.real() * std::cos(phase_rad) - u.imag() * std::sin(phase_rad));
}

ModeAnimator::ModeAnimator(View3d* view, QObject* parent) : QObject(parent), view_(view) {
  timer_.setInterval(33);
  connect(&timer_, &QTimer::timeout, this, &ModeAnimator::tick);
}

void ModeAnimator::start(const std::vector<linear::BodyModeDeformation>& deformations, double amplitude) {
  deformations_ = deformations;
  amplitude_ = amplitude;
  running_ = true;
  view_->setAnimating(true);
  clock_.start();
  timer_.start();
  showPhase(0.0);
}

void ModeAnimator::stop() {
  if (!running_) return;
  running_ = false;
  timer_.stop();
  view_->setAnimating(false);
  view_->setStatusText({});
  emit stopped();
}

void ModeAnimator::showPhase(double phase_rad) {
  for (const linear::BodyModeDeformation& d : deformations_)
    view_->showFeNodes(d.body, ModeNodePositions_B(d, amplitude_, phase_rad), 1.0);
}

void ModeAnimator::tick() {
  showPhase(2.0 * M_PI * clock_.elapsed() * 1e-3 / period_s_);
}

}  // namespace flexdyn::view3d
