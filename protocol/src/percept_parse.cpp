#include "gaitforge/protocol/percept.hpp"
#include "sexp_access.hpp"

namespace gaitforge::protocol {

namespace {

using detail::is_name;
using detail::is_named_pair;
using detail::NodeRef;

// A See's storage survives between frames, and so do its players' part lists, so steady-state
// parsing does not allocate.
thread_local Vision spare_vision;
thread_local std::vector<std::vector<SeenBodyPart>> spare_parts;

struct Reader {
  NumberMode mode;

  bool vec3(NodeRef list, std::string_view name, Vec3& out) const {
    return detail::read_values<3>(detail::find_list(list, name), mode, out);
  }

  bool polar(NodeRef pol, Polar& out) const {
    std::array<double, 3> v{};
    if (!pol.valid() || !is_name(pol.head(), "pol") || !detail::read_values<3>(pol, mode, v)) return false;
    out = {v[0], v[1], v[2]};
    return true;
  }

  bool time(NodeRef list, Percept& out) const {
    double now = 0.0;
    if (!detail::read_value(detail::find_list(list, "now"), mode, now)) return false;
    out.time_s = now;
    return true;
  }

  bool game_state(NodeRef list, Percept& out) const {
    GameState gs;
    for (NodeRef item : list.children()) {
      if (!item.is_list()) continue;
      const std::string_view name = item.head();
      int value = 0;
      if (is_name(name, "unum")) {
        if (!detail::read_int_value(item, mode, value)) return false;
        gs.unum = value;
      } else if (is_name(name, "team")) {
        if (!detail::read_atom_value(item, gs.team.emplace())) return false;
      } else if (is_name(name, "sl")) {
        if (!detail::read_int_value(item, mode, value)) return false;
        gs.score_left = value;
      } else if (is_name(name, "sr")) {
        if (!detail::read_int_value(item, mode, value)) return false;
        gs.score_right = value;
      } else if (is_name(name, "t")) {
        if (!detail::read_value(item, mode, gs.game_time_s)) return false;
      } else if (is_name(name, "pm")) {
        if (!detail::read_atom_value(item, gs.play_mode)) return false;
      }
    }
    out.game_state = std::move(gs);
    return true;
  }

  // (hear [team] time self|direction message)
  bool hear(NodeRef list, Percept& out) const {
    const std::uint32_t params = list.size() - 1;
    if (params != 3 && params != 4) return false;
    NodeRef at = list.child(1);
    for (NodeRef p = at; p.valid(); p = p.next()) {
      if (!p.is_atom()) return false;
    }
    Hear h;
    if (params == 4) {
      detail::assign_atom(at, h.team.emplace());
      at = at.next();
    }
    if (!detail::read_double(at, mode, h.game_time_s)) return false;
    at = at.next();
    if (!is_name(at.text(), "self")) {
      double direction = 0.0;
      if (!detail::read_double(at, mode, direction)) return false;
      h.direction_deg = direction;
    }
    detail::assign_atom(at.next(), h.message);
    out.hear.push_back(std::move(h));
    return true;
  }

  bool gyro(NodeRef list, Percept& out) const {
    GyroRate g;
    if (!detail::read_atom_value(detail::find_list(list, "n"), g.name) || !vec3(list, "rt", g.rate_deg_s)) return false;
    out.gyro = std::move(g);
    return true;
  }

  bool acc(NodeRef list, Percept& out) const {
    Accelerometer a;
    if (!detail::read_atom_value(detail::find_list(list, "n"), a.name) || !vec3(list, "a", a.acc_m_s2)) return false;
    out.acc = std::move(a);
    return true;
  }

  // Joints reuse the elements (and name strings) of the previous frame: a NAO's joints come in
  // the same order every cycle, so steady-state parsing copies no names.
  bool joint(NodeRef list, Percept& out, std::size_t& used) const {
    if (used == out.joints.size()) out.joints.emplace_back();
    JointAngle& j = out.joints[used];
    // The layout every server sends, (HJ (n name) (ax value)), straight from the nodes after
    // the head (preorder: L+2 is (n name), L+5 is (ax value)); anything else by name.
    const Node* name = nullptr;
    const Node* const hj = &list.node();
    if (list.size() == 3 && is_named_pair(hj + 2, "n") && is_named_pair(hj + 5, "ax")) {
      if (!detail::read_number(hj[7].text, mode, j.angle_deg)) return false;
      name = hj + 4;
    } else {
      NodeRef n = list.child(1);
      NodeRef ax = n.valid() ? n.next() : NodeRef{};
      if (!n.valid() || !is_name(n.head(), "n")) n = detail::find_list(list, "n");
      if (!ax.valid() || !is_name(ax.head(), "ax")) ax = detail::find_list(list, "ax");
      if (!n.valid() || n.size() < 2 || !n.child(1).is_atom() || !detail::read_value(ax, mode, j.angle_deg)) return false;
      name = &n.child(1).node();
    }
    if (name->escaped || !is_name(j.name, name->text)) detail::assign_atom(*name, j.name);
    ++used;
    return true;
  }

  bool force(NodeRef list, Percept& out) const {
    ForceResistance f;
    if (!detail::read_atom_value(detail::find_list(list, "n"), f.name) || !vec3(list, "c", f.c_m) ||
        !vec3(list, "f", f.f_n)) {
      return false;
    }
    out.force_resistance.push_back(std::move(f));
    return true;
  }

