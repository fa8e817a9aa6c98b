#include "monitor_log_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace gaitforge::server {

Expected<std::unique_ptr<MonitorLogWriter>> MonitorLogWriter::open(const MonitorLogSettings& settings,
                                                                  int monitor_interval_cycles) {
  std::ofstream file(settings.path, std::ios::binary | std::ios::trunc);
  if (!file) return Error{"--monitor-log " + settings.path + ": " + std::strerror(errno)};
  const int step = settings.every_frame ? monitor_interval_cycles : settings.step_cycles;
  return std::unique_ptr<MonitorLogWriter>(
      new MonitorLogWriter(std::move(file), std::max(1, step), settings.full_interval_s));
}

MonitorLogWriter::MonitorLogWriter(std::ofstream file, int step_cycles, double full_interval_s)
    : file_(std::move(file)), step_cycles_(step_cycles), full_interval_s_(full_interval_s) {}

bool MonitorLogWriter::full_due(double time_s) const {
  // Upstream compares simulated time with the last full line: more than 3 s since it.
  return lines_ == 0 || time_s - last_full_s_ > full_interval_s_ - 1e-9;
}

bool MonitorLogWriter::write(std::string_view frame, bool full, double time_s) {
  if (full) last_full_s_ = time_s;
  file_.write(frame.data(), static_cast<std::streamsize>(frame.size()));
  file_.put('\n');
  file_.flush();
  ++lines_;
  return static_cast<bool>(file_);
}

}  // namespace gaitforge::server
