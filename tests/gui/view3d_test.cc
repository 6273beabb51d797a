// The VTK 3-D view (widgets/view3d): actors per sample, body poses and deformed FE nodes against
// the core's PoseEvaluator on a real run, mode animation, screenshot, playback (play, scrub,
// growing history), wheel markers, force elements, camera presets and the reduced render
// resolution.
// Run under xvfb-run (Mesa llvmpipe); the screenshot is kept in the scratch folder.
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QToolButton>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>
#include <cmath>
#include <vtkCamera.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "core/dynamics/system_pose.h"
#include "core/integration/simulator.h"
#include "core/io/model_file.h"
#include "widgets/view3d/frame_export.h"
#include "widgets/view3d/mode_animator.h"
#include "widgets/view3d/playback_bar.h"
#include "widgets/view3d/run_player.h"
#include "widgets/view3d/view3d.h"
#include "widgets/view3d/view3d_panel.h"
#include "widgets/view3d/vtk_pose.h"

using namespace flexdyn;
using namespace flexdyn::view3d;

namespace {

struct Sample {
  ModelSpec spec;
  std::shared_ptr<const Model> model;
};

Sample LoadSample(const QString& name) {
  Sample s;
  Diagnostics diagnostics;
  s.spec = io::ReadModelFile(QStringLiteral(FLEXDYN_SOURCE_DIR "/samples/%1").arg(name).toStdString(), &diagnostics);
  if (!diagnostics.has_errors()) s.model = Compile(s.spec, CompileOptions{}, &diagnostics);
  if (!s.model) qWarning("%s", diagnostics.FormatAll().c_str());
  return s;
}

std::shared_ptr<integration::TimeHistory> Run(const Sample& s, double t_end, double output_step) {
  integration::SimulationOptions options = integration::SimulationOptions::FromSpec(s.model->simulation());
  options.t_end = t_end;
  options.output_step = output_step;
  auto history = std::make_shared<integration::TimeHistory>();
  const integration::RunResult result = integration::Simulate(s.model, options, history.get());
  if (result.status != integration::RunStatus::kCompleted) qWarning("run failed: %s", result.message.c_str());
  return history;
}

QString Scratch(const QString& name) {
  const QString dir = QStringLiteral(FLEXDYN_GUI_SCRATCH_DIR "/view3d_test/") + name;
  QDir(dir).removeRecursively();
  QDir().mkpath(dir);
  return dir;
}

double MaxAbs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

/// Body b's FE nodes in N from a pose, scaled about r0 as the view does.
Eigen::MatrixXd CoreNodes_N(const dynamics::SystemPose& pose, const Eigen::MatrixXd& r0_B, int b, double scale) {
  const Eigen::MatrixXd nodes_B = r0_B + scale * (pose.fe_nodes_B[b] - r0_B);
  const dynamics::FramePose& X = pose.bodies[b];
  return ((X.R_NF * nodes_B.transpose()).colwise() + X.p_NF_N).transpose();
}

int BodyIndex(const Model& model, const std::string& name) {
  for (int b = 0; b < model.num_bodies(); ++b)
    if (model.body(b).name == name) return b;
  return -1;
}

}  // namespace

class View3dTest : public QObject {
  Q_OBJECT

 private slots:
  void actorCountsFollowGeometry();
  void bodyPosesAndFeNodesMatchCore();
  void modeAnimationMovesNodesByModeShape();
  void screenshotIsWrittenAndNotBlank();
  void playbackBarPlaysAndScrubs();
  void growingHistoryIsPlayed();
  void wheelMarkersAvoidAliasing();
  void forceElementsFollowThePose();
  void cameraPresetsAndReducedResolution();
};

