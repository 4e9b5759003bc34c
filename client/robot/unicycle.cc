#include "client/robot/unicycle.h"

#include <cmath>

namespace ltlcg::robot {

Pose2 IntegrateUnicycle(const Pose2& p, const VelocityCommand& cmd, double dt) {
  Pose2 out = p;
  const double dyaw = cmd.w * dt;
  if (std::fabs(dyaw) < 1e-9) {
    out.x += cmd.v * dt * std::cos(p.yaw);
    out.y += cmd.v * dt * std::sin(p.yaw);
  } else {
    const double r = cmd.v / cmd.w;
    out.x += r * (std::sin(p.yaw + dyaw) - std::sin(p.yaw));
    out.y -= r * (std::cos(p.yaw + dyaw) - std::cos(p.yaw));
  }
  out.yaw = std::remainder(p.yaw + dyaw, 2 * M_PI);
  return out;
}

void Unicycle::Step(const VelocityCommand& cmd, double dt) {
  pose_ = IntegrateUnicycle(pose_, cmd, dt);
  if (noise_.sigma_m > 0) {
    std::normal_distribution<double> n(0, noise_.sigma_m);
    pose_.x += n(rng_);
    pose_.y += n(rng_);
  }
  if (noise_.sigma_rad > 0) {
    std::normal_distribution<double> n(0, noise_.sigma_rad);
    pose_.yaw = std::remainder(pose_.yaw + n(rng_), 2 * M_PI);
  }
}

}  // namespace ltlcg::robot
