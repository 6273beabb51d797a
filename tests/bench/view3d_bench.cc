// Frames per second of the 3-D view (widgets/view3d) on a 5000-node, 10-mode FE plate (100 x 50
// nodes, 9702 shell triangles) on a rigid hub, at 640x400 and 1280x800, paused (full resolution)
// and playing (reduced device-pixel ratio). One frame = the pose mapped onto the actors (5000
// nodes, body matrices), the render, the widget repaint and glFinish. The pose itself (nodes =
// r0 + Phi xi) is made outside the timed region: it stands for PoseEvaluator, benchmarked in
// flexdyn_bench. Not pass/fail. Run under xvfb-run (Mesa llvmpipe):
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/tests/flexdyn_view3d_bench
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <QApplication>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vtkRenderWindow.h>

#include "widgets/view3d/view3d.h"

namespace flexdyn::view3d {
namespace {

constexpr int kNx = 100, kNy = 50, kModes = 10;

struct PlateScene {
  SceneLayout layout;
  Eigen::MatrixXd r0_B;   ///< (5000 x 3)
  Eigen::MatrixXd phi;    ///< (15000 x 10) translation mode shapes, x y z per node
};

PlateScene MakePlate() {
  PlateScene scene;
  BodyLayout hub;
  hub.name = "hub";
  GeometrySpec box;
  box.size = {1.0, 1.0, 1.0};
  hub.shapes.push_back(box);
  BodyLayout plate;
  plate.name = "plate";
  plate.has_fe_mesh = true;
  const double lx = 6.0, ly = 3.0;
  scene.r0_B.resize(kNx * kNy, 3);
  for (int j = 0; j < kNy; ++j)
    for (int i = 0; i < kNx; ++i) scene.r0_B.row(j * kNx + i) << 0.5 + lx * i / (kNx - 1), ly * (j / (kNy - 1.0) - 0.5), 0.0;
  for (int j = 0; j + 1 < kNy; ++j)
    for (int i = 0; i + 1 < kNx; ++i) {
      const int a = j * kNx + i;
      plate.fe_mesh.triangles.push_back({a, a + 1, a + kNx + 1});
      plate.fe_mesh.triangles.push_back({a, a + kNx + 1, a + kNx});
    }
  plate.fe_mesh.nodes_B = scene.r0_B;
  // Plate-like bending modes: out-of-plane sin(k pi x / 2 lx) cos(m pi y / ly).
  scene.phi = Eigen::MatrixXd::Zero(3 * kNx * kNy, kModes);
  for (int k = 0; k < kModes; ++k)
    for (int n = 0; n < kNx * kNy; ++n) {
      const double x = scene.r0_B(n, 0) - 0.5, y = scene.r0_B(n, 1);
      scene.phi(3 * n + 2, k) = 0.05 * std::sin((k / 2 + 1) * M_PI * x / (2 * lx)) * std::cos((k % 2) * M_PI * y / ly);
    }
  scene.layout.bodies = {hub, plate};
  return scene;
}

/// A tumbling hub with the plate on it, modes ringing: what PoseEvaluator would give at t.
dynamics::SystemPose MakePose(const PlateScene& scene, double t) {
  dynamics::SystemPose pose;
  pose.t = t;
  const Eigen::Matrix3d R_NB = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  pose.bodies = {{R_NB, Eigen::Vector3d::Zero()}, {R_NB, Eigen::Vector3d::Zero()}};
  Eigen::VectorXd xi(kModes);
  for (int k = 0; k < kModes; ++k) xi(k) = std::sin((1.0 + 0.7 * k) * t);
  const Eigen::VectorXd u = scene.phi * xi;
  pose.fe_nodes_B = {Eigen::MatrixXd(), scene.r0_B + Eigen::Map<const Eigen::MatrixXd>(u.data(), 3, kNx * kNy).transpose()};
  pose.xi = {Eigen::VectorXd(), xi};
  pose.H_N = Eigen::Vector3d(1.0, 2.0, 10.0);
  return pose;
}

// Args: width, height, playing (0: paused, full resolution; 1: reduced pixel ratio 0.5),
// repaint (1: include the widget's repaint to the window, as on screen; 0: VTK render only).
void BM_View3dFrame(benchmark::State& state) {
  static const PlateScene scene = MakePlate();
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const bool playing = state.range(2) != 0;
  const bool repaint = state.range(3) != 0;
  View3d view;
  view.resize(width, height);
  view.show();
  QApplication::processEvents();
  view.setScene(scene.layout);
  view.setAnimating(playing);
  view.setFrameTimeStep(playing ? 1.0 / 30.0 : 0.0);
  // The poses of 64 frames, made before timing.
  std::vector<dynamics::SystemPose> poses;
  for (int k = 0; k < 64; ++k) poses.push_back(MakePose(scene, k / 30.0));
  view.showPose(poses[0]);
  QApplication::processEvents();
  size_t k = 0;
  if (std::getenv("FLEXDYN_BENCH_DEBUG")) {
    const int* size = view.vtkWidget()->renderWindow()->GetSize();
    std::fprintf(stderr, "render window %d x %d (dpr %.2f)\n", size[0], size[1], view.renderPixelRatio());
  }
  for (auto _ : state) {
    view.showPose(poses[k++ % poses.size()]);
    if (repaint) QApplication::processEvents();  // the widget's repaint (blit to the window)
    view.vtkWidget()->renderWindow()->WaitForCompletion();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["render_px"] = benchmark::Counter(width * height * std::pow(view.renderPixelRatio(), 2));
}
BENCHMARK(BM_View3dFrame)
    ->ArgNames({"w", "h", "playing", "repaint"})
    ->Args({640, 400, 0, 1})
    ->Args({640, 400, 1, 1})
    ->Args({1280, 800, 0, 1})
    ->Args({1280, 800, 1, 1})
    ->Args({1280, 800, 0, 0})
    ->Args({1280, 800, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

}  // namespace
}  // namespace flexdyn::view3d

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
