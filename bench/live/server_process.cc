#include "bench/live/server_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace fleetplan::bench {

ServerProcess::ServerProcess(const std::string& binary, const std::vector<std::string>& args)
    : binary_(binary) {
  ::signal(SIGPIPE, SIG_IGN);  // writing to a killed server must not kill the caller
  int in[2], out[2];
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe failed");
  std::vector<char*> argv{const_cast<char*>(binary.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    ::dup2(in[0], 0);
    ::dup2(out[1], 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 2);
    for (int fd : {in[0], in[1], out[0], out[1], null}) ::close(fd);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  stdin_ = in[1];
  stdout_ = out[0];
  reader_ = std::thread([this] { read(); });
}

ServerProcess::~ServerProcess() {
  if (stdin_ >= 0) ::close(stdin_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  finish();
  ::close(stdout_);
}

bool ServerProcess::write(const std::string& line) {
  const std::string bytes = line + "\n";
  std::string_view rest = bytes;
  while (!rest.empty()) {
    const ssize_t n = ::write(stdin_, rest.data(), rest.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

std::string ServerProcess::first_line() {
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!lines_.empty() || eof_) return lines_.empty() ? std::string() : lines_.front();
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

std::size_t ServerProcess::lines_so_far() {
  std::lock_guard<std::mutex> lock(mutex_);
  return lines_.size();
}

void ServerProcess::kill() {
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
  finish();
}

int ServerProcess::close_and_wait() {
  ::close(stdin_);
  stdin_ = -1;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  finish();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

long ServerProcess::resident_kb() const {
  if (pid_ <= 0) return 0;
  std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
  // Between fork and exec the child is a copy of this process: not the server yet.
  const std::string name = std::filesystem::path(binary_).filename().string().substr(0, 15);
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Name:", 0) == 0 && line.find(name) == std::string::npos) return 0;
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

void ServerProcess::finish() {
  if (reader_.joinable()) reader_.join();
}

void ServerProcess::read() {
  std::string partial;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(stdout_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    const auto now = Clock::now();
    partial.append(buffer, static_cast<std::size_t>(n));
    std::size_t at;
    std::lock_guard<std::mutex> lock(mutex_);
    while ((at = partial.find('\n')) != std::string::npos) {
      lines_.push_back(partial.substr(0, at));
      times_.push_back(now);
      partial.erase(0, at + 1);
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  eof_ = true;  // a line cut by a kill (no newline) is not a reply
}

}  // namespace fleetplan::bench
