// Monitor log files (PROTOCOL.md §8.5) read back: rcssserver3d's recorded stream as a log, a log
// as upstream's logger writes it while a monitor is connected, and broken logs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "fixture_files.hpp"
#include "gaitforge/protocol/monitor_log.hpp"

namespace gaitforge::protocol::testing {
namespace {

class TempLog {
 public:
  explicit TempLog(const std::string& name)
      : path_((std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".log")).string()) {}
  ~TempLog() { std::filesystem::remove(path_); }
  const std::string& write(const std::vector<std::string>& lines, bool final_newline = true) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      out << lines[i];
      if (i + 1 < lines.size() || final_newline) out << '\n';
    }
    return path_;
  }

 private:
  std::string path_;
};

MonitorLogReader open_ok(const std::string& path) {
  auto opened = MonitorLogReader::open(path);
  if (!opened.ok()) ADD_FAILURE() << opened.error().message();
  return std::move(opened).value();
}

std::string open_error(const std::string& path) {
  auto opened = MonitorLogReader::open(path);
  EXPECT_FALSE(opened.ok()) << "the log opened";
  return opened.ok() ? "" : std::string(opened.error().message());
}

// The world transforms and game state of two scenes agree.
void expect_same_scene(const MonitorScene& a, const MonitorScene& b, std::size_t line) {
  ASSERT_EQ(a.nodes().size(), b.nodes().size()) << "line " << line;
  for (std::size_t n = 0; n < a.nodes().size(); ++n) {
    ASSERT_EQ(a.nodes()[n].world, b.nodes()[n].world) << "line " << line << " node " << n;
    ASSERT_EQ(a.nodes()[n].visible, b.nodes()[n].visible) << "line " << line << " node " << n;
  }
  EXPECT_EQ(a.state().time_s, b.state().time_s) << "line " << line;
  EXPECT_EQ(a.state().play_mode, b.state().play_mode) << "line " << line;
}

// The recorded monitor stream is a log of every frame (the logger writes the monitor message per
// line): played in order and sought at random, each line gives the scene of the stream.
TEST(ProtocolMonitorLog, TheRecordedStreamReplaysFrameForFrameInOrderAndBySeeking) {
  const auto lines = fixture_lines("monitor.txt");
  ASSERT_GT(lines.size(), 100u);
  MonitorLogReader log = open_ok(std::string(GAITFORGE_FIXTURES_DIR) + "/monitor.txt");
  ASSERT_EQ(log.size(), lines.size());
  EXPECT_EQ(log.lines()[0].kind, MonitorFrameKind::full);

  std::vector<MonitorScene> stream;
  MonitorScene scene;
  for (const std::string& text : lines) {
    auto frame = parse_monitor_frame(text);
    ASSERT_TRUE(frame.ok());
    ASSERT_TRUE(scene.apply(*frame).ok());
    stream.push_back(scene);
  }
  MonitorScene replayed;
  for (std::size_t i = 0; i < log.size(); ++i) {
    auto frame = log.frame(i);
    ASSERT_TRUE(frame.ok()) << "line " << i + 1;
    ASSERT_TRUE(replayed.apply(*frame).ok()) << "line " << i + 1;
    expect_same_scene(replayed, stream[i], i + 1);
    EXPECT_EQ(log.lines()[i].time_s, stream[i].state().time_s.value_or(0.0));
  }
  // Seeking rebuilds from the last full frame: equal to the stream where it holds the full state
  // (a delta alone cannot say what moved before it), i.e. at every full frame and the line after.
  for (std::size_t i : {std::size_t{0}, log.size() / 2, log.size() - 1}) {
    MonitorScene sought;
    ASSERT_TRUE(log.seek(i, sought).ok());
    const std::size_t full = log.full_before(i);
    EXPECT_EQ(log.lines()[full].kind, MonitorFrameKind::full);
    MonitorScene expected;
    for (std::size_t k = full; k <= i; ++k) ASSERT_TRUE(expected.apply(*parse_monitor_frame(lines[k])).ok());
    expect_same_scene(sought, expected, i + 1);
  }
}

bool is_full(const std::string& frame) { return frame.find(")(RSG ") != std::string::npos; }

// Upstream's logger writes every 10th cycle, a full frame whenever the scene changed, and deltas
// that are the live stream's last delta (§8.5): every 5th frame of the stream and its full
// frames. Such a log opens and replays.
TEST(ProtocolMonitorLog, AnUpstreamLogOfEveryFifthStreamFrameReplays) {
  const auto stream = fixture_lines("monitor.txt");
  std::vector<std::string> lines;
  std::vector<std::size_t> stream_index;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (i % 5 == 0 || is_full(stream[i])) {
      lines.push_back(stream[i]);
      stream_index.push_back(i);
    }
  }
  TempLog file("upstream-log");
  MonitorLogReader log = open_ok(file.write(lines));
  ASSERT_EQ(log.size(), lines.size());
  MonitorScene replayed;
  MonitorScene live;
  std::size_t applied = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    ASSERT_TRUE(replayed.apply(*log.frame(i)).ok()) << "line " << i + 1;
    for (; applied <= stream_index[i]; ++applied) ASSERT_TRUE(live.apply(*parse_monitor_frame(stream[applied])).ok());
    // Where the log holds a full frame it shows what the stream shows.
    if (log.lines()[i].kind == MonitorFrameKind::full) expect_same_scene(replayed, live, i + 1);
  }
}

TEST(ProtocolMonitorLog, BrokenLogsNameTheLine) {
  const auto stream = fixture_lines("monitor.txt");
  ASSERT_GT(stream.size(), 3u);
  TempLog file("broken-log");

  // Truncated mid-line, as a writer killed while writing leaves it.
  std::vector<std::string> truncated{stream[0], stream[1], stream[2].substr(0, stream[2].size() / 2)};
  std::string error = open_error(file.write(truncated, false));
  EXPECT_NE(error.find("line 3 "), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;

  std::vector<std::string> garbage{stream[0], stream[1], "(time 3))(RDS 0 1)(nd"};
  error = open_error(file.write(garbage));
  EXPECT_NE(error.find("line 3 "), std::string::npos) << error;

  // A delta of another tree: its node count differs from the full frame before it.
  std::vector<std::string> wrong_tree{stream[0], "((time 1))(RDS 0 1)((nd))"};
  error = open_error(file.write(wrong_tree));
  EXPECT_NE(error.find("line 2 "), std::string::npos) << error;
  EXPECT_NE(error.find("delta"), std::string::npos) << error;

  const auto delta = std::find_if(stream.begin(), stream.end(), [](const std::string& f) { return !is_full(f); });
  ASSERT_NE(delta, stream.end());
  std::vector<std::string> no_full{*delta, stream[0]};
  error = open_error(file.write(no_full));
  EXPECT_NE(error.find("line 1 "), std::string::npos) << error;

  std::vector<std::string> blank{stream[0], "", stream[1]};
  error = open_error(file.write(blank));
  EXPECT_NE(error.find("line 2 "), std::string::npos) << error;

  EXPECT_NE(open_error(file.write({})).find("empty log"), std::string::npos);
  EXPECT_NE(open_error("/nonexistent/gaitforge.log").find("/nonexistent/gaitforge.log"), std::string::npos);
}

}  // namespace
}  // namespace gaitforge::protocol::testing