  bool player(NodeRef entry, Vision& v) const {
    SeenPlayer p;
    if (!spare_parts.empty()) {
      p.parts = std::move(spare_parts.back());
      spare_parts.pop_back();
    }
    for (NodeRef item : entry.children()) {
      if (!item.is_list()) continue;
      const std::string_view name = item.head();
      if (is_name(name, "team")) {
        if (!detail::read_atom_value(item, p.team.emplace())) return false;
      } else if (is_name(name, "id")) {
        int id = 0;
        if (!detail::read_int_value(item, mode, id)) return false;
        p.id = id;
      } else {
        SeenBodyPart part;
        part.name.assign(name);
        if (!polar(item.child(1), part.pol)) return false;
        p.parts.push_back(std::move(part));
      }
    }
    v.order.push_back({SeenKind::player, static_cast<std::uint32_t>(v.players.size())});
    v.players.push_back(std::move(p));
    return true;
  }

  bool see_entry(NodeRef entry, Vision& v) const {
    const std::string_view name = entry.head();
    if (is_name(name, "P")) return player(entry, v);
    if (is_name(name, "L")) {
      SeenLine line;
      if (entry.size() != 3 || !polar(entry.child(1), line.a) || !polar(entry.child(2), line.b)) return false;
      v.order.push_back({SeenKind::line, static_cast<std::uint32_t>(v.lines.size())});
      v.lines.push_back(line);
      return true;
    }
    if (is_name(name, "mypos") || is_name(name, "ballpos")) {
      Vec3 xyz{};
      if (!detail::read_values<3>(entry, mode, xyz)) return false;
      (is_name(name, "mypos") ? v.mypos_m : v.ballpos_m) = xyz;
      v.order.push_back({is_name(name, "mypos") ? SeenKind::mypos : SeenKind::ballpos, 0});
      return true;
    }
    if (is_name(name, "myorien")) {
      double deg = 0.0;
      if (!detail::read_value(entry, mode, deg)) return false;
      v.myorien_deg = deg;
      v.order.push_back({SeenKind::myorien, 0});
      return true;
    }
    const NodeRef pol = entry.child(1);
    if (!name.empty() && entry.size() == 2 && pol.is_list() && is_name(pol.head(), "pol")) {
      SeenObject& object = v.objects.emplace_back();
      object.name.assign(name);
      if (!polar(pol, object.pol)) {
        v.objects.pop_back();
        return false;
      }
      v.order.push_back({SeenKind::object, static_cast<std::uint32_t>(v.objects.size() - 1)});
      return true;
    }
    v.order.push_back({SeenKind::unknown, static_cast<std::uint32_t>(v.unknown.size())});
    v.unknown.emplace_back(entry.text());
    return true;
  }

  // Returns the offset of the first bad entry, or nothing.
  std::optional<std::size_t> vision(NodeRef list, Percept& out) const {
    Vision& v = out.vision.emplace(std::move(spare_vision));
    for (NodeRef entry : list.children()) {
      if (entry.index() == list.node().first_child) continue;  // the head "See"
      if (!entry.is_list()) return entry.offset();
      if (!see_entry(entry, v)) return entry.offset();
    }
    return std::nullopt;
  }
};

void clear(Vision& v) {
  v.objects.clear();
  for (SeenPlayer& player : v.players) {
    player.parts.clear();
    spare_parts.push_back(std::move(player.parts));
  }
  v.players.clear();
  v.lines.clear();
  v.mypos_m.reset();
  v.myorien_deg.reset();
  v.ballpos_m.reset();
  v.unknown.clear();
  v.order.clear();
}

void clear(Percept& p) {
  p.time_s.reset();
  p.game_state.reset();
  p.hear.clear();
  p.gyro.reset();
  p.acc.reset();
  p.force_resistance.clear();
  if (p.vision) {
    clear(*p.vision);
    spare_vision = std::move(*p.vision);
    p.vision.reset();
  }
  p.unknown.clear();
}

// Trims the reused joint list to what this frame filled, however parsing ends.
struct JointsUsed {
  std::vector<JointAngle>& joints;
  std::size_t used = 0;
  ~JointsUsed() { joints.resize(used); }
};

}  // namespace

Status parse_percept(std::string_view frame, Percept& out, const PerceptOptions& options) {
  clear(out);
  thread_local Document doc;
  const Status syntax = parse_sexp(frame, doc, options.limits);
  const Reader read{options.numbers};
  JointsUsed joints{out.joints};
  for (NodeRef predicate : doc.roots()) {
    if (!predicate.is_list()) continue;
    const std::string_view name = predicate.head();
    bool ok = true;
    if (is_name(name, "HJ")) {
      ok = read.joint(predicate, out, joints.used);
    } else if (is_name(name, "time")) {
      ok = read.time(predicate, out);
    } else if (is_name(name, "GS")) {
      ok = read.game_state(predicate, out);
    } else if (is_name(name, "GYR")) {
      ok = read.gyro(predicate, out);
    } else if (is_name(name, "ACC")) {
      ok = read.acc(predicate, out);
    } else if (is_name(name, "FRP")) {
      ok = read.force(predicate, out);
    } else if (is_name(name, "See")) {
      if (const auto bad = read.vision(predicate, out)) return Error{*bad, "malformed See entry"};
    } else if (is_name(name, "hear")) {
      ok = read.hear(predicate, out);
    } else {
      out.unknown.emplace_back(predicate.text());
    }
    if (!ok) return Error{predicate.offset(), "malformed perceptor"};
  }
  return syntax;
}

Expected<Percept> parse_percept(std::string_view frame, const PerceptOptions& options) {
  Percept percept;
  const Status status = parse_percept(frame, percept, options);
  if (!status) return status.error();
  return percept;
}

}  // namespace gaitforge::protocol
