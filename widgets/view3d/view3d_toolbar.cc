#include "widgets/view3d/view3d_toolbar.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <cmath>

#include "widgets/view3d/view3d.h"

namespace flexdyn::view3d {

View3dToolBar::View3dToolBar(View3d* view, QWidget* parent) : QToolBar(parent), view_(view) {
  setIconSize(QSize(16, 16));
  const std::pair<const char*, CameraPreset> presets[] = {
      {"+X", CameraPreset::kPlusX}, {"-X", CameraPreset::kMinusX}, {"+Y", CameraPreset::kPlusY},
      {"-Y", CameraPreset::kMinusY}, {"+Z", CameraPreset::kPlusZ}, {"-Z", CameraPreset::kMinusZ},
      {"Iso", CameraPreset::kIso}};
  for (const auto& [name, preset] : presets) {
    QAction* action = addAction(QString::fromLatin1(name));
    action->setToolTip(tr("Look along %1").arg(QString::fromLatin1(name)));
    connect(action, &QAction::triggered, view_, [this, p = preset] { view_->setCameraPreset(p); });
  }
  QAction* reset = addAction(tr("Reset"));
  reset->setToolTip(tr("Fit the camera to the scene"));
  connect(reset, &QAction::triggered, view_, &View3d::resetCamera);
  addSeparator();

  follow_ = new QComboBox(this);
  follow_->setToolTip(tr("Keep this body at the centre of the view"));
  addWidget(follow_);
  connect(follow_, qOverload<int>(&QComboBox::activated), view_, [this](int index) { view_->setFollowBody(index - 1); });

  exaggeration_ = new QSlider(Qt::Horizontal, this);
  exaggeration_->setRange(0, 30);
  exaggeration_->setMaximumWidth(110);
  exaggeration_->setToolTip(tr("Exaggeration of the FE deformation"));
  exaggeration_label_ = new QLabel(QStringLiteral("\u00d71"), this);
  exaggeration_label_->setMinimumWidth(44);
  addWidget(exaggeration_);
  addWidget(exaggeration_label_);
  connect(exaggeration_, &QSlider::valueChanged, view_, [this] {
    exaggeration_label_->setText(QStringLiteral("\u00d7%1").arg(exaggeration(), 0, 'g', 3));
    view_->setExaggeration(exaggeration());
  });
  addSeparator();

  QAction* hinges = addAction(tr("Hinges"));
  hinges->setCheckable(true);
  hinges->setToolTip(tr("Hinge point triads P and Q"));
  connect(hinges, &QAction::toggled, view_, &View3d::setHingeFramesVisible);
  QAction* sensors = addAction(tr("Sensors"));
  sensors->setCheckable(true);
  sensors->setToolTip(tr("Sensor triads"));
  connect(sensors, &QAction::toggled, view_, &View3d::setSensorFramesVisible);
  QAction* forces = addAction(tr("Forces"));
  forces->setCheckable(true);
  forces->setChecked(view_->options().force_elements);
  forces->setToolTip(tr("Force elements: springs (coils), tethers (dashed when slack), bushings"));
  connect(forces, &QAction::toggled, view_, &View3d::setForceElementsVisible);
  QAction* momentum = addAction(tr("H"));
  momentum->setCheckable(true);
  momentum->setChecked(view_->options().momentum);
  momentum->setToolTip(tr("System angular momentum H_N (and the nutation cone)"));
  connect(momentum, &QAction::toggled, view_, &View3d::setMomentumVisible);
  cone_ = new QComboBox(this);
  cone_->setToolTip(tr("Nutation cone of this body's z axis about H"));
  addWidget(cone_);
  connect(cone_, qOverload<int>(&QComboBox::activated), view_, [this](int index) { view_->setNutationBody(index - 1, 2); });
  addSeparator();

  QAction* screenshot = addAction(tr("Screenshot\u2026"));
  connect(screenshot, &QAction::triggered, this, &View3dToolBar::screenshotRequested);
  QAction* frames = addAction(tr("Export frames\u2026"));
  frames->setToolTip(tr("Playback as PNG frames (and MP4 when ffmpeg is installed)"));
  connect(frames, &QAction::triggered, this, &View3dToolBar::exportFramesRequested);
  setBodyNames({});
}

double View3dToolBar::exaggeration() const { return std::pow(10.0, exaggeration_->value() / 10.0); }

void View3dToolBar::setBodyNames(const std::vector<std::string>& names) {
  if (names == body_names_ && follow_->count() > 0) return;
  body_names_ = names;
  follow_->clear();
  cone_->clear();
  follow_->addItem(tr("Follow: none"));
  cone_->addItem(tr("Cone: none"));
  for (const std::string& name : names) {
    follow_->addItem(tr("Follow: %1").arg(QString::fromStdString(name)));
    cone_->addItem(tr("Cone: %1 z").arg(QString::fromStdString(name)));
  }
  view_->setFollowBody(-1);
  view_->setNutationBody(-1);
}

}  // namespace flexdyn::view3d
