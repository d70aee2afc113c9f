#include "dispatcher/pipeline/release_planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "planner/pddl/front_end.h"
#include "planner/pddl/signature.h"

namespace fleetplan::dispatcher {

WorldDescription world_of(const PlanningScenario& scenario) {
  WorldDescription out;
  out.domain_file = scenario.domain_file;
  out.domain = scenario.domain;
  out.objects = scenario.world_objects;
  out.init = scenario.world_init;
  for (const Placeholder& p : scenario.placeholders.robots) out.placeholders.push_back(p.name);
  return out;
}

ReleasePlanner::ReleasePlanner(const Scenario& scenario, std::vector<TaskPlanRequest> requests,
                               DecomposeMapping mapping, const Options& options)
    : requests_(std::move(requests)),
      latency_(options.latency),
      pool_(std::move(mapping), TaskPlanPool::Options{options.threads}) {
  std::map<std::string, int> task_index;
  for (int i = 0; i < static_cast<int>(scenario.tasks.size()); ++i) {
    task_index[scenario.tasks[i].id] = i;
  }
  for (int i = 0; i < static_cast<int>(requests_.size()); ++i) {
    if (!task_index.count(requests_[i].task_id)) {
      throw std::invalid_argument("a plan request names no task of the scenario: " +
                                  requests_[i].task_id);
    }
    request_of_[requests_[i].task_id] = i;
  }
  const bool goals = std::any_of(requests_.begin(), requests_.end(),
                                 [](const TaskPlanRequest& r) { return !r.goal.empty(); });
  if ((!requests_.empty() || options.keep_world) && !options.world.domain_file.empty()) {
    domain_ = options.world.domain;
    if (!domain_) {
      domain_ = std::make_shared<const planner::pddl::ast::Domain>(planner::pddl::parse_domain(
          planner::read_text_file(options.world.domain_file), options.world.domain_file));
    }
    // A temporal domain has no world yet (docs/world.md): its goals plan from the initial one.
    classical_ = !planner::pddl::is_temporal(*domain_);
    if ((goals || options.keep_world) && classical_) {
      const WorldDescription& w = options.world;
      world_ = std::make_unique<World>(domain_, w.objects, w.init, w.placeholders);
      chain_world_ = std::make_unique<World>(domain_, w.objects, w.init, w.placeholders);
    }
  }
  // All ahead, in release order: the pool plans the earliest first, as many at once as it has
  // threads, while the simulation runs. Goal tasks with a world form a chain: each waits for the
  // one before, whose plan changes the world it is planned from.
  futures_.resize(requests_.size());
  ahead_.resize(requests_.size());
  in_world_.assign(requests_.size(), 0);
  std::shared_future<Ahead> previous;
  for (int i = 0; i < static_cast<int>(requests_.size()); ++i) {
    if (!world_ || requests_[i].goal.empty()) {
      futures_[i] = pool_.submit(requests_[i]);
      continue;
    }
    const int index = task_index[requests_[i].task_id];
    in_world_[i] = 1;
    // The job has its own copy of the request: live mode adds requests while the chain runs.
    ahead_[i] = pool_.run([this, request = requests_[i], index, previous]() -> Ahead {
      World& world = *chain_world_;
      // The chain's jobs run one at a time: this one starts on the previous one's result.
      WorldState state = previous.valid() ? previous.get().after : world.initial_state();
      Ahead out;
      out.world = world.facts(state);
      out.planned = plan_task(goal_request(request, world, world.init_text(state)), pool_.mapping());
      if (out.planned.ok) {
        for (const Action& action : out.planned.graph.actions) {
          world.apply(state, index, world.resolve(action.step));
        }
      }
      out.after = std::move(state);
      return out;
    });
    previous = ahead_[i];
  }
}

TaskPlanRequest ReleasePlanner::goal_request(TaskPlanRequest request, const World& world,
                                             const std::string& init) {
  request.problem_text =
      make_problem_text(world.task().domain_name, problem_name(request.task_id),
                        world.objects_text(), init, request.goal);
  return request;
}

ReleasePlanner::~ReleasePlanner() {
  // The chain's jobs use the worlds: wait for them before the members go.
  for (const auto& future : ahead_) {
    if (future.valid()) future.wait();
  }
}

const PlannedTask& ReleasePlanner::plan_of(int request) const {
  if (ahead_[request].valid()) return ahead_[request].get().planned;
  if (futures_[request].valid()) return futures_[request].get();
  static const PlannedTask at_release = [] {
    PlannedTask t;
    t.error = "planned at its release only (the run's plan is in planned_scenario)";
    return t;
  }();
  return at_release;
}

int ReleasePlanner::add_request(TaskPlanRequest request) {
  if (request_of_.count(request.task_id)) {
    throw std::invalid_argument("a plan request for task " + request.task_id + " exists already");
  }
  const int i = static_cast<int>(requests_.size());
  request_of_[request.task_id] = i;
  const bool in_world = world_ && !request.goal.empty();
  // In the world: planned at its release, from the world as it is then; else planned now.
  futures_.push_back(in_world ? std::shared_future<PlannedTask>() : pool_.submit(request));
  ahead_.emplace_back();
  in_world_.push_back(in_world ? 1 : 0);
  requests_.push_back(std::move(request));
  return i;
}

TaskSource ReleasePlanner::source() {
  const int run = static_cast<int>(runs_.size());
  runs_.emplace_back();
  run_worlds_.push_back(RunWorld{world_ ? world_->initial_state() : WorldState{}, 0});
  return [this, run](int index, const Task& task, double,
                     const RunProgress& progress) -> std::optional<PlannedTask> {
    if (!request_of_.count(task.id)) return std::nullopt;
    return release(index, task, progress, run);
  };
}

TaskReplanner ReleasePlanner::replanner() {
  const int run = static_cast<int>(runs_.size()) - 1;
  return [this, run](int index, const Task& task, double,
                     const RunProgress& progress) -> std::optional<PlannedTask> {
    const auto it = request_of_.find(task.id);
    if (run < 0 || !world_ || it == request_of_.end() || !in_world_[it->second] ||
        !runs_[run].count(index)) {
      return std::nullopt;
    }
    return replan(index, task, progress, run);
  };
}

PlannedTask ReleasePlanner::replan(int index, const Task& task, const RunProgress& progress,
                                    int run) {
  const int i = request_of_.at(task.id);
  Given& given = runs_[run][index];
  const int plan = ++given.plans;
  const auto t0 = std::chrono::steady_clock::now();
  const WorldState now = projection(progress, run);
  // Its placeholders go on as they are (the item one carries is still on it).
  PlannedTask out =
      pool_.submit(goal_request(requests_[i], *world_, world_->init_text(now, index))).get();
  if (!out.ok) return out;
  for (Action& action : out.graph.actions) {
    action.name += fmt::format("@{}", plan);
    action.plan = plan;
    if (!action.binding_group.empty()) action.binding_group += fmt::format("@{}", plan);
  }
  out.after = dependencies(task.id, index, out.graph, progress, run);
  // The run's graph of the task: the earlier plans' actions, then these.
  const int offset = static_cast<int>(given.graph.actions.size());
  for (const Action& action : out.graph.actions) given.graph.actions.push_back(action);
  for (const auto& [a, b] : out.graph.edges) given.graph.edges.emplace_back(offset + a, offset + b);
  for (TaskDependency d : out.after) {
    if (d.action != TaskDependency::kTaskCompletion) d.action += offset;
    given.after.push_back(d);
  }
  failure_replan_seconds_.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return out;
}

PlannedTask ReleasePlanner::release(int index, const Task& task, const RunProgress& progress,
                                     int run) {
  const int i = request_of_.at(task.id);
  const auto t0 = std::chrono::steady_clock::now();
  // A task added live has no plan ahead: it is planned here, from the world as it is.
  PlannedTask planned = in_world_[i] && !ahead_[i].valid() ? PlannedTask{} : plan_of(i);
  const auto planned_at = std::chrono::steady_clock::now();
  waited_seconds_ += std::chrono::duration<double>(planned_at - t0).count();
  bool again = false;
  std::string detail;
  if (in_world_[i]) {
    // Plan from the world as it is: the prediction must be the run's projection, else plan again.
    const WorldState now = projection(progress, run);
    if (!ahead_[i].valid()) {
      const auto t1 = std::chrono::steady_clock::now();
      planned = pool_.submit(goal_request(requests_[i], *world_, world_->init_text(now))).get();
      waited_seconds_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      again = true;
      detail = "planned at its release from the world as it is";
    } else if (world_->facts(now) != ahead_[i].get().world) {
      const auto t1 = std::chrono::steady_clock::now();
      planned = pool_.submit(goal_request(requests_[i], *world_, world_->init_text(now))).get();
      waited_seconds_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      ++replanned_;
      again = true;
      detail = "planned again at its release: the world differs from the one predicted";
    }
  }
  PlannedTask out = std::move(planned);
  out.detail = detail;
  if (!out.ok) {
    Given none;  // the run gave it no actions
    none.task_id = task.id;
    runs_[run][index] = std::move(none);
    return out;
  }
  out.delay = latency_.delay(out);
  if (in_world_[i]) {
    out.after = dependencies(task.id, index, out.graph, progress, run);
    // From the release (the plan ahead in hand) to the graph with its orderings.
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - planned_at).count();
    (again ? replan_seconds_ : release_seconds_).push_back(seconds);
  }
  runs_[run][index] = Given{out.graph, out.after, 1, task.id, in_world_[i] != 0};
  return out;
}

