// The JSON-lines protocol of `fleetplan serve` (the reference is docs/live.md).
//
// In: one JSON object per line, `"event"` says which: tick, task, arrived, finished, failed,
// robot_joined, robot_left, position, observe, world, end. Any event may carry `"time"`
// (minutes; the clock moves there first). Out: one JSON object per line, `"command"` says
// which: assign, goto, start, preempt, resume, cancel, unassignable, task_done,
// deadline_missed, replanned, task_failed - and the replies error (a line that cannot be
// applied, naming the field), world (the facts, to a `world` query) and summary (at the end).
//
// With a planning scenario the session keeps its world (docs/world.md): tasks given as a goal
// are planned at their release from the world as it is (steps done, observations, the steps in
// flight), a failed action's task is planned again from it, and `observe` sets or clears facts.
// A bad line never stops the session: it gets an error reply and the next line is read.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "dispatcher/io/yaml_field.h"
#include "dispatcher/live/fleet_reader.h"
#include "dispatcher/live/live_dispatcher.h"
#include "dispatcher/world/execution_check.h"
#include "planner/lifted_task.h"

namespace fleetplan::dispatcher {
class ReleasePlanner;
}

namespace fleetplan::dispatcher {

nlohmann::ordered_json command_json(const Command& command);

class LiveSession {
 public:
  // Limits (docs/live.md): a longer line, or one nested deeper, gets an error reply. Numbers
  // must be finite, fit a double and be at most 1e12 in magnitude (YamlField::number()).
  static constexpr std::size_t kMaxLineBytes = 1 << 20;
  static constexpr int kMaxDepth = 32;

  // Throws planner::InputError when a planning scenario's world does not parse or check.
  LiveSession(Fleet fleet, LiveOptions options);
  ~LiveSession();

  // One input line -> the lines to write (commands, or one error reply). Blank lines and lines
  // starting with '#' are ignored. Never throws for bad input.
  std::vector<std::string> handle_line(std::string_view line);
  // A batch of lines (line_batches.h) in order: their replies, one after another. Lines after
  // an `end` are not read.
  std::vector<std::string> handle_lines(const std::vector<std::string>& lines);
  // The same, each line's replies handed to `sink` as soon as that line is answered (serve
  // writes them then: the first line of a batch is not kept waiting for the last).
  using ReplySink = std::function<void(const std::vector<std::string>& replies)>;
  void handle_lines(const std::vector<std::string>& lines, const ReplySink& sink);
  bool ended() const { return ended_; }  // after an `end` event
  std::uint64_t last_seq() const { return last_seq_; }
  std::uint64_t lines_written() const { return written_; }
  // The summary reply: tasks done, total wait (the paper's metric) and per-robot figures; with
  // a world, the execution check of the session (its steps replayed with the observations, as
  // after a simulated run) and the invariants. Ends the session.
  std::string summary();

  LiveDispatcher& dispatcher() { return *dispatcher_; }

  // The session's state as bytes, and read back over a session made from the same fleet file
  // and options (session_snapshot.cc; DurableSession keeps it). Not with a world yet.
  bool can_snapshot() const;
  void save(std::ostream& out);
  void load(const std::string& state);  // throws planner::InputError when it does not read

 private:
  void apply(const YamlField& root, std::vector<std::string>* out);
  bool apply_position(const nlohmann::ordered_json& parsed);  // the common case, without apply()
  void release(const YamlField& field, const PlaceBook& places, const std::function<void()>& advance);
  // The facts of `field` (a list of ground atoms), each checked against the world.
  std::vector<planner::GroundAtom> facts_of(const YamlField& field) const;
  ReleasePlanner& world(const char* field) const;  // LiveError without a world
  std::string world_reply() const;
  std::string error_reply(const std::string& field, const std::string& message, int column) const;
  std::string number(std::string line);  // the line with its number, "n", first

  Map map_;  // the fleet's map, owned here so that places stay valid
  std::map<std::string, Location> places_;
  std::shared_ptr<const PlanningScenario> planning_;  // null: tasks list their actions
  std::unique_ptr<ReleasePlanner> planner_;  // plans at release, keeps the world; before dispatcher_
  std::unique_ptr<LiveDispatcher> dispatcher_;
  std::vector<Observation> observations_;  // for the execution check at the end
  // Sensing: the facts in the world now, and in the record the check replays.
  void observe(const std::vector<planner::GroundAtom>& set,
               const std::vector<planner::GroundAtom>& clear);
  int line_number_ = 0;
  std::uint64_t last_seq_ = 0;  // the highest `seq` answered
  std::uint64_t written_ = 0;   // lines written (each one's "n")
  bool ended_ = false;
};

}  // namespace fleetplan::dispatcher