void View3dTest::actorCountsFollowGeometry() {
  Sample s = LoadSample("three_axis_slew.yaml");
  QVERIFY(s.model);
  // Give the bus four primitives; the arrays have no geometry (one fe_mesh each).
  GeometrySpec box, cylinder, sphere, cone;
  box.type = GeometrySpec::Type::kBox;
  box.size = {1.2, 1.0, 0.8};
  cylinder.type = GeometrySpec::Type::kCylinder;
  cylinder.radius = 0.1;
  cylinder.length = 0.5;
  cylinder.axis = 0;
  sphere.type = GeometrySpec::Type::kSphere;
  sphere.radius = 0.2;
  cone.type = GeometrySpec::Type::kCone;
  cone.radius = 0.3;
  cone.length = 0.2;
  s.spec.bodies[0].geometry = {box, cylinder, sphere, cone};
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setModel(s.model, s.spec);
  View3d* view = panel.view();
  QCOMPARE(view->scene().num_bodies(), 3);
  QCOMPARE(view->numBodyActors(0), 4);
  QCOMPARE(view->numBodyActors(1), 1);
  QCOMPARE(view->numBodyActors(2), 1);
  QVERIFY(view->scene().body(1).fe_actor() != nullptr);
  QCOMPARE(view->scene().num_wheels(), 4);
  QVERIFY(view->hasPose());  // the initial state is shown

  // Without geometry a rigid body gets its inertia-equivalent box: 1000 kg, J = diag(900, 800,
  // 700) about its centre; l_k^2 = 6 (sum J - 2 J_k) / m, the longest edge along the least inertia.
  s.spec.bodies[0].geometry.clear();
  panel.setModel(s.model, s.spec);
  QCOMPARE(view->numBodyActors(0), 1);
  const GeometrySpec& default_box = view->layout().bodies[0].shapes.at(0);
  QCOMPARE(default_box.type, GeometrySpec::Type::kBox);
  Eigen::Vector3d sorted = default_box.size;
  std::sort(sorted.data(), sorted.data() + 3);
  QVERIFY(std::abs(sorted(2) - std::sqrt(6.0 * (900 + 800 - 700) / 1000.0)) < 1e-9);
  QVERIFY(std::abs(sorted(0) - std::sqrt(6.0 * (800 + 700 - 900) / 1000.0)) < 1e-9);
}

void View3dTest::bodyPosesAndFeNodesMatchCore() {
  const Sample s = LoadSample("hub_appendage.yaml");
  QVERIFY(s.model);
  const auto history = Run(s, 2.0, 0.1);
  QVERIFY(history->num_rows() >= 20);
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setRun(s.model, s.spec, history);
  const int row = 13;
  const double t = history->Row(row)(0);
  panel.showTime(t + 1e-9);  // just after the row: that row is shown
  QCOMPARE(panel.player()->currentRow(), row);

  dynamics::PoseEvaluator core(s.model);
  const dynamics::SystemPose& pose = core.EvaluateRow(history->Row(row));
  View3d* view = panel.view();
  for (int b = 0; b < s.model->num_bodies(); ++b) {
    const dynamics::FramePose& X = pose.bodies[b];
    const BodyLayout& layout = view->layout().bodies[b];
    // Actor 0 is the first shape (its frame C placed in B), or the FE mesh drawn in B itself.
    const Eigen::Matrix4d X_BC = layout.shapes.empty()
                                     ? Eigen::Matrix4d::Identity()
                                     : MakeTransform(layout.shapes[0].R_BG, layout.shapes[0].position_B);
    const Eigen::Matrix4d expected = MakeTransform(X.R_NF, X.p_NF_N) * X_BC;
    const double err = MaxAbs(view->bodyActorTransform(b, 0) - expected);
    QVERIFY2(err < 1e-12, qPrintable(QString("body %1: actor matrix off by %2").arg(b).arg(err)));
  }
  const int boom = BodyIndex(*s.model, "boom");
  const Eigen::MatrixXd& r0 = s.model->body(boom).fe_node_positions_B;
  QVERIFY(MaxAbs(pose.fe_nodes_B[boom] - r0) > 1e-5);  // the boom is deformed at this time
  double err = MaxAbs(view->displayedFeNodes_N(boom) - CoreNodes_N(pose, r0, boom, 1.0));
  QVERIFY2(err < 1e-9, qPrintable(QString("FE nodes off by %1 m").arg(err)));
  view->setExaggeration(50.0);
  err = MaxAbs(view->displayedFeNodes_N(boom) - CoreNodes_N(pose, r0, boom, 50.0));
  QVERIFY2(err < 1e-9, qPrintable(QString("exaggerated FE nodes off by %1 m").arg(err)));
}

