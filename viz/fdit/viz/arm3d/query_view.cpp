#include "fdit/viz/arm3d/query_view.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "fdit/scene/scene_checkers.h"
#include "fdit/viz/arm3d/tool_motion.h"
#include "fdit/viz/slice/arrow_scale.h"

namespace fdit::viz {
namespace {

constexpr double kSearchAlpha = 0.22;
constexpr double kCarriedAlpha = 0.45;
const Rgba kNeighbourLink{0.1, 0.1, 0.12};

// splitmix64: a tiny generator whose sequence is fixed by its definition, not by a library.
struct SplitMix {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  double normal() {  // Box–Muller
    const double u = uniform(), v = uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * v);
  }
};

// The point of the step's ellipsoid in direction u (unit): x + ρ·diag(v)·u for the paper's
// axis-aligned ellipsoid, x + ρ(across·u + (along − across)(u·a)a) for the spheroid on a.
std::vector<double> boundaryPoint(const std::vector<double>& centre, const trace::Ellipsoid& e,
                                  const std::vector<double>& u) {
  std::vector<double> x = centre;
  if (e.model == "axis") {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += e.radius * e.v[i] * u[i];
    return x;
  }
  double along = 0;
  for (std::size_t i = 0; i < x.size(); ++i) along += u[i] * e.axis_direction[i];
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] += e.radius * (e.across_scale * u[i] +
                        (e.along_scale - e.across_scale) * along * e.axis_direction[i]);
  }
  return x;
}

bool hasEllipsoid(const trace::Ellipsoid& e, std::size_t n) {
  if (!(e.radius > 0)) return false;
  if (e.model == "axis") return e.v.size() == n;
  return e.model == "oriented" && e.axis_direction.size() == n;
}

std::vector<double> magnitudes(const trace::RefinementStep& step) {
  std::vector<double> m;
  for (const trace::Charge& c : step.charges) {
    double s = 0;
    for (double f : c.force) s += f * f;
    m.push_back(std::sqrt(s));
  }
  return m;
}

}  // namespace

ChargeGhosts parseChargeGhosts(const std::string& text) {
  if (text == "none") return ChargeGhosts::kNone;
  if (text == "charges") return ChargeGhosts::kCharges;
  if (text == "invalid") return ChargeGhosts::kInvalid;
  throw std::invalid_argument("expected charges, invalid or none");
}

std::vector<std::vector<double>> boundaryDirections(std::size_t dimension, int count) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < dimension; ++i) {
    for (const double s : {1.0, -1.0}) {
      std::vector<double> u(dimension, 0.0);
      u[i] = s;
      out.push_back(std::move(u));
    }
  }
  SplitMix random{0x5EA2C4A7EAULL + dimension};
  for (int k = 0; k < count; ++k) {
    std::vector<double> u(dimension);
    double norm = 0;
    for (double& c : u) {
      c = random.normal();
      norm += c * c;
    }
    norm = std::sqrt(norm);
    for (double& c : u) c /= norm;
    out.push_back(std::move(u));
  }
  return out;
}

Eigen::AlignedBox3d queryFraming(const QueryView& view) {
  Eigen::AlignedBox3d box = view.query_focus;
  if (view.force_tip) box.extend(*view.force_tip);
  const double margin = std::max(0.05, 0.12 * box.diagonal().norm());
  box.min() -= Eigen::Vector3d::Constant(margin);
  box.max() += Eigen::Vector3d::Constant(margin);
  return box;
}

double queryDecades(const SliceFrame& frame) {
  if (!frame.query) return 1;
  std::vector<double> all;
  for (const trace::RefinementStep& step : frame.query->steps) {
    const auto m = magnitudes(step);
    all.insert(all.end(), m.begin(), m.end());
  }
  return ArrowScale::decadesSpanned(all);
}

