#include "gaitforge/ga/progress.hpp"

#include <fmt/format.h>

namespace gaitforge::ga {
namespace {

std::string duration_text(double seconds) {
  const long total = static_cast<long>(seconds + 0.5);
  if (total >= 3600) return fmt::format("{}h{:02}m", total / 3600, (total / 60) % 60);
  if (total >= 60) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}s", total);
}

}  // namespace

Progress::Progress(std::FILE* out, bool terminal, std::size_t generations)
    : out_(out), terminal_(terminal), generations_(generations) {}

void Progress::generation_started(std::size_t generation, std::size_t to_evaluate) {
  generation_ = generation;
  to_evaluate_ = to_evaluate;
  evaluated_ = 0;
  generation_started_at_ = std::chrono::steady_clock::now();
  if (terminal_) draw_bar();
}

void Progress::evaluation_finished() {
  ++evaluated_;
  if (terminal_) draw_bar();
}

void Progress::draw_bar() {
  constexpr std::size_t kWidth = 30;
  const double fraction = to_evaluate_ == 0 ? 1.0 : static_cast<double>(evaluated_) / static_cast<double>(to_evaluate_);
  const auto filled = static_cast<std::size_t>(fraction * kWidth);
  const double in_generation =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - generation_started_at_).count();
  // Time left: the rest of this generation at its own pace, then the rest at the mean pace so far.
  double left = 0;
  if (evaluated_ > 0) left += in_generation / static_cast<double>(evaluated_) * static_cast<double>(to_evaluate_ - evaluated_);
  const std::size_t remaining = generations_ > generation_ + 1 ? generations_ - generation_ - 1 : 0;
  left += seconds_per_generation_ * static_cast<double>(remaining);
  const bool known = evaluated_ > 0 || seconds_per_generation_ > 0;
  fmt::print(out_, "\r\033[Kgen {} ({}/{}) [{}{}] {}/{}  ETA {}", generation_, generation_ + 1, generations_, std::string(filled, '#'),
             std::string(kWidth - filled, '.'), evaluated_, to_evaluate_, known ? duration_text(left) : "?");
  std::fflush(out_);
  bar_drawn_ = true;
}

void Progress::generation_finished(const GenerationStats& stats) {
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - generation_started_at_).count();
  ++generations_timed_;
  seconds_per_generation_ += (took - seconds_per_generation_) / static_cast<double>(generations_timed_);
  if (bar_drawn_) fmt::print(out_, "\r\033[K");
  bar_drawn_ = false;
  fmt::print(out_, "gen {:>4}  best {:.5f}  mean {:.5f}  worst {:.5f}  evaluations {}  failures {}  {:.1f} s\n",
             stats.generation, stats.best, stats.mean, stats.worst, stats.evaluations, stats.failures, took);
  std::fflush(out_);
}

void Progress::message(const std::string& text) {
  if (bar_drawn_) fmt::print(out_, "\r\033[K");
  fmt::print(out_, "{}\n", text);
  if (bar_drawn_) draw_bar();
  std::fflush(out_);
}

}  // namespace gaitforge::ga
