// bench_live: `fleetplan serve` under test.
// - The crash test of `--state` (crash_harness.h) at benchmark size: a generated session of
//   --tasks tasks (robots leaving, rejoining and failing actions), the server killed with
//   SIGKILL at --kills random points and restarted each time; a line per session, then the
//   totals. Exit 1 when a reply is missing, differs or is extra.
// - --load: a generated session with a position update for every robot every --tick minutes,
//   replayed through the server as fast as it reads (or at --rate events/s), without and with
//   --state: events per second, the time from an event written to its last reply read (median,
//   99th percentile; the events that have replies), resident memory over the run.
// - --load --in-process: the same session through a LiveSession in this process, each line
//   timed on its own (no pipe, no queue): per kind of event its count, median, 99th percentile
//   and longest - what the server spends on each.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "bench/common/command_line.h"
#include "bench/common/statistics.h"
#include "bench/live/crash_harness.h"
#include "bench/live/server_process.h"
#include "dispatcher/live/fleet_reader.h"
#include "dispatcher/live/protocol.h"

namespace po = boost::program_options;
using namespace fleetplan::bench;

namespace {

struct LoadRun {
  double seconds = 0, events_per_second = 0, p50_ms = 0, p99_ms = 0;
  // Resident memory once a tenth of the events are in, the most after that, and the growth
  // between the two (compaction keeps it flat: docs/live.md, "Compaction").
  long rss_tenth_kb = 0, rss_max_kb = 0;
  double rss_growth = 0;
  // --state: the state files at the end (journal and snapshot), and a restart on them: the
  // seconds until the server says where it resumes.
  std::uintmax_t journal_bytes = 0, snapshot_bytes = 0;
  double restart_seconds = 0;
  bool complete = false;
};

// When each line is written, in seconds from the start: none (0: as fast as the server reads),
// `uniform` (line k at k / rate) or `clock` (at its own simulated time, the clock scaled so that
// the lines take as long as at `rate` on average - as a fleet sends them: a tick's position
// updates together, the releases and completions between ticks spread out over the interval).
std::vector<double> send_times(const GeneratedSession& session, double rate,
                               const std::string& pace) {
  const std::size_t n = session.lines.size();
  std::vector<double> at(n, 0.0);
  if (rate <= 0 || n == 0) return at;
  if (pace == "uniform") {
    for (std::size_t k = 0; k < n; ++k) at[k] = k / rate;
    return at;
  }
  std::vector<double> minutes(n, 0.0);
  double last = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t key = session.lines[k].find("\"time\":");
    if (key != std::string::npos)
      last = std::max(last, std::strtod(session.lines[k].c_str() + key + 7, nullptr));
    minutes[k] = last;  // a line without a time is sent with the one before it
  }
  const double span = minutes.back() - minutes.front();
  const double scale = span > 0 ? (n / rate) / span : 0;  // seconds per simulated minute
  for (std::size_t k = 0; k < n; ++k) at[k] = (minutes[k] - minutes.front()) * scale;
  return at;
}

