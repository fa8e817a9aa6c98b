#include "gaitforge/agent/gyro_feedback.hpp"

namespace gaitforge::agent {

void add_gyro_feedback(std::span<const GyroFeedback> terms, const Eigen::Vector3d& gyro_deg_s, JointAngles& targets_deg) {
  for (const GyroFeedback& term : terms) {
    const double rate_deg_s = term.axis == GyroAxis::pitch ? gyro_deg_s.x() : gyro_deg_s.y();
    targets_deg[nao::index(term.joint)] += term.gain_deg_per_deg_s * rate_deg_s;
  }
}

}  // namespace gaitforge::agent
