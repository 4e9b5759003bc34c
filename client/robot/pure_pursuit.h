// Pure-pursuit path following for a differential-drive robot (Coulter 1992): steer along the
// circular arc through the point one lookahead distance ahead on the path. Plain C++ (no gRPC),
// so it is unit-tested on its own and reused by any robot front end.
//
// Corners are taken by turning in place at the waypoint (see PursuitParams::align_rad), so the
// robot stays on the segments the planner checked. The path is a polyline of waypoints. Progress
// along it only moves forward (the closest point is searched from the last one on), so a path that
// doubles back is followed in order. Near the goal the lookahead point becomes the goal itself and
// the speed ramps down, so the robot stops within the goal tolerance instead of orbiting it. Each
// Step is O(number of segments passed since the previous step + segments within one lookahead),
// O(1) amortised along a path.
#pragma once

#include <cstddef>
#include <vector>

namespace ltlcg::robot {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;  // metres, radians (map frame)
};

struct Point2 {
  double x = 0, y = 0;
};

struct PursuitParams {
  double lookahead_m = 0.6;
  double max_v = 0.5;  // m/s
  double max_w = 1.5;  // rad/s
  double goal_tolerance_m = 0.1;
  // Heading errors above this turn in place first (a pure-pursuit arc would swing wide), and
  // the turn goes on until the error is below align_rad. At every waypoint whose turn exceeds
  // align_rad the robot also turns in place: an optimal plan runs along the edge of the areas it
  // avoids, and the arc pure pursuit cuts from one segment onto the next bulges several
  // centimetres (0.08 m for a 30 degree turn at a 0.6 m lookahead) out of the corridor the
  // planner checked, into an avoided object's cells.
  double turn_in_place_rad = 1.2;
  double align_rad = 0.05;
  // Speed ramp near the goal: v <= slowdown_gain * distance to goal.
  double slowdown_gain = 1.0;
};

struct VelocityCommand {
  double v = 0, w = 0;
};

class PurePursuit {
 public:
  explicit PurePursuit(PursuitParams params = {}) : params_(params) {}

  // Replaces the path (a replan); progress restarts at its first segment. An empty path means
  // "stop". A single waypoint is a goal point.
  void SetPath(std::vector<Point2> waypoints);
  // The command for the current pose; {0, 0} once the goal is reached.
  VelocityCommand Step(const Pose2& pose);

  bool goal_reached() const { return goal_reached_; }
  const std::vector<Point2>& path() const { return path_; }
  const PursuitParams& params() const { return params_; }
  // Distance from `p` to the path (0 for an empty path).
  double DistanceToPath(const Point2& p) const;

 private:
  // The point `lookahead` further along the path from the projection of `p` (updates segment_).
  Point2 LookaheadPoint(const Point2& p);

  PursuitParams params_;
  std::vector<Point2> path_;
  std::size_t segment_ = 0;  // index of the segment [path_[i], path_[i+1]] we are on
  bool goal_reached_ = false;
  bool turning_ = false;      // turning in place until aligned within align_rad
  bool new_segment_ = false;  // the last LookaheadPoint moved on to the next segment
};

}  // namespace ltlcg::robot