LoadRun replay(const std::string& binary, const GeneratedSession& session, const std::string& dir,
               bool state, const std::vector<double>& send_at, std::size_t compact_after) {
  using Clock = ServerProcess::Clock;
  std::filesystem::create_directories(dir);
  const std::string fleet = dir + "/fleet.yaml", journal = dir + "/load.journal";
  std::ofstream(fleet) << session.fleet;
  std::filesystem::remove(journal);
  std::filesystem::remove(journal + ".snapshot");
  std::vector<std::string> args{"serve", "--compact-after", std::to_string(compact_after)};
  if (state) args.insert(args.end(), {"--state", journal});
  args.push_back(fleet);
  ServerProcess server(binary, args);
  std::atomic<bool> done{false};
  std::atomic<std::size_t> written{0};
  std::vector<std::pair<std::size_t, long>> rss;  // (lines written by then, VmRSS)
  std::thread sampler([&] {
    while (!done) {
      rss.emplace_back(written.load(), server.resident_kb());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  std::vector<Clock::time_point> sent(session.lines.size());
  const auto t0 = Clock::now();
  for (std::size_t k = 0; k < session.lines.size(); ++k) {
    if (send_at[k] > 0)
      std::this_thread::sleep_until(t0 + std::chrono::duration<double>(send_at[k]));
    if (!server.write(session.lines[k])) break;
    sent[k] = Clock::now();
    written = k + 1;
  }
  server.close_and_wait();
  done = true;
  sampler.join();
  LoadRun out;
  const auto& lines = server.lines();
  const auto& times = server.times();
  const std::size_t first = state ? 1 : 0;  // `resumed`
  std::vector<double> latency;
  std::size_t r = first;
  for (std::size_t k = 0; k < session.lines.size() && r <= lines.size(); ++k) {
    r += static_cast<std::size_t>(session.replies_of[k]);
    if (session.replies_of[k] > 0 && r <= lines.size()) {
      latency.push_back(std::chrono::duration<double>(times[r - 1] - sent[k]).count());
    }
  }
  out.complete = lines.size() == first + session.replies.size();
  const auto end = times.empty() ? Clock::now() : times.back();
  out.seconds = std::chrono::duration<double>(end - t0).count();
  out.events_per_second = session.lines.size() / std::max(1e-9, out.seconds);
  out.p50_ms = 1e3 * quantile(latency, 0.5);
  out.p99_ms = 1e3 * quantile(latency, 0.99);
  // The pipe holds lines the server has not read yet: a sample counts from a tenth on.
  const std::size_t tenth = session.lines.size() / 10;
  for (const auto& [lines_in, kb] : rss) {
    if (kb == 0 || lines_in < tenth) continue;
    if (out.rss_tenth_kb == 0) out.rss_tenth_kb = kb;
    out.rss_max_kb = std::max(out.rss_max_kb, kb);
  }
  if (out.rss_tenth_kb > 0) {
    out.rss_growth = static_cast<double>(out.rss_max_kb) / out.rss_tenth_kb - 1;
  }
  if (state) {
    const auto size = [](const std::string& path) {
      std::error_code error;
      const std::uintmax_t bytes = std::filesystem::file_size(path, error);
      return error ? std::uintmax_t{0} : bytes;
    };
    out.journal_bytes = size(journal);
    out.snapshot_bytes = size(journal + ".snapshot");
    const auto r0 = Clock::now();
    ServerProcess again(binary, args);
    again.first_line();  // `resumed`
    out.restart_seconds = std::chrono::duration<double>(Clock::now() - r0).count();
    again.kill();
  }
  return out;
}

int run_load(const std::string& binary, const LiveSessionOptions& options, std::uint64_t seed,
             const std::string& dir, double rate, const std::string& pace,
             std::size_t compact_after) {
  if (pace != "clock" && pace != "uniform") {
    std::cerr << "bench_live: --pace is clock or uniform, not '" << pace << "'\n";
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const GeneratedSession session = generate_live_session(seed, options);
  const double generation =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t positions = 0;
  for (const std::string& line : session.lines) positions += line.find("\"position\"") != std::string::npos;
  std::cout << fmt::format(
      "session: {} robots, {} tasks ({} done), {} events ({} position updates, every {} min); "
      "generated in process in {:.1f} s ({:.0f} events/s)\n\n",
      options.robots, options.tasks, session.tasks_done, session.lines.size(), positions,
      options.position_tick, generation, session.lines.size() / generation);
  const std::vector<double> send_at = send_times(session, rate, pace);
  if (rate > 0) {
    std::cout << fmt::format("written at {} events/s on average, paced by {}\n\n", rate,
                             pace == "clock" ? "the session's clock" : "line (uniform)");
  }
  std::cout << fmt::format("{:<10} {:>10} {:>9} {:>12} {:>10} {:>10} {:>10} {:>10} {:>10}\n",
                           "serve", "events", "seconds", "events/s", "p50 ms", "p99 ms", "RSS 10%",
                           "RSS max", "growth");
  bool complete = true;
  for (const bool state : {false, true}) {
    const LoadRun run = replay(binary, session, dir, state, send_at, compact_after);
    complete = complete && run.complete;
    std::cout << fmt::format(
        "{:<10} {:>10} {:>9.2f} {:>12.0f} {:>10.3f} {:>10.3f} {:>7.1f} MB {:>7.1f} MB "
        "{:>9.1f}%{}\n",
        state ? "--state" : "plain", session.lines.size(), run.seconds, run.events_per_second,
        run.p50_ms, run.p99_ms, run.rss_tenth_kb / 1024.0, run.rss_max_kb / 1024.0,
        100 * run.rss_growth, run.complete ? "" : "  (replies missing)");
    if (state) {
      std::cout << fmt::format(
          "{:<10} state at the end: journal {:.1f} MB, snapshot {:.1f} MB; a restart on it "
          "resumes in {:.2f} s\n",
          "", run.journal_bytes / 1048576.0, run.snapshot_bytes / 1048576.0, run.restart_seconds);
    }
  }
  return complete ? 0 : 1;
}

// Each line of the session through an in-process LiveSession, timed on its own; a table by
// kind of event (the line's "event").
int run_in_process(const LiveSessionOptions& options, std::uint64_t seed,
                   std::size_t compact_after) {
  const GeneratedSession session = generate_live_session(seed, options);
  fleetplan::dispatcher::LiveOptions live;
  live.policy = options.policy;
  live.compact_after = compact_after;
  fleetplan::dispatcher::LiveSession server(
      fleetplan::dispatcher::read_fleet(session.fleet, "generated-fleet.yaml"), live);
  std::vector<std::string> kinds;
  std::vector<std::vector<double>> times;
  std::size_t replies = 0;
  for (const std::string& line : session.lines) {
    const auto t0 = std::chrono::steady_clock::now();
    replies += server.handle_line(line).size();
    const double ms =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::size_t key = line.find("\"event\":\"");
    const std::string kind =
        key == std::string::npos ? "?" : line.substr(key + 9, line.find('"', key + 9) - (key + 9));
    const std::size_t k =
        static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin());
    if (k == kinds.size()) {
      kinds.push_back(kind);
      times.emplace_back();
    }
    times[k].push_back(ms);
  }
  std::cout << fmt::format("session: {} robots, {} tasks, {} events, {} replies\n\n",
                           options.robots, options.tasks, session.lines.size(), replies);
  std::cout << fmt::format("{:<14} {:>8} {:>10} {:>10} {:>10} {:>10}\n", "event", "lines",
                           "total ms", "p50 ms", "p99 ms", "max ms");
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    double total = 0;
    for (const double t : times[k]) total += t;
    std::cout << fmt::format("{:<14} {:>8} {:>10.1f} {:>10.3f} {:>10.3f} {:>10.3f}\n", kinds[k],
                             times[k].size(), total, quantile(times[k], 0.5),
                             quantile(times[k], 0.99),
                             *std::max_element(times[k].begin(), times[k].end()));
  }
  return replies == session.replies.size() - 1 ? 0 : 1;  // the generator's also count the summary
}

}  // namespace

int main(int argc, char** argv) {
  int sessions = 1, kills = 100;
  std::uint64_t first_seed = 1;
  LiveSessionOptions session;
  session.tasks = 500;
  std::string binary = FLEETPLAN_BINARY;
  std::string dir = (std::filesystem::temp_directory_path() / "fleetplan-crash").string();
  po::options_description options("bench_live options");
  options.add_options()("help,h", "this help")(
      "sessions", po::value(&sessions)->default_value(sessions), "generated sessions")(
      "first-seed", po::value(&first_seed)->default_value(first_seed), "the first session's seed")(
      "kills", po::value(&kills)->default_value(kills), "SIGKILLs per session")(
      "tasks", po::value(&session.tasks)->default_value(session.tasks), "tasks per session")(
      "robots", po::value(&session.robots)->default_value(session.robots), "robots")(
      "binary", po::value(&binary)->default_value(binary), "the fleetplan executable")(
      "dir", po::value(&dir)->default_value(dir), "where the fleet and state files go")(
      "load", "the load benchmark instead of the crash test")(
      "tick", po::value(&session.position_tick)->default_value(1.0),
      "--load: minutes between two position updates of every robot")(
      "gap", po::value(&session.mean_gap)->default_value(session.mean_gap),
      "mean minutes between two task releases")(
      "side", po::value(&session.side)->default_value(session.side), "the map is side x side")(
      "rate", po::value<double>()->default_value(0),
      "--load: events per second written on average (0: as fast as the server reads)")(
      "pace", po::value<std::string>()->default_value("clock"),
      "--load with --rate: clock (each line at its simulated time, the clock scaled to the "
      "rate: a tick's positions together, the other events spread between ticks) or uniform "
      "(line k at k / rate: the events between two ticks come bunched after the tick's "
      "positions)")("compact-after", po::value<std::size_t>()->default_value(256),
                    "--load: the server's --compact-after (0: it never lets finished tasks go)")(
      "in-process",
      "--load: each line through a LiveSession in this process, timed on its own: per kind of "
      "event the median, 99th percentile and longest (what the server spends, without pipe "
      "or queue)")(
      "write-session",
      "--load: only write the session (DIR/fleet.yaml, DIR/session.jsonl) to "
      "replay by hand, e.g. under a profiler: fleetplan serve DIR/fleet.yaml < DIR/session.jsonl");
  po::variables_map vm;
  if (const int code = parse_command_line(argc, argv, options, "bench_live", vm); code >= 0) {
    return code;
  }
  if (vm.count("load") && vm.count("write-session")) {
    const GeneratedSession generated = generate_live_session(first_seed, session);
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/fleet.yaml") << generated.fleet;
    std::ofstream lines(dir + "/session.jsonl");
    for (const std::string& line : generated.lines) lines << line << "\n";
    std::cout << fmt::format("{}/fleet.yaml, {}/session.jsonl: {} lines\n", dir, dir,
                             generated.lines.size());
    return lines ? 0 : 1;
  }
  if (vm.count("load") && vm.count("in-process")) {
    return run_in_process(session, first_seed, vm["compact-after"].as<std::size_t>());
  }
  if (vm.count("load")) {
    return run_load(binary, session, first_seed, dir, vm["rate"].as<double>(),
                    vm["pace"].as<std::string>(), vm["compact-after"].as<std::size_t>());
  }
  session.position_tick = 0;  // the crash test's sessions have no position updates
  int bad = 0, total_kills = 0, torn = 0;
  std::size_t replies = 0;
  double seconds = 0;
  for (int s = 0; s < sessions; ++s) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(s);
    const GeneratedSession generated = generate_live_session(seed, session);
    CrashOptions crash;
    crash.kills = kills;
    crash.seed = seed;
    const CrashOutcome outcome =
        run_crash_test(binary, generated, fmt::format("{}/{}", dir, seed), crash);
    std::cout << fmt::format(
        "session {}: {} lines, {} tasks ({} done), {} replies; {} kills, {} torn records "
        "dropped, {} lines sent again; missing {}, different {}, extra {}; {:.1f} s\n",
        seed, generated.lines.size(), session.tasks, generated.tasks_done, outcome.replies,
        outcome.kills, outcome.torn, outcome.resent_lines, outcome.missing, outcome.different,
        outcome.extra, outcome.seconds);
    for (const std::string& p : outcome.problems) std::cout << "  " << p << "\n";
    bad += !outcome.ok();
    total_kills += outcome.kills;
    torn += outcome.torn;
    replies += outcome.replies;
    seconds += outcome.seconds;
  }
  std::cout << fmt::format(
      "\n== bench_live: {} session(s), {} kills, {} torn records, {} replies compared, {} "
      "session(s) with a difference, {:.1f} s\n",
      sessions, total_kills, torn, replies, bad, seconds);
  return bad > 0 ? 1 : 0;
}