void View3dTest::modeAnimationMovesNodesByModeShape() {
  const Sample s = LoadSample("hub_appendage.yaml");
  QVERIFY(s.model);
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setModel(s.model, s.spec);
  View3d* view = panel.view();
  const int boom = BodyIndex(*s.model, "boom");
  const Body& body = s.model->body(boom);
  const int n = static_cast<int>(body.fe_node_positions_B.rows());
  // Mode 2 of the boom with a complex scale (its phase must show in the animation).
  linear::BodyModeDeformation d;
  d.body = boom;
  d.body_name = body.name;
  d.node_positions_B = body.fe_node_positions_B;
  d.node_displacements.resize(n, 6);
  const std::complex<double> scale(0.6, 0.8);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) d.node_displacements(i, k) = scale * body.fe_mode_shapes(6 * i + k, 1);
  const Eigen::MatrixXd at_rest_N = view->displayedFeNodes_N(boom);
  const dynamics::FramePose X_NB = view->pose().bodies[boom];

  const double amplitude = 0.5, phase = 0.7;
  panel.showMode({d}, amplitude);
  QVERIFY(panel.modeAnimator()->isRunning());
  panel.modeAnimator()->showPhase(phase);
  Eigen::MatrixXd expected_B(n, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      expected_B(i, k) = d.node_positions_B(i, k) +
                         amplitude * std::real(d.node_displacements(i, k) * std::polar(1.0, phase));
  const Eigen::MatrixXd expected_N = ((X_NB.R_NF * expected_B.transpose()).colwise() + X_NB.p_NF_N).transpose();
  const double err = MaxAbs(view->displayedFeNodes_N(boom) - expected_N);
  QVERIFY2(err < 1e-12, qPrintable(QString("mode nodes off by %1 m").arg(err)));
  QVERIFY(MaxAbs(view->displayedFeNodes_N(boom) - at_rest_N) > 1e-3);

  // The timer moves the nodes; stop returns to the run pose.
  const Eigen::MatrixXd before = view->displayedFeNodes_N(boom);
  QTest::qWait(300);
  QVERIFY(MaxAbs(view->displayedFeNodes_N(boom) - before) > 1e-6);
  QSignalSpy stopped(panel.modeAnimator(), &ModeAnimator::stopped);
  panel.stopMode();
  QCOMPARE(stopped.count(), 1);
  QVERIFY(MaxAbs(view->displayedFeNodes_N(boom) - at_rest_N) < 1e-12);
}

