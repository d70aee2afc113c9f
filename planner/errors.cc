#include "planner/errors.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fleetplan::planner {

std::string format_diagnostic(const SourceLocation& where, const std::string& severity,
                              const std::string& message) {
  std::ostringstream out;
  if (!where.file.empty()) out << where.file << ":";
  if (where.known()) out << where.line << ":" << where.column << ":";
  if (!where.file.empty() || where.known()) out << " ";
  out << severity << ": " << message;
  if (where.known() && !where.line_text.empty()) {
    out << "\n  " << where.line_text << "\n  ";
    // Keep tabs so the caret lines up under the same glyph in a terminal.
    for (int i = 1; i < where.column && i - 1 < static_cast<int>(where.line_text.size()); ++i) {
      out << (where.line_text[i - 1] == '\t' ? '\t' : ' ');
    }
    out << "^";
  }
  return out.str();
}

InputError::InputError(SourceLocation where, std::string message)
    : std::runtime_error(format_diagnostic(where, "error", message)),
      where_(std::move(where)),
      message_(std::move(message)) {}

std::string read_text_file(const std::string& path, const std::string& what) {
  SourceLocation where;
  where.file = path;
  const auto fail = [&](const std::string& reason) -> std::string {
    throw FileError(where, what.empty() ? reason : "cannot read " + what + " '" + path + "': " + reason);
  };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail("no such file");
  // An ifstream opens a directory on Linux and reads nothing: say what it is instead.
  if (std::filesystem::is_directory(path, ec)) fail("is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail("read error");
  return std::move(text).str();
}

}  // namespace fleetplan::planner
