#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "fdit/cli/number_checks.h"
#include "fdit/common/input_error.h"
#include "fdit/common/limits.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"
#include "fdit/robot/robot_checker.h"
#include "fdit/scene/scene_checkers.h"
#include "fdit/scene/scene_file.h"
#include "fdit/viz/arm3d/arm_figure.h"
#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/arm3d/query_figure.h"
#include "fdit/viz/arm3d/trace_configurations.h"
#include "fdit/viz/osmesa/offscreen_view.h"
#include "fdit/viz/render/option_text.h"
#include "fdit/viz/render3d/query_render.h"
#include "programs.h"

namespace fdit::cli {
namespace {

struct Render3dOptions {
  std::string trace;
  std::string scene;
  std::vector<std::string> config = {"start"};
  std::string path_file;
  std::optional<std::size_t> solution;  // none: the last
  std::optional<double> along;
  std::string camera = "oblique";
  std::string frame;  // default: scene, or query with --query / --pick
  std::string size = "1024x768";
  int supersample = 2;
  std::string ghosts;  // a number (--config path) or charges|invalid|none (a query)
  bool no_highlight = false;
  bool no_grid = false;
  bool no_world = false;
  bool no_caption = false;
  // A query step (fdit render's options of the same names).
  std::optional<std::uint64_t> query;
  std::optional<std::size_t> step;
  std::string pick;
  bool row = false;
  bool all_steps = false;
  std::vector<std::string> steps;
  bool no_samples = false;
  std::string out;