void View3dTest::screenshotIsWrittenAndNotBlank() {
  const Sample s = LoadSample("three_axis_slew.yaml");
  QVERIFY(s.model);
  const auto history = Run(s, 1.0, 0.5);
  View3dPanel panel;
  panel.resize(900, 650);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setRun(s.model, s.spec, history);
  panel.view()->setSensorFramesVisible(true);
  panel.view()->setNutationBody(0, 2);
  panel.view()->setExaggeration(20.0);
  panel.showTime(1.0);
  panel.view()->setCameraPreset(CameraPreset::kPlusX);
  const QString path = Scratch("screenshot") + "/three_axis_slew.png";
  QVERIFY(panel.saveScreenshot(path));
  QImage image(path);
  QVERIFY(!image.isNull());
  QCOMPARE(image.width(), static_cast<int>(panel.view()->width() * panel.view()->devicePixelRatioF()));
  // Not blank: the grey levels vary (a uniform or gradient-only picture has little variance).
  double sum = 0.0, sum2 = 0.0;
  const int step = 3;
  int count = 0;
  for (int y = 0; y < image.height(); y += step)
    for (int x = 0; x < image.width(); x += step) {
      const double g = qGray(image.pixel(x, y));
      sum += g;
      sum2 += g * g;
      ++count;
    }
  const double variance = sum2 / count - std::pow(sum / count, 2);
  qInfo("screenshot %s: grey variance %.1f", qPrintable(path), variance);
  QVERIFY(variance > 100.0);

  // A second look: the hub with its inertia box, the FE boom and the hinge triads, iso view.
  const Sample hub = LoadSample("hub_appendage.yaml");
  QVERIFY(hub.model);
  panel.setModel(hub.model, hub.spec);
  panel.view()->setHingeFramesVisible(true);
  panel.view()->setNutationBody(0, 2);
  panel.view()->setCameraPreset(CameraPreset::kIso);
  QVERIFY(panel.saveScreenshot(QFileInfo(path).path() + "/hub_appendage.png"));

  // Frame export: PNG frames (MP4 only if ffmpeg is installed).
  FrameExportOptions options;
  options.t0_s = 0.0;
  options.t1_s = 1.0;
  options.frames_per_second = 4.0;
  QString error;
  panel.setRun(s.model, s.spec, history);
  const QString frames = Scratch("frames");
  QSignalSpy mp4(&panel, &View3dPanel::mp4Finished);
  QCOMPARE(panel.exportFrames(frames, options, &error), 5);
  QVERIFY(QFileInfo::exists(frames + "/frame_00004.png"));

  // The MP4 (ffmpeg is in app/scripts/debian-packages.txt): 5 frames at 4 fps, read back by ffprobe.
  if (view3d::FindFfmpeg().isEmpty()) QSKIP("ffmpeg not on PATH: MP4 export not checked");
  QVERIFY(mp4.wait(60000));
  QVERIFY2(mp4.at(0).at(0).toBool(), qPrintable(mp4.at(0).at(1).toString()));
  const QString mp4_path = frames + "/playback.mp4";
  QCOMPARE(mp4.at(0).at(1).toString(), mp4_path);
  QProcess probe;
  probe.start(QStandardPaths::findExecutable("ffprobe"),
              {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
               "stream=nb_read_frames,codec_name,width,height,avg_frame_rate", "-of", "csv=p=0", mp4_path});
  QVERIFY(probe.waitForFinished(60000));
  const QStringList fields = QString::fromLatin1(probe.readAllStandardOutput()).trimmed().split(',');
  QCOMPARE(fields.size(), 5);  // codec, width, height, rate, frames
  QCOMPARE(fields[0], QStringLiteral("h264"));
  QCOMPARE(fields[1].toInt() % 2, 0);
  QCOMPARE(fields[2].toInt() % 2, 0);
  const QImage first(frames + "/frame_00000.png");  // padded to even sizes, never scaled
  QCOMPARE(fields[1].toInt(), (first.width() + 1) / 2 * 2);
  QCOMPARE(fields[2].toInt(), (first.height() + 1) / 2 * 2);
  QCOMPARE(fields[3], QStringLiteral("4/1"));
  QCOMPARE(fields[4].toInt(), 5);
}

void View3dTest::playbackBarPlaysAndScrubs() {
  const Sample s = LoadSample("hub_appendage.yaml");
  QVERIFY(s.model);
  const auto history = Run(s, 5.0, 0.1);
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setRun(s.model, s.spec, history);
  PlaybackBar* bar = panel.playbackBar();
  QSignalSpy times(&panel, &View3dPanel::timeChanged);

  // Play advances time (at x1 real time, ~0.5 s in half a second); pause stops it.
  QTest::mouseClick(bar->playButton(), Qt::LeftButton);
  QVERIFY(panel.player()->isPlaying());
  QVERIFY(panel.view()->renderPixelRatio() < panel.view()->devicePixelRatioF());  // reduced while playing
  QTest::qWait(500);
  QVERIFY(panel.player()->time() > 0.2);
  QVERIFY(times.count() > 3);
  QTest::mouseClick(bar->playButton(), Qt::LeftButton);
  QVERIFY(!panel.player()->isPlaying());
  QCOMPARE(panel.view()->renderPixelRatio(), panel.view()->devicePixelRatioF());
  const double t_paused = panel.player()->time();
  QTest::qWait(150);
  QCOMPARE(panel.player()->time(), t_paused);

  // Scrub: the slider's middle is t = 2.5 s; the shown row is the one at or before it.
  bar->slider()->setValue(bar->slider()->maximum() / 2);
  QVERIFY(std::abs(panel.player()->time() - 2.5) < 1e-9);
  QVERIFY(std::abs(history->Row(panel.player()->currentRow())(0) - 2.5) < 1e-6);
  QVERIFY(std::abs(panel.view()->pose().t - 2.5) < 1e-6);

  // Steps move one row; showTime (a plot click) moves the bar too.
  const int row = panel.player()->currentRow();
  QTest::mouseClick(bar->stepForwardButton(), Qt::LeftButton);
  QCOMPARE(panel.player()->currentRow(), row + 1);
  panel.showTime(4.0);
  QVERIFY(std::abs(bar->time() - 4.0) < 1e-9);
  QVERIFY(bar->timeLabel()->text().startsWith("4.000"));

  // Speed x10 with loop: after 1 s of wall time playback has wrapped past the 5 s end.
  bar->setSpeed(10.0);
  panel.player()->setSpeed(bar->speed());
  bar->loopBox()->setChecked(true);
  panel.showTime(0.0);
  QTest::mouseClick(bar->playButton(), Qt::LeftButton);
  bool wrapped = false;
  double last = 0.0;
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 1500 && !wrapped) {
    QTest::qWait(30);
    wrapped = panel.player()->time() < last;
    last = panel.player()->time();
  }
  QVERIFY(wrapped);
  QVERIFY(panel.player()->isPlaying());
  panel.player()->pause();
}

