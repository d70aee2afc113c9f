// The offers and rounds part (offers.h): who can ever do a group, and the RoundProblem of a
// round - what is on offer, who may take part, the matrices of eq. 9 or the times (estimates.cc).
#include "dispatcher/sim/offers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetplan::dispatcher::sim_detail {
namespace {

constexpr double kReachSlack = 1e-9;

}  // namespace

Offers::Offers(View view, std::unique_ptr<Policy> policy, double epsilon)
    : view_(std::move(view)), policy_(std::move(policy)), epsilon_(epsilon) {}

// Capabilities get small ids as they first appear, in a task or on a robot (live mode adds both
// while it runs); every robot keeps one c per id.
int Offers::capability_id(const std::string& name) {
  const auto [it, inserted] =
      capability_ids_.try_emplace(name, static_cast<int>(capability_names_.size()));
  if (inserted) {
    capability_names_.push_back(name);
    for (std::vector<double>& row : robot_capabilities_) row.push_back(0.0);
  }
  return it->second;
}

void Offers::index_robot(int r) {
  if (static_cast<int>(robot_capabilities_.size()) <= r) robot_capabilities_.resize(r + 1);
  robot_capabilities_[r].assign(capability_names_.size(), 0.0);
  for (const auto& [name, c] : view_.scenario.robots[r].capabilities) {
    const int id = capability_id(name);
    robot_capabilities_[r][id] = c;
  }
}

bool Offers::can_ever_do(int r, int rep) const {
  const Robot& robot = view_.scenario.robots[r];
  if (!view_.may_serve(r)) return false;  // out of service for good
  const std::vector<ActionState>& actions = view_.actions;
  for (int id : actions[rep].capability_ids) {
    if (robot_capabilities_[r][id] <= 0) return false;
  }
  const Map& map = view_.scenario.map;
  for (int member : actions[rep].group) {
    const Location& where = actions[member].action->location;
    if (robot.is_fixed()) {
      if (euclidean(robot.start.point, where.point) > robot.reach + kReachSlack) return false;
    } else if (map.is_road_map() && !std::isfinite(map.distance(robot.start, where))) {
      return false;
    }
  }
  return true;
}

std::string Offers::compute(int id) {
  const int fleet = static_cast<int>(view_.robots.size());
  const std::vector<Robot>& robots = view_.scenario.robots;
  ActionState& rep = view_.actions[id];
  rep.suitability.assign(fleet, 0.0);
  // Out of service with a recover or join to come still counts (view_.may_serve, faults.cc).
  for (int cap : rep.capability_ids) {
    bool anybody = false;
    std::string gone;  // capable robots out of service for good
    for (int r = 0; r < fleet; ++r) {
      if (robot_capabilities_[r][cap] <= 0) continue;
      if (view_.may_serve(r))
        anybody = true;
      else
        gone += (gone.empty() ? "" : ", ") + robots[r].name;
    }
    if (!anybody) {
      return gone.empty() ? fmt::format("no robot has capability {}", capability_names_[cap])
                          : fmt::format(
                                "no robot in service has capability {} (out of "
                                "service: {})",
                                capability_names_[cap], gone);
    }
  }
  bool capable = false;
  bool ever = false;
  bool reachable_mobile = false;
  std::string gone;  // robots able to do it all, out of service for good
  for (int r = 0; r < fleet; ++r) {
    const bool has_all = std::all_of(rep.capability_ids.begin(), rep.capability_ids.end(),
                                     [&](int cap) { return robot_capabilities_[r][cap] > 0; });
    if (!has_all) continue;
    if (!view_.may_serve(r)) {
      gone += (gone.empty() ? "" : ", ") + robots[r].name;
      continue;
    }
    capable = true;
    if (!robots[r].is_fixed()) reachable_mobile = true;
    if (can_ever_do(r, id)) {
      ever = true;
      rep.suitability[r] = robot_capabilities_[r][rep.capability_ids[0]];
    }
  }
  std::string reason;
  if (!capable) {
    reason = fmt::format("no single robot can do every action of binding group {}",
                         rep.action->binding_group);
  } else if (!ever) {
    reason = reachable_mobile ? "not connected on the road map to any capable robot"
                              : "out of reach of every capable fixed robot";
  }
  if (!ever && !gone.empty()) reason += " (out of service: " + gone + ")";
  return reason;
}

void Offers::robot_joined(int r) {
  for (int id : open_reps_) {
    ActionState& rep = view_.actions[id];
    if (rep.status != ActionStatus::kOpen) continue;
    rep.suitability.resize(view_.robots.size(), 0.0);
    rep.suitability[r] = can_ever_do(r, id) ? robot_capabilities_[r][rep.capability_ids[0]] : 0.0;
  }
}

Offers::Impossible Offers::recheck() {
  Impossible impossible;
  for (int id : open_reps_) {
    if (view_.actions[id].status != ActionStatus::kOpen) continue;
    const std::string why = compute(id);
    if (!why.empty()) {
      for (int member : view_.actions[id].group) impossible.emplace_back(member, why);
    }
  }
  return impossible;
}

void Offers::restrict_to(int rep, int robot) {
  std::vector<double>& suitability = view_.actions[rep].suitability;
  for (int other = 0; other < static_cast<int>(suitability.size()); ++other) {
    if (other != robot) suitability[other] = 0;
  }
}

void Offers::open(const std::vector<int>& reps) {
  open_reps_.insert(open_reps_.end(), reps.begin(), reps.end());
}

void Offers::open_once(int rep) {
  if (std::find(open_reps_.begin(), open_reps_.end(), rep) == open_reps_.end()) {
    open_reps_.push_back(rep);
  }
}

