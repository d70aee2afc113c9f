// `fleetplan serve --state PATH` (docs/live.md, "Durable state"): a LiveSession whose input
// lines are journaled (journal.h) before their replies are written. Opened on an existing
// journal it replays it - the session is deterministic given its lines, so it is then exactly
// where it was: robots, tasks, holdings, agendas, the clock, the world, the line and reply
// numbers, the last `seq`. It always says where it stands first - a `resumed` line (lines 0 on
// a new state) - followed by the replies of the last kMaxBatch journaled lines again: a batch
// is journaled with one fsync before its replies are written (group commit), so a crash may
// take the replies of a whole batch with it; a bridge skips the numbers it has seen.
//
// Every `snapshot_after` lines (after a batch) the session's state is written to a snapshot
// beside the journal and the journal starts afresh, so a session left running keeps a bounded
// state file and restarts from the snapshot plus the lines after it. A session with a world
// is not snapshotted yet: its journal keeps every line.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dispatcher/live/journal.h"
#include "dispatcher/live/protocol.h"

namespace fleetplan::dispatcher {

class DurableSession {
 public:
  // Lines journaled together, at most (cmd_serve reads batches of this size).
  static constexpr std::size_t kMaxBatch = 64;

  // `fleet_text`: the fleet file's text, which the journal is bound to. Throws as Journal and
  // LiveSession do.
  DurableSession(Fleet fleet, LiveOptions options, const std::string& state_path,
                 std::string_view fleet_text, std::uint64_t snapshot_after = kSnapshotAfter);
  static constexpr std::uint64_t kSnapshotAfter = 20000;  // lines; 0: never

  // The first lines to write: `resumed`, and the replies to the last journaled lines again.
  const std::vector<std::string>& resume_lines() const { return resume_; }
  // Journals the lines (durable together, at most kMaxBatch of them), then answers them in
  // order: their replies, one after another.
  std::vector<std::string> handle_lines(const std::vector<std::string>& lines);
  // The same, each line's replies to `sink` as soon as it is answered (after the journal write:
  // every line of the batch is durable before any reply goes out).
  void handle_lines(const std::vector<std::string>& lines, const LiveSession::ReplySink& sink);
  std::vector<std::string> handle_line(std::string_view line) {
    return handle_lines({std::string(line)});
  }
  std::string summary() { return session_->summary(); }
  bool ended() const { return session_->ended(); }
  LiveSession& session() { return *session_; }
  std::size_t replayed() const { return replayed_; }    // lines restored: snapshot and journal
  std::size_t snapshots() const { return snapshots_; }  // written by this process

 private:
  void snapshot();

  std::string snapshot_path_;
  std::uint32_t fleet_ = 0;
  Journal journal_;
  std::unique_ptr<LiveSession> session_;
  std::vector<std::string> resume_;
  std::size_t replayed_ = 0;
  std::uint64_t lines_ = 0;           // journaled so far, in the snapshot and after it
  std::uint64_t snapshot_after_ = 0;  // lines
  std::size_t snapshots_ = 0;
};

}  // namespace fleetplan::dispatcher
