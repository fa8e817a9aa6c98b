#include "gaitforge/ga/command_template.hpp"

#include <array>
#include <utility>

namespace gaitforge::ga {
namespace {

constexpr std::array<std::string_view, 6> kPlaceholders{"params", "fitness", "trace", "seed", "workdir", "bindir"};

std::string value_of(std::string_view name, const CommandPlaceholders& values) {
  if (name == "params") return values.params.string();
  if (name == "fitness") return values.fitness.string();
  if (name == "trace") return values.trace.string();
  if (name == "seed") return values.seed;
  if (name == "workdir") return values.workdir.string();
  return values.bindir.string();
}

// Calls `on_text` for literal runs and `on_placeholder` for each {name}; error on a bad one.
template <class OnText, class OnPlaceholder>
Status scan(std::string_view argument, OnText on_text, OnPlaceholder on_placeholder) {
  std::size_t at = 0;
  while (at < argument.size()) {
    const std::size_t open = argument.find('{', at);
    if (open == std::string_view::npos) {
      on_text(argument.substr(at));
      break;
    }
    on_text(argument.substr(at, open - at));
    const std::size_t close = argument.find('}', open);
    if (close == std::string_view::npos) return Error{"unclosed '{' in '" + std::string(argument) + "'"};
    const std::string_view name = argument.substr(open + 1, close - open - 1);
    bool known = false;
    for (std::string_view placeholder : kPlaceholders) known = known || placeholder == name;
    if (!known) {
      return Error{"unknown placeholder {" + std::string(name) +
                   "} (known: {params} {fitness} {trace} {seed} {workdir} {bindir})"};
    }
    on_placeholder(name);
    at = close + 1;
  }
  return success();
}

}  // namespace

Status check_template_argument(std::string_view argument) {
  return scan(argument, [](std::string_view) {}, [](std::string_view) {});
}

bool uses_placeholder(const std::vector<std::string>& command, std::string_view name) {
  bool used = false;
  for (const std::string& argument : command) {
    (void)scan(argument, [](std::string_view) {}, [&](std::string_view placeholder) { used = used || placeholder == name; });
  }
  return used;
}

std::vector<std::string> expand_command(const std::vector<std::string>& command, const CommandPlaceholders& values) {
  std::vector<std::string> argv;
  for (const std::string& argument : command) {
    std::string expanded;
    // The config was checked when it was read, so the scan cannot fail here.
    (void)scan(
        argument, [&](std::string_view text) { expanded += text; },
        [&](std::string_view name) { expanded += value_of(name, values); });
    argv.push_back(std::move(expanded));
  }
  return argv;
}

}  // namespace gaitforge::ga
