#pragma once
// Wires the 3-D view (widgets/view3d) to the workbench: it shows the document's model in its
// initial state until a run is selected in the Runs dock, then plays that run; its playback
// time and the plots' time cursor follow each other; a mode picked in the Eigenvalues dock is
// animated on the FE bodies (linear::CalcModeDeformations of the current linear model).
#include <QObject>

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

 private:
  void showRun(int id);
  void showDocumentModel();

  Document* document_;
  RunDocks* runs_;
  AnalysisDocks* analysis_;
  view3d::View3dPanel* panel_;
  int shown_run_ = 0;
  bool following_time_ = false;  // guards the time-cursor loop
};

}  // namespace flexdyn::workbench
