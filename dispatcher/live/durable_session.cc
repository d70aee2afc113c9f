#include "dispatcher/live/durable_session.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

namespace fleetplan::dispatcher {

DurableSession::DurableSession(Fleet fleet, LiveOptions options, const std::string& state_path,
                               std::string_view fleet_text)
    : journal_(state_path, crc32(fleet_text)),
      session_(std::make_unique<LiveSession>(std::move(fleet), std::move(options))) {
  std::vector<std::string> last;
  for (const std::string& record : journal_.records()) {
    last = session_->handle_line(record);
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
  resume_.insert(resume_.end(), last.begin(), last.end());
}

std::vector<std::string> DurableSession::handle_line(std::string_view line) {
  journal_.append(line);  // write-ahead: durable before anything it causes is written
  return session_->handle_line(line);
}

}  // namespace fleetplan::dispatcher
