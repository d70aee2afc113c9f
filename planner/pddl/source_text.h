// The text of one PDDL file and where each AST node came from.
//
// The parser records, for every position-tagged node, the byte range it covers; a node's
// `id_first` is the index of its range here. Line and column are computed on demand (errors and
// the locations the lifted task keeps), from a table of line starts built once per file.
#pragma once

#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "planner/errors.h"

namespace fleetplan::planner::pddl {

struct SourceSpan {
  std::size_t begin = 0;
  std::size_t end = 0;
};

class SourceText {
 public:
  SourceText(std::string file, std::string_view text);

  const std::string& file() const { return file_; }
  std::string_view text() const { return text_; }

  // The location of a byte offset (clamped to the text), with the line's text for the caret.
  SourceLocation location_at(std::size_t offset) const;
  // The location where a tagged node starts; unknown for a node the parser did not tag.
  SourceLocation location_of(const boost::spirit::x3::position_tagged& node) const;
  // The byte range of a tagged node (empty at 0 when untagged).
  SourceSpan span_of(const boost::spirit::x3::position_tagged& node) const;

  // Used by the parser: records a range and returns its id.
  int add_span(std::size_t begin, std::size_t end);

 private:
  std::string file_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
  std::vector<SourceSpan> spans_;
};

}  // namespace fleetplan::planner::pddl
