#include <algorithm>
#include <numeric>

#include "gaitforge/protocol/number_format.hpp"
#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::protocol {

namespace {

// Ranks of the NAO's pre-order scene walk (§6.2). Perceptors of one body sit between the joints
// of the body's parent and child: See on the head, after hj2; FRP rf on the right foot, after
// rlj5, before rlj6; the toe's rf1 after rlj6, before rlj7.
constexpr int kSeeRank = 2;
constexpr int kUnrankedJoint = 100;
constexpr int kUnrankedForce = 101;

int joint_rank(std::string_view name) {
  if (name == "hj1") return 0;
  if (name == "hj2") return 1;
  // [rl][al]j<digit>
  if (name.size() != 4 || name[2] != 'j' || name[3] < '1' || name[3] > '7') return kUnrankedJoint;
  const int n = name[3] - '0';
  const bool right = name[0] == 'r';
  if (!right && name[0] != 'l') return kUnrankedJoint;
  if (name[1] == 'a') {
    if (n > 4) return kUnrankedJoint;
    return (right ? 10 : 20) + 2 * n;
  }
  if (name[1] != 'l') return kUnrankedJoint;
  return (right ? 30 : 50) + 2 * n;
}

int force_rank(std::string_view name) {
  if (name == "rf") return joint_rank("rlj5") + 1;
  if (name == "rf1") return joint_rank("rlj6") + 1;
  if (name == "lf") return joint_rank("llj5") + 1;
  if (name == "lf1") return joint_rank("llj6") + 1;
  return kUnrankedForce;
}

void append_vec3(std::string& out, const Vec3& v) {
  append_fixed2(out, v[0]);
  out.push_back(' ');
  append_fixed2(out, v[1]);
  out.push_back(' ');
  append_fixed2(out, v[2]);
}

void append_polar(std::string& out, const Polar& p) {
  out.append("(pol ");
  append_vec3(out, {p.distance_m, p.horizontal_deg, p.vertical_deg});
  out.push_back(')');
}

void write_game_state(const GameState& gs, std::string& out) {
  out.append("(GS ");
  const std::size_t start = out.size();
  const auto sep = [&] {
    if (out.size() != start) out.push_back(' ');
  };
  if (gs.unum) {
    out.append("(unum ");
    append_int(out, *gs.unum);
    out.push_back(')');
  }
  if (gs.team) {
    sep();
    out.append("(team ").append(*gs.team).push_back(')');
  }
  if (gs.score_left) {
    sep();
    out.append("(sl ");
    append_int(out, *gs.score_left);
    out.push_back(')');
  }
  if (gs.score_right) {
    sep();
    out.append("(sr ");
    append_int(out, *gs.score_right);
    out.push_back(')');
  }
  sep();
  out.append("(t ");
  append_fixed2(out, gs.game_time_s);
  out.push_back(')');
  if (!gs.play_mode.empty()) out.append(" (pm ").append(gs.play_mode).push_back(')');
  out.push_back(')');
}

void write_hear(const Hear& h, std::string& out) {
  out.append("(hear ");
  if (h.team) out.append(*h.team).push_back(' ');
  append_fixed2(out, h.game_time_s);
  out.push_back(' ');
  if (h.direction_deg) append_fixed2(out, *h.direction_deg); else out.append("self");
  out.push_back(' ');
  out.append(h.message).push_back(')');
}

void write_player(const SeenPlayer& p, std::string& out) {
  out.append("(P");
  if (p.team) out.append(" (team ").append(*p.team).push_back(')');
  if (p.id) {
    out.append(" (id ");
    append_int(out, *p.id);
    out.push_back(')');
  }
  for (const SeenBodyPart& part : p.parts) {
    out.append(" (").append(part.name).push_back(' ');
    append_polar(out, part.pol);
    out.push_back(')');
  }
  out.push_back(')');
}

void write_seen(const Vision& v, SeenRef ref, std::string& out) {
  switch (ref.kind) {
    case SeenKind::object: {
      const SeenObject& o = v.objects[ref.index];
      out.append("(").append(o.name).push_back(' ');
      append_polar(out, o.pol);
      out.push_back(')');
      break;
    }
    case SeenKind::player:
      write_player(v.players[ref.index], out);
      break;
    case SeenKind::line:
      out.append("(L ");
      append_polar(out, v.lines[ref.index].a);
      out.push_back(' ');
      append_polar(out, v.lines[ref.index].b);
      out.push_back(')');
      break;
    case SeenKind::mypos:
      out.append("(mypos ");
      append_vec3(out, *v.mypos_m);
      out.push_back(')');
      break;
    case SeenKind::myorien:
      out.append("(myorien ");
      append_fixed2(out, *v.myorien_deg);
      out.push_back(')');
      break;
    case SeenKind::ballpos:
      out.append("(ballpos ");
      append_vec3(out, *v.ballpos_m);
      out.push_back(')');
      break;
    case SeenKind::unknown:
      out.append(v.unknown[ref.index]);
      break;
  }
}

// True if `order` names every entry once, each kind's indices counting up from 0.
bool order_is_complete(const Vision& v) {
  std::array<std::uint32_t, 7> next{};
  for (const SeenRef& ref : v.order) {
    const auto k = static_cast<std::size_t>(ref.kind);
    if (k >= next.size() || ref.index != next[k]) return false;
    ++next[k];
  }
  const auto count = [&](SeenKind k) { return next[static_cast<std::size_t>(k)]; };
  return count(SeenKind::object) == v.objects.size() && count(SeenKind::player) == v.players.size() &&
         count(SeenKind::line) == v.lines.size() && count(SeenKind::unknown) == v.unknown.size() &&
         count(SeenKind::mypos) == (v.mypos_m ? 1u : 0u) && count(SeenKind::myorien) == (v.myorien_deg ? 1u : 0u) &&
         count(SeenKind::ballpos) == (v.ballpos_m ? 1u : 0u);
}

void write_vision(const Vision& v, std::string& out) {
  out.append("(See ");
  bool first = true;
  const auto emit = [&](SeenRef ref) {
    if (!first) out.push_back(' ');
    first = false;
    write_seen(v, ref, out);
  };
  if (order_is_complete(v)) {
    for (const SeenRef& ref : v.order) emit(ref);
  } else {
    const auto each = [&](SeenKind kind, std::size_t n) {
      for (std::uint32_t i = 0; i < n; ++i) emit({kind, i});
    };
    each(SeenKind::object, v.objects.size());
    each(SeenKind::player, v.players.size());
    if (v.mypos_m) emit({SeenKind::mypos, 0});
    if (v.myorien_deg) emit({SeenKind::myorien, 0});
    if (v.ballpos_m) emit({SeenKind::ballpos, 0});
    each(SeenKind::line, v.lines.size());
    each(SeenKind::unknown, v.unknown.size());
  }
  out.push_back(')');
}

void write_joint(const JointAngle& j, std::string& out) {
  out.append("(HJ (n ").append(j.name).append(") (ax ");
  append_fixed2(out, j.angle_deg);
  out.append("))");
}

void write_force(const ForceResistance& f, std::string& out) {
  out.append("(FRP (n ").append(f.name).append(") (c ");
  append_vec3(out, f.c_m);
  out.append(") (f ");
  append_vec3(out, f.f_n);
  out.append("))");
}

// The body-attached perceptors (See, FRP) to place among the joints, by rank.
struct Attached {
  int rank;
  int force_index;  // -1 for See
};

}  // namespace

