#include "app/workbench/view3d_link.h"

#include <algorithm>

#include "app/workbench/analysis_docks.h"
#include "app/workbench/document.h"
#include "app/workbench/run_docks.h"
#include "app/workbench/run_panel.h"
#include "app/workbench/transfer_function_panel.h"
#include "core/linear/mode_deformation.h"
#include "core/linear/root_locus.h"
#include "widgets/analysis/root_locus_widget.h"
#include "widgets/view3d/view3d_panel.h"

namespace flexdyn::workbench {

View3dLink::View3dLink(Document* document, RunDocks* runs, AnalysisDocks* analysis,
                       view3d::View3dPanel* panel, QObject* parent)
    : QObject(parent), document_(document), runs_(runs), analysis_(analysis), panel_(panel) {
  connect(document_, &Document::compiled, this, [this]() {
    if (shown_run_ == 0) showDocumentModel();
  });
  connect(runs_->runPanel(), &RunPanel::currentRunChanged, this, &View3dLink::showRun);
  connect(runs_->runs(), &RunManager::runRemoved, this, [this](int id) {
    if (id == shown_run_) showRun(0);
  });
  // One time: a click on a plot moves the view, the playback moves the plots' cursor.
  connect(runs_, &RunDocks::timeClicked, panel_, &view3d::View3dPanel::showTime);
  connect(panel_, &view3d::View3dPanel::timeChanged, this, [this](double t_s) {
    if (following_time_) return;
    following_time_ = true;
    runs_->setTime(t_s);
    following_time_ = false;
  });
  connect(analysis_, &AnalysisDocks::modeSelected, this, &View3dLink::showMode);
  connect(analysis_->rootLocus(), &widgets::RootLocusWidget::closedLoopPoleSelected, this,
          &View3dLink::showClosedLoopMode);
  showDocumentModel();
}

void View3dLink::showDocumentModel() {
  shown_run_ = 0;
  if (document_->model()) panel_->setModel(document_->model(), document_->spec());
}

void View3dLink::showRun(int id) {
  const RunRecord* record = runs_->runs()->run(id);
  if (record == nullptr || !record->model || !record->spec || !record->rows_match_model) {
    showDocumentModel();
    return;
  }
  shown_run_ = id;
  panel_->setRun(record->model, *record->spec, record->history);
}

bool View3dLink::showMode(int index) {
  const LinearModel* lm = analysis_->analysis()->current();
  if (lm == nullptr || index < 0 || index >= static_cast<int>(lm->modes.size())) return false;
  return animate(*lm->model, lm->modes[index], lm->sys.state_names);
}

bool View3dLink::showClosedLoopMode(int index) {
  const LinearModel* lm = analysis_->analysis()->current();
  const KeptTransferFunction* tf = analysis_->transferFunctionPanel()->current();
  widgets::RootLocusWidget* locus = analysis_->rootLocus();
  if (lm == nullptr || tf == nullptr || index < 0 || index >= locus->shownClosedLoopPoles().size())
    return false;
  const std::complex<double> pole = locus->shownClosedLoopPoles()(index);
  linear::StateSpace closed;
  try {
    closed = linear::MakeClosedLoop(tf->siso, locus->gain());
  } catch (const std::exception&) {
    return false;
  }
  // The closed-loop mode whose eigenvalue is the picked pole.
  const std::vector<linear::Mode> modes = linear::CalcModes(closed, true);
  if (modes.empty()) return false;
  const auto nearest = std::min_element(modes.begin(), modes.end(), [&](const linear::Mode& a, const linear::Mode& b) {
    return std::abs(a.eigenvalue - pole) < std::abs(b.eigenvalue - pole);
  });
  return animate(*lm->model, *nearest, closed.state_names);
}

bool View3dLink::animate(const Model& model, const linear::Mode& mode,
                         const std::vector<std::string>& state_names) {
  const std::vector<linear::BodyModeDeformation> deformations =
      linear::CalcModeDeformations(model, mode, state_names);
  // Display scale only: the largest node translation becomes 5 % of the largest body extent.
  double largest = 0.0, extent = 0.0;
  for (const linear::BodyModeDeformation& d : deformations) {
    if (d.node_displacements.rows() == 0) continue;
    largest = std::max(largest, d.node_displacements.leftCols(3).cwiseAbs().maxCoeff());
    const Eigen::Vector3d span = d.node_positions_B.colwise().maxCoeff() - d.node_positions_B.colwise().minCoeff();
    extent = std::max(extent, span.norm());
  }
  if (largest <= 0.0) return false;
  panel_->showMode(deformations, 0.05 * extent / largest);
  return true;
}

}  // namespace flexdyn::workbench