  bool queryMode() const { return query.has_value() || !pick.empty(); }
  std::string frameOr(const char* fallback) const { return frame.empty() ? fallback : frame; }
};

int pathGhosts(const Render3dOptions& o) {
  if (o.ghosts.empty()) return 20;
  std::size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(o.ghosts, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != o.ghosts.size() || n < 2 || n > 200) {
    throw UsageError("--ghosts " + quotedInput(o.ghosts) +
                     ": with --config path, a number of copies from 2 to 200 (charges, invalid "
                     "and none are for --query)");
  }
  return n;
}

// A path as `fdit plan --path` writes it: one waypoint a line, joint values apart by spaces,
// each a finite decimal number (value_text's rule, as --set reads numbers). The file is read
// like every other a user names: a regular file within FDIT_MAX_INPUT_BYTES.
std::vector<viz::Configuration> readPathFile(const std::string& file, std::size_t dimension) {
  std::istringstream in(readBoundedFile(file, "the path file"));
  std::vector<viz::Configuration> path;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream values(line);
    viz::Configuration q;
    std::string word;
    while (values >> word) {
      try {
        q.push_back(readReal("a joint value", word, RealRange::finite()));
      } catch (const std::invalid_argument&) {
        throw InputError({file, number, 0}, "expected finite numbers, got " + quotedInput(word));
      }
    }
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
    try {
      q.push_back(readReal("q", item, RealRange::finite()));
    } catch (const std::invalid_argument&) {
      throw UsageError("--config joints=...: " + quotedInput(item) + " is not a finite number");
    }
  }
  if (q.size() != dimension) {
    throw UsageError("--config joints=... needs " + std::to_string(dimension) + " values, got " +
                     std::to_string(q.size()));
  }
  return q;
}

// What the configurations are drawn from: a scene file (with a --path file for paths) or a
// trace, which embeds its scene and records its samples and solutions.
struct Inputs {
  scene::Scene scene;
  std::optional<viz::TraceConfigurations> trace;
  std::vector<viz::Configuration> path_file;
};

Inputs loadInputs(const Render3dOptions& o) {
  if (o.trace.empty() == o.scene.empty()) {
    throw UsageError("render3d draws either a TRACE or a --scene FILE: give exactly one");
  }
  Inputs in;
  if (!o.trace.empty()) {
    if (!o.path_file.empty()) {
      throw UsageError("--path is for --scene; a trace draws its own solution (--solution N)");
    }
    in.trace.emplace(o.trace);
    in.scene = in.trace->scene();
    return in;
  }
  if (o.solution) throw UsageError("--solution N picks a trace's solution; give a TRACE");
  in.scene = scene::loadSceneFile(o.scene);
  if (!in.scene.robot) {
    throw UsageError(o.scene + " has no robot section; render3d draws robot scenes");
  }
  if (!o.path_file.empty()) in.path_file = readPathFile(o.path_file, in.scene.dimension);
  return in;
}

// The solution's path (a trace) or the --path file's; what transition and path draw.
std::vector<viz::Configuration> pathOf(const Render3dOptions& o, const Inputs& in,
                                       std::vector<std::string>& notes) {
  if (in.trace) {
    viz::TraceSolution s = in.trace->solution(o.solution.value_or(0));
    std::ostringstream note;
    note << "solution " << s.number << " of " << s.of << ": cost " << s.cost << ", found at "
         << s.wall_time << " s in batch " << s.batch << ", " << s.path.size() << " waypoints";
    notes.push_back(note.str());
    return std::move(s.path);
  }
  if (in.path_file.empty()) {
    throw UsageError("--config " + o.config[0] + " needs --path FILE (or a TRACE to draw from)");
  }
  return in.path_file;
}

trace::SampleId parseSampleId(const Render3dOptions& o) {
  if (o.config.size() != 2)
    throw UsageError("--config sample needs a sample id: --config sample N");
  const std::string& text = o.config[1];
  std::size_t used = 0;
  unsigned long long id = 0;
  try {
    id = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || text[0] == '-' || id >= trace::kNoSample) {
    throw UsageError("--config sample " + text + ": expected a sample id (0, 1, 2, ...)");
  }
  return static_cast<trace::SampleId>(id);
}

// Option combinations that make no sense, refused before any file is read.
void checkOptions(const Render3dOptions& o) {
  const std::string& what = o.config[0];
  if (o.config.size() > 1 && what != "sample") {
    throw UsageError("--config " + what + " takes no value, but '" + o.config[1] +
                     "' followed it (name the TRACE before the options)");
  }
  if (o.along && what != "transition") throw UsageError("--along is for --config transition");
  if (o.along && !(*o.along >= 0 && *o.along <= 1)) {
    std::ostringstream text;
    text << "--along " << *o.along
         << ": expected a fraction of the path from 0 (start) to 1 (goal)";
    throw UsageError(text.str());
  }
  if (o.solution && what != "transition" && what != "path") {
    throw UsageError("--solution is for --config transition or path");
  }
  if (o.solution && *o.solution == 0) {
    throw UsageError("--solution 0: solutions are numbered from 1 (the first found)");
  }
  const std::string frame = o.frameOr("scene");
  if (frame != "scene" && frame != "robot" && frame != "slot") {
    throw UsageError("--frame '" + frame + "': expected scene, robot or slot");
  }
}

// The box the camera presets frame. Around the robot, a margin keeps what it reaches for in
// view (the containers beside the slot, the pallet under the pick).
Eigen::AlignedBox3d framedBox(const Render3dOptions& o, const viz::ArmFigure& figure) {
  constexpr double kRobotMargin = 0.2;  // metres
  // Around the placed container, enough of its neighbours to see the gaps on either side.
  constexpr double kSlotMargin = 0.06;
  const std::string frame = o.frameOr("scene");
  if (frame == "scene") return figure.focus;
  if (frame == "slot") {
    if (figure.slot_focus.isEmpty()) {
      throw UsageError("--frame slot frames the carried box at the goal; this scene carries none");
    }
    Eigen::AlignedBox3d box = figure.slot_focus;
    box.min() -= Eigen::Vector3d::Constant(kSlotMargin);
    box.max() += Eigen::Vector3d::Constant(kSlotMargin);
    return box;
  }
  Eigen::AlignedBox3d box = figure.robot_focus;
  box.min() -= Eigen::Vector3d::Constant(kRobotMargin);
  box.max() += Eigen::Vector3d::Constant(kRobotMargin);
  return box;
}

// What to draw. Configurations come from the scene (start, goal), the command line (joints=),
// a path file or a trace (its solution's path, its samples); this is the one place that
// decides.
viz::ArmFigureSpec figureContent(const Render3dOptions& o, const Inputs& in,
                                 std::vector<std::string>& notes) {
  const std::string& what = o.config[0];
  viz::ArmFigureSpec spec;
  spec.ghosts = pathGhosts(o);
  spec.highlight_collisions = !o.no_highlight;
  spec.ground_grid = !o.no_grid;
  spec.world = !o.no_world;
  const scene::Scene& scene = in.scene;
  if (what == "start") {
    spec.solid = {scene.start};
  } else if (what == "goal") {
    spec.solid = {scene.goal};
  } else if (what == "transition") {
    const double along = o.along.value_or(0.5);
    spec.solid = {viz::configurationAlong(pathOf(o, in, notes), along)};
    notes.push_back("transition: " + std::to_string(static_cast<int>(along * 100 + 0.5)) +
                    " % along the path by joint-space length");
  } else if (what == "path") {
    spec.path = pathOf(o, in, notes);
    spec.solid = {spec.path.back()};
  } else if (what == "sample") {
    const trace::SampleId id = parseSampleId(o);
    if (!in.trace) throw UsageError("--config sample N draws a trace's sample; give a TRACE");
    const viz::TraceSample s = in.trace->sample(id);
    spec.solid = {s.q};
    notes.push_back("sample " + std::to_string(s.id) + " (added in batch " +
                    std::to_string(s.batch) +
                    "): " + (s.valid ? "valid" : "invalid (in collision)"));
  } else if (what.rfind("joints=", 0) == 0) {
    spec.solid = {parseJoints(what.substr(7), scene.dimension)};
  } else {
    throw UsageError("--config '" + what +
                     "': expected start, goal, transition, path, sample N or joints=q0,q1,...");
  }
  return spec;
}

// The caption's first line: what the picture is of.
std::string whatIsDrawn(const Render3dOptions& o, const Inputs& in) {
  const std::string& what = o.config[0];
  std::string line = in.scene.name + " \u00B7 ";
  if (what == "start" || what == "goal") return line + what + " configuration";
  if (what == "transition") return line + "a configuration along the solution";
  if (what == "path") return line + "the solution path (ghosts and end-effector trail)";
  if (what == "sample") return line + "a sample of the run";
  return line + "the configuration given";
}

void runQuery3d(const Render3dOptions& o) {
  if (o.trace.empty()) throw UsageError("--query and --pick draw a trace's query; give a TRACE");
  if (!o.scene.empty() || !o.path_file.empty() || o.solution || o.along ||
      o.config != std::vector<std::string>{"start"}) {
    throw UsageError(
        "--query and --pick draw a query step; --config, --solution, --along, "
        "--scene and --path are for configurations");
  }
  if (o.query && !o.pick.empty()) throw UsageError("give --query N or --pick RULE, not both");
  viz::Query3dRequest r;
  r.moment.trace = o.trace;
  r.moment.out = o.out;
  r.moment.moment = viz::Moment::Kind::kQuery;
  r.moment.query = o.query;
  if (!o.pick.empty()) {
    try {
      r.moment.pick = viz::parsePickRule(o.pick);
    } catch (const std::invalid_argument&) {
      throw UsageError("--pick " + quotedInput(o.pick) + ": expected " + viz::pickRuleNames());
    }
  }
  r.moment.step = o.step;
  r.moment.row = o.row;
  r.moment.all_steps = o.all_steps;
  for (const std::string& list : o.steps) {
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) r.step_names.push_back(item);
  }
  if (viz::imageFormatOf(o.out) != viz::ImageFormat::kPng) {
    throw UsageError("--out " + o.out + ": render3d writes PNG");
  }
  if (!o.ghosts.empty()) {
    try {
      r.view.ghosts = viz::parseChargeGhosts(o.ghosts);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--ghosts " + quotedInput(o.ghosts) + " with a query: " + e.what());
    }
  }
  r.view.samples = !o.no_samples;
  r.view.world = !o.no_world;
  r.view.ground_grid = !o.no_grid;
  r.camera = o.camera;
  r.frame = o.frameOr("query");
  r.caption = !o.no_caption;
  try {
    r.size = viz::parseViewSize(o.size);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--size " + quotedInput(o.size) + ": " + e.what());
  }
  r.size.supersample = o.supersample;
  const viz::Query3dResult result = viz::renderQuery3d(r);
  for (const std::string& w : result.warnings) std::cerr << "fdit: warning: " << w << "\n";
  std::cout << "query " << result.query << ", steps";
  for (std::size_t s : result.steps) std::cout << " " << s;
  std::cout << "\n";
  for (const std::string& f : result.files) {
    std::cout << "wrote " << f << " (" << r.size.width << "x" << r.size.height << ", supersampling "
              << r.size.supersample << ")\n";
  }
  std::cout << "drawn in " << static_cast<long>(result.render_ms) << " ms\n";
}

