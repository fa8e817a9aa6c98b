// The paper's 19-parameter symmetric walk (Eq. 2-7) as a Fourier gait on 12 joints.
#pragma once

#include <array>

#include "gaitforge/agent/fourier_gait.hpp"
#include "gaitforge/nao/paper_walk.hpp"

namespace gaitforge::agent {

// Genes A1..A6 (deg), phi1..phi6 (rad), C1..C6 (deg), T (s); index i-1 = nao::kPaperJoints[i-1].
struct PaperGenes {
  std::array<double, nao::kPaperJointCount> amplitude_deg{};
  std::array<double, nao::kPaperJointCount> phase_rad{};
  std::array<double, nao::kPaperJointCount> offset_deg{};
  double period_s = 1.0;
};

// One single-frequency oscillator per left joint; the right roll joints copy the left
// trajectory, the right pitch joints run with phase + pi.
FourierGait paper_walk(const PaperGenes& genes);

}  // namespace gaitforge::agent
