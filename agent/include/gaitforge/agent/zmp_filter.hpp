// The zero moment point of the cart-table (linear inverted pendulum) model from the
// ground-truth centre of mass: zmp = com_xy - (com_z / g) * com_xy''. The acceleration is a
// central second difference over a window of kZmpHalfWindowSamples monitor samples either side
// (exact for a parabola, and for the uneven spacing of the samples' game times), so the ZMP of a
// sample is known that many samples later.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include <Eigen/Core>

namespace gaitforge::agent {

inline constexpr double kGravityM_s2 = 9.81;
// 2 samples: 0.08 s either side on a monitor stream of one frame every 2 cycles. Foot impacts
// and the stream's 6 significant digits stay below a millimetre of ZMP; a 2 Hz sway keeps 92 %
// of its acceleration.
inline constexpr int kZmpHalfWindowSamples = 2;

// zmp = com_xy - (com_z / g) * com_xy''.
Eigen::Vector2d cart_table_zmp(const Eigen::Vector3d& com_m, const Eigen::Vector2d& com_acceleration_m_s2);

// The second derivative at t0 of the parabola through (t_before, before), (t0, at), (t_after, after).
Eigen::Vector2d central_second_difference(double t_before, const Eigen::Vector2d& before, double t0,
                                          const Eigen::Vector2d& at, double t_after, const Eigen::Vector2d& after);

struct ZmpSample {
  std::uint64_t frame = 0;  // the monitor frame the sample came from
  double time_s = 0.0;      // its game time
  Eigen::Vector2d com_acceleration_m_s2 = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_m = Eigen::Vector2d::Zero();
};

class ZmpFilter {
 public:
  explicit ZmpFilter(int half_window_samples = kZmpHalfWindowSamples);

  // The centre of mass of monitor frame `frame` at game time `time_s`. A sample at the time of
  // the one before replaces it (the game clock stands still before PlayOn); one before it
  // starts afresh. Returns the ZMP of the sample half a window back once it is known.
  std::optional<ZmpSample> add(std::uint64_t frame, double time_s, const Eigen::Vector3d& com_m);

  // True while `frame` may still get a ZMP from later samples.
  bool awaits(std::uint64_t frame) const;

 private:
  struct Sample {
    std::uint64_t frame;
    double time_s;
    Eigen::Vector3d com_m;
  };
  int half_window_;
  std::deque<Sample> samples_;  // the last 2 * half_window + 1 at most
};

}  // namespace gaitforge::agent
