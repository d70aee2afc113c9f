#include "bench/live/live_session.h"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <queue>
#include <random>

#include "dispatcher/live/fleet_reader.h"
#include "dispatcher/live/protocol.h"

namespace fleetplan::bench {

namespace {

using Json = nlohmann::json;

// What the simulated bridge has to send later: a scheduled event (a release, a robot leaving or
// rejoining) or a robot's report (arrived, finished or failed), the latter valid only while the
// robot's token for it is the one it was scheduled with.
struct Pending {
  double time = 0;
  long order = 0;
  Json event;
  std::string robot;  // reports: whose
  int kind = 0;       // 0 scheduled, 1 arrival, 2 completion
  long token = 0;
  bool operator>(const Pending& o) const { return time != o.time ? time > o.time : order > o.order; }
};

struct RobotSpec {
  std::string name;
  Json joined;  // the robot_joined payload
};

class Recorder {
 public:
  Recorder(std::uint64_t seed, const LiveSessionOptions& options)
      : rng_(seed), options_(options) {}

  GeneratedSession run() {
    GeneratedSession out;
    out.fleet = fleet();
    dispatcher::LiveOptions live;
    live.policy = options_.policy;
    dispatcher::LiveSession session(dispatcher::read_fleet(out.fleet, "generated-fleet.yaml"),
                                    live);
    schedule_tasks();
    while (!queue_.empty()) {
      Pending p = queue_.top();
      queue_.pop();
      if (p.kind == 1 && arrival_[p.robot] != p.token) continue;  // superseded or cancelled
      if (p.kind == 2 && finish_[p.robot] != p.token) continue;
      if (p.kind == 0 && p.event["event"] == "robot_joined") gone_[p.robot] = false;
      if (p.kind != 0 && gone_[p.robot]) continue;
      if (p.kind == 0 && p.event["event"] == "robot_left") {
        if (gone_[p.robot]) continue;
        gone_[p.robot] = true;
        ++arrival_[p.robot];
        ++finish_[p.robot];
      }
      now_ = std::max(now_, p.time);
      if (p.kind == 0 && p.event["event"] == "positions") {
        // Every robot in service says where it is (where it last arrived).
        for (const RobotSpec& r : robots_) {
          if (gone_[r.name]) continue;
          Json position{{"event", "position"}, {"robot", r.name}, {"time", now_},
                        {"position", at_.count(r.name) ? at_[r.name] : r.joined["position"]}};
          position["seq"] = static_cast<std::uint64_t>(out.lines.size() + 1);
          out.lines.push_back(position.dump());
          std::vector<std::string> replies = session.handle_line(out.lines.back());
          out.replies_of.push_back(static_cast<int>(replies.size()));
          for (std::string& reply : replies) answer(reply, out);
        }
        if (!queue_.empty()) push(now_ + options_.position_tick, p.event);
        continue;
      }
      Json event = p.event;
      event["time"] = now_;
      event["seq"] = static_cast<std::uint64_t>(out.lines.size() + 1);
      const std::string line = event.dump();
      out.lines.push_back(line);
      std::vector<std::string> replies = session.handle_line(line);
      out.replies_of.push_back(static_cast<int>(replies.size()));
      for (std::string& reply : replies) answer(reply, out);
    }
    out.replies.push_back(session.summary());
    out.tasks_done = Json::parse(out.replies.back())["tasks_done"].get<int>();
    return out;
  }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }

  std::string fleet() {
    std::string text = "name: generated\nrobots:\n";
    for (int r = 1; r <= options_.robots; ++r) {
      RobotSpec spec;
      spec.name = fmt::format("r{}", r);
      Json caps{{"move", std::round(uniform(0.5, 1) * 100) / 100}};
      if (r % 2 == 0) caps["pick"] = std::round(uniform(0.5, 1) * 100) / 100;
      const double x = std::round(uniform(0, options_.side)), y = std::round(uniform(0, options_.side));
      const double speed = std::round(uniform(1, 2) * 10) / 10;
      spec.joined = {{"name", spec.name}, {"capabilities", caps}, {"position", {x, y}},
                     {"speed", speed}};
      text += fmt::format("  - {{name: {}, capabilities: {}, position: [{}, {}], speed: {}}}\n",
                          spec.name, caps.dump(), x, y, speed);
      robots_.push_back(spec);
    }
    return text;
  }

