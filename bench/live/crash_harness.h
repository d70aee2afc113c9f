// The crash test of `fleetplan serve --state` (docs/live.md, "Durable state"): a generated
// session (live_session.h) is fed to the executable, which is killed with SIGKILL at random
// points - while it reads, journals, plans, answers - and restarted with the same state file
// each time. The bridge side does what a bridge must: after each restart it reads `resumed`,
// sends again from the line after its `seq`, and keeps the replies by their number `n`. At the
// end every reply must be the uninterrupted session's, with no number missing and none with
// other text: no task lost, none done twice, the same robots and summary.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bench/live/live_session.h"

namespace fleetplan::bench {

struct CrashOptions {
  int kills = 25;
  std::uint64_t seed = 1;  // kill points and delays
  int max_burst = 60;      // lines written before a kill, at most
  double max_delay_ms = 3;  // then the kill comes after a random delay up to this
  // The server's --compact-after: small, so that kills come before, during and after
  // compactions (the uninterrupted replies are a session's without compaction).
  std::size_t compact_after = 8;
  // The server's --snapshot-after: small, so that kills come around snapshots too.
  std::uint64_t snapshot_after = 100;
};

struct CrashOutcome {
  int kills = 0;
  int restarts = 0;
  int torn = 0;                 // restarts that found a torn record (and dropped it)
  std::size_t replies = 0;      // the uninterrupted session's
  int missing = 0;              // of those, never seen
  int different = 0;            // seen with other text
  int extra = 0;                // numbers the uninterrupted session does not have
  int resent_lines = 0;         // input lines sent again after a restart
  double seconds = 0;
  std::vector<std::string> problems;  // the first few differences, for the report
  bool ok() const { return missing == 0 && different == 0 && extra == 0 && problems.empty(); }
};

// `dir`: where the fleet file and the state go (created files are left for inspection).
CrashOutcome run_crash_test(const std::string& binary, const GeneratedSession& session,
                            const std::string& dir, const CrashOptions& options = {});

}  // namespace fleetplan::bench
