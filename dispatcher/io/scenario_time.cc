#include "dispatcher/io/scenario_time.h"

#include <fmt/format.h>
#include <charconv>

namespace fleetplan::dispatcher {

namespace {

// A field of exactly two digits (one for the hours) with value <= max.
std::optional<int> clock_part(std::string_view text, std::size_t min_digits, int max) {
  if (text.size() < min_digits || text.size() > 2) return std::nullopt;
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value > max) return std::nullopt;
  return value;
}

}  // namespace

std::optional<double> parse_clock_time(std::string_view text) {
  const auto first = text.find(':');
  if (first == std::string_view::npos) return std::nullopt;
  const auto second = text.find(':', first + 1);
  const auto hours = clock_part(text.substr(0, first), 1, 47);
  const auto minutes = clock_part(text.substr(first + 1, second - first - 1), 2, 59);
  std::optional<int> seconds = 0;
  if (second != std::string_view::npos) seconds = clock_part(text.substr(second + 1), 2, 59);
  if (!hours || !minutes || !seconds) return std::nullopt;
  return *hours * 60.0 + *minutes + *seconds / 60.0;
}

double read_time(const YamlField& field, double start_clock) {
  double minutes = 0;
  if (field.is_number()) {
    minutes = field.number();
  } else if (field.is_scalar()) {
    const auto clock = parse_clock_time(field.text());
    if (!clock) {
      field.fail("expected minutes or a clock time \"HH:MM\", got '" + field.text() + "'");
    }
    minutes = *clock - start_clock;
    if (minutes < 0) {
      field.fail(fmt::format("clock time {} is before the scenario's start", field.text()));
    }
  } else {
    field.fail("expected minutes or a clock time \"HH:MM\"");
  }
  if (minutes < 0) field.fail(fmt::format("a time must be >= 0, got {}", minutes));
  return minutes;
}

double read_duration(const YamlField& field) {
  const double minutes = field.number();
  if (minutes < 0) field.fail(fmt::format("a duration must be >= 0 minutes, got {}", minutes));
  return minutes;
}

}  // namespace fleetplan::dispatcher
