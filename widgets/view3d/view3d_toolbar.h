#pragma once
// The 3-D view's toolbar: camera presets and reset, follow-a-body, FE exaggeration, hinge and
// sensor frames, force elements, the H arrow with a body's nutation cone, screenshot and frame export. Camera
// and display choices go straight to the View3d; screenshot/export are signals for the panel.

#include <QToolBar>
#include <string>
#include <vector>

class QComboBox;
class QLabel;
class QSlider;

namespace flexdyn::view3d {

class View3d;

class View3dToolBar : public QToolBar {
  Q_OBJECT

 public:
  explicit View3dToolBar(View3d* view, QWidget* parent = nullptr);

  /// Fills the follow and nutation-cone lists (keeps the choices when the names are the same).
  void setBodyNames(const std::vector<std::string>& names);
  /// Exaggeration of the slider position: 10^(value / 10), x1 to x1000.
  double exaggeration() const;

  QComboBox* followBox() const { return follow_; }
  QComboBox* coneBox() const { return cone_; }
  QSlider* exaggerationSlider() const { return exaggeration_; }

 signals:
  void screenshotRequested();
  void exportFramesRequested();

 private:
  View3d* view_;
  QComboBox *follow_, *cone_;
  QSlider* exaggeration_;
  QLabel* exaggeration_label_;
  std::vector<std::string> body_names_;
};

}  // namespace flexdyn::view3d
