// The write-ahead journal of `fleetplan serve --state PATH` (docs/live.md, "Durable state"):
// every input line, appended and fsync'd before the replies it causes are written, so that a
// server restarted with the same PATH replays the lines and is exactly where it was.
//
// Format: a header line "fleetplan-journal 1 <fleet>\n" (the crc32 of the fleet file's text:
// the journal replays only against the same file), then one record per line:
// "<length> <crc32, 8 hex digits> <payload>\n", the payload a line as read (no newline in it).
// A record torn by a crash mid-write - short, without its newline, or whose checksum does not
// match - is detected on open, reported, and cut off with everything after it: a journal is
// never misread.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fleetplan::dispatcher {

std::uint32_t crc32(std::string_view bytes);

class Journal {
 public:
  // Opens the journal at `path`, creating it (with its header) when absent, and reads its good
  // records. Throws planner::FileError when it cannot be read or written, and planner::InputError
  // when it belongs to another fleet file or is not a journal.
  Journal(std::string path, std::uint32_t fleet);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  const std::vector<std::string>& records() const { return records_; }
  // Bytes cut off the end on open (a torn or corrupt record and what followed it); 0 normally.
  std::size_t dropped_bytes() const { return dropped_; }
  // Appends one record per payload and makes them durable: one write, then one fsync (a batch
  // of lines costs one sync). Throws planner::FileError.
  void append(const std::vector<std::string>& payloads);
  void append(std::string_view payload) { append(std::vector<std::string>{std::string(payload)}); }
  // Records kept in memory: records() is for the replay on open; append() does not grow it.
  void forget_records() { records_.clear(); records_.shrink_to_fit(); }

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<std::string> records_;
  std::size_t dropped_ = 0;
};

}  // namespace fleetplan::dispatcher
