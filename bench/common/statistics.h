// The runners' summary statistics.
#pragma once

#include <algorithm>
#include <vector>

namespace fleetplan::bench {

// The q-quantile (0..1) of xs by the nearest rank; 0 for none.
inline double quantile(std::vector<double> xs, double q) {
  if (xs.empty()) return 0;
  std::sort(xs.begin(), xs.end());
  const auto last = xs.size() - 1;
  return xs[std::min(last, static_cast<std::size_t>(q * static_cast<double>(last) + 0.5))];
}

}  // namespace fleetplan::bench
