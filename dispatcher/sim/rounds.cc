// Allocation rounds: what is on offer, who may take part (and, for a policy that plans ahead,
// the busy robots' prospective rows), the matrices of eq. 9 and the times (estimates.cc),
// applying the policy's answer and the round it asks for later; and the check at release that
// somebody can ever do an action.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher::sim_detail {
namespace {

constexpr double kReachSlack = 1e-9;

}  // namespace

// Capabilities get small ids as they first appear, in a task or on a robot (live mode adds both
// while it runs); every robot keeps one suitability per id.
int Engine::capability_id(const std::string& name) {
  const auto [it, inserted] =
      capability_ids_.try_emplace(name, static_cast<int>(capability_names_.size()));
  if (inserted) {
    capability_names_.push_back(name);
    for (RobotRun& robot : robots_) robot.suitability.push_back(0.0);
  }
  return it->second;
}

void Engine::index_robot(int r) {
  robots_[r].suitability.assign(capability_names_.size(), 0.0);
  for (const auto& [name, c] : scenario_.robots[r].capabilities) {
    const int id = capability_id(name);
    robots_[r].suitability[id] = c;
  }
}

bool Engine::can_ever_do(int r, int rep) const {
  const Robot& robot = scenario_.robots[r];
  if (!may_serve(r)) return false;  // out of service for good
  for (int id : actions_[rep].capability_ids) {
    if (robots_[r].suitability[id] <= 0) return false;
  }
  for (int member : actions_[rep].group) {
    const Location& where = actions_[member].action->location;
    if (robot.is_fixed()) {
      if (euclidean(robot.start.point, where.point) > robot.reach + kReachSlack) return false;
    } else if (scenario_.map.is_road_map() &&
               !std::isfinite(scenario_.map.distance(robot.start, where))) {
      return false;
    }
  }
  return true;
}

// Who can ever do the group `rep` stands for (rep.suitability); *reason says why nobody can.
void Engine::compute_offer(int id, std::string* reason) {
  const int fleet = static_cast<int>(robots_.size());
  ActionState& rep = actions_[id];
  rep.suitability.assign(fleet, 0.0);
  reason->clear();
  // Out of service with a recover or join to come still counts (faults.cc).
  auto in_service = [&](int r) { return may_serve(r); };
  for (int cap : rep.capability_ids) {
    bool anybody = false;
    std::string gone;  // capable robots out of service for good
    for (int r = 0; r < fleet; ++r) {
      if (robots_[r].suitability[cap] <= 0) continue;
      if (in_service(r))
        anybody = true;
      else
        gone += (gone.empty() ? "" : ", ") + scenario_.robots[r].name;
    }
    if (!anybody) {
      *reason = gone.empty() ? fmt::format("no robot has capability {}", capability_names_[cap])
                             : fmt::format(
                                   "no robot in service has capability {} (out of "
                                   "service: {})",
                                   capability_names_[cap], gone);
      return;
    }
  }
  bool capable = false;
  bool ever = false;
  bool reachable_mobile = false;
  std::string gone;  // robots able to do it all, out of service for good
  for (int r = 0; r < fleet; ++r) {
    const bool has_all = std::all_of(rep.capability_ids.begin(), rep.capability_ids.end(),
                                     [&](int cap) { return robots_[r].suitability[cap] > 0; });
    if (!has_all) continue;
    if (!in_service(r)) {
      gone += (gone.empty() ? "" : ", ") + scenario_.robots[r].name;
      continue;
    }
    capable = true;
    if (!scenario_.robots[r].is_fixed()) reachable_mobile = true;
    if (can_ever_do(r, id)) {
      ever = true;
      rep.suitability[r] = robots_[r].suitability[rep.capability_ids[0]];
    }
  }
  if (!capable) {
    *reason = fmt::format("no single robot can do every action of binding group {}",
                          rep.action->binding_group);
  } else if (!ever) {
    *reason = reachable_mobile ? "not connected on the road map to any capable robot"
                               : "out of reach of every capable fixed robot";
  }
  if (!ever && !gone.empty()) *reason += " (out of service: " + gone + ")";
}

