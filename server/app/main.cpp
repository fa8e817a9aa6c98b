// gaitforge-server: prints "listening agent=<port> monitor=<port>" on stdout, then serves.
#include <cstdio>
#include <iostream>

#include "gaitforge/server/command_line.hpp"
#include "gaitforge/server/server.hpp"

int main(int argc, char** argv) {
  using namespace gaitforge::server;
  auto parsed = parse_command_line(argc, argv);
  if (const auto* early = std::get_if<EarlyExit>(&parsed)) {
    (early->exit_code == 0 ? std::cout : std::cerr) << early->text << std::flush;
    return early->exit_code;
  }
  const Settings& settings = std::get<Settings>(parsed);
  configure_logging(settings.log);
  auto created = Server::create(settings);
  if (!created) {
    std::cerr << "gaitforge-server: " << created.error().message() << '\n';
    return 1;
  }
  Server& server = **created;
  std::printf("listening agent=%u monitor=%u\n", static_cast<unsigned>(server.agent_port()),
              static_cast<unsigned>(server.monitor_port()));
  std::fflush(stdout);
  return server.run(true);
}