void runRender3d(const Render3dOptions& o) {
  if (o.queryMode()) return runQuery3d(o);
  if (o.step || o.row || o.all_steps || !o.steps.empty() || o.no_samples) {
    throw UsageError(
        "--step, --steps, --row, --all-steps and --no-samples belong to a query: "
        "give --query N or --pick RULE");
  }
  checkOptions(o);
  viz::ViewSize size;
  try {
    size = viz::parseViewSize(o.size);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--size " + quotedInput(o.size) + ": " + e.what());
  }
  size.supersample = o.supersample;
  if (o.out.size() < 4 || o.out.compare(o.out.size() - 4, 4, ".png") != 0) {
    throw UsageError("--out " + o.out + ": render3d writes PNG images, so the name ends in .png");
  }
  try {
    viz::checkViewBudget(size);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--size " + o.size + " with --supersample " + std::to_string(o.supersample) +
                     ": " + e.what());
  }
  const Inputs in = loadInputs(o);
  std::vector<NamedFile> inputs{{"the input trace", o.trace}, {"the --path file", o.path_file}};
  for (std::size_t i = 0; i < in.scene.files.size(); ++i) {
    inputs.push_back({i == 0 ? "the --scene file" : "the URDF the scene reads", in.scene.files[i]});
  }
  refuseOutputsOverInputs({{"--out", o.out}}, inputs);
  if (in.trace) {
    for (const std::string& w : in.trace->warnings()) std::cerr << "fdit: warning: " << w << "\n";
  }
  std::vector<std::string> notes;
  const viz::ArmFigureSpec spec = figureContent(o, in, notes);
  const auto t0 = std::chrono::steady_clock::now();
  const viz::ArmFigure figure = viz::buildArmFigure(in.scene, spec);
  // --camera slot frames the slot whatever --frame says; --frame slot with another camera
  // looks through the same narrow lens.
  Render3dOptions framing = o;
  if (o.camera == "slot") framing.frame = "slot";
  viz::Camera camera = viz::cameraFromSpec(o.camera, framedBox(framing, figure),
                                           static_cast<double>(size.width) / size.height);
  if (o.frameOr("scene") == "slot" && o.camera != "slot") camera = viz::narrowed(camera, 10);
  // Every 3D image says what it shows, as the 2D figures do, unless asked not to.
  std::vector<std::string> caption;
  if (!o.no_caption) {
    caption.push_back(whatIsDrawn(o, in));
    caption.insert(caption.end(), notes.begin(), notes.end());
  }
  const viz::PageSize page{static_cast<double>(size.width), static_cast<double>(size.height)};
  viz::Rect block;
  try {
    block = viz::captionedPictureBlock(page, caption.size());
  } catch (const std::invalid_argument& e) {
    throw UsageError("--size " + quotedInput(o.size) + ": " + e.what());
  }
  viz::ViewSize picture = size;
  picture.width = static_cast<int>(block.width);
  picture.height = static_cast<int>(block.height);
  if (picture.height != size.height) {
    camera = viz::cameraFromSpec(o.camera, framedBox(framing, figure),
                                 static_cast<double>(picture.width) / picture.height);
    if (o.frameOr("scene") == "slot" && o.camera != "slot") camera = viz::narrowed(camera, 10);
  }
  viz::OffscreenView view;
  const viz::RgbImage drawn = view.render(figure.drawing, camera, picture);
  viz::writePng(caption.empty() ? drawn : viz::composeCaptioned(page, drawn, caption), o.out);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string& n : notes) std::cout << n << "\n";
  const auto checker = scene::makeRobotChecker(in.scene);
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
  CLI::App* cmd = addCommand(app, "render3d");
  cmd->add_option("trace", o->trace,
                  "Trace of a run on a robot scene; its embedded scene is drawn (or give --scene)");
  cmd->add_option("--scene", o->scene,
                  "Robot scene file instead of a trace (scenes/darko-shelf.yaml)");
  cmd->add_option("--config", o->config,
                  "What to draw: start, goal, transition (a configuration partway along the "
                  "path, --along), path (ghosts and end-effector trail along it), sample N (a "
                  "trace's sample; colliding bodies red) or joints=q0,q1,...")
      ->expected(1, 2)
      ->capture_default_str();
  cmd->add_option("--solution", o->solution,
                  "Which of the trace's solutions gives the path: 1 the first, ... (default: "
                  "the last)")
      ->check(cli::wholeNumber(0, std::numeric_limits<std::uint32_t>::max()));  // 0: checkOptions
  // --along is checked in checkOptions, which also refuses NaN.
  cmd->add_option("--along", o->along,
                  "Where the transition lies along the path by joint-space length, 0 (start) "
                  "to 1 (goal); default 0.5");
  cmd->add_option("--path", o->path_file, "With --scene: a path file as `fdit plan --path` writes");
  cmd->add_option("--camera", o->camera,
                  "front, side, top, oblique, slot (the carried box at the goal seen from behind "
                  "the shelf, close enough to see its clearance), orbit:AZ,EL[,DIST] (degrees, "
                  "metres) or look:EX,EY,EZ,TX,TY,TZ")
      ->capture_default_str();
  cmd->add_option("--frame", o->frame,
                  "What the camera presets frame: scene (all but the floor; the default), robot "
                  "(the robot, its ghosts and trail, and 0.2 m around them), slot (the carried "
                  "box at the goal and 6 cm around it, through a narrow lens) or, with a query, "
                  "query (its tool point, charges and search area; the default there)");
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--supersample", o->supersample, "Anti-aliasing: render N times larger, average")
      ->check(cli::wholeNumber(1, 8))
      ->capture_default_str();
  cmd->add_option("--ghosts", o->ghosts,
                  "--config path: translucent copies along the path (2..200, default 20); a "
                  "query: ghost robots for its charges (charges), the invalid ones only, their "
                  "colliding bodies red (invalid), or none (the default)");
  cmd->add_option("--query", o->query,
                  "Draw neighbour query N (as `fdit trace query`) in 3D: the vertex as the "
                  "robot, its charges, force and search area at their tool points")
      ->check(cli::wholeNumber(0, std::numeric_limits<std::int64_t>::max()));
  cmd->add_option("--step", o->step, "With --query: the refinement step (default: the chosen one)")
      ->check(cli::wholeNumber(0, std::numeric_limits<std::uint32_t>::max()));
  cmd->add_option("--pick", o->pick,
                  "Find the query by a rule instead of --query: " + viz::pickRuleNames());
  cmd->add_flag("--row", o->row,
                "The query's steps side by side in one PNG over one legend (the paper's Fig. 3 "
                "layout; --size is each panel's)");
  cmd->add_flag("--all-steps", o->all_steps, "One PNG a step: FILE-stepS.png");
  cmd->add_option("--steps", o->steps,
                  "With --row or --all-steps: which steps, e.g. 0,3,8 or ball,middle,chosen")
      ->delimiter(',');
  cmd->add_flag("--no-samples", o->no_samples, "A query without the moment's other samples");
  cmd->add_flag("--no-caption", o->no_caption,
                "No caption (nor, for a query, legend and bars): the picture fills the image");
  cmd->add_flag("--no-highlight", o->no_highlight, "Do not draw colliding bodies red");
  cmd->add_flag("--no-grid", o->no_grid, "Leave out the ground grid");
  cmd->add_flag("--no-world", o->no_world, "Leave out the scene's boxes: the robot alone");
  cmd->add_option("--out", o->out, "PNG file to write")->required();
  cmd->callback([o] { runRender3d(*o); });
}

}  // namespace fdit::cli
