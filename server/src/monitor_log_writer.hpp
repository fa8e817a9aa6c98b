// The monitor log file (PROTOCOL.md §8.5): which cycles get a line, full or delta, and the
// writing of lines, each flushed so that a killed server leaves whole lines behind.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

class MonitorLogWriter {
 public:
  // Creates (truncates) the file. A failure is a message naming the file.
  static Expected<std::unique_ptr<MonitorLogWriter>> open(const MonitorLogSettings& settings,
                                                          int monitor_interval_cycles);

  // True when cycle `cycle` gets a line.
  bool due(std::int64_t cycle) const { return cycle % step_cycles_ == 0; }
  // True when the line at simulated time `time_s` must be a full frame even without a
  // structural change.
  bool full_due(double time_s) const;
  // Appends one frame as a line; `full` marks it as the new full-frame time. False once a write
  // has failed (disk full, file gone).
  bool write(std::string_view frame, bool full, double time_s);
  std::int64_t lines() const { return lines_; }

 private:
  MonitorLogWriter(std::ofstream file, int step_cycles, double full_interval_s);
  std::ofstream file_;
  int step_cycles_;
  double full_interval_s_;
  double last_full_s_ = 0.0;
  std::int64_t lines_ = 0;
};

}  // namespace gaitforge::server
