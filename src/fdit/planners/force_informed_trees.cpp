#include "fdit/planners/force_informed_trees.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <chrono>
#include <stdexcept>

#include "fdit/planners/informed/informed_search.h"

namespace ob = ompl::base;

namespace fdit::planners {

// The world as OMPL gives it: validity and motion checks through the SpaceInformation (so
// OMPL-level counters see them), informed sampling, the goal region and the clock.
class OmplSearchContext final : public SearchContext {
 public:
  OmplSearchContext(ob::Planner& planner, const ob::SpaceInformationPtr& si,
                    const ob::ProblemDefinitionPtr& pdef)
      : planner_(planner),
        si_(si),
        pdef_(pdef),
        n_(si->getStateDimension()),
        a_(si->allocState()),
        b_(si->allocState()),
        sampler_(pdef->getOptimizationObjective()->allocInformedStateSampler(pdef, 100u)) {}
  ~OmplSearchContext() override {
    si_->freeState(a_);
    si_->freeState(b_);
  }

  void begin(const ob::PlannerTerminationCondition* ptc) {
    ptc_ = ptc;
    if (!started_) {
      started_ = true;
      t0_ = std::chrono::steady_clock::now();
    }
  }

  bool isStateValid(const double* x) override { return si_->isValid(load(a_, x)); }
  bool isMotionValid(const double* a, const double* b) override {
    return si_->checkMotion(load(a_, a), load(b_, b));
  }
  bool sampleInformed(double* x, double max_cost) override {
    if (!sampler_->sampleUniform(a_, ob::Cost(max_cost))) return false;
    const double* v = a_->as<ob::RealVectorStateSpace::StateType>()->values;
    std::copy(v, v + n_, x);
    return true;
  }
  double informedMeasure(double max_cost) override {
    return sampler_->getInformedMeasure(ob::Cost(max_cost));
  }
  bool isInGoalRegion(const double* x) override {
    return pdef_->getGoal()->isSatisfied(load(a_, x));
  }
  double segmentLength() const override {
    return si_->getStateSpace()->getLongestValidSegmentLength();
  }
  bool shouldStop() override { return ptc_ && (*ptc_)(); }
  double wallTime() override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  void onSolution(const std::vector<VertexId>& path, double cost,
                  const SearchGraph& graph) override {
    auto geometric = std::make_shared<ompl::geometric::PathGeometric>(si_);
    for (VertexId v : path) geometric->append(load(a_, graph.coordinates(v)));
    const auto objective = pdef_->getOptimizationObjective();
    ob::PlannerSolution solution(geometric);
    solution.setPlannerName(planner_.getName());
    solution.setOptimized(objective, ob::Cost(cost), objective->isSatisfied(ob::Cost(cost)));
    pdef_->addSolutionPath(solution);
    if (const auto& callback = pdef_->getIntermediateSolutionCallback()) {
      const auto& states = geometric->getStates();
      callback(&planner_, std::vector<const ob::State*>(states.begin(), states.end()),
               ob::Cost(cost));
    }
  }

 private:
  ob::State* load(ob::State* s, const double* x) const {
    double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    std::copy(x, x + n_, v);
    return s;
  }

