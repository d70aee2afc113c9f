// Typed errors of the planner library.
//
// The library never exits: it throws one of these, and only the `fleetplan` executable's main
// turns them into the documented exit codes (see ExitCode). Input errors carry a source position
// so that the message reads like a compiler's:
//
//   domain.pddl:12:7: error: expected ')' to close (:action move
//     (:action move :parameters (?x) :precondition (at ?x
//         ^
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace fleetplan::planner {

// Exit codes of the `fleetplan` executable. They are part of the user interface (README).
enum class ExitCode : int {
  kSuccess = 0,
  kInvalidPlan = 1,
  kInputError = 2,  // missing file, syntax, semantics, unsupported feature
  kUnsolvable = 3,
  kLimitReached = 4,  // time or memory limit
  kInternalError = 5,
};

// A position in a source file; line and column start at 1. An empty file name means "no
// position known" (e.g. a task built in memory).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  // The text of the line, for the caret display. May be empty.
  std::string line_text;

  bool known() const { return line > 0; }
};

// Renders "file:line:col: <severity>: message" followed by the source line and a caret.
std::string format_diagnostic(const SourceLocation& where, const std::string& severity,
                              const std::string& message);

// Base of every error caused by the user's input. what() is the full, formatted diagnostic.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// A file that cannot be read (missing, a directory, no permission).
class FileError : public InputError {
 public:
  using InputError::InputError;
};

// Malformed PDDL text.
class SyntaxError : public InputError {
 public:
  using InputError::InputError;
};

// Well-formed PDDL that does not make sense (undefined names, wrong arity, duplicates, ...).
class SemanticError : public InputError {
 public:
  using InputError::InputError;
};

// A PDDL construct that parses but that this planner cannot plan with (yet).
class UnsupportedFeature : public InputError {
 public:
  using InputError::InputError;
};

// Thrown by search when the task is proved to have no plan.
class Unsolvable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown when a time or memory budget is exhausted.
class LimitReached : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A warning that does not stop the work (e.g. a requirement used but not declared).
struct Diagnostic {
  SourceLocation where;
  std::string message;
  std::string format() const { return format_diagnostic(where, "warning", message); }
};

// The whole file as text, byte for byte: the one file reader of the project. Throws FileError
// at `path` - "no such file", "is a directory", or the system's reason; with `what` (e.g.
// "scenario") the message is "cannot read scenario '<path>': <reason>".
std::string read_text_file(const std::string& path, const std::string& what = {});

}  // namespace fleetplan::planner