void Engine::mark_impossible(int t) {
  std::vector<std::pair<int, std::string>> work;
  for (int id : tasks_[t].actions) {
    if (actions_[id].group_rep != id) continue;
    std::string reason;
    compute_offer(id, &reason);
    if (!reason.empty()) {
      for (int member : actions_[id].group) work.emplace_back(member, reason);
    }
  }
  propagate_impossible(std::move(work));
  check_separations(tasks_[t].actions);  // two robots needed where one can do both
}

// Whatever depends on an impossible action, or shares its binding group, is impossible too.
void Engine::propagate_impossible(std::vector<std::pair<int, std::string>> work) {
  while (!work.empty()) {
    auto [id, reason] = std::move(work.back());
    work.pop_back();
    ActionState& state = actions_[id];
    if (state.status == ActionStatus::kImpossible || state.status == ActionStatus::kDone ||
        state.status == ActionStatus::kReplaced)
      continue;
    if (state.status == ActionStatus::kHeld && !drop_held(id, reason)) continue;
    state.status = ActionStatus::kImpossible;
    state.reason = reason;
    emit(EventKind::kActionUnassignable, -1, id, reason);
    release_reservations(id);
    for (int waiter : state.completion_waiters) {
      if (!tasks_[waiter].reason.empty()) continue;
      tasks_[waiter].reason =
          fmt::format("its goal counts on {}/{}, which cannot be done ({})",
                      scenario_.tasks[state.task].id, state.action->name, reason);
    }
    const std::string because =
        fmt::format("depends on an action that cannot be done ({})", state.action->name);
    for (int succ : state.successors) work.emplace_back(succ, because);
    for (int member : actions_[state.group_rep].group) {
      work.emplace_back(member,
                        fmt::format("its binding group holds an action that cannot be done ({})",
                                    state.action->name));
    }
  }
}

Engine::BidOrigin Engine::bid_origin(int r) const {
  const Robot& robot = scenario_.robots[r];
  const RobotRun& run = robots_[r];
  if (robot.is_fixed()) return {robot.start, 0, true};
  if (run.state == RobotState::kTravelling && scenario_.map.is_road_map()) {
    return {run.destination, (run.arrive - now_) * robot.speed, false};
  }
  return {current_location(r), 0, false};
}

double Engine::bid_distance(const BidOrigin& origin, int action) const {
  const Location& where = actions_[action].action->location;
  if (origin.fixed) return euclidean(origin.from.point, where.point);
  return origin.trip_rest + scenario_.map.distance(origin.from, where);
}