  ob::Planner& planner_;
  ob::SpaceInformationPtr si_;
  ob::ProblemDefinitionPtr pdef_;
  std::size_t n_;
  ob::State* a_;
  ob::State* b_;
  ob::InformedSamplerPtr sampler_;
  const ob::PlannerTerminationCondition* ptc_ = nullptr;
  bool started_ = false;
  std::chrono::steady_clock::time_point t0_;
};

namespace {

bool parseChoice(const std::string& value, std::initializer_list<const char*> choices,
                 const char* what) {
  for (const char* c : choices) {
    if (value == c) return true;
  }
  std::string list;
  for (const char* c : choices) list += (list.empty() ? "" : "|") + std::string(c);
  throw std::invalid_argument(std::string(what) + " must be one of " + list);
}

}  // namespace

ForceInformedTrees::ForceInformedTrees(const ob::SpaceInformationPtr& si, bool elliptical,
                                       const std::string& name)
    : ob::Planner(si, name) {
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = true;
  specs_.canReportIntermediateSolutions = true;
  nbr_.elliptical = elliptical;
  declareParameters();
  addPlannerProgressProperty("iterations INTEGER", [this] {
    return std::to_string(search_ ? search_->counters().iterations : 0);
  });
  addPlannerProgressProperty("best cost DOUBLE", [this] { return std::to_string(bestCost()); });
  addPlannerProgressProperty("batches INTEGER", [this] { return std::to_string(batchCount()); });
  addPlannerProgressProperty("samples INTEGER", [this] {
    return std::to_string(search_ ? search_->counters().samples : 0);
  });
  addPlannerProgressProperty("invalid samples INTEGER", [this] {
    return std::to_string(search_ ? search_->counters().invalid_samples : 0);
  });
  addPlannerProgressProperty("state collision checks INTEGER", [this] {
    return std::to_string(search_ ? search_->counters().state_checks : 0);
  });
  addPlannerProgressProperty("edge collision checks INTEGER", [this] {
    return std::to_string(search_ ? search_->counters().edge_checks : 0);
  });
  addPlannerProgressProperty("nearest neighbour calls INTEGER",
                             [this] { return std::to_string(queryCount()); });
}

ForceInformedTrees::~ForceInformedTrees() = default;

void ForceInformedTrees::declareParameters() {
  auto& p = params_;
  p.declareParam<unsigned int>(
      "samples_per_batch",
      [this](unsigned int v) {
        if (v == 0) throw std::invalid_argument("samples_per_batch must be positive");
        core_.batch_size = v;
      },
      [this] { return core_.batch_size; });
  p.declareParam<double>(
      "rewire_factor",
      [this](double v) {
        if (!(v > 0)) throw std::invalid_argument("rewire_factor must be positive");
        core_.rewire_factor = v;
      },
      [this] { return core_.rewire_factor; });
  p.declareParam<bool>(
      "use_k_nearest", [this](bool v) { core_.use_k_nearest = v; },
      [this] { return core_.use_k_nearest; });
  p.declareParam<bool>(
      "use_graph_pruning", [this](bool v) { core_.pruning = v; }, [this] { return core_.pruning; });
  p.declareParam<unsigned int>(
      "initial_sparse_checks",
      [this](unsigned int v) {
        if (v == 0) throw std::invalid_argument("initial_sparse_checks must be positive");
        core_.initial_sparse_checks = v;
      },
      [this] { return static_cast<unsigned int>(core_.initial_sparse_checks); });
  p.declareParam<double>(
      "suboptimality_factor",
      [this](double v) {
        if (!(v >= 1))
          throw std::invalid_argument("suboptimality_factor must be >= 1 (inf allowed)");
        core_.suboptimality_factor = v;
      },
      [this] { return core_.suboptimality_factor; });
  p.declareParam<unsigned int>(
      "max_batches", [this](unsigned int v) { core_.max_batches = v; },
      [this] { return core_.max_batches; });

  p.declareParam<std::string>(
      "nn_index",
      [this](const std::string& v) {
        parseChoice(v, {"auto", "kdtree", "scan", "gnat"}, "nn_index");
        core_.nn_index = v;
      },
      [this] { return core_.nn_index; });
  p.declareParam<std::string>(
      "neighbours",
      [this](const std::string& v) {
        parseChoice(v, {"knn", "elliptical"}, "neighbours");
        nbr_.elliptical = v == "elliptical";
      },
      [this] { return std::string(nbr_.elliptical ? "elliptical" : "knn"); });
  p.declareParam<bool>(
      "invalid_charges", [this](bool v) { nbr_.invalid_charges = v; },
      [this] { return nbr_.invalid_charges; });
  p.declareParam<bool>(
      "force", [this](bool v) { nbr_.force = v; }, [this] { return nbr_.force; });
  p.declareParam<std::string>(
      "ellipse",
      [this](const std::string& v) {
        parseChoice(v, {"axis", "oriented"}, "ellipse");
        nbr_.ellipse = v;
      },
      [this] { return nbr_.ellipse; });
  p.declareParam<std::string>(
      "stretch",
      [this](const std::string& v) {
        parseChoice(v, {"along", "across"}, "stretch");
        nbr_.stretch = v;
      },
      [this] { return nbr_.stretch; });
  p.declareParam<double>(
      "v_min",
      [this](double v) {
        if (!(v > 0 && v <= 1)) throw std::invalid_argument("v_min must be in (0, 1]");
        nbr_.v_min = v;
      },
      [this] { return nbr_.v_min; });
  p.declareParam<double>(
      "phi_max",
      [this](double v) {
        if (!(v >= 0)) throw std::invalid_argument("phi_max must be >= 0");
        nbr_.phi_max = v;
      },
      [this] { return nbr_.phi_max; });
  p.declareParam<unsigned int>(
      "max_steps", [this](unsigned int v) { nbr_.max_steps = v; },
      [this] { return nbr_.max_steps; });
  p.declareParam<std::string>(
      "keep",
      [this](const std::string& v) {
        parseChoice(v, {"last", "best"}, "keep");
        nbr_.keep = v;
      },
      [this] { return nbr_.keep; });
  p.declareParam<bool>(
      "reverse_elliptical", [this](bool v) { nbr_.reverse_elliptical = v; },
      [this] { return nbr_.reverse_elliptical; });
  p.declareParam<std::string>(
      "neighbour_set",
      [this](const std::string& v) {
        parseChoice(v, {"charges", "valid_k"}, "neighbour_set");
        nbr_.neighbour_set = v;
      },
      [this] { return nbr_.neighbour_set; });
  p.declareParam<std::string>(
      "phi_definition",
      [this](const std::string& v) {
        parseChoice(v, {"share", "ratio"}, "phi_definition");
        nbr_.phi_definition = v;
      },
      [this] { return nbr_.phi_definition; });
  p.declareParam<std::string>(
      "stop_rule",
      [this](const std::string& v) {
        parseChoice(v, {"threshold", "rise"}, "stop_rule");
        nbr_.stop_rule = v;
      },
      [this] { return nbr_.stop_rule; });
  p.declareParam<double>(
      "falloff",
      [this](double v) {
        if (!(v >= 0 || v == -1))
          throw std::invalid_argument("falloff must be >= 0, or -1 for n - 1");
        nbr_.falloff = v;
      },
      [this] { return nbr_.falloff; });
  p.declareParam<bool>(
      "goal_pull", [this](bool v) { nbr_.goal_pull = v; }, [this] { return nbr_.goal_pull; });
  p.declareParam<bool>(
      "normalise", [this](bool v) { nbr_.normalise = v; }, [this] { return nbr_.normalise; });
  p.declareParam<bool>(
      "widen_final_query", [this](bool v) { nbr_.widen_final_query = v; },
      [this] { return nbr_.widen_final_query; });
  p.declareParam<std::string>(
      "variant", [this](const std::string& v) { setVariant(v); }, [this] { return variant_; });
  p["neighbours"].setRangeSuggestion("knn,elliptical");
  p["nn_index"].setRangeSuggestion("auto,kdtree,scan,gnat");
  p["ellipse"].setRangeSuggestion("axis,oriented");
  p["stretch"].setRangeSuggestion("along,across");
  p["keep"].setRangeSuggestion("last,best");
  p["phi_definition"].setRangeSuggestion("share,ratio");
  p["neighbour_set"].setRangeSuggestion("charges,valid_k");
  p["stop_rule"].setRangeSuggestion("threshold,rise");
  p["variant"].setRangeSuggestion("paper,reference");
}

void ForceInformedTrees::setVariant(const std::string& variant) {
  parseChoice(variant, {"paper", "reference"}, "variant");
  variant_ = variant;
  const bool ref = variant == "reference";
  // The authors' public implementation (docs/design.md, "The authors' code"): Phi as
  // invalid/valid, stop as soon as Phi rises, at most three passes, a widened final query
  // intersected with the plain k-NN, 1/r falloff plus a unit pull to the goal, normalised.
  nbr_.phi_definition = ref ? "ratio" : "share";
  nbr_.stop_rule = ref ? "rise" : "threshold";
  nbr_.max_steps = ref ? 3 : 8;
  nbr_.widen_final_query = ref;
  nbr_.falloff = ref ? 1 : -1;
  nbr_.goal_pull = ref;
  nbr_.normalise = ref;
}

void ForceInformedTrees::setObserver(trace::PlannerObserver* observer) {
  observer_ = observer;
  if (search_) search_->setObserver(observer);
}

void ForceInformedTrees::setup() {
  ob::Planner::setup();
  if (si_->getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR) {
    OMPL_ERROR("%s: needs an R^n (RealVectorStateSpace) state space", getName().c_str());
    setup_ = false;
    return;
  }
  if (pdef_) {
    if (!pdef_->hasOptimizationObjective()) {
      pdef_->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si_));
    }
    if (!std::dynamic_pointer_cast<ob::PathLengthOptimizationObjective>(
            pdef_->getOptimizationObjective())) {
      OMPL_ERROR("%s: only the path-length objective is supported", getName().c_str());
      setup_ = false;
    }
  }
}

