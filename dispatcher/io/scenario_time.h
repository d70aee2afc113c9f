// Times in a scenario file.
//
// The simulator counts minutes from 0. A scenario may write a time either as a number of minutes
// (`release: 2.5`) or as a clock time "HH:MM" or "HH:MM:SS" (`release: "09:01"`, as the paper's
// table 2 does); a clock time means minutes after the scenario's `start` clock time (default
// "00:00"), so with `start: "09:00"` the time "09:01" is minute 1. Durations are always minutes.
#pragma once

#include <optional>
#include <string_view>

#include "dispatcher/io/yaml_field.h"

namespace fleetplan::dispatcher {

// "HH:MM" or "HH:MM:SS" (hours 0-47, to allow runs past midnight) as minutes since 00:00.
std::optional<double> parse_clock_time(std::string_view text);

// A time field (number of minutes, or clock time relative to `start_clock`); >= 0.
double read_time(const YamlField& field, double start_clock);

// A duration field: a number of minutes >= 0.
double read_duration(const YamlField& field);

}  // namespace fleetplan::dispatcher
