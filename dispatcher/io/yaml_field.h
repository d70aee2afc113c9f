// A YAML node together with where it came from: its field path ("robots[2].capabilities.pick")
// and its source position, so that every check the scenario reader makes can fail with a message
// naming the field, its line and column, and the line itself with a caret.
//
// yaml-cpp is permissive in ways a configuration file should not be (an unknown key is silently
// ignored, a duplicate key silently shadows, "1.5" and 1.5 are the same); YamlField turns each of
// those into a ScenarioError instead.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planner/errors.h"

namespace fleetplan::dispatcher {

// The scenario text, kept for the caret line of messages.
class ScenarioSource {
 public:
  ScenarioSource(std::string file, std::string_view text);
  const std::string& file() const { return file_; }
  // yaml-cpp marks count from 0; SourceLocation counts from 1.
  planner::SourceLocation locate(const YAML::Mark& mark) const;

 private:
  std::string file_;
  std::vector<std::string> lines_;
};

class YamlField {
 public:
  YamlField(std::shared_ptr<const ScenarioSource> source, YAML::Node node, std::string path);

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  const ScenarioSource& source() const { return *source_; }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return node_.IsNull(); }

  // Throws a ScenarioError "<path>: <message>" at this field's position.
  [[noreturn]] void fail(const std::string& message) const;

  // Maps. Every key must be one of `allowed` (and appear once), else an error at the key.
  void expect_keys(std::initializer_list<std::string_view> allowed) const;
  std::optional<YamlField> find(const std::string& key) const;
  YamlField require(const std::string& key) const;  // error here when absent
  // The entries of a map in file order; each value's path is "<path>.<key>".
  std::vector<std::pair<std::string, YamlField>> entries() const;

  // Sequences: the items, each with path "<path>[i]". A null (empty) value is an empty list.
  std::vector<YamlField> items() const;

  // Scalars, with the field's path in the error when the conversion fails.
  std::string text() const;
  // Finite and at most kMaxMagnitude in magnitude: beyond, the sums and distances of minutes
  // and map units would lose the precision the simulator works with.
  static constexpr double kMaxMagnitude = 1e12;
  double number() const;
  std::int64_t integer() const;
  bool is_number() const;

 private:
  std::shared_ptr<const ScenarioSource> source_;
  YAML::Node node_;
  std::string path_;
};

// Parses `text` into the root field (path ""). YAML syntax errors become ScenarioErrors.
YamlField parse_yaml(std::string_view text, const std::string& file_name);

}  // namespace fleetplan::dispatcher
