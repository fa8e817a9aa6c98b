#include "log_player.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <map>

#include <spdlog/spdlog.h>

namespace gaitforge::view {

namespace {

constexpr auto kTickPeriod = std::chrono::milliseconds(40);
constexpr double kTickS = 0.04;
constexpr double kMinSpeed = 0.05;
constexpr double kMaxSpeed = 64.0;
// Beyond this many lines ahead a jump rebuilds from the last full frame instead of stepping.
constexpr std::size_t kMaxStepLines = 16;

std::optional<double> number_after(std::string_view text, std::string_view word) {
  if (!text.starts_with(word)) return std::nullopt;
  text.remove_prefix(word.size());
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

double LogPlayer::estimate_step_s(const std::vector<protocol::MonitorLogLine>& lines) {
  std::map<long, int> counts;  // steps rounded to milliseconds
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const double step = lines[i].time_s - lines[i - 1].time_s;
    if (step > 1e-6 && step < 10.0) ++counts[std::lround(step * 1000.0)];
  }
  if (counts.empty()) return 0.2;
  const auto most = std::max_element(counts.begin(), counts.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  return static_cast<double>(most->first) / 1000.0;
}

LogPlayer::LogPlayer(boost::asio::io_context& io, SharedState& state, protocol::MonitorLogReader log)
    : state_(state), log_(std::move(log)), tick_(io) {
  reset_status();
}

void LogPlayer::reset_status() {
  const double speed = status_.speed;
  status_ = SourceStatus{};
  status_.live = false;
  status_.connected = true;
  status_.source = log_.path();
  status_.lines = log_.size();
  status_.step_s = estimate_step_s(log_.lines());
  status_.first_time_s = log_.lines().front().time_s;
  status_.last_time_s = log_.lines().back().time_s;
  status_.playing = true;
  status_.speed = speed;
}

void LogPlayer::replace(protocol::MonitorLogReader log) {
  log_ = std::move(log);
  scene_ = protocol::MonitorScene();
  line_ = 0;
  pending_s_ = 0;
  reset_status();
  go_to(0);
  publish_status();
}

void LogPlayer::start() {
  go_to(0);
  publish_status();
  tick();
}

void LogPlayer::stop() {
  stopped_ = true;
  tick_.cancel();
}

void LogPlayer::command(std::string_view text) {
  if (text == "play") {
    if (line_ + 1 >= log_.size()) go_to(0);  // play at the end starts again
    status_.playing = true;
  } else if (text == "pause") {
    status_.playing = false;
  } else if (auto speed = number_after(text, "speed")) {
    status_.speed = std::clamp(*speed, kMinSpeed, kMaxSpeed);
  } else if (auto line = number_after(text, "seek")) {
    go_to(static_cast<std::size_t>(std::clamp(*line, 0.0, static_cast<double>(log_.size() - 1))));
    pending_s_ = 0;
  } else if (auto lines = number_after(text, "step")) {
    const double target = std::clamp(static_cast<double>(line_) + std::round(*lines), 0.0,
                                     static_cast<double>(log_.size() - 1));
    status_.playing = false;
    go_to(static_cast<std::size_t>(target));
  } else {
    spdlog::warn("unknown command from a tab: '{}'", text.substr(0, 40));
    return;
  }
  publish_status();
}

void LogPlayer::go_to(std::size_t line) {
  const bool forward = scene_.has_scene() && line > line_ && line - line_ <= kMaxStepLines;
  Status done;
  if (forward) {
    for (std::size_t next = line_ + 1; next <= line && done.ok(); ++next) {
      auto frame = log_.frame(next);
      done = frame.ok() ? scene_.apply(*frame) : Status(frame.error());
      ++state_.stats().source_frames;
    }
  } else if (line != line_ || !scene_.has_scene()) {
    done = log_.seek(line, scene_);
    ++state_.stats().source_frames;
  }
  if (!done.ok()) {
    // The file was checked when opened; it changed since.
    spdlog::error("{}: line {}: {}; replay paused", log_.path(), line + 1, done.error().message());
    status_.playing = false;
    status_.message = "the log file changed while playing it";
    publish_status();
    return;
  }
  line_ = line;
  ++frames_;
  publish_scene();
}

void LogPlayer::tick() {
  if (status_.playing) {
    pending_s_ += kTickS * status_.speed;
    const auto whole = static_cast<std::size_t>(pending_s_ / status_.step_s);
    if (whole > 0) {
      pending_s_ -= static_cast<double>(whole) * status_.step_s;
      go_to(std::min(line_ + whole, log_.size() - 1));
      if (line_ + 1 >= log_.size()) {
        status_.playing = false;
        publish_status();
      }
    }
  }
  tick_.expires_after(kTickPeriod);
  tick_.async_wait([this](boost::system::error_code error) {
    if (!error && !stopped_) tick();
  });
}

void LogPlayer::publish_scene() {
  ++state_.stats().published;
  state_.publish(MessageKind::scene, std::make_shared<const std::string>(scene_message(scene_, frames_, line_)));
}

void LogPlayer::publish_status() {
  state_.publish(MessageKind::status, std::make_shared<const std::string>(status_message(status_)));
}

}  // namespace gaitforge::view
