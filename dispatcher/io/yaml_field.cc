#include "dispatcher/io/yaml_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "dispatcher/io/scenario_error.h"

namespace fleetplan::dispatcher {

namespace {

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Edit distance, to suggest the field a typo meant.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

const char* kind_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "a scalar";
    default:
      return "nothing";
  }
}

}  // namespace

ScenarioSource::ScenarioSource(std::string file, std::string_view text) : file_(std::move(file)) {
  std::string line;
  std::istringstream in{std::string(text)};
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines_.push_back(line);
  }
}

planner::SourceLocation ScenarioSource::locate(const YAML::Mark& mark) const {
  planner::SourceLocation where;
  where.file = file_;
  if (mark.is_null() || mark.line < 0) return where;
  where.line = mark.line + 1;
  where.column = mark.column + 1;
  if (mark.line < static_cast<int>(lines_.size())) where.line_text = lines_[mark.line];
  return where;
}

YamlField::YamlField(std::shared_ptr<const ScenarioSource> source, YAML::Node node,
                     std::string path)
    : source_(std::move(source)), node_(std::move(node)), path_(std::move(path)) {}

void YamlField::fail(const std::string& message) const {
  const std::string text = path_.empty() ? message : path_ + ": " + message;
  throw ScenarioError(source_->locate(node_.Mark()), text);
}

void YamlField::expect_keys(std::initializer_list<std::string_view> allowed) const {
  if (!node_.IsMap()) fail(std::string("expected a mapping, got ") + kind_name(node_));
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YamlField key(source_, it->first, path_);
    if (!it->first.IsScalar()) key.fail("a key must be a plain name");
    const std::string name = it->first.Scalar();
    const YamlField named_key(source_, it->first, child_path(path_, name));
    if (!seen.insert(name).second) named_key.fail("duplicate field");
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string message = "unknown field";
    std::string_view best;
    std::size_t best_distance = 3;  // suggest only close matches
    for (std::string_view candidate : allowed) {
      const std::size_t d = edit_distance(name, candidate);
      if (d < best_distance) best_distance = d, best = candidate;
    }
    if (!best.empty()) message.append(" (did you mean '").append(best).append("'?)");
    message += "; allowed here:";
    for (std::string_view candidate : allowed) message.append(" ").append(candidate);
    named_key.fail(message);
  }
}

std::optional<YamlField> YamlField::find(const std::string& key) const {
  if (!node_.IsMap()) fail(std::string("expected a mapping, got ") + kind_name(node_));
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return YamlField(source_, it->second, child_path(path_, key));
    }
  }
  return std::nullopt;
}

YamlField YamlField::require(const std::string& key) const {
  auto field = find(key);
  if (!field) fail("missing field '" + key + "'");
  return *field;
}

std::vector<std::pair<std::string, YamlField>> YamlField::entries() const {
  if (node_.IsNull()) return {};
  if (!node_.IsMap()) fail(std::string("expected a mapping, got ") + kind_name(node_));
  std::vector<std::pair<std::string, YamlField>> out;
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) YamlField(source_, it->first, path_).fail("a key must be a name");
    const std::string name = it->first.Scalar();
    if (!seen.insert(name).second) {
      YamlField(source_, it->first, child_path(path_, name)).fail("duplicate key");
    }
    out.emplace_back(name, YamlField(source_, it->second, child_path(path_, name)));
  }
  return out;
}

std::vector<YamlField> YamlField::items() const {
  if (node_.IsNull()) return {};
  if (!node_.IsSequence()) fail(std::string("expected a list, got ") + kind_name(node_));
  std::vector<YamlField> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(source_, node_[i], path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::string YamlField::text() const {
  if (!node_.IsScalar()) fail(std::string("expected a string, got ") + kind_name(node_));
  return node_.Scalar();
}

bool YamlField::is_number() const {
  if (!node_.IsScalar()) return false;
  double value = 0;
  return YAML::convert<double>::decode(node_, value) && std::isfinite(value);
}

double YamlField::number() const {
  if (!node_.IsScalar()) fail(std::string("expected a number, got ") + kind_name(node_));
  double value = 0;
  if (!YAML::convert<double>::decode(node_, value)) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail("expected a finite number, got '" + node_.Scalar() + "'");
  if (std::abs(value) > kMaxMagnitude) {
    fail(fmt::format("{} is out of range: numbers are at most {:g} in magnitude", node_.Scalar(),
                     kMaxMagnitude));
  }
  return value;
}

std::int64_t YamlField::integer() const {
  if (!node_.IsScalar()) fail(std::string("expected an integer, got ") + kind_name(node_));
  std::int64_t value = 0;
  if (!YAML::convert<std::int64_t>::decode(node_, value)) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
  return value;
}

YamlField parse_yaml(std::string_view text, const std::string& file_name) {
  auto source = std::make_shared<const ScenarioSource>(file_name, text);
  try {
    return YamlField(source, YAML::Load(std::string(text)), "");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source->locate(e.mark), "invalid YAML: " + e.msg);
  }
}

}  // namespace fleetplan::dispatcher
