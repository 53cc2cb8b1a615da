// The robot scene's costs, measured in one run: FCL collision checks per second on the DARKO
// shelf scene, and the offscreen 3D view's frame and path-image times.
//   fdit_bench_robot [scenes/darko-shelf.yaml]     (run from the repository root)

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "fdit/common/rng.h"
#include "fdit/robot/motion_bound.h"
#include "fdit/robot/robot_checker.h"
#include "fdit/scene/scene_checkers.h"
#include "fdit/scene/scene_file.h"
#include "fdit/viz/arm3d/arm_figure.h"
#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/osmesa/offscreen_view.h"

namespace {

using Clock = std::chrono::steady_clock;
using fdit::viz::Configuration;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct CheckRate {
  double per_second_wall = 0, per_second_cpu = 0, valid = 0;
};

// Times `isValid` over the given states (wall and process CPU time: the machine is shared).
CheckRate time(const fdit::robot::RobotChecker& checker, const std::vector<Configuration>& states) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  int valid = 0;
  for (const auto& q : states) valid += checker.isValid(q.data()) ? 1 : 0;
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double wall = msSince(t0) / 1000;
  return {states.size() / wall, states.size() / cpu, static_cast<double>(valid) / states.size()};
}

void report(const char* what, const CheckRate& r) {
  std::printf("  %-44s %9.0f /s wall  %9.0f /s cpu  (%.2f us cpu each, %4.1f %% valid)\n", what,
              r.per_second_wall, r.per_second_cpu, 1e6 / r.per_second_cpu, 100 * r.valid);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "scenes/darko-shelf.yaml";
  const fdit::scene::Scene scene = fdit::scene::loadSceneFile(file);
  const auto checker = fdit::scene::makeRobotChecker(scene);
  const std::size_t n = scene.dimension;
  fdit::StableRng rng(2024);

  std::printf("%s: %zu joints, %zu world boxes, resolution %.4g (at most %.2f mm a step)\n",
              file.c_str(), n, scene.robot->world.size(), scene.resolution,
              1000 * scene.resolution * fdit::robot::motionBound(*scene.robot).points_per_step);
  std::printf("collision checks (RobotChecker::isValid: bounds, forward kinematics, FCL)\n");
  const int count = 200000;
  std::vector<Configuration> uniform(count, Configuration(n));
  for (auto& q : uniform) {
    for (std::size_t a = 0; a < n; ++a) q[a] = rng.uniform(scene.lower[a], scene.upper[a]);
  }
  const CheckRate u = time(checker, uniform);
  report("uniform in the joint limits", u);
  // What a planner's motion checks look like: states a resolution apart along segments.
  std::vector<Configuration> along;
  while (along.size() < static_cast<std::size_t>(count)) {
    const Configuration& a = uniform[along.size() % 997];
    const Configuration& b = uniform[(along.size() * 7 + 13) % 1009];
    double d = 0;
    for (std::size_t i = 0; i < n; ++i) d += (b[i] - a[i]) * (b[i] - a[i]);
    const int steps = std::min(2000, static_cast<int>(std::sqrt(d) / scene.resolution));
    for (int k = 0; k < steps && along.size() < static_cast<std::size_t>(count); ++k) {
      Configuration q(n);
      for (std::size_t i = 0; i < n; ++i) q[i] = a[i] + (b[i] - a[i]) * k / steps;
      along.push_back(q);
    }
  }
  const CheckRate m = time(checker, along);
  report("consecutive states along motions", m);
  std::vector<Configuration> near(count, Configuration(n));
  for (auto& q : near) {
    for (std::size_t a = 0; a < n; ++a) q[a] = scene.goal[a] + rng.uniform(-0.05, 0.05);
  }
  const CheckRate g = time(checker, near);
  report("within 0.05 rad of the goal (in the slot)", g);

  std::printf("offscreen 3D view (OSMesa, llvmpipe), oblique camera\n");
  fdit::viz::OffscreenView view;
  fdit::viz::ArmFigureSpec one;
  one.solid = {scene.goal};
  auto t0 = Clock::now();
  const fdit::viz::ArmFigure figure = fdit::viz::buildArmFigure(scene, one);
  const double build_ms = msSince(t0);
  const auto camera = fdit::viz::cameraFromSpec("oblique", figure.focus, 1024.0 / 768);
  t0 = Clock::now();
  view.render(figure.drawing, camera, {1024, 768, 2});
  const double first_ms = msSince(t0);
  for (const int s : {1, 2, 3}) {
    const int frames = 5;
    t0 = Clock::now();
    fdit::viz::RgbImage image;
    for (int i = 0; i < frames; ++i) image = view.render(figure.drawing, camera, {1024, 768, s});
    const double frame_ms = msSince(t0) / frames;
    t0 = Clock::now();
    fdit::viz::writePng(image, "/tmp/fdit-bench-robot.png");
    const double png_ms = msSince(t0);
    std::printf(
        "  1024x768, supersampling %d: %6.1f ms a frame (+ %.1f ms PNG) = %.2f of the "
        "200 ms goal\n",
        s, frame_ms, png_ms, (frame_ms + png_ms) / 200);
  }
  std::printf("  first frame, with GL context and shader compilation: %.1f ms; draw list %.2f ms\n",
              first_ms, build_ms);

  // A 20-ghost path image: start, a state in front of the shelf, goal.
  fdit::viz::ArmFigureSpec path;
  const Configuration free = {0.0,       0.125546,  -0.565639, -0.087192,
                              -2.097644, -0.046721, 1.533766,  -0.735248};
  path.path = {scene.start, free, scene.goal};
  path.solid = {scene.goal};
  path.ghosts = 20;
  t0 = Clock::now();
  const fdit::viz::ArmFigure ghosts = fdit::viz::buildArmFigure(scene, path);
  const double ghost_build_ms = msSince(t0);
  t0 = Clock::now();
  const auto image = view.render(ghosts.drawing, camera, {1024, 768, 2});
  const double ghost_ms = msSince(t0);
  t0 = Clock::now();
  fdit::viz::writePng(image, "/tmp/fdit-bench-robot.png");
  const double ghost_png_ms = msSince(t0);
  std::printf(
      "  20-ghost path image, 1024x768, supersampling 2: draw list %.1f ms (%zu items), "
      "frame %.1f ms, PNG %.1f ms: %.1f ms in all\n",
      ghost_build_ms, ghosts.drawing.items.size(), ghost_ms, ghost_png_ms,
      ghost_build_ms + ghost_ms + ghost_png_ms);
  std::remove("/tmp/fdit-bench-robot.png");
  return 0;
}
