// gaitforge-view: prints "listening http=<port>" on stdout, then serves the page. Flags follow
// rcssmonitor3d where it has them (--server, --server-port, --logfile).
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "gaitforge/view/viewer.hpp"

#ifndef GAITFORGE_VERSION
#define GAITFORGE_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  using namespace gaitforge::view;
  ViewerOptions options;
  CLI::App app{"gaitforge-view: watch a SimSpark game or a monitor log in a browser", "gaitforge-view"};
  app.get_formatter()->column_width(32);
  app.add_option("--server", options.server_host, "SimSpark server to watch (its monitor port)")->capture_default_str();
  app.add_option("--server-port", options.server_port, "the server's monitor port")->capture_default_str();
  app.add_option("--log,--logfile", options.log_path, "replay this monitor log instead of a live game")
      ->check(CLI::ExistingFile);
  app.add_option("--trace", options.trace_path, "overlay this trial trace (gaitforge-agent --trace-out) on the replay")
      ->check(CLI::ExistingFile);
  app.add_option("--fitness", options.fitness_path, "show this trial's fitness file")->check(CLI::ExistingFile);
  app.add_option("--run", options.run_dir, "a gaitforge-evolve run folder: list its generations, replay their best trials")
      ->check(CLI::ExistingDirectory)
      ->excludes("--log");
  app.add_option("--http-port", options.http_port, "port of the page, 0 = any free port")->capture_default_str();
  app.add_option("--bind", options.bind_address, "address to serve on (0.0.0.0 exposes it)")->capture_default_str();
  app.add_option("--three-dir", options.three_dir, "folder of three.min.js (Debian's libjs-three)")
      ->capture_default_str();
  app.add_option("--reconnect", options.reconnect_s, "seconds between attempts to reach the server")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.set_version_flag("--version", std::string("gaitforge-view ") + GAITFORGE_VERSION);
  CLI11_PARSE(app, argc, argv);

  auto logger = spdlog::stderr_logger_st("gaitforge-view");
  logger->set_pattern("%Y-%m-%d %H:%M:%S.%e %l %v");
  spdlog::set_default_logger(logger);
  auto created = Viewer::create(options);
  if (!created.ok()) {
    std::cerr << "gaitforge-view: " << created.error().message() << '\n';
    return 1;
  }
  auto& viewer = **created;
  std::printf("listening http=%u\n", static_cast<unsigned>(viewer.http_port()));
  std::fflush(stdout);
  const int code = viewer.run(true);
  // What it did, for benchmarks and for a user wondering whether a tab was kept up with.
  const ViewerStats& stats = viewer.stats();
  spdlog::info("stats: source_frames={} published={} sent_messages={} sent_bytes={} skipped_messages={} tabs_opened={}",
               stats.source_frames.load(), stats.published.load(), stats.sent_messages.load(), stats.sent_bytes.load(),
               stats.skipped_messages.load(), stats.sessions_opened.load());
  return code;
}