void write_percept(const Percept& p, std::string& out) {
  if (p.time_s) {
    out.append("(time (now ");
    append_fixed2(out, *p.time_s);
    out.append("))");
  }
  if (p.game_state) write_game_state(*p.game_state, out);
  for (const Hear& h : p.hear) write_hear(h, out);
  if (p.gyro) {
    out.append("(GYR (n ").append(p.gyro->name).append(") (rt ");
    append_vec3(out, p.gyro->rate_deg_s);
    out.append("))");
  }
  if (p.acc) {
    out.append("(ACC (n ").append(p.acc->name).append(") (a ");
    append_vec3(out, p.acc->acc_m_s2);
    out.append("))");
  }

  // Attached perceptors in rank order (stable); a NAO has at most See + 4 FRP.
  std::vector<Attached> attached;
  attached.reserve(p.force_resistance.size() + 1);
  if (p.vision) attached.push_back({kSeeRank, -1});
  for (std::size_t i = 0; i < p.force_resistance.size(); ++i) {
    attached.push_back({force_rank(p.force_resistance[i].name), static_cast<int>(i)});
  }
  std::stable_sort(attached.begin(), attached.end(), [](const Attached& a, const Attached& b) { return a.rank < b.rank; });
  std::size_t next_attached = 0;
  const auto flush_below = [&](int rank) {
    for (; next_attached < attached.size() && attached[next_attached].rank < rank; ++next_attached) {
      const Attached& a = attached[next_attached];
      if (a.force_index < 0) write_vision(*p.vision, out); else write_force(p.force_resistance[static_cast<std::size_t>(a.force_index)], out);
    }
  };

  // Joints by rank, stable; already in order when filled from the datasheet or a parse.
  const auto rank_of = [&](std::size_t i) { return joint_rank(p.joints[i].name); };
  bool sorted = true;
  for (std::size_t i = 1; i < p.joints.size() && sorted; ++i) sorted = rank_of(i - 1) <= rank_of(i);
  if (sorted) {
    for (const JointAngle& j : p.joints) {
      flush_below(joint_rank(j.name));
      write_joint(j, out);
    }
  } else {
    std::vector<std::size_t> by_rank(p.joints.size());
    std::iota(by_rank.begin(), by_rank.end(), std::size_t{0});
    std::stable_sort(by_rank.begin(), by_rank.end(), [&](std::size_t a, std::size_t b) { return rank_of(a) < rank_of(b); });
    for (std::size_t i : by_rank) {
      flush_below(rank_of(i));
      write_joint(p.joints[i], out);
    }
  }
  flush_below(kUnrankedForce + 1);
  for (const std::string& text : p.unknown) out.append(text);
}

}  // namespace gaitforge::protocol
