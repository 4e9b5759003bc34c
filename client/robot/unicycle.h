// Kinematic unicycle (differential-drive) model for the simulated robot of ltlcg-robot --sim:
// x' = v cos(yaw), y' = v sin(yaw), yaw' = w, integrated exactly over a step with constant
// (v, w). Optional Gaussian noise on the executed motion (fixed seed, reproducible). O(1) a step.
#pragma once

#include <cstdint>
#include <random>

#include "client/robot/pure_pursuit.h"

namespace ltlcg::robot {

struct UnicycleNoise {
  double sigma_m = 0;    // std-dev of position noise per step, metres
  double sigma_rad = 0;  // std-dev of heading noise per step, radians
};

class Unicycle {
 public:
  Unicycle(Pose2 start, UnicycleNoise noise = {}, std::uint64_t seed = 1)
      : pose_(start), noise_(noise), rng_(seed) {}

  // Applies (v, w) for dt seconds, then adds the noise.
  void Step(const VelocityCommand& cmd, double dt);
  const Pose2& pose() const { return pose_; }
  // Moves the robot to (x, y), heading kept: a shove or a kidnapping, the disturbance the
  // execution monitor must notice.
  void Displace(double x, double y) {
    pose_.x = x;
    pose_.y = y;
  }

 private:
  Pose2 pose_;
  UnicycleNoise noise_;
  std::mt19937_64 rng_;
};

// Exact constant-twist integration (no noise).
Pose2 IntegrateUnicycle(const Pose2& pose, const VelocityCommand& cmd, double dt);

}  // namespace ltlcg::robot