Offers::BidOrigin Offers::bid_origin(int r) const {
  const Robot& robot = view_.scenario.robots[r];
  const RobotRun& run = view_.robots[r];
  if (robot.is_fixed()) return {robot.start, 0, true};
  if (run.state == RobotState::kTravelling && view_.scenario.map.is_road_map()) {
    return {run.destination, (run.arrive - view_.now) * robot.speed, false};
  }
  return {view_.current_location(r), 0, false};
}

double Offers::bid_distance(const BidOrigin& origin, int action) const {
  const Location& where = view_.actions[action].action->location;
  if (origin.fixed) return euclidean(origin.from.point, where.point);
  return origin.trip_rest + view_.scenario.map.distance(origin.from, where);
}

// Who takes part: every robot in service and not reserved that the policy considers (waiting[i]:
// robot i waits at an action); then, for a policy that plans ahead, the busy robots an event will
// free - travelling or executing - so that an action kept for one is offered again when it is.
void Offers::add_candidates(RoundProblem& problem, std::vector<char>& waiting) const {
  const std::vector<RobotRun>& robots = view_.robots;
  const bool emergency_offered = std::any_of(problem.actions.begin(), problem.actions.end(),
                                             [](const OfferedAction& a) { return a.emergency; });
  for (int r = 0; r < static_cast<int>(robots.size()); ++r) {
    const RobotRun& run = robots[r];
    if (run.state == RobotState::kFailed) continue;
    if (view_.temporal.reserved(r)) continue;  // stays with an action (Action::present)
    const int priority =
        run.target >= 0
            ? static_cast<int>(view_.scenario.tasks[view_.actions[run.target].task].priority)
            : 1;
    Candidate candidate;
    candidate.robot = r;
    candidate.availability = availability(run.state, priority);
    candidate.holds_any = !run.agenda.empty();
    if (policy_->considers(candidate, emergency_offered)) {
      problem.robots.push_back(candidate);
      waiting.push_back(run.state == RobotState::kWaiting);
    }
  }
  if (!problem.may_defer || !policy_->plans_ahead()) return;
  for (int r = 0; r < static_cast<int>(robots.size()); ++r) {
    const RobotRun& run = robots[r];
    if (view_.temporal.reserved(r) || run.agenda.empty()) continue;
    if (run.state != RobotState::kTravelling && run.state != RobotState::kExecuting) continue;
    Candidate candidate;
    candidate.robot = r;
    candidate.holds_any = true;
    candidate.prospective = true;
    problem.robots.push_back(candidate);
    waiting.push_back(0);
  }
}

// c (and d, for a policy that reads distances) per robot and action, column by column as the
// matrices are laid out.
void Offers::fill_values(RoundProblem& problem, const std::vector<char>& waiting) const {
  const int n = static_cast<int>(problem.robots.size());
  const int m = static_cast<int>(problem.actions.size());
  problem.suitability.setZero(n, m);
  // A policy that values time reads arrival times instead (fill_round_times).
  const bool distances = !policy_->values_time();
  if (distances) problem.distance.setConstant(n, m, std::numeric_limits<double>::infinity());
  std::vector<BidOrigin> origins;
  if (distances) {
    for (int i = 0; i < n; ++i) origins.push_back(bid_origin(problem.robots[i].robot));
  }
  std::vector<int> robot_of(n);  // the rows' robots, packed (the loop below is a round's hottest)
  for (int i = 0; i < n; ++i) robot_of[i] = problem.robots[i].robot;
  for (int j = 0; j < m; ++j) {
    const int id = problem.actions[j].id;
    const bool is_ready = view_.ready(id);
    const double* capable = view_.actions[id].suitability.data();  // 0: never this robot
    // Only a temporal plan's actions can be separated (asked once per action, not per pair).
    const bool separable = view_.temporal.temporal(view_.actions[id].task);
    double* column = &problem.suitability(0, j);
    for (int i = 0; i < n; ++i) {
      // A waiting robot may serve another action and come back (docs/method.md) - one it can start
      // on arrival. Taking one that must wait too would only park it elsewhere, holding work
      // other robots could do.
      if (waiting[i] && !is_ready) continue;
      const int r = robot_of[i];
      const double c = capable[r];
      if (c <= 0) continue;
      // Separated actions never on one robot at once: c = 0 for every policy (temporal plans).
      if (separable && view_.temporal.separation_blocks(r, id)) continue;
      column[i] = c;
      if (distances) problem.distance(i, j) = bid_distance(origins[i], id);
    }
  }
}

Offers::Round Offers::run(bool may_defer) {
  const std::vector<ActionState>& actions = view_.actions;
  open_reps_.erase(
      std::remove_if(open_reps_.begin(), open_reps_.end(),
                     [&](int id) { return actions[id].status != ActionStatus::kOpen; }),
      open_reps_.end());
  Round round;
  if (open_reps_.empty()) return round;
  RoundProblem& problem = round.problem;
  problem.time = view_.now;
  problem.epsilon = epsilon_;
  problem.may_defer = may_defer;
  for (int id : open_reps_) {
    const Task& task = view_.scenario.tasks[actions[id].task];
    OfferedAction offered;
    offered.id = id;
    offered.emergency = task.is_emergency();
    offered.price_base = task.price_base;
    offered.priority = static_cast<double>(static_cast<int>(task.priority));
    problem.actions.push_back(offered);
  }
  std::vector<char> waiting;
  add_candidates(problem, waiting);
  if (problem.robots.empty()) return round;
  fill_values(problem, waiting);
  if (policy_->values_time()) {
    view_.estimates.fill_round_times(problem, policy_->candidates_per_action());
  }
  round.answer = policy_->allocate(problem);
  round.held = true;
  return round;
}

}  // namespace fleetplan::dispatcher::sim_detail
