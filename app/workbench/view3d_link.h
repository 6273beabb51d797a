#pragma once
// Wires the 3-D view (widgets/view3d) to the workbench: it shows the document's model in its
// initial state until a run is selected in the Runs dock, then plays that run; its playback
// time and the plots' time cursor follow each other; a mode picked in the Eigenvalues dock is
// animated on the FE bodies (linear::CalcModeDeformations of the current linear model).
#include <QObject>
#include <string>
#include <vector>

#include "core/linear/eigen_analysis.h"
#include "core/model/model.h"

namespace flexdyn::view3d {
class View3dPanel;
}  // namespace flexdyn::view3d

namespace flexdyn::workbench {

class AnalysisDocks;
class Document;
class RunDocks;

class View3dLink : public QObject {
  Q_OBJECT
 public:
  View3dLink(Document* document, RunDocks* runs, AnalysisDocks* analysis,
             view3d::View3dPanel* panel, QObject* parent);

  /// The run the view plays (0: the document's model, initial state).
  int shownRun() const { return shown_run_; }
  /// Animates mode `index` of the current linear model; false if it deforms no FE body.
  bool showMode(int index);
  /// Animates the closed-loop mode of closed-loop pole `index` of the root-locus dock (the mode
  /// shape of A - k B C at its gain k, of the current transfer function's loop).
  bool showClosedLoopMode(int index);

 private:
  void showRun(int id);
  bool animate(const Model& model, const linear::Mode& mode, const std::vector<std::string>& state_names);
  void showDocumentModel();

  Document* document_;
  RunDocks* runs_;
  AnalysisDocks* analysis_;
  view3d::View3dPanel* panel_;
  int shown_run_ = 0;
  bool following_time_ = false;  // guards the time-cursor loop
};

}  // namespace flexdyn::workbench
