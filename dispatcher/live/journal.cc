#include "dispatcher/live/journal.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <boost/crc.hpp>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <sstream>

#include "planner/errors.h"

namespace fleetplan::dispatcher {

namespace {

constexpr std::string_view kMagic = "fleetplan-journal 1 ";

[[noreturn]] void io_error(const std::string& path, const std::string& what) {
  throw planner::FileError({path, 0, 0, ""},
                           fmt::format("state file '{}': {}: {}", path, what, std::strerror(errno)));
}

std::string read_all(int fd, const std::string& path) {
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) io_error(path, "cannot read it");
    if (n == 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

void write_all(int fd, std::string_view bytes, const std::string& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) io_error(path, "cannot write it");
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

// One record at `text[at]`: its payload and the offset after it, or false when it is torn.
bool parse_record(std::string_view text, std::size_t& at, std::string& payload) {
  const std::string_view rest = text.substr(at);
  const std::size_t space = rest.find(' ');
  if (space == std::string_view::npos || space == 0 || space > 12) return false;
  std::size_t length = 0;
  if (std::from_chars(rest.data(), rest.data() + space, length).ec != std::errc()) return false;
  if (rest.size() < space + 1 + 8 + 1 + length + 1) return false;
  std::uint32_t crc = 0;
  const char* hex = rest.data() + space + 1;
  if (std::from_chars(hex, hex + 8, crc, 16).ptr != hex + 8 || hex[8] != ' ') return false;
  const std::string_view body = rest.substr(space + 1 + 8 + 1, length);
  if (rest[space + 1 + 8 + 1 + length] != '\n' || crc32(body) != crc) return false;
  payload.assign(body);
  at += space + 1 + 8 + 1 + length + 1;
  return true;
}

}  // namespace

std::uint32_t crc32(std::string_view bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

Journal::Journal(std::string path, std::uint32_t fleet) : path_(std::move(path)), fleet_(fleet) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) io_error(path_, "cannot open it");
  const std::string text = read_all(fd_, path_);
  std::string header = fmt::format("{}{:08x}\n", kMagic, fleet);
  if (text.empty()) {
    write_all(fd_, header, path_);
    if (::fsync(fd_) != 0) io_error(path_, "cannot sync it");
    return;
  }
  if (text.compare(0, kMagic.size(), kMagic) != 0) {
    ::close(fd_);
    throw planner::InputError({path_, 1, 1, ""},
                              "'" + path_ + "' is not a fleetplan state file (journal)");
  }
  // After a snapshot: "<magic><fleet> <base>\n".
  if (text.compare(0, header.size() - 1, header, 0, header.size() - 1) == 0 &&
      text.size() > header.size() && text[header.size() - 1] == ' ') {
    const std::size_t end = text.find('\n', header.size());
    const char* first = text.data() + header.size();
    const char* last = end == std::string::npos ? first : text.data() + end;
    if (std::from_chars(first, last, base_).ptr == last && last != first) {
      header = text.substr(0, end + 1);
    }
  }
  if (text.compare(0, header.size(), header) != 0) {
    ::close(fd_);
    throw planner::InputError({path_, 1, 1, ""},
                              "the state file '" + path_ +
                                  "' was written for another fleet file: serve the file it was "
                                  "made with, or start a new state");
  }
  std::size_t at = header.size();
  std::string payload;
  while (at < text.size() && parse_record(text, at, payload)) records_.push_back(payload);
  if (at < text.size()) {
    // A torn write (the crash came mid-record) or damage: cut it off, never misread it.
    dropped_ = text.size() - at;
    spdlog::warn("state file {}: {} byte(s) after record {} are torn or corrupt; dropped", path_,
                 dropped_, records_.size());
    if (::ftruncate(fd_, static_cast<off_t>(at)) != 0) io_error(path_, "cannot truncate it");
    if (::fsync(fd_) != 0) io_error(path_, "cannot sync it");
  }
  if (::lseek(fd_, 0, SEEK_END) < 0) io_error(path_, "cannot seek in it");
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

namespace {

// A file written beside `path` (path.tmp) and renamed over it once complete and synced, with the
// directory synced too: after a crash `path` is the old file or the new one, whole.
class FileBeside : public std::streambuf {
 public:
  explicit FileBeside(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) io_error(tmp_, "cannot create it");
    setp(buffer_, buffer_ + sizeof buffer_);
  }
  ~FileBeside() override {
    if (fd_ >= 0) ::close(fd_);
  }
  FileBeside(const FileBeside&) = delete;
  FileBeside& operator=(const FileBeside&) = delete;

