#include "gaitforge/agent/paper_walk.hpp"

#include <numbers>

namespace gaitforge::agent {

FourierGait paper_walk(const PaperGenes& genes) {
  FourierGait gait;
  gait.period_s = genes.period_s;
  for (int i = 0; i < nao::kPaperJointCount; ++i) {
    const nao::PaperJoint& paper = nao::kPaperJoints[i];
    const Harmonic left{genes.amplitude_deg[i], genes.phase_rad[i]};
    const Harmonic right{left.amplitude_deg,
                         left.phase_rad + (paper.right_adds_pi ? std::numbers::pi : 0.0)};
    gait.joints.push_back({paper.left, genes.offset_deg[i], {left}});
    gait.joints.push_back({paper.right, genes.offset_deg[i], {right}});
  }
  return gait;
}

}  // namespace gaitforge::agent
