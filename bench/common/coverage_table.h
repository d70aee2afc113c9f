// The per-domain comparison both benchmark runners print: instances, coverage of ours and of
// the baseline, and median ratios (ours / baseline) of some figures over the instances both
// solved, then the total. The row types differ (classical rows have cost and ground sizes,
// temporal rows makespans), so the table takes the ratios as functions of a row pair.
#pragma once

#include "bench/common/bench_util.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace fleetplan::bench {

// Finds the baseline row of (domain, problem); rows need `domain`, `problem` and `status`.
template <class Row>
class BaselineIndex {
 public:
  explicit BaselineIndex(const std::vector<Row>& rows) {
    for (const Row& r : rows) rows_[{r.domain, r.problem}] = &r;
  }
  const Row* find(const Row& ours) const {
    const auto it = rows_.find({ours.domain, ours.problem});
    return it == rows_.end() ? nullptr : it->second;
  }

 private:
  std::map<std::pair<std::string, std::string>, const Row*> rows_;
};

// A ratio column: its heading and the ratio of a pair both solved (negative: no figure).
template <class Row>
struct RatioColumn {
  std::string heading;
  std::function<double(const Row& ours, const Row& baseline)> ratio;
};

// Prints the table; `baseline_name` heads the baseline's coverage column, and a domain where we
// solved fewer than the baseline is marked "< <below_mark>".
template <class Row>
void print_coverage_table(std::ostream& out, const std::vector<Row>& ours,
                          const BaselineIndex<Row>& baseline, const std::string& baseline_name,
                          const std::string& below_mark,
                          const std::vector<RatioColumn<Row>>& columns, int name_width) {
  struct Domain {
    int instances = 0, ours = 0, theirs = 0, both = 0;
    std::vector<std::vector<double>> ratios;
  };
  std::map<std::string, Domain> domains;
  Domain total;
  for (const Row& r : ours) {
    const Row* b = baseline.find(r);
    const bool we = r.status == "solved", they = b != nullptr && b->status == "solved";
    for (Domain* d : {&domains[r.domain], &total}) {
      d->ratios.resize(columns.size());
      ++d->instances;
      d->ours += we;
      d->theirs += they;
      if (!(we && they)) continue;
      ++d->both;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const double ratio = columns[c].ratio(r, *b);
        if (ratio >= 0) d->ratios[c].push_back(ratio);
      }
    }
  }
  // One line of the table: the first five cells, then one per ratio column.
  const auto cells = [&](const std::string& name, const std::string& instances,
                         const std::string& a, const std::string& b, const std::string& both,
                         const std::vector<std::string>& figures) {
    std::string text =
        fmt::format("{:<{}} {:>5} {:>6} {:>6} {:>5}", name, name_width, instances, a, b, both);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const int width = std::max<int>(11, static_cast<int>(columns[c].heading.size()));
      text += fmt::format(" {:>{}}", figures[c], width);
    }
    return text;
  };
  std::vector<std::string> headings;
  for (const auto& c : columns) headings.push_back(c.heading);
  out << '\n' << cells("domain", "inst", "ours", baseline_name, "both", headings) << '\n';
  const auto line = [&](const std::string& name, const Domain& d) {
    std::vector<std::string> figures;
    for (const std::vector<double>& ratios : d.ratios) figures.push_back(num(median(ratios), 3));
    figures.resize(columns.size(), "-");
    out << cells(name, std::to_string(d.instances), std::to_string(d.ours),
                 std::to_string(d.theirs), std::to_string(d.both), figures)
        << (d.ours < d.theirs ? "  < " + below_mark : "") << '\n';
  };
  for (const auto& [name, d] : domains) line(name, d);
  line("TOTAL", total);
}

}  // namespace fleetplan::bench
