// Percepts, server -> agent (PROTOCOL.md §6): typed, with units in the names.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {

using Vec3 = std::array<double, 3>;

// (GS (unum 7) (team left) (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff)), §6.4.
struct GameState {
  std::optional<int> unum;          // only in the first GS after a successful init
  std::optional<std::string> team;  // "left" / "right"; same condition
  std::optional<int> score_left;    // sl
  std::optional<int> score_right;   // sr
  double game_time_s = 0.0;         // t
  std::string play_mode;            // pm, e.g. "BeforeKickOff", "pass_left"
};

// (hear <team> <game time> <self|direction> <message>), §6.10.
struct Hear {
  std::optional<std::string> team;         // absent when the server does not label messages
  double game_time_s = 0.0;
  std::optional<double> direction_deg;     // nullopt = "self" (own message)
  std::string message;
};

// (GYR (n torso) (rt x y z)): torso angular velocity in the torso frame, deg/s.
struct GyroRate {
  std::string name = "torso";
  Vec3 rate_deg_s{};
};

// (ACC (n torso) (a x y z)): m/s², +9.81 on z when standing still.
struct Accelerometer {
  std::string name = "torso";
  Vec3 acc_m_s2{};
};

// (HJ (n rlj4) (ax -61.32)).
struct JointAngle {
  std::string name;  // perceptor name: hj1, raj1, llj6, ...
  double angle_deg = 0.0;
};

// (FRP (n lf) (c x y z) (f x y z)): point and force in the foot frame.
struct ForceResistance {
  std::string name;  // lf, rf; type 4 also lf1, rf1 (toes)
  Vec3 c_m{};
  Vec3 f_n{};
};

// (pol d theta phi), camera-relative (§6.9).
struct Polar {
  double distance_m = 0.0;
  double horizontal_deg = 0.0;  // theta, positive to the left
  double vertical_deg = 0.0;    // phi, positive up
};

// A flag (F1L..F2R), goal post (G1L..G2R), the ball (B), or any other (<name> (pol ...)).
struct SeenObject {
  std::string name;
  Polar pol;
};

struct SeenBodyPart {
  std::string name;  // head, rlowerarm, llowerarm, rfoot, lfoot
  Polar pol;
};

// (P (team <name>) (id <unum>) (<part> (pol ...))...).
struct SeenPlayer {
  std::optional<std::string> team;
  std::optional<int> id;
  std::vector<SeenBodyPart> parts;
};

// (L (pol ...) (pol ...)).
struct SeenLine {
  Polar a;
  Polar b;
};

enum class SeenKind : std::uint8_t { object, player, line, mypos, myorien, ballpos, unknown };

// Where an entry of a See sits in wire order: kind and index into its vector.
struct SeenRef {
  SeenKind kind;
  std::uint32_t index;  // 0 for mypos/myorien/ballpos
};

// (See ...), §6.9.
struct Vision {
  std::vector<SeenObject> objects;
  std::vector<SeenPlayer> players;
  std::vector<SeenLine> lines;
  std::optional<Vec3> mypos_m;       // (mypos x y z), team frame; off upstream
  std::optional<double> myorien_deg; // (myorien deg)
  std::optional<Vec3> ballpos_m;     // (ballpos x y z)
  std::vector<std::string> unknown;  // raw text of entries not recognised
  // Wire order of all entries. parse_percept fills it. When it does not list every entry exactly
  // once, write_percept ignores it and writes the upstream order: objects, players, mypos,
  // myorien, ballpos, lines, unknown. (The real server interleaves players and flags in scene
  // order, so exact reproduction needs this list.)
  std::vector<SeenRef> order;
};

// One percept frame. Absent predicates are nullopt / empty.
struct Percept {
  std::optional<double> time_s;           // (time (now T))
  std::optional<GameState> game_state;    // GS
  std::vector<Hear> hear;
  std::optional<GyroRate> gyro;
  std::optional<Accelerometer> acc;
  std::vector<JointAngle> joints;         // in wire order
  std::vector<ForceResistance> force_resistance;
  std::optional<Vision> vision;
  std::vector<std::string> unknown;       // raw text of predicates not recognised, e.g. "(TCH ...)"
};

struct PerceptOptions {
  NumberMode numbers = NumberMode::strict;
  SexpLimits limits;
};

// Parses one percept frame into `out` (cleared first; its storage is reused). Unknown predicates
// and unknown entries of See are kept as text, unknown sub-items of known predicates ignored.
// Errors: the reader's (§2.1, see Document), or a known predicate that is malformed (missing
// field, non-numeric number in strict mode) at that predicate's offset. On error `out` holds
// everything parsed before the bad predicate.
Status parse_percept(std::string_view frame, Percept& out, const PerceptOptions& options = {});
Expected<Percept> parse_percept(std::string_view frame, const PerceptOptions& options = {});

// Appends the frame payload the real server would send for `percept` (§2.2 format, §6.2 order).
// The order is the writer's job: whatever order the vectors are in, it writes
//   time, GS, hear..., GYR, ACC, then the joints by rank hj1 hj2 raj1-4 laj1-4 rlj1-7 llj1-7
//   (unranked names after them, in vector order), with See right after hj2, FRP rf after rlj5,
//   rf1 after rlj6, lf after llj5, lf1 after llj6 (other FRP names after the joints), and finally
//   the unknown predicates verbatim.
// This reproduces every recorded frame byte for byte (tests/protocol).
void write_percept(const Percept& percept, std::string& out);

}  // namespace gaitforge::protocol
