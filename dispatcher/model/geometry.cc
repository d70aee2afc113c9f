#include "dispatcher/model/geometry.h"

#include <cmath>

namespace fleetplan::dispatcher {

double euclidean(const Point& a, const Point& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace fleetplan::dispatcher
