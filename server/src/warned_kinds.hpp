// Input a client may send that rcssserver3d tolerates with a log line: the server logs each kind
// once per client (a tool that sends it every cycle fills no log) and counts every one, without
// formatting a word for the ones it does not log.
#pragma once

#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <string>
#include <set>
#include <string_view>

namespace gaitforge::server {

enum class IgnoredInput : std::uint8_t {
  frame_warning,    // an agent command the reader skipped; detail: the reader's phrase
  frame_error,      // a syntax error that ended an agent frame; detail: the reader's phrase
  no_effector,      // a command for an effector the agent does not have; detail: the predicate
  second_scene,     // scene once the agent has (or awaits) a body
  scene,            // an unknown scene or robot type
  say_before_init,  // say from an agent without a team
  beam,             // beam to a non-finite position
  trainer_command,  // an ignored trainer command; detail: the reader's phrase and the command name
};
inline constexpr std::size_t kIgnoredInputKinds = 8;

class WarnedKinds {
 public:
  // Counts one input of `kind`; true for the first of its kind.
  bool first(IgnoredInput kind);
  // Counts one input of `kind` about `detail` (and `name`); true for the first of its kind with
  // that detail and name. Copies them only then.
  bool first(IgnoredInput kind, std::string_view detail, std::string_view name = {});
  // How many of `kind` were counted, logged or not.
  std::int64_t count(IgnoredInput kind) const { return counts_[static_cast<std::size_t>(kind)]; }

 private:
  struct Key {
    IgnoredInput kind;
    std::string_view detail;
    std::string_view name;
    auto operator<=>(const Key&) const = default;
  };
  struct Seen {
    IgnoredInput kind;
    std::string detail;
    std::string name;
    Key key() const { return {kind, detail, name}; }
  };
  // Looks a Key up among the Seen without copying its strings.
  struct ByKey {
    using is_transparent = void;
    static Key key(const Seen& s) { return s.key(); }
    static Key key(const Key& k) { return k; }
    template <class A, class B>
    bool operator()(const A& a, const B& b) const {
      return key(a) < key(b);
    }
  };
  std::array<std::int64_t, kIgnoredInputKinds> counts_{};
  // Ordered: an agent that sends a new unknown predicate every cycle costs a lookup, not a scan.
  std::set<Seen, ByKey> seen_;
};

}  // namespace gaitforge::server
