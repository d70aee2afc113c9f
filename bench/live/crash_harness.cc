#include "bench/live/crash_harness.h"

#include "bench/live/server_process.h"

#include <fmt/format.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

namespace fleetplan::bench {

namespace {

using Json = nlohmann::json;

std::uint64_t number_of(const std::string& reply) {
  const Json j = Json::parse(reply);
  return j.value("n", std::uint64_t{0});
}

}  // namespace

CrashOutcome run_crash_test(const std::string& binary, const GeneratedSession& session,
                            const std::string& dir, const CrashOptions& options) {
  ::signal(SIGPIPE, SIG_IGN);  // writing to a killed server must not kill the harness
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::create_directories(dir);
  const std::string fleet = dir + "/fleet.yaml", state = dir + "/state.journal";
  std::ofstream(fleet) << session.fleet;
  std::filesystem::remove(state);
  std::filesystem::remove(state + ".snapshot");  // a new state: no snapshot of an old one

  std::map<std::uint64_t, std::string> reference, seen;
  for (const std::string& reply : session.replies) reference[number_of(reply)] = reply;
  CrashOutcome out;
  out.replies = reference.size();
  std::mt19937_64 rng(options.seed);
  std::size_t sent_before = 0;  // the furthest line sent so far
  for (;;) {
    ServerProcess server(binary, {"serve", "--compact-after", std::to_string(options.compact_after),
                                  "--snapshot-after", std::to_string(options.snapshot_after),
                                  "--state", state, fleet});
    const std::string first = server.first_line();
    if (first.empty()) {
      out.problems.push_back("the server wrote nothing after a restart");
      break;
    }
    const Json resumed = Json::parse(first);
    if (resumed.value("command", "") != "resumed") {
      out.problems.push_back("the first line is not `resumed`: " + first);
      break;
    }
    out.torn += resumed.value("dropped_bytes", 0) > 0;
    std::size_t next = resumed.value("seq", std::size_t{0});  // lines carry seq = index + 1
    if (next < sent_before) out.resent_lines += static_cast<int>(sent_before - next);
    const bool last = out.kills >= options.kills;
    const std::size_t burst =
        last ? session.lines.size()
             : std::uniform_int_distribution<std::size_t>(1, options.max_burst)(rng);
    const std::size_t end = std::min(session.lines.size(), next + burst);
    for (; next < end; ++next) {
      if (!server.write(session.lines[next])) break;
    }
    sent_before = std::max(sent_before, next);
    if (last) {
      if (const int code = server.close_and_wait(); code != 0) {
        out.problems.push_back(fmt::format("the last run exited with {}", code));
      }
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(
          std::uniform_real_distribution<double>(0, options.max_delay_ms * 1000)(rng))));
      server.kill();
      ++out.kills;
    }
    ++out.restarts;
    for (std::size_t k = 1; k < server.lines().size(); ++k) {
      const std::string& reply = server.lines()[k];
      const std::uint64_t n = number_of(reply);
      const auto [it, fresh] = seen.emplace(n, reply);
      if (!fresh && it->second != reply) {
        ++out.different;
        if (out.problems.size() < 5) {
          out.problems.push_back(fmt::format("reply {} differs: {} / {}", n, it->second, reply));
        }
      }
    }
    if (last) break;
  }
  for (const auto& [n, reply] : reference) {
    const auto it = seen.find(n);
    if (it == seen.end()) {
      ++out.missing;
      if (out.problems.size() < 5) out.problems.push_back(fmt::format("reply {} missing", n));
    } else if (it->second != reply) {
      ++out.different;
      if (out.problems.size() < 5) {
        out.problems.push_back(fmt::format("reply {}: {} (uninterrupted: {})", n, it->second, reply));
      }
    }
  }
  for (const auto& [n, reply] : seen) out.extra += reference.count(n) == 0;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace fleetplan::bench
