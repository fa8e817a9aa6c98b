#include "gaitforge/protocol/number_format.hpp"
#include "gaitforge/protocol/trainer.hpp"

namespace gaitforge::protocol {

namespace {

// "(name" + " " before the first sub-list + sub-lists back to back + ")".
class Command {
 public:
  Command(std::string& out, std::string_view name) : out_(out) { out_.append("(").append(name); }
  ~Command() { out_.push_back(')'); }
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  void atom(std::string_view text) {
    out_.push_back(' ');
    out_.append(text);
  }
  void number(double value) {
    out_.push_back(' ');
    append_shortest(out_, value);
  }
  template <std::size_t N>
  void values(std::string_view name, const std::array<double, N>& v) {
    open(name);
    for (double x : v) number(x);
    out_.push_back(')');
  }
  void value(std::string_view name, double v) { values<1>(name, {v}); }
  void integer(std::string_view name, int v) {
    open(name);
    out_.push_back(' ');
    append_int(out_, v);
    out_.push_back(')');
  }
  void text(std::string_view name, std::string_view v) {
    open(name);
    atom(v);
    out_.push_back(')');
  }
  void player(const PlayerRef& p) {
    if (p.team) text("team", to_string(*p.team));
    if (p.unum) integer("unum", *p.unum);
  }

 private:
  void open(std::string_view name) {
    if (!has_sublist_) out_.push_back(' ');
    has_sublist_ = true;
    out_.append("(").append(name);
  }
  std::string& out_;
  bool has_sublist_ = false;
};

struct TrainerWriter {
  std::string& out;

  void operator()(const SetPlayMode& c) const { Command(out, "playMode").atom(c.play_mode); }
  void operator()(const KickOff& c) const { Command(out, "kickOff").atom(to_string(c.team)); }
  void operator()(const DropBall&) const { Command(out, "dropBall"); }
  void operator()(const SetBall& c) const {
    Command cmd(out, "ball");
    if (c.pos_m) cmd.values("pos", *c.pos_m);
    if (c.vel_m_s) cmd.values("vel", *c.vel_m_s);
  }
  void operator()(const SetAgent& c) const {
    Command cmd(out, "agent");
    cmd.player(c.player);
    if (c.pos_m) cmd.values("pos", *c.pos_m);
    if (c.move) cmd.values("move", *c.move);
    if (c.battery) cmd.value("battery", *c.battery);
    if (c.temperature) cmd.value("temperature", *c.temperature);
  }
  void operator()(const SelectPlayer& c) const { Command(out, "select").player(c.player); }
  void operator()(const KillPlayer& c) const { Command(out, "kill").player(c.player); }
  void operator()(const ReposPlayer& c) const { Command(out, "repos").player(c.player); }
  void operator()(const SetGameTime& c) const { Command(out, "time").number(c.time_s); }
  void operator()(const SetScore& c) const {
    Command cmd(out, "score");
    cmd.integer("left", c.left);
    cmd.integer("right", c.right);
  }
  void operator()(const RequestFullState&) const { Command(out, "reqfullstate"); }
  void operator()(const KillSim&) const { Command(out, "killsim"); }
  void operator()(const GetAck&) const { Command(out, "getAck"); }
  void operator()(const MonitorInit&) const { Command(out, "init"); }
  void operator()(const UnknownTrainerCommand& c) const { out.append(c.text); }
};

}  // namespace

void write_trainer_command(const TrainerCommand& command, std::string& out) {
  std::visit(TrainerWriter{out}, command);
}

void write_trainer_commands(std::span<const TrainerCommand> commands, std::string& out) {
  for (const TrainerCommand& c : commands) write_trainer_command(c, out);
}

}  // namespace gaitforge::protocol
