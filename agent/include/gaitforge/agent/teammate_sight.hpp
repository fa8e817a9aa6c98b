// Teammates from vision, and whether to leave the ball to one of them. A teammate is a See `P`
// entry of the robot's own team with another unum (the robot's own limbs come with its own),
// placed where the mean of its visible body parts is, in the torso's horizontal frame (the torso
// taken as upright, as for the ball: ball_sight.hpp); between sightings the gyro's yaw rate turns
// it with the body. Lying or standing alike: a teammate on the ground at the ball is in the way.
#pragma once

#include <string_view>
#include <vector>

#include "gaitforge/agent/ball_sight.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::agent {

struct SeenTeammate {
  int unum = 0;
  double distance_m = 0.0;   // horizontal, camera to the mean of its visible parts
  double bearing_deg = 0.0;  // from the torso's forward axis, positive to the left
  double seen_at_s = 0.0;    // server time of the sighting
};

class TeammateSight {
 public:
  // A vision percept at server time `now_s`, with the neck angles of the same percept; `team` and
  // `own_unum` are the robot's own. Each teammate in it replaces its earlier sighting.
  void see(const protocol::Vision& vision, std::string_view team, int own_unum, double neck_yaw_deg, double head_pitch_deg,
           double now_s);
  // The body turned at `yaw_rate_deg_s` (GYR z, positive counter-clockwise) for `dt_s`.
  void turn(double yaw_rate_deg_s, double dt_s);
  void forget() { seen_.clear(); }

  const std::vector<SeenTeammate>& seen() const { return seen_; }

 private:
  std::vector<SeenTeammate> seen_;  // the latest sighting of each teammate
};

// The player file's [teammates]: when and how far a player stands back from the ball.
struct TeammateSettings {
  double hold_distance_m = 1.5;  // one teammate is nearer to the ball: stand this far from it
  double hold_spacing_m = 1.0;   // each further teammate nearer to it: this much farther
  double nearer_by_m = 0.3;      // nearer means: its distance to the ball is less than ours by more than this
  double remember_s = 1.0;       // a teammate not seen this long does not count
};

// How many of the teammates seen within `remember_s` before `now_s` are nearer to the ball than
// the robot (the camera) by more than `nearer_by_m`; 0: the ball is ours.
int teammates_nearer_to_ball(const BallEstimate& ball, const std::vector<SeenTeammate>& teammates, double now_s,
                             const TeammateSettings& settings);

// How far from the ball the robot stands with `nearer` teammates nearer to it (> 0).
double hold_distance_m(int nearer, const TeammateSettings& settings);

}  // namespace gaitforge::agent
