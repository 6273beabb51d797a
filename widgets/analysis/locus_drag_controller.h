#pragma once
// LocusDragController: drags a closed-loop pole of a RootLocusPlot along its branch. A left press
// within a few pixels of a closed-loop pole grabs that pole's branch; each move with the button
// held projects the mouse onto the branch's precomputed samples (LocusInterpolation, no
// eigensolve) and reports the gain there; the release reports the final gain.

#include <QObject>
#include <memory>

namespace flexdyn::widgets {

class LocusInterpolation;
class RootLocusPlot;

class LocusDragController : public QObject {
  Q_OBJECT

 public:
  explicit LocusDragController(RootLocusPlot* plot);

  void setInterpolation(std::shared_ptr<const LocusInterpolation> interpolation);
  bool isDragging() const { return branch_ >= 0; }
  int draggedBranch() const { return branch_; }

 signals:
  void dragStarted(int branch);
  /// Gain at the mouse's projection on the grabbed branch.
  void dragMoved(double k);
  void dragFinished(double k);

 protected:
  bool eventFilter(QObject* object, QEvent* event) override;

 private:
  double gainAt(const QPointF& canvas_pos) const;

  RootLocusPlot* plot_ = nullptr;
  std::shared_ptr<const LocusInterpolation> interpolation_;
  int branch_ = -1;
  double last_k_ = 0.0;
};

}  // namespace flexdyn::widgets
