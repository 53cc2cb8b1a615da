#include "fdit/planners/force_informed_trees.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <chrono>
#include <stdexcept>
#include <type_traits>

#include "fdit/common/value_text.h"
#include "fdit/planners/informed/informed_search.h"
#include "fdit/planners/parameter_table.h"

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

ForceInformedTrees::ForceInformedTrees(const ob::SpaceInformationPtr& si, NeighbourSearch search,
                                       const std::string& name)
    : ob::Planner(si, !name.empty()                            ? name
                      : search == NeighbourSearch::kElliptical ? "FDITstar"
                                                               : "EITstar") {
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = true;
  specs_.canReportIntermediateSolutions = true;
  settings_.neighbours.search = search;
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

namespace {

// A row as OMPL's ParamSet holds a parameter of type T: typed (its setter takes and its getter
// gives a T, and its range is the row's in OMPL's syntax), but text is read and written by the
// row, as strictly as `--set` reads it: OMPL's own cast would read "1e9" as 1 and wrap "-1".
template <class T>
class RowParam final : public ob::SpecificParam<T> {
 public:
  explicit RowParam(const ParameterRow& row)
      : ob::SpecificParam<T>(
            row.name, [&row](T value) { row.set(textOf(value)); },
            [&row] { return valueOf(row.get()); }),
        row_(row) {
    this->setRangeSuggestion(row.range);
  }
  bool setValue(const std::string& text) override {
    try {
      row_.set(text);
      return true;
    } catch (const std::invalid_argument& e) {
      OMPL_WARN("%s", e.what());
      return false;
    }
  }
  std::string getValue() const override { return row_.get(); }

 private:
  static std::string textOf(T value) {
    if constexpr (std::is_same_v<T, std::string>) {
      return value;
    } else if constexpr (std::is_same_v<T, bool>) {
      return value ? "1" : "0";
    } else if constexpr (std::is_same_v<T, double>) {
      return formatReal(value);
    } else {
      return std::to_string(value);
    }
  }
  static T valueOf(const std::string& text) {
    if constexpr (std::is_same_v<T, std::string>) {
      return text;
    } else if constexpr (std::is_same_v<T, bool>) {
      return text == "1";
    } else if constexpr (std::is_same_v<T, double>) {
      return readReal("", text, {});
    } else {
      return static_cast<T>(std::stoul(text));
    }
  }

  const ParameterRow& row_;
};

}  // namespace

void ForceInformedTrees::declareParameters() {
  rows_ = parameterTable(settings_);
  for (const ParameterRow& row : rows_) {
    switch (row.type) {
      case ParameterType::kFlag:
        params_.add(std::make_shared<RowParam<bool>>(row));
        break;
      case ParameterType::kWhole:
        params_.add(std::make_shared<RowParam<unsigned int>>(row));
        break;
      case ParameterType::kReal:
        params_.add(std::make_shared<RowParam<double>>(row));
        break;
      case ParameterType::kChoice:
        params_.add(std::make_shared<RowParam<std::string>>(row));
        break;
    }
  }
}

void ForceInformedTrees::setParameter(const std::string& name, const std::string& text) {
  for (const ParameterRow& row : rows_) {
    if (row.name == name) return row.set(text);
  }
  throw std::invalid_argument("no parameter '" + name + "'");
}

void ForceInformedTrees::setSettings(const Settings& settings) {
  checkSettings(settings);
  settings_ = settings;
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
    search_ = std::make_unique<planners::InformedSearch>(*context_, settings_.core,
                                                         settings_.neighbours, n, coords(goal));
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