int Engine::allocation_round() {
  const auto started = std::chrono::steady_clock::now();
  open_reps_.erase(
      std::remove_if(open_reps_.begin(), open_reps_.end(),
                     [&](int id) { return actions_[id].status != ActionStatus::kOpen; }),
      open_reps_.end());
  if (open_reps_.empty()) return 0;
  RoundProblem problem;
  problem.time = now_;
  problem.epsilon = epsilon_;
  // In a simulation whose queue holds nothing but rounds asked for, no event would make an action
  // put off any readier: nothing may be put off (in live mode the robots' reports are the events).
  problem.may_defer = external_ || queue_.size() > static_cast<std::size_t>(wakes_in_queue_);
  bool emergency_offered = false;
  for (int id : open_reps_) {
    const Task& task = scenario_.tasks[actions_[id].task];
    OfferedAction offered;
    offered.id = id;
    offered.emergency = task.is_emergency();
    offered.price_base = task.price_base;
    offered.priority = static_cast<double>(static_cast<int>(task.priority));
    problem.actions.push_back(offered);
    emergency_offered = emergency_offered || task.is_emergency();
  }
  std::vector<char> waiting;
  for (int r = 0; r < static_cast<int>(robots_.size()); ++r) {
    const RobotRun& run = robots_[r];
    if (run.state == RobotState::kFailed) continue;
    if (temporal_.reserved(r)) continue;  // stays with an action (Action::present)
    const int priority =
        run.target >= 0 ? static_cast<int>(scenario_.tasks[actions_[run.target].task].priority) : 1;
    Candidate candidate;
    candidate.robot = r;
    candidate.availability = availability(run.state, priority);
    candidate.holds_any = !run.agenda.empty();
    if (policy_->considers(candidate, emergency_offered)) {
      problem.robots.push_back(candidate);
      waiting.push_back(run.state == RobotState::kWaiting);
    }
  }
  // Busy robots' next free moments (policies that plan ahead): only robots an event will free -
  // travelling or executing - so that an action kept for one is offered again when it is.
  if (problem.may_defer && policy_->plans_ahead()) {
    for (int r = 0; r < static_cast<int>(robots_.size()); ++r) {
      const RobotRun& run = robots_[r];
      if (temporal_.reserved(r) || run.agenda.empty()) continue;
      if (run.state != RobotState::kTravelling && run.state != RobotState::kExecuting) continue;
      Candidate candidate;
      candidate.robot = r;
      candidate.holds_any = true;
      candidate.prospective = true;
      problem.robots.push_back(candidate);
      waiting.push_back(0);
    }
  }
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  if (n == 0) return 0;
  problem.suitability.setZero(n, m);
  // A policy that values time reads arrival times instead (fill_round_times).
  const bool distances = !policy_->values_time();
  if (distances) problem.distance.setConstant(n, m, std::numeric_limits<double>::infinity());
  std::vector<BidOrigin> origins;
  if (distances) {
    for (int i = 0; i < n; ++i) origins.push_back(bid_origin(problem.robots[i].robot));
  }
  for (int j = 0; j < m; ++j) {  // column by column, as the matrices are laid out
    const int id = problem.actions[j].id;
    const bool is_ready = ready(id);
    const std::vector<double>& capable = actions_[id].suitability;  // 0: never this robot
    for (int i = 0; i < n; ++i) {
      // A waiting robot may serve another action and come back (docs/method.md) - one it can start
      // on arrival. Taking one that must wait too would only park it elsewhere, holding work
      // other robots could do.
      if (waiting[i] && !is_ready) continue;
      const int r = problem.robots[i].robot;
      const double c = capable[r];
      if (c <= 0) continue;
      // Separated actions never on one robot at once: c = 0 for every policy (temporal plans).
      if (temporal_.separation_blocks(r, id)) continue;
      problem.suitability(i, j) = c;
      if (distances) problem.distance(i, j) = bid_distance(origins[i], id);
    }
  }
  if (policy_->values_time()) estimates_.fill_round_times(problem);
  const RoundAssignment answer = policy_->allocate(problem);
  int assigned = 0;
  for (int j = 0; j < m; ++j) {
    const int i = answer.robot_of_action[j];
    if (i < 0 || problem.robots[i].prospective) continue;  // kept on offer for a busy robot
    // A policy giving one robot two separated actions in a round: the second waits.
    if (temporal_.separation_blocks(problem.robots[i].robot, problem.actions[j].id)) continue;
    assign(problem.robots[i].robot, problem.actions[j].id);
    ++assigned;
  }
  // Put off until later: a round then, unless one is queued already by that time.
  if (answer.wake_at > now_ && std::isfinite(answer.wake_at) &&
      !(wake_queued_ > now_ && wake_queued_ <= answer.wake_at)) {
    push(answer.wake_at, QueuedKind::kWake, 0, 0);
    wake_queued_ = answer.wake_at;
  }
  RoundStatistics stats;
  stats.time = now_;
  stats.actions = m;
  stats.bidders = answer.bidders;
  stats.iterations = answer.iterations;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  stats.total_value = answer.total_value;
  result_.rounds.push_back(stats);
  emit(EventKind::kAuction, -1, -1,
       fmt::format("actions={} bidders={} iterations={} assigned={} value={:.3f}", m,
                   answer.bidders, answer.iterations, assigned, answer.total_value));
  if (options_.log_rounds) {
    spdlog::debug("{} round at {:.2f}: {} actions, {} robots, {} assigned", policy_->name(), now_,
                  m, n, assigned);
  }
  return assigned;
}

void Engine::assign(int r, int rep) {
  RobotRun& robot = robots_[r];
  const std::vector<int>& group = actions_[rep].group;
  actions_[rep].suitability = {};  // only needed while on offer
  for (int member : group) {
    actions_[member].status = ActionStatus::kHeld;
    actions_[member].robot = r;
    emit(EventKind::kAssigned, r, member,
         member == rep ? std::string() : fmt::format("bound to {}", actions_[rep].action->name));
  }
  // Won actions go first: the robot serves them, then comes back to what it held.
  robot.agenda.insert(robot.agenda.begin(), group.begin(), group.end());
  dirty_[r] = 1;
}

}  // namespace fleetplan::dispatcher::sim_detail