void ReleasePlanner::apply_step(WorldState& state, const std::pair<int, int>& step,
                                int run) {
  const std::map<int, Given>& given = runs_[run];
  const auto it = given.find(step.first);
  if (it == given.end() || !it->second.in_world) return;  // not a goal task of this world
  const Action& action = it->second.graph.actions.at(step.second);
  if (!action.step.empty()) world_->apply(state, step.first, world_->resolve(action.step));
}

WorldState& ReleasePlanner::current(const RunProgress& progress, int run) {
  RunWorld& w = run_worlds_.at(run);
  // The steps done since the last call, in the order they finished.
  for (; w.applied < progress.done.size(); ++w.applied) {
    apply_step(w.state, progress.done[w.applied], run);
  }
  return w.state;
}

WorldState ReleasePlanner::projection(const RunProgress& progress, int run) {
  WorldState state = current(progress, run);
  for (const auto& step : progress.in_flight) apply_step(state, step, run);
  return state;
}

namespace {
WorldError no_world() {
  return WorldError({}, "this scenario keeps no world (it has no goal tasks, or a temporal "
                        "domain; docs/world.md)");
}
}  // namespace

planner::GroundAtom ReleasePlanner::parse_fact(const std::string& fact) const {
  if (!world_) throw no_world();
  return world_->parse_fact(fact);
}

