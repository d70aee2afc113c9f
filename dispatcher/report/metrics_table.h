// The metrics as aligned plain-text tables, one column per policy (`fleetplan dispatch` prints
// one column, `fleetplan compare` one per policy).
//
// Sections: the metrics (the paper's total waiting time first, and for compare its change
// against greedy), per-robot times, who did each action, and every action not done with its
// reason - nothing is left out silently.
#pragma once

#include <string>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher {

// Left-aligned label columns (the first `label_columns`) and right-aligned value columns,
// padded to the widest cell.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header, std::size_t label_columns = 1)
      : header_(std::move(header)), label_columns_(label_columns) {}
  void add_row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::string format() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::size_t label_columns_;
};

std::string format_metrics_table(const Scenario& scenario,
                                 const std::vector<SimulationResult>& results);

}  // namespace fleetplan::dispatcher
