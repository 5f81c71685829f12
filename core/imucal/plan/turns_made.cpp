#include "imucal/plan/turns_made.h"

#include <limits>

#include "imucal/model/units.h"

namespace imucal {

namespace {

/// Every sequence of up to `depth` quarter turns from `from`, breadth first (fewest turns
/// first), each with the attitude it ends on.
struct Route {
  std::vector<SignedAxis> axes;
  Quaternion attitude;
};
std::vector<Route> quarterTurnRoutes(const Quaternion& from, int depth) {
  std::vector<Route> routes{{{}, from}};
  for (std::size_t begin = 0, level = 0; int(level) < depth; ++level) {
    const std::size_t end = routes.size();
    for (std::size_t r = begin; r < end; ++r)
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {1, -1}) {
          Route next = routes[r];
          next.axes.push_back(SignedAxis{axis, sign});
          next.attitude = attitudeAfterTurn(routes[r].attitude, next.axes.back(), 0.5 * units::kPi);
          routes.push_back(next);
        }
    begin = end;
  }
  return routes;
}

}  // namespace

TurnsMade turnsMade(const Quaternion& from, const SignedAxis& down, const Quaternion& measured, const Turn& planned) {
  // Any face-aligned attitude is at most three quarter turns from another.
  const std::vector<Route> routes = quarterTurnRoutes(from, 3);
  const Route* best = nullptr;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Route& r : routes) {  // the first of the fewest turns wins a tie
    if (downAxis(r.attitude) != down) continue;
    const double angle = angleBetween(r.attitude, measured);
    if (angle < nearest - 1e-9) {
      nearest = angle;
      best = &r;
    }
  }
  TurnsMade made;
  made.attitude = best->attitude;
  for (const SignedAxis& axis : best->axes) {
    if (!made.turns.empty() && made.turns.back().axis == axis) {
      made.turns.back().angle += 0.5 * units::kPi;  // two quarter turns about one axis: a half turn
      continue;
    }
    made.turns.push_back({axis, 0.5 * units::kPi, planned.rate, 0.0});
  }
  if (!made.turns.empty()) made.turns.back().dwell = planned.dwell;
  return made;
}

}  // namespace imucal
