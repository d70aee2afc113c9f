#include "planner/pddl/source_text.h"

#include <algorithm>

namespace fleetplan::planner::pddl {

SourceText::SourceText(std::string file, std::string_view text)
    : file_(std::move(file)), text_(text) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
}

SourceLocation SourceText::location_at(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  // The last line start not after offset.
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - 1;
  const std::size_t start = *it;
  std::size_t stop = text_.find('\n', start);
  if (stop == std::string::npos) stop = text_.size();
  if (stop > start && text_[stop - 1] == '\r') --stop;  // CRLF files
  SourceLocation where;
  where.file = file_;
  where.line = static_cast<int>(it - line_starts_.begin()) + 1;
  where.column = static_cast<int>(offset - start) + 1;
  where.line_text = text_.substr(start, stop - start);
  return where;
}

SourceLocation SourceText::location_of(const boost::spirit::x3::position_tagged& node) const {
  if (node.id_first < 0 || node.id_first >= static_cast<int>(spans_.size())) {
    SourceLocation where;
    where.file = file_;
    return where;
  }
  return location_at(spans_[node.id_first].begin);
}

SourceSpan SourceText::span_of(const boost::spirit::x3::position_tagged& node) const {
  if (node.id_first < 0 || node.id_first >= static_cast<int>(spans_.size())) return {};
  return spans_[node.id_first];
}

int SourceText::add_span(std::size_t begin, std::size_t end) {
  spans_.push_back({begin, end});
  return static_cast<int>(spans_.size()) - 1;
}

}  // namespace fleetplan::planner::pddl