void ReleasePlanner::observe(const RunProgress& progress,
                             const std::vector<planner::GroundAtom>& set,
                             const std::vector<planner::GroundAtom>& clear) {
  const int run = static_cast<int>(runs_.size()) - 1;
  if (!world_ || run < 0) throw std::logic_error("observe: no world, or no run");
  WorldState& state = current(progress, run);
  for (const planner::GroundAtom& atom : clear) state.shared.erase(atom);
  for (const planner::GroundAtom& atom : set) state.shared.insert(atom);
}

std::vector<std::string> ReleasePlanner::facts(const RunProgress& progress) {
  if (!world_) throw no_world();
  const int run = static_cast<int>(runs_.size()) - 1;
  if (run < 0) return world_->facts(world_->initial_state());
  return world_->facts(current(progress, run));
}

const planner::Formula& ReleasePlanner::goal_of(int request) {
  auto parsed = goals_.find(request);
  if (parsed == goals_.end()) {
    parsed = goals_.emplace(request, world_->parse_goal(requests_[request].goal)).first;
  }
  return parsed->second;
}

std::vector<TaskDependency> ReleasePlanner::dependencies(const std::string& task_id, int index,
                                                         const ActionGraph& graph,
                                                         const RunProgress& progress, int run) {
  // The task's own steps still running (after a failure) share its placeholders' facts too.
  std::vector<StepAccess> mine, mine_own;
  for (const Action& action : graph.actions) {
    const WorldStep step = world_->resolve(action.step);
    mine.push_back(world_->access(step));
    mine_own.push_back(world_->access(step, /*own=*/true));
  }
  const StepAccess goal = world_->access(goal_of(request_of_.at(task_id)));
  std::vector<TaskDependency> out;
  const std::map<int, Given>& given = runs_[run];
  for (const auto& [task, action_index] : progress.in_flight) {
    const auto it = given.find(task);
    if (it == given.end() || !it->second.in_world) continue;  // not in this world, or its own
    const Action& before = it->second.graph.actions.at(action_index);
    const bool same_task = task == index;
    const StepAccess access = world_->access(world_->resolve(before.step), same_task);
    const std::string& before_task = it->second.task_id;
    for (int a = 0; a < static_cast<int>(mine.size()); ++a) {
      if (must_follow(access, same_task ? mine_own[a] : mine[a])) {
        out.push_back(TaskDependency{before_task, before.name, a});
      }
    }
    // The goal may count on the step too (all of it, when the plan is empty): the task is done
    // only once that step is.
    if (must_follow(access, goal)) {
      out.push_back(TaskDependency{before_task, before.name, TaskDependency::kTaskCompletion});
    }
  }
  return out;
}