void View3dTest::growingHistoryIsPlayed() {
  const Sample s = LoadSample("hub_appendage.yaml");
  QVERIFY(s.model);
  const auto full = Run(s, 2.0, 0.1);
  auto growing = std::make_shared<integration::TimeHistory>(full->columns());
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  // No rows yet: the initial state is shown; the first row appears as soon as it arrives.
  panel.setRun(s.model, s.spec, growing);
  QVERIFY(panel.view()->hasPose());
  QCOMPARE(panel.player()->currentRow(), -1);
  for (int i = 0; i < 5; ++i) growing->AppendRow(full->Row(i));
  QSignalSpy range(panel.player(), &RunPlayer::rangeChanged);
  QVERIFY(QTest::qWaitFor([&] { return panel.player()->currentRow() == 0; }, 2000));
  QVERIFY(std::abs(panel.player()->endTime() - full->Row(4)(0)) < 1e-12);
  // Playing at the live front waits there while rows keep coming, then moves on.
  panel.player()->setSpeed(5.0);
  panel.player()->play();
  for (int i = 5; i < full->num_rows(); ++i) {
    growing->AppendRow(full->Row(i));
    QTest::qWait(40);
  }
  QVERIFY(range.count() > 3);
  QVERIFY(QTest::qWaitFor([&] { return panel.player()->currentRow() == full->num_rows() - 1; }, 3000));
  QVERIFY(std::abs(panel.playbackBar()->time() - full->Row(full->num_rows() - 1)(0)) < 1e-9);
  panel.player()->pause();
}

void View3dTest::wheelMarkersAvoidAliasing() {
  // 30 rad/s at 1/30 s per frame: 57 deg per frame -> the marker turns at half the rate.
  StroboscopicMarker m = CalcStroboscopicMarker(10.0, 30.0, 1.0 / 30.0);
  QCOMPARE(m.divisor, 2);
  QVERIFY(std::abs(m.angle_rad - std::fmod(10.0, 4.0 * M_PI) / 2.0) < 1e-12);
  m = CalcStroboscopicMarker(10.0, 3000.0, 1.0 / 30.0);
  QVERIFY(std::abs(3000.0 / 30.0) / m.divisor <= kMaxMarkerStep_rad);
  QVERIFY(std::abs(3000.0 / 30.0) / (m.divisor / 2) > kMaxMarkerStep_rad);
  QCOMPARE(CalcStroboscopicMarker(10.0, 3000.0, 0.0).divisor, 1);  // still picture: true angle

  const Sample s = LoadSample("three_axis_slew.yaml");
  QVERIFY(s.model);
  const auto history = Run(s, 1.0, 0.5);
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setRun(s.model, s.spec, history);
  View3d* view = panel.view();
  const WheelActors& wheel = view->scene().wheel(0);
  // Paused: the marker is the core's rotor frame W (the spoke is fixed in W).
  const dynamics::FramePose X_NW = view->pose().wheels[0];
  const Eigen::Matrix4d W = MakeTransform(X_NW.R_NF, X_NW.p_NF_N);
  const Eigen::Matrix4d marker = UserTransform(wheel.marker_actor());
  QCOMPARE(wheel.marker().divisor, 1);
  const Eigen::Matrix4d X_WM = W.inverse() * marker;  // the spoke's fixed placement in W
  QVERIFY((X_WM.topRightCorner<3, 1>().norm() < 1e-12));
  QVERIFY(((X_WM.block<3, 1>(0, 2) - s.model->wheels()[0].axis_S).norm() < 1e-12));
  // The spoke stays in the wheel plane: its x axis is normal to the spin axis in N.
  const Eigen::Vector3d axis_N = view->pose().sensors[s.model->wheels()[0].sensor].R_NF * s.model->wheels()[0].axis_S;
  QVERIFY((std::abs(marker.block<3, 1>(0, 0).dot(axis_N)) < 1e-12));
  // Fast playback: 30 rad/s at 1 s of run per frame is aliased -> tinted marker and a note.
  view->setFrameTimeStep(1.0);
  view->reshowPose();
  QVERIFY(view->scene().wheel(0).marker().divisor > 1);
  QVERIFY(view->vtkWidget()->toolTip().contains("stroboscopic"));
}

