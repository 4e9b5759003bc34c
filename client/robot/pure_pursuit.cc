#include "client/robot/pure_pursuit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ltlcg::robot {
namespace {

double Dist(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Closest point to p on segment [a, b] as a parameter in [0, 1].
double Project(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  if (len2 <= 0) return 0;
  return std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
}

Point2 Lerp(const Point2& a, const Point2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

double WrapAngle(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

void PurePursuit::SetPath(std::vector<Point2> waypoints) {
  path_ = std::move(waypoints);
  segment_ = 0;
  turning_ = false;
  new_segment_ = false;
  goal_reached_ = path_.empty();
}

double PurePursuit::DistanceToPath(const Point2& p) const {
  if (path_.empty()) return 0;
  if (path_.size() == 1) return Dist(p, path_[0]);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) {
    best =
        std::min(best, Dist(p, Lerp(path_[i], path_[i + 1], Project(p, path_[i], path_[i + 1]))));
  }
  return best;
}

Point2 PurePursuit::LookaheadPoint(const Point2& p) {
  if (path_.size() == 1) return path_[0];
  // Waypoints are reached in order and never skipped, and the look-ahead point never leaves the
  // current segment: the planner checked safety and the task's word only along the segments,
  // so cutting a corner (or jumping to a later segment that passes nearby, as at a reversal)
  // could leave the safe corridor or miss the label the task needs.
  // An intermediate waypoint counts as reached within 3 cm (or once passed): the turn happens
  // there, not up to goal_tolerance before it, which would cut the corner by as much.
  const double vertex_tolerance = std::min(params_.goal_tolerance_m, 0.03);
  while (segment_ + 2 < path_.size() && (Dist(p, path_[segment_ + 1]) <= vertex_tolerance ||
                                         Project(p, path_[segment_], path_[segment_ + 1]) >= 1.0)) {
    ++segment_;
    new_segment_ = true;
  }
  const Point2& a = path_[segment_];
  const Point2& b = path_[segment_ + 1];
  const Point2 from = Lerp(a, b, Project(p, a, b));
  const double left = Dist(from, b);
  if (left <= params_.lookahead_m) return b;
  return Lerp(from, b, params_.lookahead_m / left);
}

VelocityCommand PurePursuit::Step(const Pose2& pose) {
  if (path_.empty()) {
    goal_reached_ = true;
    return {};
  }
  const Point2 here{pose.x, pose.y};
  const double to_goal = Dist(here, path_.back());
  // Reached once within tolerance after the last segment is the current one (a path that
  // passes its own goal early must still be followed to the end).
  if (to_goal <= params_.goal_tolerance_m && segment_ + 2 >= path_.size()) goal_reached_ = true;
  if (goal_reached_) return {};

  const Point2 target = LookaheadPoint(here);
  const double dx = target.x - pose.x, dy = target.y - pose.y;
  const double heading_error = WrapAngle(std::atan2(dy, dx) - pose.yaw);
  const double w_max = params_.max_w;
  if (std::fabs(heading_error) > params_.turn_in_place_rad ||
      (new_segment_ && std::fabs(heading_error) > params_.align_rad)) {
    turning_ = true;
  }
  new_segment_ = false;
  if (turning_ && std::fabs(heading_error) > params_.align_rad) {
    // Proportional near alignment so the turn does not overshoot the threshold at max_w.
    return {0, std::copysign(std::min(w_max, 2 * std::fabs(heading_error)), heading_error)};
  }
  turning_ = false;
  // Arc through the target: curvature = 2 sin(alpha) / L, L = distance to the target.
  const double l = std::max(std::hypot(dx, dy), 1e-6);
  const double curvature = 2 * std::sin(heading_error) / l;
  // Slow down for the goal only on the last segment: a path may pass its own goal earlier
  // (e.g. a round trip), and the straight-line distance to it says nothing there.
  const bool last_segment = segment_ + 2 >= path_.size();
  double v =
      last_segment ? std::min(params_.max_v, params_.slowdown_gain * to_goal) : params_.max_v;
  // Respect max_w by slowing down along the same arc (the curvature is kept).
  if (std::fabs(curvature * v) > w_max) v = w_max / std::fabs(curvature);
  return {v, curvature * v};
}

}  // namespace ltlcg::robot
