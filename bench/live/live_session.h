// Generated live sessions (docs/live.md): a fleet file and the lines a bridge sends to
// `fleetplan serve` for it - tasks released over time, robots leaving, rejoining and failing
// actions, arrivals and completions answering the server's goto and start - recorded by driving
// an in-process LiveSession with a simulated bridge, so that the session is the one a real
// bridge would have sent. Every line carries `seq` (1, 2, ...). The crash test replays the lines
// through the executable, killed and restarted, and compares its replies with `replies`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fleetplan::bench {

struct LiveSessionOptions {
  int robots = 6;
  int tasks = 300;
  double mean_gap = 1.0;          // minutes between releases (exponential)
  double leave_probability = 0.02;  // per task release: a robot leaves (and rejoins later)
  double failure_probability = 0.05;  // of a start: the robot reports failed instead
  double side = 40;               // the map is side x side
  double position_tick = 0;       // > 0: a position update for every robot every this many minutes
  std::string policy = "auction";  // the server's (the bridge answers its commands)
};

struct GeneratedSession {
  std::string fleet;                // the fleet file's text (YAML)
  std::vector<std::string> lines;   // the events, in order, each with its seq
  std::vector<std::string> replies;  // the server's replies to them, and the summary
  std::vector<int> replies_of;      // per line: how many replies it got
  int tasks_done = 0;
};

GeneratedSession generate_live_session(std::uint64_t seed, const LiveSessionOptions& options = {});

}  // namespace fleetplan::bench