void ForceInformedTrees::clear() {
  ob::Planner::clear();
  search_.reset();
  context_.reset();
}

ob::PlannerStatus ForceInformedTrees::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (!setup_) return ob::PlannerStatus::ABORT;
  if (!search_) {
    const ob::State* start = pis_.nextStart();
    const ob::State* goal = pis_.nextGoal(ptc);
    if (!start) return ob::PlannerStatus::INVALID_START;
    if (!goal) return ob::PlannerStatus::INVALID_GOAL;
    const std::size_t n = si_->getStateDimension();
    auto coords = [n](const ob::State* s) {
      const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return std::vector<double>(v, v + n);
    };
    context_ = std::make_unique<planners::OmplSearchContext>(*this, si_, pdef_);
    search_ = std::make_unique<planners::InformedSearch>(*context_, core_, nbr_, n, coords(goal));
    search_->setObserver(observer_);
    search_->addStart(coords(start).data());
    search_->addGoal(coords(goal).data());
  }
  context_->begin(&ptc);
  search_->run();
  context_->begin(nullptr);
  return std::isfinite(search_->solutionCost()) ? ob::PlannerStatus::EXACT_SOLUTION
                                                : ob::PlannerStatus::TIMEOUT;
}

void ForceInformedTrees::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (!search_) return;
  const auto& g = search_->graph();
  const std::size_t n = si_->getStateDimension();
  // PlannerData keeps pointers to states it does not own; these live in `data` once decoupled.
  std::vector<ob::State*> states(g.sampleCount(), nullptr);
  auto stateOf = [&](planners::VertexId id) {
    if (!states[id]) {
      states[id] = si_->allocState();
      double* v = states[id]->as<ob::RealVectorStateSpace::StateType>()->values;
      std::copy(g.coordinates(id), g.coordinates(id) + n, v);
    }
    return states[id];
  };
  for (planners::VertexId id = 0; id < g.sampleCount(); ++id) {
    if (!g.isAlive(id) || !g.isValidSample(id)) continue;
    const auto& v = g.vertex(id);
    const ob::PlannerDataVertex vertex(stateOf(id), static_cast<int>(id));
    if (v.start) {
      data.addStartVertex(vertex);
    } else if (v.goal) {
      data.addGoalVertex(vertex);
    } else {
      data.addVertex(vertex);
    }
  }
  for (planners::VertexId id = 0; id < g.sampleCount(); ++id) {
    if (!g.isAlive(id) || !g.isValidSample(id)) continue;
    const auto& v = g.vertex(id);
    if (v.forward_parent != planners::kNoVertex) {
      data.addEdge(ob::PlannerDataVertex(stateOf(v.forward_parent)),
                   ob::PlannerDataVertex(stateOf(id)));
    }
  }
  data.decoupleFromPlanner();
  for (ob::State* s : states) {
    if (s) si_->freeState(s);
  }
}

double ForceInformedTrees::bestCost() const {
  return search_ ? search_->solutionCost() : std::numeric_limits<double>::infinity();
}

std::uint64_t ForceInformedTrees::queryCount() const {
  return search_ ? search_->counters().queries : 0;
}

std::uint32_t ForceInformedTrees::batchCount() const {
  return search_ ? search_->counters().batches : 0;
}

}  // namespace fdit::planners