QueryView buildQueryView(const scene::Scene& scene, const SliceFrame& frame,
                         const QueryViewOptions& options) {
  if (!scene.robot) throw std::invalid_argument("the 3D query view needs a robot scene");
  const trace::RefinementStep* step = frame.currentStep();
  if (step == nullptr) throw std::invalid_argument("the 3D query view needs a query moment");
  const trace::QueryEvent& query = *frame.query;
  const std::size_t n = scene.dimension;
  if (query.centre.size() != n) {
    throw std::invalid_argument("the query vertex has " + std::to_string(query.centre.size()) +
                                " coordinates for a " + std::to_string(n) + "-joint robot");
  }
  const robot::RobotChecker checker = scene::makeRobotChecker(scene);
  std::unordered_map<trace::SampleId, const FrameSample*> by_id;
  for (const FrameSample& s : frame.samples) by_id[s.id] = &s;
  auto sampleOf = [&](trace::SampleId id) -> const FrameSample& {
    const auto it = by_id.find(id);
    if (it == by_id.end()) {
      throw std::invalid_argument("sample " + std::to_string(id) + " of the query is not live");
    }
    return *it->second;
  };

  QueryView view;
  view.tool = endEffector(checker, query.centre.data());
  view.radius = step->ellipsoid.radius;
  for (const trace::Charge& c : step->charges) {
    view.charge_tools.push_back(endEffector(checker, sampleOf(c.id).x.data()));
  }
  if (hasEllipsoid(step->ellipsoid, n)) {
    for (const auto& u : boundaryDirections(n, options.search_configurations)) {
      const auto x = boundaryPoint(query.centre, step->ellipsoid, u);
      view.search_tools.push_back(endEffector(checker, x.data()));
    }
  }
  const Eigen::Vector3d velocity = toolVelocity(checker, query.centre, step->resultant);
  double force_norm = 0;
  for (double f : step->resultant) force_norm += f * f;
  force_norm = std::sqrt(force_norm);
  if (force_norm > 0) view.tool_speed = velocity.norm() / force_norm;

  // Sizes follow what the camera frames: the tool point and its charges. The search area is
  // not framed: in 8-D its boundary can map to most of the workspace, and it is drawn whole.
  view.query_focus.extend(view.tool);
  for (const auto& p : view.charge_tools) view.query_focus.extend(p);
  const double scale = std::max(0.15, view.query_focus.diagonal().norm());
  const double largest = 0.022 * scale;
  const double dot = 0.32 * largest, line = 0.07 * largest, link = 0.2 * largest;

  ArmFigureSpec spec;
  spec.solid = {query.centre};
  spec.world = options.world;
  spec.ground_grid = options.ground_grid;
  spec.carried_alpha = kCarriedAlpha;
  if (options.ghosts != ChargeGhosts::kNone) {
    for (const trace::Charge& c : step->charges) {
      if (options.ghosts == ChargeGhosts::kInvalid && c.sign > 0) continue;
      const Rgba tint = c.sign > 0 ? palette::kValidSample : palette::kInvalidSample;
      spec.ghost_robots.push_back({sampleOf(c.id).x.vector(), tint, c.sign < 0});
    }
  }
  view.figure = buildArmFigure(scene, spec);
  DrawList& drawing = view.figure.drawing;

  // The charges: sized by |F_i| on the 2D figures' log scale.
  const auto m = magnitudes(*step);
  view.decades = options.decades ? *options.decades : ArrowScale::decadesSpanned(m);
  const ArrowScale sizes(ArrowScaling::kLogarithmic, m, view.decades);
  const std::unordered_set<trace::SampleId> neighbours(query.neighbours.begin(),
                                                       query.neighbours.end());
  std::unordered_set<trace::SampleId> linked;
  for (std::size_t i = 0; i < step->charges.size(); ++i) {
    const trace::Charge& c = step->charges[i];
    const bool valid = c.sign > 0;
    const double r = largest * std::max(sizes.fraction(m[i]), ArrowScale::kLogFloor);
    view.charge_radii.push_back(r);
    drawing.addSphere(view.charge_tools[i], r,
                      valid ? palette::kValidSample : palette::kInvalidSample);
    if (neighbours.count(c.id) != 0) {
      drawing.addSegment(view.charge_tools[i], view.tool, link, kNeighbourLink);
      linked.insert(c.id);
    } else {
      drawing.addSegment(view.charge_tools[i], view.tool, line,
                         valid ? palette::kAttraction : palette::kRepulsion);
    }
  }
  // Neighbours that are not charges of this step (another step's, when this one is not the
  // chosen one) are linked too: the set the planner got is always shown whole.
  for (trace::SampleId id : query.neighbours) {
    if (linked.count(id) != 0 || by_id.count(id) == 0) continue;
    drawing.addSegment(endEffector(checker, sampleOf(id).x.data()), view.tool, link,
                       kNeighbourLink);
    linked.insert(id);
  }
  view.neighbour_links = linked.size();

  if (options.samples) {
    std::unordered_set<trace::SampleId> charges;
    for (const trace::Charge& c : step->charges) charges.insert(c.id);
    for (const FrameSample& s : frame.samples) {
      if (charges.count(s.id) != 0 || s.id == query.vertex) continue;
      drawing.addSphere(endEffector(checker, s.x.data()), dot,
                        s.valid ? palette::kValidSample : palette::kInvalidSample, 0,
                        /*coarse=*/true);
      ++view.sample_dots;
    }
  }
  // The vertex's own tool point, dark, inside the translucent box.
  drawing.addSphere(view.tool, 0.45 * largest, palette::kQueryVertex);

  if (view.tool_speed > 0) {
    const double length = std::max(view.tool_speed * view.radius, 4 * largest);
    view.force_tip = view.tool + velocity.normalized() * length;
    drawing.addArrow(view.tool, *view.force_tip, 0.16 * largest, 1.6 * largest,
                     palette::kResultantForce);
  }
  if (!view.search_tools.empty()) {
    const int layer = drawing.nextLayer();
    Rgba orange = palette::kSearchEllipse;
    orange.a = kSearchAlpha;
    for (const auto& p : view.search_tools) drawing.addSphere(p, 0.03 * scale, orange, layer, true);
  }
  return view;
}

}  // namespace fdit::viz
