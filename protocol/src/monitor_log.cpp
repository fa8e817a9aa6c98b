#include "gaitforge/protocol/monitor_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace gaitforge::protocol {

namespace {

Error line_error(const std::string& path, std::size_t line, std::size_t byte, std::string_view reason) {
  return Error{path + " line " + std::to_string(line) + " byte " + std::to_string(byte) + ": " + std::string(reason)};
}

}  // namespace

Expected<MonitorLogReader> MonitorLogReader::open(const std::string& path, const MonitorOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return Error{path + ": " + std::strerror(errno)};
  std::vector<MonitorLogLine> lines;
  MonitorScene scene;
  std::string text;
  std::uint64_t offset = 0;
  double time_s = 0.0;
  while (std::getline(file, text)) {
    const bool ended = !file.eof();  // getline stopped at a '\n'
    const std::size_t number = lines.size() + 1;
    if (text.empty()) return line_error(path, number, 0, "empty line");
    if (text.size() > UINT32_MAX) return line_error(path, number, 0, "line too long");
    auto frame = parse_monitor_frame(text, options);
    if (!frame.ok()) {
      const std::string_view reason = ended ? frame.error().message() : "truncated: the file ends inside this line";
      return line_error(path, number, *frame.error().offset(), reason);
    }
    if (lines.empty() && frame->kind != MonitorFrameKind::full) {
      return line_error(path, number, 0, "the first line is not a full frame (RSG)");
    }
    if (const Status applied = scene.apply(*frame); !applied.ok()) {
      return line_error(path, number, 0,
                        std::string(applied.error().message()) + " (scene node " + std::to_string(*applied.error().offset()) + ")");
    }
    if (frame->state.time_s) time_s = *frame->state.time_s;
    lines.push_back({offset, static_cast<std::uint32_t>(text.size()), frame->kind, time_s});
    offset += text.size() + (ended ? 1 : 0);
  }
  if (lines.empty()) return Error{path + ": empty log (no line)"};
  file.clear();
  return MonitorLogReader(path, std::move(file), std::move(lines), options);
}

MonitorLogReader::MonitorLogReader(std::string path, std::ifstream file, std::vector<MonitorLogLine> lines,
                                   MonitorOptions options)
    : path_(std::move(path)), file_(std::move(file)), lines_(std::move(lines)), options_(options) {}

Expected<MonitorFrame> MonitorLogReader::frame(std::size_t index) {
  if (index >= lines_.size()) return Error{index, "no such line in the log"};
  const MonitorLogLine& line = lines_[index];
  buffer_.resize(line.length);
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(line.offset));
  if (!file_.read(buffer_.data(), line.length)) return Error{index, "the log file changed since it was opened"};
  return parse_monitor_frame(buffer_, options_);
}

std::size_t MonitorLogReader::full_before(std::size_t index) const {
  index = std::min(index, lines_.size() - 1);
  while (index > 0 && lines_[index].kind != MonitorFrameKind::full) --index;
  return index;
}

Status MonitorLogReader::seek(std::size_t index, MonitorScene& scene) {
  if (index >= lines_.size()) return Error{index, "no such line in the log"};
  MonitorScene rebuilt;
  for (std::size_t i = full_before(index); i <= index; ++i) {
    auto parsed = frame(i);
    if (!parsed.ok()) return parsed.error();
    if (Status applied = rebuilt.apply(*parsed); !applied.ok()) return applied;
  }
  scene = std::move(rebuilt);
  return {};
}

std::size_t MonitorLogReader::line_at_time(double time_s) const {
  const auto it = std::lower_bound(lines_.begin(), lines_.end(), time_s,
                                   [](const MonitorLogLine& line, double t) { return line.time_s < t; });
  return static_cast<std::size_t>(it - lines_.begin());
}

}  // namespace gaitforge::protocol
