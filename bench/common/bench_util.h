// What the benchmark runners share: running `fleetplan` in a child process under a wall-clock
// limit, and reading and writing TSV figures ("-" for an absent one).
#pragma once

#include "planner/errors.h"

#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fleetplan::bench {

// Runs argv (argv[0] a path) with stderr to `log` and stdout to `out` (discarded when empty);
// kills it after `kill_after_s` seconds of wall time. Returns the exit code, or -1 if it was
// killed or crashed. *cpu_s (if given) receives the child's user + system time, which on a
// shared machine says more than the wall time.
inline int run_child(const std::vector<std::string>& argv, const std::string& log,
                     double kill_after_s, double* cpu_s = nullptr, const std::string& out = "") {
  std::cout.flush();  // the child must not inherit (and flush) our buffered output
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const std::string out_path = out.empty() ? "/dev/null" : out;
    if (!std::freopen(log.c_str(), "w", stderr) || !std::freopen(out_path.c_str(), "w", stdout)) {
      _exit(127);
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  rusage usage{};
  const auto record_cpu = [&] {
    if (cpu_s == nullptr) return;
    *cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
             static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  };
  while (wait4(pid, &status, WNOHANG, &usage) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        kill_after_s) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      record_cpu();
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  record_cpu();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A file the runner expects but may be missing (a run's log): its text, or empty.
inline std::string read_file(const std::string& path) {
  try {
    return planner::read_text_file(path);
  } catch (const planner::FileError&) {
    return {};
  }
}

inline std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, '\t')) fields.push_back(field);
  return fields;
}

// "-", empty and words (e.g. a validator's verdict in a figures column) stand for an absent
// figure: -1.
inline double to_double(const std::string& s) {
  try {
    return s.empty() || s == "-" ? -1 : std::stod(s);
  } catch (const std::logic_error&) {
    return -1;
  }
}

inline std::string num(double v, int decimals) {
  return v < 0 ? "-" : fmt::format("{:.{}f}", v, decimals);
}

// The median of the values (-1 for none).
inline double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace fleetplan::bench
