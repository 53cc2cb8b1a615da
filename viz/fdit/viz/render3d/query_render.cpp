#include "fdit/viz/render3d/query_render.h"

#include <chrono>

#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/arm3d/query_figure.h"
#include "fdit/viz/replay/trace_frames.h"

namespace fdit::viz {
namespace {

Eigen::AlignedBox3d withMargin(Eigen::AlignedBox3d box) {
  const double margin = 0.2;  // metres, as render3d's --frame robot
  box.min() -= Eigen::Vector3d::Constant(margin);
  box.max() += Eigen::Vector3d::Constant(margin);
  return box;
}

Eigen::AlignedBox3d focusOf(const std::string& frame, const QueryView& view) {
  if (frame == "scene") return view.figure.focus;
  if (frame == "robot") return withMargin(view.figure.robot_focus);
  return queryFraming(view);
}

}  // namespace

std::size_t resolveStepName(const std::string& name, std::size_t count, std::size_t chosen) {
  if (name == "ball") return 0;
  if (name == "chosen") return chosen;
  if (name == "last") return count - 1;
  if (name == "middle") return chosen / 2;
  std::size_t used = 0;
  unsigned long value = 0;
  try {
    value = std::stoul(name, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != name.size() || name[0] == '-') {
    throw UsageError("--steps " + name + ": expected a step number, ball, middle, chosen or last");
  }
  if (value >= count) {
    throw UsageError("--steps " + name + ": the query has " + std::to_string(count) +
                     " steps (0.." + std::to_string(count - 1) + ")");
  }
  return value;
}

Query3dResult renderQuery3d(const Query3dRequest& request) {
  const RenderRequest& r = request.moment;
  if (request.frame != "query" && request.frame != "robot" && request.frame != "scene") {
    throw UsageError("--frame '" + request.frame +
                     "' with --query: expected query, robot or scene");
  }
  refuseOutputsOverInputs({{"--out", r.out}}, {{"the input trace", r.trace}});
  TraceFrames frames(r.trace);
  if (!frames.scene().robot) {
    throw UsageError(r.trace + " is a run on " + frames.scene().name +
                     ", not on a robot scene: draw its queries with `fdit render`");
  }
  RenderRequest plain = r;
  plain.steps.clear();
  SliceFrame frame = requestedFrame(frames, plain);
  Query3dResult result;
  result.warnings = frames.warnings();
  result.query = frame.query->query;

  const std::size_t count = frame.query->steps.size();
  std::vector<std::size_t> steps = r.steps;
  for (const std::string& name : request.step_names) {
    steps.push_back(resolveStepName(name, count, frame.query->chosen_step));
  }
  if (!steps.empty() && !r.row && !r.all_steps) {
    throw UsageError("--steps chooses the steps that --row or --all-steps draws; give one");
  }
  if (r.row || r.all_steps) {
    RenderRequest chosen = r;
    chosen.steps = steps;
    steps = stepsToDraw(frame, chosen);
  } else {
    steps = {frame.step};
  }
  result.steps = steps;

  const auto t0 = std::chrono::steady_clock::now();
  QueryViewOptions options = request.view;
  if (!options.decades) options.decades = queryDecades(frame);  // one size scale a query
  std::vector<SliceFrame> panels;
  std::vector<QueryView> views;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    panels.push_back(frame);
    panels.back().step = steps[i];
    if (r.row) {
      const std::string label = "(" + std::string(1, static_cast<char>('a' + i % 26)) + ")";
      panels.back().title = r.title.empty() ? label : label + " " + r.title;
    } else {
      panels.back().title = r.title;
    }
    try {
      views.push_back(buildQueryView(frames.scene(), panels.back(), options));
    } catch (const std::invalid_argument& e) {
      throw UsageError("cannot draw query " + std::to_string(result.query) + " of " + r.trace +
                       " in 3D: " + e.what());
    }
  }
  // Panels of one query share one camera, so their pictures line up.
  Eigen::AlignedBox3d focus;
  for (const QueryView& v : views) focus.extend(focusOf(request.frame, v));

  PageSize page{static_cast<double>(request.size.width), static_cast<double>(request.size.height)};
  std::vector<QueryFigure> figures;
  const QueryFigureParts parts{request.caption, !r.row, request.caption};
  const bool ghosts = options.ghosts != ChargeGhosts::kNone;
  for (std::size_t i = 0; i < views.size(); ++i) {
    try {
      figures.emplace_back(panels[i], views[i], page, parts, ghosts);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--size: ") + e.what());
    }
  }
  const Rect& picture = figures.front().picture();
  const Camera camera =
      cameraFromSpec(request.camera, focus, picture.width / std::max(1.0, picture.height));
  OffscreenView offscreen;
  std::vector<RgbImage> pictures;
  for (const QueryView& v : views) {
    ViewSize size = request.size;
    size.width = static_cast<int>(picture.width);
    size.height = static_cast<int>(picture.height);
    pictures.push_back(offscreen.render(v.figure.drawing, camera, size));
  }
  if (r.row) {
    std::vector<const QueryFigure*> row;
    for (const QueryFigure& f : figures) row.push_back(&f);
    const RgbImage image = composeQueryRow(row, pictures);
    result.render_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    writePng(image, r.out);
    result.files.push_back(r.out);
    return result;
  }
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const RgbImage image = composeQueryFigure(figures[i], pictures[i]);
    const std::string file = r.all_steps ? stepFileName(r.out, steps[i]) : r.out;
    if (i + 1 == figures.size()) {
      result.render_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    refuseOutputsOverInputs({{"--out", file}}, {{"the input trace", r.trace}});
    writePng(image, file);
    result.files.push_back(file);
  }
  return result;
}

}  // namespace fdit::viz
