// The write-ahead journal of `fleetplan serve --state PATH` (docs/live.md, "Durable state"):
// every input line, appended and fsync'd before the replies it causes are written, so that a
// server restarted with the same PATH replays the lines and is exactly where it was.
//
// Format: a header line "fleetplan-journal 1 <fleet>[ <base>]\n" (the crc32 of the fleet file's
// text: the journal replays only against the same file; `base`: the lines of the session before
// its first record, which a snapshot holds - none when absent), then one record per line:
// "<length> <crc32, 8 hex digits> <payload>\n", the payload a line as read (no newline in it).
// A record torn by a crash mid-write - short, without its newline, or whose checksum does not
// match - is detected on open, reported, and cut off with everything after it: a journal is
// never misread.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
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
  // The session's lines before the first record (in a snapshot).
  std::uint64_t base() const { return base_; }
  // Starts afresh after a snapshot of the first `base` lines: the new journal (no records) is
  // written beside, synced and renamed over the old one - a crash leaves one or the other.
  void restart(std::uint64_t base);

 private:
  std::string path_;
  std::uint32_t fleet_ = 0;
  int fd_ = -1;
  std::vector<std::string> records_;
  std::size_t dropped_ = 0;
  std::uint64_t base_ = 0;
};

// The snapshot beside a journal (docs/live.md, "Durable state"): "<journal>.snapshot", a header
// line "fleetplan-snapshot 1 <fleet> <lines>\n", the session's state after its first `lines`
// lines, and a trailer "\nend <bytes> <crc32>\n" (the state's size and checksum: it is streamed
// to the file as it is written, never held whole in memory). Written beside and renamed, so a
// crash never leaves a torn one; a snapshot that does not check is an error, not dropped: the
// lines it holds are no longer in the journal.
struct Snapshot {
  std::uint64_t lines = 0;
  std::string state;
};
std::string snapshot_path(const std::string& journal_path);
// nullopt when there is none. Throws planner::FileError, and planner::InputError when it belongs
// to another fleet file or does not check.
std::optional<Snapshot> read_snapshot(const std::string& path, std::uint32_t fleet);
// `write_state` writes the state of the first `lines` lines to the stream it is given.
void write_snapshot(const std::string& path, std::uint32_t fleet, std::uint64_t lines,
                    const std::function<void(std::ostream&)>& write_state);

}  // namespace fleetplan::dispatcher
