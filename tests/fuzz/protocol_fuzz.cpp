// libFuzzer target over the whole protocol library: the input is used as one frame payload for
// every parser, and as a byte stream for the frame decoder. Beyond "no crash, no UB, no hang" it
// checks that each writer's output is a fixpoint: parse(write(parse(x))) writes the same bytes.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "gaitforge/protocol/effector.hpp"
#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "gaitforge/protocol/sexp.hpp"
#include "gaitforge/protocol/trainer.hpp"

namespace gp = gaitforge::protocol;

namespace {

[[noreturn]] void fail(const char* what, std::string_view a, std::string_view b) {
  std::fprintf(stderr, "protocol_fuzz: %s\n--- first\n%.*s\n--- second\n%.*s\n", what, static_cast<int>(a.size()),
               a.data(), static_cast<int>(b.size()), b.data());
  std::abort();
}

void check_reader(std::string_view input) {
  const gp::Document doc = gp::parse_sexp(input);
  if (doc.error() && *doc.error()->offset() > input.size()) fail("error offset past the frame", input, "");
  for (const gp::Node& n : doc.nodes()) {
    if (n.text.data() < input.data() || n.text.data() + n.text.size() > input.data() + input.size()) {
      fail("node outside the frame", input, n.text);
    }
  }
}

// Strings are written raw, as the real server does; only plain atoms survive a round trip.
bool plain_atoms_only(std::string_view input) {
  return input.find_first_of("\"\\") == std::string_view::npos;
}

void check_percept(std::string_view input, bool plain) {
  gp::Percept p;
  if (!gp::parse_percept(input, p).ok() || !plain) return;
  std::string first, second;
  gp::write_percept(p, first);
  if (!gp::parse_percept(first, p).ok()) fail("written percept does not parse", input, first);
  gp::write_percept(p, second);
  if (first != second) fail("percept writer is not a fixpoint", first, second);
}

void check_agent_commands(std::string_view input, bool plain) {
  const gp::AgentCommands c = gp::parse_agent_commands(input);
  std::string first, second;
  gp::write_agent_commands(c.commands, first);
  if (!plain) return;
  const gp::AgentCommands again = gp::parse_agent_commands(first);
  if (again.error) fail("written commands do not parse", input, first);
  gp::write_agent_commands(again.commands, second);
  if (first != second) fail("command writer is not a fixpoint", first, second);
}

void check_trainer_commands(std::string_view input, bool plain) {
  const gp::TrainerCommands c = gp::parse_trainer_commands(input);
  std::string first, second;
  gp::write_trainer_commands(c.commands, first);
  if (!plain) return;
  const gp::TrainerCommands again = gp::parse_trainer_commands(first);
  if (again.error) fail("written trainer commands do not parse", input, first);
  gp::write_trainer_commands(again.commands, second);
  if (first != second) fail("trainer writer is not a fixpoint", first, second);
}

void check_monitor(std::string_view input, bool plain, gp::MonitorScene& scene) {
  const auto frame = gp::parse_monitor_frame(input);
  if (!frame.ok()) return;
  (void)scene.apply(*frame);
  (void)gp::find_agents(scene);
  (void)gp::find_ball(scene);
  for (const gp::SceneAgent& a : gp::find_agents(scene)) (void)gp::robot_meshes(scene, a);
  if (!plain) return;
  std::string first, second;
  gp::write_monitor_frame(*frame, first);
  const auto again = gp::parse_monitor_frame(first);
  if (!again.ok()) fail("written monitor frame does not parse", input, first);
  gp::write_monitor_frame(*again, second);
  if (first != second) fail("monitor writer is not a fixpoint", first, second);
}

void check_decoder(std::string_view input) {
  // Chunk sizes come from the input itself; a small limit exercises the oversize path.
  gp::FrameDecoder decoder(4096);
  std::size_t at = 0;
  std::size_t frames = 0;
  while (at < input.size()) {
    const std::size_t n = std::min<std::size_t>(1 + static_cast<unsigned char>(input[at]) % 64, input.size() - at);
    decoder.feed(input.substr(at, n));
    at += n;
    while (const auto frame = decoder.next()) {
      if (frame->size() > decoder.max_frame_bytes()) fail("frame over the limit", input, *frame);
      (void)gp::parse_percept(*frame);
      (void)gp::parse_agent_commands(*frame);
      ++frames;
    }
  }
  if (!decoder.failed() && decoder.buffered_bytes() > decoder.max_frame_bytes() + 4) {
    fail("decoder holds more than one frame", input, "");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const bool plain = plain_atoms_only(input);
  check_reader(input);
  check_percept(input, plain);
  check_agent_commands(input, plain);
  check_trainer_commands(input, plain);
  gp::MonitorScene scene;
  check_monitor(input, plain, scene);
  check_decoder(input);
  return 0;
}
