#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arm3d/arm_figure.h"
#include "arm3d/camera.h"
#include "arm3d/offscreen_view.h"
#include "cli/commands.h"
#include "common/input_error.h"
#include "common/usage_error.h"
#include "robot/robot_checker.h"
#include "scene/scene_file.h"

namespace fdit::cli {
namespace {

struct Render3dOptions {
  std::string scene;
  std::string config = "start";
  std::string path_file;
  std::string camera = "oblique";
  std::string size = "1024x768";
  int supersample = 2;
  int ghosts = 20;
  bool no_highlight = false;
  bool no_grid = false;
  std::string out;
};

// A path as `fdit plan --path` writes it: one waypoint a line, joint values apart by spaces.
std::vector<viz::Configuration> readPathFile(const std::string& file, std::size_t dimension) {
  std::ifstream in(file);
  if (!in)
    throw InputError({file, 0, 0}, std::string("cannot read the path: ") + std::strerror(errno));
  std::vector<viz::Configuration> path;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream values(line);
    viz::Configuration q;
    double v = 0;
    while (values >> v) q.push_back(v);
    if (!values.eof()) throw InputError({file, number, 0}, "expected numbers, got '" + line + "'");
    if (q.empty()) continue;
    if (q.size() != dimension) {
      throw InputError({file, number, 0}, "expected " + std::to_string(dimension) +
                                              " joint values, got " + std::to_string(q.size()));
    }
    path.push_back(std::move(q));
  }
  if (path.empty()) throw InputError({file, 0, 0}, "the path has no waypoints");
  return path;
}

viz::Configuration parseJoints(const std::string& list, std::size_t dimension) {
  viz::Configuration q;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    try {
      q.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw UsageError("--config joints=...: '" + item + "' is not a number");
    }
  }
  if (q.size() != dimension) {
    throw UsageError("--config joints=... needs " + std::to_string(dimension) + " values, got " +
                     std::to_string(q.size()));
  }
  return q;
}

// What to draw. Configurations come from the scene (start, goal), the command line (joints=)
// or a path file; this is the one place that decides, so another source (a trace) slots in here.
viz::ArmFigureSpec figureContent(const Render3dOptions& o, const Scene& scene) {
  viz::ArmFigureSpec spec;
  spec.ghosts = o.ghosts;
  spec.highlight_collisions = !o.no_highlight;
  spec.ground_grid = !o.no_grid;
  std::vector<viz::Configuration> path;
  if (!o.path_file.empty()) path = readPathFile(o.path_file, scene.dimension);
  auto needPath = [&] {
    if (path.empty()) throw UsageError("--config " + o.config + " needs --path FILE");
  };
  if (o.config == "start") {
    spec.solid = {scene.start};
  } else if (o.config == "goal") {
    spec.solid = {scene.goal};
  } else if (o.config == "transition") {
    needPath();
    spec.solid = {viz::evenlySpaced(path, 3)[1]};  // halfway along the path
  } else if (o.config == "path") {
    needPath();
    spec.path = path;
    spec.solid = {path.back()};
  } else if (o.config.rfind("joints=", 0) == 0) {
    spec.solid = {parseJoints(o.config.substr(7), scene.dimension)};
  } else {
    throw UsageError("--config '" + o.config +
                     "': expected start, goal, transition, path or joints=q0,q1,...");
  }
  return spec;
}

viz::ViewSize parseSize(const std::string& text, int supersample) {
  viz::ViewSize size;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> size.width >> x >> size.height) || x != 'x' || !in.eof() || size.width < 16 ||
      size.height < 16 || size.width > 8192 || size.height > 8192) {
    throw UsageError("--size '" + text + "': expected WIDTHxHEIGHT, each 16..8192");
  }
  size.supersample = supersample;
  return size;
}

void runRender3d(const Render3dOptions& o) {
  const viz::ViewSize size = parseSize(o.size, o.supersample);
  const Scene scene = loadSceneFile(o.scene);
  if (!scene.robot) {
    throw UsageError(o.scene + " has no robot section; render3d draws robot scenes");
  }
  const viz::ArmFigureSpec spec = figureContent(o, scene);
  const auto t0 = std::chrono::steady_clock::now();
  const viz::ArmFigure figure = viz::buildArmFigure(scene, spec);
  const viz::Camera camera =
      viz::cameraFromSpec(o.camera, figure.focus, static_cast<double>(size.width) / size.height);
  viz::OffscreenView view;
  const viz::RgbImage image = view.render(figure.drawing, camera, size);
  viz::writePng(image, o.out);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const robot::RobotChecker checker(scene);
  for (const auto& q : spec.solid) {
    if (!checker.withinBounds(q.data()))
      std::cout << "note: the configuration is outside the joint bounds\n";
  }
  if (!figure.contacts.empty()) {
    std::cout << "in collision, drawn red:"
              << robot::describeContacts(checker, spec.solid[0].data()) << "\n";
  }
  std::cout << "wrote " << o.out << " (" << size.width << "x" << size.height << ", supersampling "
            << size.supersample << ", " << static_cast<long>(ms) << " ms)\n";
}

}  // namespace

void addRender3dCommand(CLI::App& app) {
  auto o = std::make_shared<Render3dOptions>();
  CLI::App* cmd =
      app.add_subcommand("render3d", "Draw a robot scene in 3D, offscreen (OSMesa), to PNG");
  cmd->add_option("--scene", o->scene, "Robot scene file (scenes/darko-shelf.yaml)")->required();
  cmd->add_option("--config", o->config,
                  "What to draw: start, goal, transition (halfway along --path), path (ghosts "
                  "and end-effector trail along --path) or joints=q0,q1,...")
      ->capture_default_str();
  cmd->add_option("--path", o->path_file, "Path file as written by `fdit plan --path`");
  cmd->add_option("--camera", o->camera,
                  "front, side, top, oblique, orbit:AZ,EL[,DIST] (degrees, metres) or "
                  "look:EX,EY,EZ,TX,TY,TZ")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--supersample", o->supersample, "Anti-aliasing: render N times larger, average")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--ghosts", o->ghosts, "Translucent copies along the path (--config path)")
      ->check(CLI::Range(2, 200))
      ->capture_default_str();
  cmd->add_flag("--no-highlight", o->no_highlight, "Do not draw colliding bodies red");
  cmd->add_flag("--no-grid", o->no_grid, "Leave out the ground grid");
  cmd->add_option("--out", o->out, "PNG file to write")->required();
  cmd->callback([o] { runRender3d(*o); });
}

}  // namespace fdit::cli
