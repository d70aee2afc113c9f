#include "bench/live/crash_harness.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <thread>

namespace fleetplan::bench {

namespace {

using Json = nlohmann::json;

// One run of the server: its stdin to write, its complete stdout lines read by a thread.
class Server {
 public:
  Server(const std::string& binary, const std::string& fleet, const std::string& state) {
    int in[2], out[2];
    if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::dup2(in[0], 0);
      ::dup2(out[1], 1);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 2);
      for (int fd : {in[0], in[1], out[0], out[1], null}) ::close(fd);
      ::execl(binary.c_str(), binary.c_str(), "serve", "--state", state.c_str(), fleet.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    stdin_ = in[1];
    stdout_ = out[0];
    reader_ = std::thread([this] { read(); });
  }
  ~Server() {
    if (stdin_ >= 0) ::close(stdin_);
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (reader_.joinable()) reader_.join();
    ::close(stdout_);
  }

  // False once the server is gone (a write to a dead pipe).
  bool write(const std::string& line) {
    std::string bytes = line + "\n";
    std::string_view rest = bytes;
    while (!rest.empty()) {
      const ssize_t n = ::write(stdin_, rest.data(), rest.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return false;
      rest.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
  }
  // The first line (`resumed`), waiting for it.
  std::string first_line() {
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!lines_.empty() || eof_) return lines_.empty() ? std::string() : lines_.front();
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  void kill() {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    finish();
  }
  int close_and_wait() {
    ::close(stdin_);
    stdin_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    finish();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  void finish() {
    if (reader_.joinable()) reader_.join();
  }
  void read() {
    std::string partial;
    char buffer[1 << 16];
    for (;;) {
      const ssize_t n = ::read(stdout_, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      partial.append(buffer, static_cast<std::size_t>(n));
      std::size_t at;
      while ((at = partial.find('\n')) != std::string::npos) {
        std::lock_guard<std::mutex> lock(mutex_);
        lines_.push_back(partial.substr(0, at));
        partial.erase(0, at + 1);
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    eof_ = true;  // a line cut by the kill (no newline) is not a reply
  }

  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1;
  std::thread reader_;
  std::mutex mutex_;
  std::vector<std::string> lines_;
  bool eof_ = false;
};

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

  std::map<std::uint64_t, std::string> reference, seen;
  for (const std::string& reply : session.replies) reference[number_of(reply)] = reply;
  CrashOutcome out;
  out.replies = reference.size();
  std::mt19937_64 rng(options.seed);
  std::size_t sent_before = 0;  // the furthest line sent so far
  for (;;) {
    Server server(binary, fleet, state);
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
