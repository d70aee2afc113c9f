#include "dispatcher/live/durable_session.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <deque>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace fleetplan::dispatcher {

DurableSession::DurableSession(Fleet fleet, LiveOptions options, const std::string& state_path,
                               std::string_view fleet_text)
    : journal_(state_path, crc32(fleet_text)),
      session_(std::make_unique<LiveSession>(std::move(fleet), std::move(options))) {
  // The replies of the last kMaxBatch lines: the last batch's may not have been written.
  std::deque<std::vector<std::string>> last;
  for (const std::string& record : journal_.records()) {
    if (session_->ended()) break;  // lines journaled in the batch of an `end` are not read
    last.push_back(session_->handle_line(record));
    if (last.size() > kMaxBatch) last.pop_front();
    ++replayed_;
  }
  journal_.forget_records();
  if (replayed_ > 0) {
    spdlog::info("state {}: {} line(s) replayed; resuming at reply {}", state_path, replayed_,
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
  session_->handle_lines(lines, sink);
}

std::vector<std::string> DurableSession::handle_lines(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  handle_lines(lines, [&](const std::vector<std::string>& replies) {
    out.insert(out.end(), replies.begin(), replies.end());
  });
  return out;
}

}  // namespace fleetplan::dispatcher
