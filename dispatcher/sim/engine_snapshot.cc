// A snapshot of a live run (docs/live.md, "Durable state"): everything the engine and its parts
// keep, written with Boost.Serialization, so that `fleetplan serve --state` restarts from the
// snapshot and the lines journaled after it instead of replaying the whole session. What the
// fleet file gives (the map, the fleet events, the options) is not in it: the engine is built
// from the same file first, then its state is read over it.
//
// Every field of every struct below must be written: the static_asserts on their sizes fail the
// build when a struct grows, pointing here (the sizes are those of the x86-64 ABI that gcc and
// clang share on Debian).
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <sstream>
#include <stdexcept>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher {
namespace {

// Every field in order, to the archive or from it.
template <class Archive, class... Fields>
void fields(Archive& ar, Fields&... each) {
  (ar & ... & each);
}

}  // namespace

template <class Archive>
void serialize(Archive& ar, Point& p, unsigned) {
  static_assert(sizeof(Point) == 16);
  fields(ar, p.x, p.y);
}
template <class Archive>
void serialize(Archive& ar, Location& l, unsigned) {
  static_assert(sizeof(Location) == 56);
  fields(ar, l.name, l.point, l.waypoint);
}
template <class Archive>
void serialize(Archive& ar, Action& a, unsigned) {
  static_assert(sizeof(Action) == 288);
  fields(ar, a.name, a.capability, a.location, a.duration, a.binding_group, a.robot_type, a.actor,
         a.present, a.step, a.plan);
}
template <class Archive>
void serialize(Archive& ar, TimedOrdering& o, unsigned) {
  static_assert(sizeof(TimedOrdering) == 16);
  fields(ar, o.from, o.from_end, o.to, o.to_end);
}
template <class Archive>
void serialize(Archive& ar, ActionGraph& g, unsigned) {
  static_assert(sizeof(ActionGraph) == 72);
  fields(ar, g.actions, g.edges, g.timed_orderings);
}
template <class Archive>
void serialize(Archive& ar, TaskDependency& d, unsigned) {
  static_assert(sizeof(TaskDependency) == 72);
  fields(ar, d.before_task, d.before_action, d.action);
}
template <class Archive>
void serialize(Archive& ar, Task& t, unsigned) {
  static_assert(sizeof(Task) == 192);
  fields(ar, t.id, t.release, t.deadline, t.priority, t.price_base, t.description, t.graph,
         t.after);
}
template <class Archive>
void serialize(Archive& ar, Robot& r, unsigned) {
  static_assert(sizeof(Robot) == 184);
  fields(ar, r.name, r.type, r.capabilities, r.start, r.speed, r.reach);
}
template <class Archive>
void serialize(Archive& ar, Event& e, unsigned) {
  static_assert(sizeof(Event) == 144);
  fields(ar, e.time, e.kind, e.robot, e.task, e.action, e.detail);
}
template <class Archive>
void serialize(Archive& ar, Segment& s, unsigned) {
  static_assert(sizeof(Segment) == 128);
  fields(ar, s.robot, s.kind, s.start, s.end, s.task, s.action, s.emergency);
}
template <class Archive>
void serialize(Archive& ar, RoundStatistics& r, unsigned) {
  static_assert(sizeof(RoundStatistics) == 40);
  fields(ar, r.time, r.actions, r.bidders, r.iterations, r.seconds, r.total_value);
}
template <class Archive>
void serialize(Archive& ar, RobotMetrics& m, unsigned) {
  static_assert(sizeof(RobotMetrics) == 80);
  fields(ar, m.robot, m.wait, m.travel, m.busy, m.idle, m.actions_done, m.down);
}
template <class Archive>
void serialize(Archive& ar, CompactedRun& c, unsigned) {
  static_assert(sizeof(CompactedRun) == 200);
  fields(ar, c.robots, c.down, c.lost_work, c.makespan, c.actions_not_done, c.robot_faults,
         c.action_failures, c.replans, c.tasks_recovered, c.failed_tasks, c.tasks_total,
         c.tasks_done, c.tasks_started, c.emergencies_started, c.deadline_misses, c.response_sum,
         c.completion_sum, c.emergency_response_sum, c.tasks, c.actions, c.events, c.segments,
         c.rounds);
}

