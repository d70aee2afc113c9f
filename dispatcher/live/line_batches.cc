#include "dispatcher/live/line_batches.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace fleetplan::dispatcher {

namespace {
constexpr std::size_t kReadBytes = 1 << 16;
}

LineBatches::LineBatches(int fd, std::size_t limit, std::size_t max_lines, std::size_t max_bytes)
    : fd_(fd),
      limit_(limit),
      max_lines_(std::max<std::size_t>(1, max_lines)),
      max_bytes_(max_bytes) {}

bool LineBatches::fill() {
  buffer_.erase(0, at_);
  at_ = 0;
  const std::size_t old = buffer_.size();
  buffer_.resize(old + kReadBytes);
  for (;;) {
    const ssize_t n = ::read(fd_, buffer_.data() + old, kReadBytes);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::system_error(errno, std::generic_category(), "reading events");
    buffer_.resize(old + static_cast<std::size_t>(n));
    return n > 0;
  }
}

bool LineBatches::next(std::vector<std::string>& lines) {
  lines.clear();
  std::size_t bytes = 0;
  for (;;) {
    while (at_ < buffer_.size() && lines.size() < max_lines_ &&
           (lines.empty() || bytes < max_bytes_)) {
      const char* begin = buffer_.data() + at_;
      const std::size_t left = buffer_.size() - at_;
      const void* newline = std::memchr(begin, '\n', left);
      const std::size_t length =
          newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : left;
      const std::size_t room = limit_ + 1 - std::min(limit_ + 1, partial_.size());
      partial_.append(begin, std::min(length, room));
      partial_length_ += length;
      at_ += length;
      if (!newline) break;  // the rest of the line is still to come
      ++at_;
      bytes += partial_.size();
      lines.push_back(std::move(partial_));
      partial_.clear();
      partial_length_ = 0;
    }
    if (!lines.empty()) return true;
    if (ended_) {
      if (partial_length_ == 0) return false;
      lines.push_back(std::move(partial_));
      partial_.clear();
      partial_length_ = 0;
      return true;
    }
    ended_ = !fill();
  }
}

}  // namespace fleetplan::dispatcher
