// Fuzzes the scenario reader (dispatcher/io): YAML text -> validated Scenario. Its answer to bad
// input must be a ScenarioError (an InputError); yaml-cpp's own exceptions escaping would be a
// finding.
//
// Seeds: the .yaml files of problems/ (.ci/fuzz copies them at run time).
#include <cstddef>
#include <cstdint>

#include "dispatcher/io/scenario_reader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fleetplan::fuzz::expect_only_input_errors([&] {
    const auto scenario =
        fleetplan::dispatcher::read_scenario(fleetplan::fuzz::as_text(data, size), "fuzz.yaml");
    (void)scenario;
  });
  return 0;
}
