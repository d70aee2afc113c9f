#include "dispatcher/live/journal.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <boost/crc.hpp>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <iterator>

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

Journal::Journal(std::string path, std::uint32_t fleet) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) io_error(path_, "cannot open it");
  const std::string text = read_all(fd_, path_);
  const std::string header = fmt::format("{}{:08x}\n", kMagic, fleet);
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
