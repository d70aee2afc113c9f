// The workload families as gtest parameters: test names and printing.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>

#include "bench/workload/workload.h"

namespace fleetplan::dispatcher::bench {

// gtest prints a failing parameter with this instead of its bytes.
inline void PrintTo(const WorkloadFamily& family, std::ostream* out) {
  *out << family.name;
}

inline std::string family_name(const ::testing::TestParamInfo<WorkloadFamily>& info) {
  std::string name = info.param.name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace fleetplan::dispatcher::bench