  void push(double time, Json event, const std::string& robot = {}, int kind = 0, long token = 0) {
    queue_.push({time, order_++, std::move(event), robot, kind, token});
  }

  void schedule_tasks() {
    if (options_.position_tick > 0) push(options_.position_tick, {{"event", "positions"}});
    double t = 0;
    std::exponential_distribution<double> gap(1.0 / options_.mean_gap);
    for (int k = 1; k <= options_.tasks; ++k) {
      t += gap(rng_);
      Json actions = Json::array();
      const int n = std::uniform_int_distribution<int>(1, 3)(rng_);
      for (int a = 0; a < n; ++a) {
        Json action{{"name", fmt::format("a{}", a)},
                    {"capability", uniform(0, 1) < 0.6 ? "move" : "pick"},
                    {"at", {std::round(uniform(0, options_.side)), std::round(uniform(0, options_.side))}},
                    {"duration", std::round(uniform(0.5, 3) * 10) / 10}};
        if (a > 0 && uniform(0, 1) < 0.5) action["after"] = {fmt::format("a{}", a - 1)};
        actions.push_back(action);
      }
      push(t, {{"event", "task"}, {"task", {{"id", fmt::format("t{}", k)}, {"actions", actions}}}});
      if (uniform(0, 1) < options_.leave_probability) {
        const RobotSpec& r = robots_[std::uniform_int_distribution<std::size_t>(0, robots_.size() - 1)(rng_)];
        push(t + uniform(0, 1), {{"event", "robot_left"}, {"robot", r.name}, {"reason", "battery"}});
        push(t + uniform(5, 15), {{"event", "robot_joined"}, {"robot", r.joined}});
      }
    }
  }

  void answer(std::string& reply, GeneratedSession& out) {
    out.replies.push_back(reply);
    const Json c = Json::parse(reply);
    const std::string command = c.value("command", "");
    const std::string robot = c.value("robot", "");
    const double t = c.value("time", now_);
    const std::string what = c.value("task", "") + "/" + c.value("action", "");
    if (command == "goto") {
      at_[robot] = c["at"];  // where it will stand
      arrival_for_[robot] = what;
      const long token = ++arrival_[robot];
      push(t + uniform(0.5, 3), {{"event", "arrived"}, {"robot", robot}}, robot, 1, token);
    } else if (command == "start") {
      finish_for_[robot] = what;
      const long token = ++finish_[robot];
      const double duration = c["duration"].get<double>();
      if (uniform(0, 1) < options_.failure_probability) {
        push(t + duration / 2, {{"event", "failed"}, {"robot", robot}, {"reason", "dropped it"}},
             robot, 2, token);
      } else {
        push(t + duration,
             {{"event", "finished"}, {"robot", robot}, {"task", c["task"]}, {"action", c["action"]}},
             robot, 2, token);
      }
    } else if (command == "preempt") {
      ++finish_[robot];
    } else if (command == "resume") {
      finish_for_[robot] = what;
      const long token = ++finish_[robot];
      push(t + c["remaining"].get<double>(),
           {{"event", "finished"}, {"robot", robot}, {"task", c["task"]}, {"action", c["action"]}},
           robot, 2, token);
    } else if (command == "cancel") {
      // What it was doing for that action is off (a held action it was not at: nothing).
      if (arrival_for_[robot] == what) ++arrival_[robot];
      if (finish_for_[robot] == what) ++finish_[robot];
    }
  }

  std::mt19937_64 rng_;
  LiveSessionOptions options_;
  std::vector<RobotSpec> robots_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue_;
  std::map<std::string, long> arrival_, finish_;
  std::map<std::string, std::string> arrival_for_, finish_for_;  // "task/action" of each
  std::map<std::string, bool> gone_;
  std::map<std::string, Json> at_;  // where each robot last went
  double now_ = 0;
  long order_ = 0;
};

}  // namespace

GeneratedSession generate_live_session(std::uint64_t seed, const LiveSessionOptions& options) {
  return Recorder(seed, options).run();
}

}  // namespace fleetplan::bench
