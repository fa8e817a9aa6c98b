// What the coordinator tells the user while it runs: a bar with an ETA on a terminal, one plain
// line per generation otherwise.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace gaitforge::ga {

struct GenerationStats {
  std::size_t generation = 0;
  double best = 0;
  double mean = 0;
  double worst = 0;
  std::size_t evaluations = 0;
  std::size_t failures = 0;
  double wall_s = 0;
};

class Progress {
 public:
  Progress(std::FILE* out, bool terminal, std::size_t generations);

  void generation_started(std::size_t generation, std::size_t to_evaluate);
  void evaluation_finished();
  void generation_finished(const GenerationStats& stats);
  void message(const std::string& text);

 private:
  void draw_bar();
  std::FILE* out_;
  bool terminal_;
  std::size_t generations_;
  std::size_t generation_ = 0;
  std::size_t to_evaluate_ = 0;
  std::size_t evaluated_ = 0;
  std::size_t generations_timed_ = 0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point generation_started_at_ = started_;
  double seconds_per_generation_ = 0;
  bool bar_drawn_ = false;
};

}  // namespace gaitforge::ga
