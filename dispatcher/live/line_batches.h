// The input of `fleetplan serve`: event lines from a file descriptor, in batches of the whole
// lines that have arrived. With --state a batch is one write-ahead step: its lines are
// journaled with one fsync, then answered (group commit, docs/live.md "Durable state"); without
// it the replies of a batch are flushed together. A batch never waits for input beyond its
// first line: it is what the bridge has written so far, so no reply waits on a later line.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fleetplan::dispatcher {

class LineBatches {
 public:
  // A line longer than `limit` bytes is read to its end but only limit + 1 bytes of it are
  // kept (LiveSession then answers that it is too long), so no input makes it hold more.
  LineBatches(int fd, std::size_t limit, std::size_t max_lines, std::size_t max_bytes);

  // Blocks until a whole line has arrived (or the input ended), then moves into `lines` the
  // whole lines read so far - at least one, at most max_lines, and past the first no more than
  // max_bytes in all. A last line without its newline counts at the end of the input. False
  // when the input has ended and every line was given. Throws std::system_error when the
  // descriptor cannot be read.
  bool next(std::vector<std::string>& lines);

 private:
  bool fill();  // one read(); false at the end of the input

  int fd_;
  std::size_t limit_, max_lines_, max_bytes_;
  std::string buffer_;  // bytes read; buffer_[at_..] not yet looked at
  std::size_t at_ = 0;
  std::string partial_;             // the line being read (at most limit_ + 1 bytes of it)
  std::size_t partial_length_ = 0;  // its whole length so far
  bool ended_ = false;
};

}  // namespace fleetplan::dispatcher
