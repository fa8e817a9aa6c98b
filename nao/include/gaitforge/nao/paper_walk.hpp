// The 2009 paper's symmetric walk: which six left joints carry an oscillator, and how the
// right side follows them (Picado et al., Eq. 2-7; NAO_MODEL.md §8).
#pragma once

#include <array>
#include <string_view>

#include "gaitforge/nao/joints.hpp"

namespace gaitforge::nao {

struct PaperJoint {
  std::string_view paper_name;  // as printed in the paper's Table 1
  std::string_view gene_suffix; // short name used in gene names (A_<suffix>, phi_<suffix>, C_<suffix>)
  JointId left;
  JointId right;
  // Right pitch joints run half a period behind (phase + pi); right roll joints copy the left.
  bool right_adds_pi;
};

inline constexpr int kPaperJointCount = 6;
// A1..6, phi1..6, C1..6 and the period T.
inline constexpr int kPaperGeneCount = 3 * kPaperJointCount + 1;

inline constexpr std::array<PaperJoint, kPaperJointCount> kPaperJoints{{
    {"LShoulder1", "shoulder_pitch", JointId::l_shoulder_pitch, JointId::r_shoulder_pitch, true},
    {"LThigh1", "hip_roll", JointId::l_hip_roll, JointId::r_hip_roll, false},
    {"LThigh2", "hip_pitch", JointId::l_hip_pitch, JointId::r_hip_pitch, true},
    {"LKnee", "knee", JointId::l_knee, JointId::r_knee, true},
    {"LAnkle1", "ankle_pitch", JointId::l_ankle_pitch, JointId::r_ankle_pitch, true},
    {"LAnkle2", "ankle_roll", JointId::l_ankle_roll, JointId::r_ankle_roll, false},
}};

}  // namespace gaitforge::nao
