// bench_live: the crash test of `fleetplan serve --state` (crash_harness.h) at benchmark size -
// a generated session of --tasks tasks (robots leaving, rejoining and failing actions), the
// server killed with SIGKILL at --kills random points and restarted each time; a line per
// session, then the totals. Exit 1 when a reply is missing, differs or is extra.
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <filesystem>
#include <iostream>

#include "bench/common/command_line.h"
#include "bench/live/crash_harness.h"

namespace po = boost::program_options;
using namespace fleetplan::bench;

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
      "dir", po::value(&dir)->default_value(dir), "where the fleet and state files go");
  po::variables_map vm;
  if (const int code = parse_command_line(argc, argv, options, "bench_live", vm); code >= 0) {
    return code;
  }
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