std::vector<PlannedTask> ReleasePlanner::results() const {
  std::vector<PlannedTask> out;
  for (int i = 0; i < static_cast<int>(requests_.size()); ++i) out.push_back(plan_of(i));
  return out;
}

Scenario ReleasePlanner::planned_scenario(const Scenario& base, int run) const {
  Scenario out = base;
  for (int t = 0; t < static_cast<int>(out.tasks.size()); ++t) {
    Task& task = out.tasks[t];
    const auto it = request_of_.find(task.id);
    if (it == request_of_.end()) continue;
    if (run >= 0 && run < static_cast<int>(runs_.size())) {
      if (const auto g = runs_[run].find(t); g != runs_[run].end()) {
        task.graph = g->second.graph;
        task.after = g->second.after;
        continue;
      }
    }
    const PlannedTask& planned = plan_of(it->second);
    task.graph = planned.ok ? planned.graph : ActionGraph{};
  }
  return out;
}

std::vector<WorldTask> ReleasePlanner::world_tasks(const Scenario& base) {
  std::vector<WorldTask> out(base.tasks.size());
  if (!has_world()) return out;
  for (int t = 0; t < static_cast<int>(base.tasks.size()); ++t) {
    const auto it = request_of_.find(base.tasks[t].id);
    if (it == request_of_.end()) continue;
    const TaskPlanRequest& request = requests_[it->second];
    if (!request.goal.empty()) {
      if (!world_) continue;
      try {
        out[t].goal = goal_of(it->second);
      } catch (const planner::InputError&) {
        continue;  // a goal that does not parse was never planned either: reported as such
      }
      out[t].world = world_.get();
      continue;
    }
    // A problem file: its own objects and :init, its own world (docs/world.md).
    try {
      const std::string problem = request.problem_text.empty()
                                      ? planner::read_text_file(request.problem_file)
                                      : request.problem_text;
      own_worlds_.push_back(std::make_unique<World>(domain_, problem, request.problem_file));
    } catch (const planner::InputError&) {
      continue;  // not planned either: reported as such
    }
    out[t].world = own_worlds_.back().get();
    out[t].goal = out[t].world->own_goal();
  }
  return out;
}

}  // namespace fleetplan::dispatcher