  // What went through the stream since the last call: bytes and checksum.
  std::uint64_t counted() const { return counted_; }
  std::uint32_t checksum() const { return crc_.checksum(); }
  void count_from_here() {
    flush();
    counted_ = 0;
    crc_.reset();
  }
  void commit() {
    flush();
    if (::fsync(fd_) != 0) io_error(tmp_, "cannot sync it");
    ::close(fd_);
    fd_ = -1;
    if (::rename(tmp_.c_str(), path_.c_str()) != 0) io_error(path_, "cannot rename it");
    const std::string dir = std::filesystem::path(path_).parent_path().string();
    const int dir_fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd < 0) io_error(path_, "cannot open its directory");
    if (::fsync(dir_fd) != 0) io_error(path_, "cannot sync its directory");
    ::close(dir_fd);
  }

 protected:
  int overflow(int c) override {
    flush();
    if (c != traits_type::eof()) {
      *pptr() = static_cast<char>(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    flush();
    return 0;
  }

 private:
  void flush() {
    const std::string_view bytes(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    crc_.process_bytes(bytes.data(), bytes.size());
    counted_ += bytes.size();
    write_all(fd_, bytes, tmp_);
    setp(buffer_, buffer_ + sizeof buffer_);
  }

  std::string path_, tmp_;
  int fd_ = -1;
  char buffer_[1 << 16];
  boost::crc_32_type crc_;
  std::uint64_t counted_ = 0;
};

constexpr std::string_view kSnapshotMagic = "fleetplan-snapshot 1 ";

}  // namespace

void Journal::restart(std::uint64_t base) {
  {
    FileBeside file(path_);
    std::ostream(&file) << fmt::format("{}{:08x} {}\n", kMagic, fleet_, base);
    file.commit();
  }
  ::close(fd_);
  fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) io_error(path_, "cannot open it");
  if (::lseek(fd_, 0, SEEK_END) < 0) io_error(path_, "cannot seek in it");
  base_ = base;
}

std::string snapshot_path(const std::string& journal_path) {
  return journal_path + ".snapshot";
}

std::optional<Snapshot> read_snapshot(const std::string& path, std::uint32_t fleet) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 && errno == ENOENT) return std::nullopt;
  if (fd < 0) io_error(path, "cannot open it");
  std::string text = read_all(fd, path);
  ::close(fd);
  const auto bad = [&](const std::string& why) {
    return planner::InputError({path, 1, 1, ""}, "the snapshot '" + path + "' " + why);
  };
  if (text.compare(0, kSnapshotMagic.size(), kSnapshotMagic) != 0) {
    throw bad("is not a fleetplan snapshot");
  }
  const std::size_t header_end = text.find('\n');
  std::istringstream header(
      header_end == std::string::npos
          ? std::string()
          : text.substr(kSnapshotMagic.size(), header_end - kSnapshotMagic.size()));
  std::string fleet_hex;
  Snapshot snapshot;
  header >> fleet_hex >> snapshot.lines;
  if (!header || header_end == std::string::npos) throw bad("has a damaged header");
  if (fleet_hex != fmt::format("{:08x}", fleet)) {
    throw bad("was written for another fleet file: serve the file it was made with");
  }
  const std::size_t trailer = text.rfind("\nend ");
  std::istringstream end(trailer == std::string::npos ? std::string() : text.substr(trailer + 5));
  std::uint64_t bytes = 0;
  std::string crc_hex;
  end >> bytes >> crc_hex;
  const std::size_t start = header_end + 1;
  if (!end || trailer < start || trailer - start != bytes ||
      fmt::format("{:08x}", crc32(std::string_view(text).substr(start, bytes))) != crc_hex) {
    throw bad(
        "does not check (damaged on disk?): its lines are no longer in the journal, so "
        "the state cannot be restored");
  }
  text.resize(trailer);
  text.erase(0, start);
  snapshot.state = std::move(text);
  return snapshot;
}

void write_snapshot(const std::string& path, std::uint32_t fleet, std::uint64_t lines,
                    const std::function<void(std::ostream&)>& write_state) {
  FileBeside file(path);
  std::ostream out(&file);
  out << fmt::format("{}{:08x} {}\n", kSnapshotMagic, fleet, lines) << std::flush;
  file.count_from_here();
  write_state(out);
  out.flush();
  const std::uint64_t bytes = file.counted();
  const std::uint32_t crc = file.checksum();
  out << fmt::format("\nend {} {:08x}\n", bytes, crc) << std::flush;
  if (!out) io_error(path, "cannot write it");
  file.commit();
}

void Journal::append(const std::vector<std::string>& payloads) {
  if (payloads.empty()) return;
  std::string records;
  for (const std::string& payload : payloads) {
    fmt::format_to(std::back_inserter(records), "{} {:08x} {}\n", payload.size(), crc32(payload),
                   payload);
  }
  write_all(fd_, records, path_);
  if (::fdatasync(fd_) != 0) io_error(path_, "cannot sync it");
}

}  // namespace fleetplan::dispatcher
