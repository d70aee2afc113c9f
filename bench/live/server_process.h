// `fleetplan serve` as a child process for the live benchmarks and the crash test: its stdin to
// write lines to, its stdout read line by line by a thread (each line with the time it came),
// SIGKILL or a clean end, and its resident memory.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fleetplan::bench {

class ServerProcess {
 public:
  using Clock = std::chrono::steady_clock;
  // `args` after the binary, e.g. {"serve", "--state", path, fleet}; stderr goes to /dev/null.
  ServerProcess(const std::string& binary, const std::vector<std::string>& args);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  bool write(const std::string& line);  // false once the server is gone
  std::string first_line();             // waits for it; empty if the server wrote none
  std::size_t lines_so_far();
  void kill();            // SIGKILL, then waits for the process and the reader
  int close_and_wait();   // closes stdin, waits; the exit code (-1 if killed by a signal)
  long resident_kb() const;  // VmRSS now (0 once gone, or not exec'd yet)
  pid_t pid() const { return pid_; }
  // Complete lines only (a line cut by a kill is not kept), with when they were read.
  const std::vector<std::string>& lines() const { return lines_; }
  const std::vector<Clock::time_point>& times() const { return times_; }

 private:
  void finish();
  void read();

  std::string binary_;
  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1;
  std::thread reader_;
  std::mutex mutex_;
  std::vector<std::string> lines_;
  std::vector<Clock::time_point> times_;
  bool eof_ = false;
};

}  // namespace fleetplan::bench
