// Monitor log files (PROTOCOL.md §8.5): one monitor frame per line, as rcssserver3d 0.7.3's
// logger and `gaitforge-server --monitor-log` write them. The reader checks the whole file once
// and then keeps only an index of its lines, so a long 22-robot log costs a few bytes per line;
// frames are read back from the file on demand.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "gaitforge/protocol/monitor.hpp"

namespace gaitforge::protocol {

struct MonitorLogLine {
  std::uint64_t offset = 0;  // of the line's first byte in the file
  std::uint32_t length = 0;  // without the '\n'
  MonitorFrameKind kind = MonitorFrameKind::full;
  double time_s = 0.0;       // game time: the line's (time ...) or the previous line's
};

class MonitorLogReader {
 public:
  // Reads and checks every line: each must parse as a monitor frame, the first must be full, and
  // every delta must fit the tree of the full frame before it. A failure is a message naming
  // the file, the line (1-based) and the byte within it.
  static Expected<MonitorLogReader> open(const std::string& path, const MonitorOptions& options = {});

  const std::string& path() const { return path_; }
  const std::vector<MonitorLogLine>& lines() const { return lines_; }
  std::size_t size() const { return lines_.size(); }

  // The frame of line `index` (0-based), read from the file.
  Expected<MonitorFrame> frame(std::size_t index);
  // Rebuilds `scene` as it is after line `index`: from the last full frame at or before it.
  Status seek(std::size_t index, MonitorScene& scene);
  // Index of the last full frame at or before `index`.
  std::size_t full_before(std::size_t index) const;
  // The first line whose time is at or after `time_s` (size() if none).
  std::size_t line_at_time(double time_s) const;

 private:
  MonitorLogReader(std::string path, std::ifstream file, std::vector<MonitorLogLine> lines, MonitorOptions options);
  std::string path_;
  std::ifstream file_;
  std::vector<MonitorLogLine> lines_;
  MonitorOptions options_;
  std::string buffer_;
};

}  // namespace gaitforge::protocol