void View3dTest::forceElementsFollowThePose() {
  const Sample s = LoadSample("tethered_probe.yaml");
  QVERIFY(s.model);
  const auto history = Run(s, 12.0, 0.1);
  QVERIFY(history->num_rows() >= 100);
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setRun(s.model, s.spec, history);
  View3d* view = panel.view();
  QCOMPARE(view->scene().num_force_elements(), 2);
  const ForceElementActors& isolator = view->scene().force_element(0);
  const ForceElementActors& tether = view->scene().force_element(1);
  QCOMPARE(isolator.layout().name, std::string("isolator"));
  QVERIFY(isolator.layout().bushing);
  QVERIFY(isolator.marker_actor() && isolator.from_triad() && isolator.to_triad());
  QCOMPARE(tether.layout().name, std::string("tether"));
  QVERIFY(tether.layout().tension_only);
  QVERIFY(tether.marker_actor() == nullptr);

  // Every row: the tether runs from the core's point A to its point B, dashed exactly when the
  // core says slack; the bushing's triads are the core's triads A and B (scaled).
  dynamics::PoseEvaluator core(s.model);
  int slack_rows = 0, taut_rows = 0;
  double worst = 0.0;
  Eigen::Vector3d first_B = Eigen::Vector3d::Zero();
  double moved_B = 0.0;
  for (int row = 0; row < history->num_rows(); row += 2) {  // 0.2 s apart; taut for ~0.6 s
    panel.showTime(history->Row(row)(0) + 1e-9);
    QCOMPARE(panel.player()->currentRow(), row);
    const dynamics::SystemPose& pose = core.EvaluateRow(history->Row(row));
    const dynamics::ForceElementPose& t = pose.force_elements[1];
    const Eigen::MatrixXd line = tether.DisplayedLinePoints_N();
    QVERIFY(line.rows() >= 2);
    worst = std::max({worst, (line.row(0).transpose() - t.from.p_NF_N).norm(),
                      (line.row(line.rows() - 1).transpose() - t.to.p_NF_N).norm()});
    QCOMPARE(tether.dashed(), t.slack);
    QCOMPARE(line.rows() > 2, t.slack);  // dashes, or one solid segment
    (t.slack ? slack_rows : taut_rows)++;
    if (row == 0) first_B = t.to.p_NF_N;
    moved_B = std::max(moved_B, (view->pose().force_elements[1].to.p_NF_N - first_B).norm());
    for (const auto& [triad, X] : {std::pair{isolator.from_triad(), pose.force_elements[0].from},
                                   std::pair{isolator.to_triad(), pose.force_elements[0].to}}) {
      const Eigen::Matrix4d M = UserTransform(triad);
      const double scale = M.block<3, 1>(0, 0).norm();
      worst = std::max({worst, (M.topRightCorner<3, 1>() - X.p_NF_N).norm(),
                        (M.topLeftCorner<3, 3>() / scale - X.R_NF).norm()});
    }
  }
  QVERIFY2(worst < 1e-12, qPrintable(QString("force-element actors off by %1").arg(worst)));
  QVERIFY(slack_rows > 0 && taut_rows > 0);  // the tether goes taut and slack again
  QVERIFY2(moved_B > 1.0, qPrintable(QString("the probe moved %1 m").arg(moved_B)));
  QVERIFY(QString(view->scene().text_actor()->GetInput()).contains("tether: l = "));
  view->setForceElementsVisible(false);
  QVERIFY(!tether.line_actor()->GetVisibility() && !isolator.from_triad()->GetVisibility());
  QVERIFY(!QString(view->scene().text_actor()->GetInput()).contains("tether"));
  view->setForceElementsVisible(true);
  QVERIFY(tether.line_actor()->GetVisibility());

  // A plain spring is a coil from A to B, warm in tension, cool in compression.
  ForceElementActors spring(ForceElementLayout{"strut", false, false});
  dynamics::ForceElementPose strut;
  strut.from.p_NF_N = {0, 0, 1};
  strut.to.p_NF_N = {2, 0, 1};
  strut.tension = 5.0;
  spring.SetPose(strut, 3.0);
  const Eigen::MatrixXd coil = spring.DisplayedLinePoints_N();
  QVERIFY(coil.rows() > 20);
  QVERIFY((coil.row(0).transpose() - strut.from.p_NF_N).norm() < 1e-15);
  QVERIFY((coil.row(coil.rows() - 1).transpose() - strut.to.p_NF_N).norm() < 1e-15);
  QVERIFY(coil.col(0).minCoeff() >= 0.0 && coil.col(0).maxCoeff() <= 2.0);  // between A and B
  double warm[3], cool[3];
  spring.line_actor()->GetProperty()->GetColor(warm);
  strut.tension = -5.0;
  spring.SetPose(strut, 3.0);
  spring.line_actor()->GetProperty()->GetColor(cool);
  QVERIFY(warm[0] > warm[2] && cool[2] > cool[0]);
}

