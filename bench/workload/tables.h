// bench_workload's tables (README.md here): per family the policies' metrics averaged over the
// seeds, the clairvoyant optimum's ratios and the win rates of `auction`; the summary over the
// families; and the JSON of a family's runs and tables.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "runs.h"

namespace fleetplan::dispatcher::bench {

void print_family(const FamilyResult& result, const std::vector<std::string>& policies);
void print_summary(const std::vector<FamilyResult>& results,
                   const std::vector<std::string>& policies);
nlohmann::json family_json(const FamilyResult& result, const std::vector<std::string>& policies);

}  // namespace fleetplan::dispatcher::bench
