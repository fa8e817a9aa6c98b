#include "gaitforge/view/viewer.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <spdlog/spdlog.h>

#include "gaitforge/view/page_messages.hpp"
#include "listener.hpp"
#include "live_source.hpp"
#include "log_player.hpp"
#include "shared_state.hpp"
#include "static_content.hpp"

namespace gaitforge::view {

namespace asio = boost::asio;

struct Viewer::Impl {
  explicit Impl(StaticContent c) : content(std::move(c)) {}

  asio::io_context io{1};
  StaticContent content;
  SharedState state;
  std::shared_ptr<Listener> listener;
  std::optional<LiveSource> live;
  std::optional<LogPlayer> player;
  Overlay overlay;

  void publish_overlay() {
    state.publish(MessageKind::overlay, std::make_shared<const std::string>(overlay_message(overlay)));
  }
  // A tab's "open N": replay generation N of the run with its trace and fitness.
  void open_generation(std::string_view text);
};

namespace {

struct TrialFiles {
  std::string log;
  std::string trace;    // empty: none
  std::string fitness;  // empty: none
};

// The files of generation `generation`'s best trial (the trace and fitness only if kept).
TrialFiles best_trial_files(const RunListing& run, std::size_t generation) {
  const std::filesystem::path dir = generation_dir(run.dir, generation);
  auto if_there = [](const std::filesystem::path& file) { return std::filesystem::exists(file) ? file.string() : ""; };
  return {(dir / kBestLogName).string(), if_there(dir / kBestTraceName), if_there(dir / kBestFitnessName)};
}

// Reads the trace and the fitness named (either may be empty) into the overlay.
Status load_trial_overlay(const std::string& trace_path, const std::string& fitness_path, Overlay& overlay) {
  overlay.trace.reset();
  overlay.fitness.reset();
  overlay.fitness_path = fitness_path;
  if (!trace_path.empty()) {
    auto trace = read_trial_trace(trace_path);
    if (!trace) return trace.error();
    overlay.trace = std::move(*trace);
  }
  if (!fitness_path.empty()) {
    auto terms = read_fitness_terms(fitness_path);
    if (!terms) return terms.error();
    overlay.fitness = std::move(*terms);
  }
  return success();
}

}  // namespace

void Viewer::Impl::open_generation(std::string_view text) {
  std::size_t generation = 0;
  const std::string_view number = text.substr(5);
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), generation);
  const auto& gens = overlay.run->generations;
  const auto it = std::find_if(gens.begin(), gens.end(), [&](const RunGeneration& g) { return g.generation == generation; });
  if (error != std::errc{} || end != number.data() + number.size() || it == gens.end() || !it->kept_log) {
    spdlog::warn("a tab asked to '{}': no such generation with a kept log", text.substr(0, 40));
    return;
  }
  const TrialFiles files = best_trial_files(*overlay.run, generation);
  auto log = protocol::MonitorLogReader::open(files.log);
  if (!log.ok()) {
    spdlog::error("{}", log.error().message());
    return;
  }
  Overlay next = overlay;
  if (const Status loaded = load_trial_overlay(files.trace, files.fitness, next); !loaded.ok()) {
    spdlog::error("{}", loaded.error().message());
    return;
  }
  next.open_generation = generation;
  overlay = std::move(next);
  publish_overlay();
  player->replace(std::move(log).value());
}

Expected<std::unique_ptr<Viewer>> Viewer::create(const ViewerOptions& options) {
  auto content = StaticContent::load(options.three_dir);
  if (!content.ok()) return content.error();
  auto impl = std::make_unique<Impl>(std::move(content).value());

  boost::system::error_code error;
  const auto address = asio::ip::make_address(options.bind_address, error);
  if (error) return Error{"--bind " + options.bind_address + ": not an IP address"};

  std::string log_path = options.log_path;
  std::string trace_path = options.trace_path;
  std::string fitness_path = options.fitness_path;
  if (!options.run_dir.empty()) {
    auto run = list_run(options.run_dir);
    if (!run) return run.error();
    const auto& gens = run->generations;
    const auto kept = std::find_if(gens.rbegin(), gens.rend(), [](const RunGeneration& g) { return g.kept_log; });
    if (kept == gens.rend()) {
      return Error{options.run_dir + ": no generation kept its best trial's log (run with [results] keep_best_logs = true)"};
    }
    const TrialFiles files = best_trial_files(*run, kept->generation);
    log_path = files.log;
    if (trace_path.empty()) trace_path = files.trace;
    if (fitness_path.empty()) fitness_path = files.fitness;
    impl->overlay.open_generation = kept->generation;
    impl->overlay.run = std::move(*run);
  }
  if (const Status loaded = load_trial_overlay(trace_path, fitness_path, impl->overlay); !loaded.ok()) {
    return loaded.error();
  }

  const bool live = log_path.empty();
  if (live) {
    impl->live.emplace(impl->io, impl->state, options.server_host, options.server_port, options.reconnect_s);
  } else {
    auto log = protocol::MonitorLogReader::open(log_path);
    if (!log.ok()) return log.error();
    impl->player.emplace(impl->io, impl->state, std::move(log).value());
    impl->state.set_command_handler([impl = impl.get()](std::string_view text) {
      if (impl->overlay.run && text.starts_with("open ")) {
        impl->open_generation(text);
      } else {
        impl->player->command(text);
      }
    });
  }
  impl->state.publish(MessageKind::hello, std::make_shared<const std::string>(hello_message(live)));
  impl->publish_overlay();

  impl->listener = std::make_shared<Listener>(impl->io, asio::ip::tcp::endpoint(address, options.http_port),
                                              impl->content, impl->state);
  if (!impl->listener->status().ok()) return impl->listener->status().error();
  return std::unique_ptr<Viewer>(new Viewer(std::move(impl)));
}

Viewer::Viewer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Viewer::~Viewer() = default;

std::uint16_t Viewer::http_port() const { return impl_->listener->port(); }

int Viewer::run(bool handle_signals) {
  Impl& impl = *impl_;
  std::optional<asio::signal_set> signals;
  if (handle_signals) {
    signals.emplace(impl.io, SIGINT, SIGTERM);
    signals->async_wait([this](const boost::system::error_code& error, int signal) {
      if (error) return;
      spdlog::info("signal {}: shutting down", signal);
      stop();
    });
  }
  impl.listener->run();
  if (impl.live) impl.live->start();
  if (impl.player) impl.player->start();
  impl.io.run();
  return 0;
}

void Viewer::stop() {
  asio::post(impl_->io, [impl = impl_.get()] {
    impl->listener->close();
    if (impl->live) impl->live->stop();
    if (impl->player) impl->player->stop();
    impl->io.stop();  // open tabs are simply dropped
  });
}

const ViewerStats& Viewer::stats() const { return impl_->state.stats(); }

}  // namespace gaitforge::view