void View3dTest::cameraPresetsAndReducedResolution() {
  const Sample s = LoadSample("hub_appendage.yaml");
  QVERIFY(s.model);
  View3dPanel panel;
  panel.resize(800, 600);
  panel.show();
  QVERIFY(QTest::qWaitForWindowExposed(&panel));
  panel.setModel(s.model, s.spec);
  View3d* view = panel.view();
  const std::pair<CameraPreset, Eigen::Vector3d> presets[] = {
      {CameraPreset::kPlusX, {1, 0, 0}}, {CameraPreset::kMinusY, {0, -1, 0}},
      {CameraPreset::kPlusZ, {0, 0, 1}}, {CameraPreset::kIso, Eigen::Vector3d(-1, -1, -1).normalized()}};
  for (const auto& [preset, direction] : presets) {
    view->setCameraPreset(preset);
    double d[3];
    view->renderer()->GetActiveCamera()->GetDirectionOfProjection(d);
    QVERIFY((Eigen::Vector3d(d[0], d[1], d[2]) - direction).norm() < 1e-9);
  }
  // Follow the boom: the focal point sits at its origin.
  const int boom = BodyIndex(*s.model, "boom");
  view->setFollowBody(boom);
  double f[3];
  view->renderer()->GetActiveCamera()->GetFocalPoint(f);
  QVERIFY((Eigen::Vector3d(f[0], f[1], f[2]) - view->pose().bodies[boom].p_NF_N).norm() < 1e-9);
  view->setFollowBody(-1);

  const double full = view->devicePixelRatioF();
  view->setReducedPixelRatio(0.5);
  view->setAnimating(true);
  QCOMPARE(view->renderPixelRatio(), 0.5 * full);
  // The render buffer itself is smaller (not only the ratio recorded).
  QCOMPARE(view->vtkWidget()->renderWindow()->GetSize()[0], static_cast<int>(view->vtkWidget()->width() * 0.5 * full));
  // A screenshot while animating is still at full resolution.
  QCOMPARE(view->grabImage().width(), static_cast<int>(view->width() * full));
  view->setAnimating(false);
  QCOMPARE(view->renderPixelRatio(), full);
}

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  View3dTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "view3d_test.moc"
