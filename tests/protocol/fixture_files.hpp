// Reads the recorded rcssserver3d streams (one frame payload per line) at test time.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gaitforge::protocol::testing {

// All lines of GAITFORGE_FIXTURES_DIR/<name>, without the newline. Fails the test if missing.
std::vector<std::string> fixture_lines(std::string_view name);

// The agent-port percept transcripts (server -> agent).
std::vector<std::string> percept_fixture_names();
// What the agents sent (*.sent.txt, *.sent_before_first.txt).
std::vector<std::string> sent_fixture_names();

}  // namespace gaitforge::protocol::testing