namespace sim_detail {

template <class Archive>
void serialize(Archive& ar, ActionState& s, unsigned) {
  static_assert(sizeof(ActionState) == 320);
  // s.action points into the task's graph: set again after loading (Engine::state()).
  fields(ar, s.task, s.index, s.successors, s.predecessors, s.preds_left, s.group_rep, s.group,
         s.topo_rank, s.capability_ids, s.suitability, s.status, s.robot, s.remaining, s.started,
         s.first_start, s.end, s.reason, s.completion_waiters, s.fails, s.start_waits, s.end_waits,
         s.on_start, s.on_end, s.start_announced, s.holding);
}
template <class Archive>
void serialize(Archive& ar, RobotRun& r, unsigned) {
  static_assert(sizeof(RobotRun) == 200);
  fields(ar, r.position, r.agenda, r.state, r.target, r.destination, r.depart, r.arrive,
         r.exec_start, r.token, r.segment_open, r.segment_kind, r.segment_start, r.segment_action);
}
template <class Archive>
void serialize(Archive& ar, TaskRun& t, unsigned) {
  static_assert(sizeof(TaskRun) == 120);
  fields(ar, t.actions, t.released, t.left, t.first_start, t.completion, t.done, t.missed,
         t.from_source, t.reason, t.awaits, t.plans);
}
template <class Archive>
void serialize(Archive& ar, QueuedEvent& e, unsigned) {
  static_assert(sizeof(QueuedEvent) == 32);
  fields(ar, e.time, e.kind, e.index, e.token, e.seq);
}

template <class Archive>
void Faults::serialize(Archive& ar, unsigned) {
  static_assert(sizeof(Partial) == 40);
  fields(ar, returns_);
  std::size_t count = partials_.size();
  fields(ar, count);
  partials_.resize(count);
  for (Partial& kept : partials_) fields(ar, kept.robot, kept.remaining, kept.segments);
}

template <class Archive>
void TemporalDemands::serialize(Archive& ar, unsigned) {
  static_assert(sizeof(ActionDemands) == 96);
  std::size_t count = actions_.size();
  fields(ar, count);
  actions_.resize(count);
  for (ActionDemands& d : actions_)
    fields(ar, d.separated, d.companions, d.reserves_for, d.must_precede);
  fields(ar, reserved_for_, temporal_);
}

template <class Archive>
void Offers::serialize(Archive& ar, unsigned) {
  fields(ar, capability_names_, capability_ids_, robot_capabilities_, open_reps_);
}

bool Engine::can_snapshot() const {
  return !options_.task_source && !options_.replan && replanned_graphs_.empty() && !probe_ &&
         !finished_;
}

// The run's state, in one order for writing and reading. What the fleet file and the options
// give is the engine's already; the estimates' memo is per round.
template <class Archive>
void Engine::state(Archive& ar) {
  fields(ar, scenario_.tasks, scenario_.robots, now_, done_steps_, seq_, queue_.items(), actions_,
         robots_, tasks_, dirty_, wake_queued_, wakes_in_queue_);
  fields(ar, result_.events, result_.segments, result_.rounds, result_.replanning_seconds,
         result_.compacted);
  std::string rng;
  if constexpr (Archive::is_saving::value) {
    std::ostringstream text;
    text << failure_rng_;
    rng = text.str();
  }
  fields(ar, rng);
  if constexpr (Archive::is_loading::value) {
    std::istringstream text(rng);
    text >> failure_rng_;
    queue_.reorder();
    for (ActionState& s : actions_) s.action = &scenario_.tasks[s.task].graph.actions[s.index];
    estimates_.forget();
  }
  fields(ar, faults_, temporal_, offers_);
}

void Engine::save(boost::archive::binary_oarchive& archive) {
  if (!can_snapshot()) throw std::logic_error("this run keeps state outside the engine");
  state(archive);
}

void Engine::load(boost::archive::binary_iarchive& archive) {
  if (!can_snapshot()) throw std::logic_error("this run keeps state outside the engine");
  state(archive);
}

}  // namespace sim_detail
}  // namespace fleetplan::dispatcher
