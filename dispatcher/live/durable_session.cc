#include "dispatcher/live/durable_session.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace fleetplan::dispatcher {

DurableSession::DurableSession(Fleet fleet, LiveOptions options, const std::string& state_path,
                               std::string_view fleet_text, std::uint64_t snapshot_after)
    : snapshot_path_(snapshot_path(state_path)),
      fleet_(crc32(fleet_text)),
      journal_(state_path, fleet_),
      session_(std::make_unique<LiveSession>(std::move(fleet), std::move(options))),
      snapshot_after_(snapshot_after) {
  // The snapshot holds the session's first lines; the journal, from its base on. A crash
  // between writing a snapshot and starting the journal afresh leaves an older journal: the
  // lines the snapshot holds are skipped.
  const std::optional<Snapshot> snapshot = read_snapshot(snapshot_path_, fleet_);
  std::size_t skip = 0;
  if (snapshot) {
    if (journal_.base() > snapshot->lines ||
        snapshot->lines - journal_.base() > journal_.records().size()) {
      throw planner::InputError(
          {state_path, 1, 1, ""},
          fmt::format("the state file '{}' goes on from line {}, its snapshot '{}' holds {} "
                      "lines: they do not belong together (remove both to start a new state)",
                      state_path, journal_.base(), snapshot_path_, snapshot->lines));
    }
    session_->load(snapshot->state);
    skip = snapshot->lines - journal_.base();
    lines_ = snapshot->lines;
  } else if (journal_.base() > 0) {
    throw planner::InputError({state_path, 1, 1, ""},
                              fmt::format("the state file '{}' goes on from line {}, and its "
                                          "snapshot '{}' is missing",
                                          state_path, journal_.base(), snapshot_path_));
  }
  // The replies of the last kMaxBatch lines: the last batch's may not have been written.
  std::deque<std::vector<std::string>> last;
  const std::vector<std::string>& records = journal_.records();
  for (std::size_t k = skip; k < records.size(); ++k) {
    if (session_->ended()) break;  // lines journaled in the batch of an `end` are not read
    last.push_back(session_->handle_line(records[k]));
    if (last.size() > kMaxBatch) last.pop_front();
    ++replayed_;
  }
  lines_ += records.size() - skip;
  replayed_ += snapshot ? snapshot->lines : 0;
  journal_.forget_records();
  if (replayed_ > 0) {
    spdlog::info("state {}: {} line(s) restored ({} from the snapshot); resuming at reply {}",
                 state_path, replayed_, snapshot ? snapshot->lines : 0,
                 session_->lines_written() + 1);
  }
  nlohmann::ordered_json j;
  j["time"] = session_->dispatcher().now();
  j["command"] = "resumed";
  j["lines"] = replayed_;
  j["seq"] = session_->last_seq();
  j["next"] = session_->lines_written() + 1;  // the number of the next new reply
  j["dropped_bytes"] = journal_.dropped_bytes();
  resume_.push_back(j.dump());
  for (const std::vector<std::string>& replies : last) {
    resume_.insert(resume_.end(), replies.begin(), replies.end());
  }
}

void DurableSession::handle_lines(const std::vector<std::string>& lines,
                                  const LiveSession::ReplySink& sink) {
  if (lines.size() > kMaxBatch) {
    throw std::invalid_argument(
        fmt::format("a batch of {} lines (at most {})", lines.size(), kMaxBatch));
  }
  journal_.append(lines);  // write-ahead: durable before anything they cause is written
  lines_ += lines.size();
  session_->handle_lines(lines, sink);
  // Every reply of the batch is written: the snapshot may stand for its lines.
  if (snapshot_after_ > 0 && lines_ - journal_.base() >= snapshot_after_ &&
      session_->can_snapshot()) {
    snapshot();
  }
}

void DurableSession::snapshot() {
  const auto t0 = std::chrono::steady_clock::now();
  write_snapshot(snapshot_path_, fleet_, lines_, [&](std::ostream& out) { session_->save(out); });
  journal_.restart(lines_);
  ++snapshots_;
  spdlog::debug("snapshot after line {} in {:.1f} ms", lines_,
                1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

std::vector<std::string> DurableSession::handle_lines(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  handle_lines(lines, [&](const std::vector<std::string>& replies) {
    out.insert(out.end(), replies.begin(), replies.end());
  });
  return out;
}

}  // namespace fleetplan::dispatcher
