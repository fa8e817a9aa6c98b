// gaitforge-view's HTTP and WebSocket endpoints over real TCP: the page and three.js, the live
// scene of an in-process gaitforge-server with one robot, a server that goes away and comes
// back, log replay commands, many tabs and a tab that stops reading.
#include <gtest/gtest.h>

#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <thread>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "../server/tcp_client.hpp"
#include "gaitforge/view/trial_overlay.hpp"
#include "gaitforge/view/viewer.hpp"

namespace gaitforge::view {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;

const std::string kThreeDir = "/usr/share/javascript/three";

class RunningViewer {
 public:
  explicit RunningViewer(ViewerOptions options) {
    options.http_port = 0;
    options.three_dir = kThreeDir;
    auto created = Viewer::create(options);
    if (!created.ok()) throw std::runtime_error(std::string(created.error().message()));
    viewer_ = std::move(created).value();
    thread_ = std::thread([this] { viewer_->run(false); });
  }
  ~RunningViewer() {
    viewer_->stop();
    thread_.join();
  }
  std::uint16_t port() const { return viewer_->http_port(); }
  const ViewerStats& stats() const { return viewer_->stats(); }

 private:
  std::unique_ptr<Viewer> viewer_;
  std::thread thread_;
};

http::response<http::string_body> get(std::uint16_t port, const std::string& target,
                                      http::verb verb = http::verb::get) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  stream.expires_after(5s);
  http::request<http::string_body> request{verb, target, 11};
  request.set(http::field::host, "127.0.0.1");
  request.prepare_payload();
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(stream, buffer, response);
  return response;
}

// A tab: a WebSocket client whose reads time out instead of blocking for ever.
class Tab {
 public:
  explicit Tab(std::uint16_t port, int receive_buffer_bytes = 0) : socket_(io_) {
    auto& raw = socket_.next_layer();
    raw.open(tcp::v4());
    if (receive_buffer_bytes > 0) raw.set_option(asio::socket_base::receive_buffer_size(receive_buffer_bytes));
    raw.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    timeval timeout{0, 200000};
    ::setsockopt(raw.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    socket_.handshake("127.0.0.1", "/ws");
  }
  // The next message, or "" after `wait`.
  std::string next(std::chrono::milliseconds wait = 5s) {
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < deadline) {
      beast::error_code error;
      beast::flat_buffer buffer;
      socket_.read(buffer, error);
      if (!error) return beast::buffers_to_string(buffer.data());
      if (error != asio::error::would_block && error != asio::error::try_again && error != asio::error::timed_out) return "";
    }
    return "";
  }
  // The first message of `type` whose text satisfies `accept`, or "".
  std::string wait_for(const std::string& type, const std::function<bool(const std::string&)>& accept = {},
                       std::chrono::milliseconds wait = 10s) {
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string message = next(deadline - std::chrono::steady_clock::now() > 0ms
                                           ? std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now())
                                           : 1ms);
      if (message.find("\"type\":\"" + type + "\"") != std::string::npos && (!accept || accept(message))) return message;
    }
    return "";
  }
  void send(const std::string& text) { socket_.write(asio::buffer(text)); }

 private:
  asio::io_context io_;
  websocket::stream<tcp::socket> socket_;
};

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

long number_of(const std::string& message, const std::string& key) {
  std::smatch match;
  if (!std::regex_search(message, match, std::regex("\"" + key + "\":(-?\\d+)"))) return -1;
  return std::stol(match[1]);
}

std::size_t robot_parts(const std::string& message) {
  std::size_t parts = 0;
  const std::regex part(R"(\[\d+(,-?[\d.]+){7}\])");
  for (auto it = std::sregex_iterator(message.begin(), message.end(), part); it != std::sregex_iterator(); ++it) ++parts;
  return parts;
}

// One robot that answers every percept with (syn), on its own thread.
class Robot {
 public:
  explicit Robot(std::uint16_t port) : client_(port) {
    client_.send_frame("(scene rsg/agent/nao/nao.rsg)");
    thread_ = std::thread([this] {
      bool first = true;
      while (!stop_) {
        if (!client_.receive(50ms)) continue;
        client_.send_frame(std::string(first ? "(init (unum 7)(teamname Reds))" : "") + "(syn)");
        first = false;
      }
    });
  }
  ~Robot() {
    stop_ = true;
    thread_.join();
  }

 private:
  server::testing::TcpClient client_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::string fixture_log() { return std::string(GAITFORGE_FIXTURES_DIR) + "/monitor.txt"; }

TEST(ViewEndpoints, HttpServesThePageAndThreeJsFromTheDebianFolder) {
  ViewerOptions options;
  options.log_path = fixture_log();
  RunningViewer viewer(options);
  const auto page = get(viewer.port(), "/");
  EXPECT_EQ(page.result(), http::status::ok);
  EXPECT_TRUE(has(std::string(page[http::field::content_type]), "text/html"));
  EXPECT_TRUE(has(page.body(), "<script src=\"three.min.js\"></script>"));
  EXPECT_TRUE(has(page.body(), "viewer.js"));

  std::ifstream three(kThreeDir + "/three.min.js", std::ios::binary);
  std::stringstream expected;
  expected << three.rdbuf();
  const auto script = get(viewer.port(), "/three.min.js?v=1");
  EXPECT_EQ(script.result(), http::status::ok);
  EXPECT_EQ(script.body().size(), expected.str().size());
  EXPECT_EQ(script.body(), expected.str());
  EXPECT_TRUE(has(get(viewer.port(), "/OrbitControls.js").body(), "OrbitControls"));
  EXPECT_TRUE(has(get(viewer.port(), "/viewer.js").body(), "gaitforgeState"));
  EXPECT_EQ(get(viewer.port(), "/missing").result(), http::status::not_found);
  EXPECT_EQ(get(viewer.port(), "/", http::verb::post).result(), http::status::method_not_allowed);
}

TEST(ViewEndpoints, AMissingThreeJsOrLogIsAnErrorNamingTheFile) {
  ViewerOptions options;
  options.three_dir = "/nonexistent/three";
  auto created = Viewer::create(options);
  ASSERT_FALSE(created.ok());
  EXPECT_TRUE(has(std::string(created.error().message()), "/nonexistent/three/three.min.js"));
  options.three_dir = kThreeDir;
  options.log_path = "/nonexistent/game.log";
  created = Viewer::create(options);
  ASSERT_FALSE(created.ok());
  EXPECT_TRUE(has(std::string(created.error().message()), "/nonexistent/game.log"));

  // A log cut in its third line (a recording that was killed) is refused, naming the line.
  const std::string cut = ::testing::TempDir() + "/gaitforge-view-cut.log";
  {
    std::ifstream in(fixture_log());
    std::ofstream out(cut);
    std::string line;
    for (int i = 0; i < 3 && std::getline(in, line); ++i) out << (i < 2 ? line + "\n" : line.substr(0, line.size() / 2));
  }
  options.log_path = cut;
  created = Viewer::create(options);
  ASSERT_FALSE(created.ok());
  EXPECT_TRUE(has(std::string(created.error().message()), "line 3 ")) << created.error().message();
  std::filesystem::remove(cut);
}

// Each tab costs one message in flight and one waiting per kind; past 64 tabs a new one is
// refused (503) instead of growing the viewer without bound, and a closed tab's place is free.
TEST(ViewEndpoints, TabsPast64AreRefusedAndAClosedTabsPlaceIsFree) {
  ViewerOptions options;
  options.log_path = fixture_log();
  RunningViewer viewer(options);
  std::vector<std::unique_ptr<Tab>> tabs;
  for (int i = 0; i < 64; ++i) tabs.push_back(std::make_unique<Tab>(viewer.port()));
  EXPECT_FALSE(tabs.back()->wait_for("scene").empty());
  EXPECT_THROW(Tab{viewer.port()}, boost::system::system_error);  // the handshake gets 503
  tabs.pop_back();
  std::unique_ptr<Tab> again;
  const auto until = std::chrono::steady_clock::now() + 10s;  // the viewer sees the close soon
  while (!again && std::chrono::steady_clock::now() < until) {
    try {
      again = std::make_unique<Tab>(viewer.port());
    } catch (const boost::system::system_error&) {
      std::this_thread::sleep_for(50ms);
    }
  }
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->wait_for("scene").empty());
}

TEST(ViewEndpoints, LiveGameOfOneRobotReachesTheTabThroughTheWebSocket) {
  server::testing::RunningServer server(server::testing::test_settings());
  Robot robot(server.agent_port());
  ViewerOptions options;
  options.server_port = server.monitor_port();
  RunningViewer viewer(options);
  Tab tab(viewer.port());
  const std::string hello = tab.wait_for("hello");
  EXPECT_TRUE(has(hello, "\"source\":\"live\"")) << hello;
  EXPECT_TRUE(has(hello, "{\"name\":\"naobody\",\"shape\":\"box\""));
  EXPECT_FALSE(tab.wait_for("status", [](const std::string& m) { return has(m, "\"connected\":true"); }).empty());
  const std::string scene = tab.wait_for("scene", [](const std::string& m) { return has(m, "\"unum\":7"); });
  ASSERT_FALSE(scene.empty());
  EXPECT_TRUE(has(scene, "\"teamLeft\":\"Reds\""));
  EXPECT_TRUE(has(scene, "\"side\":\"left\",\"unum\":7"));
  EXPECT_TRUE(has(scene, "\"playMode\":\"BeforeKickOff\""));
  EXPECT_EQ(robot_parts(scene), 12u);
  // Frames keep coming: later scenes carry later source frames.
  const long first = number_of(scene, "frame");
  const std::string later = tab.wait_for("scene", [&](const std::string& m) { return number_of(m, "frame") > first + 5; });
  EXPECT_FALSE(later.empty());
}

TEST(ViewEndpoints, AServerThatGoesAwayIsReportedAndReconnectedTo) {
  auto settings = server::testing::test_settings(false);
  auto server = std::make_unique<server::testing::RunningServer>(settings);
  const std::uint16_t port = server->monitor_port();
  ViewerOptions options;
  options.server_port = port;
  options.reconnect_s = 0.2;
  RunningViewer viewer(options);
  Tab tab(viewer.port());
  ASSERT_FALSE(tab.wait_for("status", [](const std::string& m) { return has(m, "\"connected\":true"); }).empty());
  ASSERT_FALSE(tab.wait_for("scene").empty());
  server.reset();
  const std::string gone = tab.wait_for("status", [](const std::string& m) { return has(m, "\"connected\":false"); });
  ASSERT_FALSE(gone.empty());
  EXPECT_TRUE(has(gone, "reconnecting")) << gone;
  settings.network.monitor_port = port;
  server = std::make_unique<server::testing::RunningServer>(settings);
  EXPECT_FALSE(tab.wait_for("status", [](const std::string& m) { return has(m, "\"connected\":true"); }).empty());
  EXPECT_FALSE(tab.wait_for("scene").empty());
  EXPECT_GE(viewer.stats().connections.load(), 2);
}

TEST(ViewEndpoints, LogReplayPausesSeeksStepsAndChangesSpeed) {
  ViewerOptions options;
  options.log_path = fixture_log();
  RunningViewer viewer(options);
  Tab tab(viewer.port());
  EXPECT_TRUE(has(tab.wait_for("hello"), "\"source\":\"log\""));
  const std::string status = tab.wait_for("status");
  EXPECT_TRUE(has(status, "\"playing\":true")) << status;
  EXPECT_TRUE(has(status, "\"step\":0.2")) << status;  // the recording's game clock stands at 0
  const long lines = number_of(status, "lines");
  EXPECT_GT(lines, 100);
  tab.send("pause");
  EXPECT_FALSE(tab.wait_for("status", [](const std::string& m) { return has(m, "\"playing\":false"); }).empty());
  tab.send("seek 100");
  const std::string at = tab.wait_for("scene", [](const std::string& m) { return number_of(m, "line") == 100; });
  ASSERT_FALSE(at.empty());
  EXPECT_EQ(robot_parts(at), 12u);
  tab.send("step 1");
  EXPECT_FALSE(tab.wait_for("scene", [](const std::string& m) { return number_of(m, "line") == 101; }).empty());
  tab.send("step -2");
  EXPECT_FALSE(tab.wait_for("scene", [](const std::string& m) { return number_of(m, "line") == 99; }).empty());
  tab.send("speed 8");
  tab.send("play");
  EXPECT_FALSE(tab.wait_for("status", [](const std::string& m) { return has(m, "\"speed\":8"); }).empty());
  // 8x of 0.04 s lines: 8 lines per 40 ms tick.
  EXPECT_FALSE(tab.wait_for("scene", [](const std::string& m) { return number_of(m, "line") > 180; }, 3s).empty());
  tab.send("seek 99999");
  EXPECT_FALSE(tab.wait_for("scene", [&](const std::string& m) { return number_of(m, "line") == lines - 1; }).empty());
  tab.send("no such command");
  tab.send("seek banana");
  tab.send("pause");
  EXPECT_FALSE(tab.wait_for("status", [](const std::string& m) { return has(m, "\"playing\":false"); }).empty());
}

// Twenty tabs are each served; a tab that stops reading is skipped frames while the others keep
// their rate, and what the viewer holds for it stays one frame in flight and one waiting.
TEST(ViewEndpoints, ManyTabsAreServedAndASlowTabSkipsFrames) {
  ViewerOptions options;
  options.log_path = fixture_log();
  RunningViewer viewer(options);
  std::vector<std::unique_ptr<Tab>> tabs;
  for (int i = 0; i < 20; ++i) tabs.push_back(std::make_unique<Tab>(viewer.port()));
  for (auto& tab : tabs) EXPECT_FALSE(tab->wait_for("scene").empty());
  tabs.resize(1);
  Tab slow(viewer.port(), 4096);
  EXPECT_FALSE(slow.wait_for("hello").empty());
  tabs[0]->send("speed 64");  // a scene every 40 ms of about 1 KiB; the slow tab's socket fills
  const auto skipped_before = viewer.stats().skipped_messages.load();
  long last_line = -1;
  int scenes = 0;
  // The slow tab's socket buffers fill in a few seconds (the viewer's send buffer is bounded).
  const auto until = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < until && viewer.stats().skipped_messages.load() <= skipped_before + 20) {
    const std::string m = tabs[0]->next(200ms);
    if (has(m, "\"type\":\"scene\"")) {
      ++scenes;
      last_line = number_of(m, "line");
      if (last_line == 0) tabs[0]->send("seek 1");  // keep it playing: the log is short at 64x
    }
    if (has(m, "\"playing\":false")) tabs[0]->send("play");
  }
  EXPECT_GT(scenes, 30);  // about 25 per second reach the reading tab meanwhile
  EXPECT_GT(viewer.stats().skipped_messages.load(), skipped_before + 20);
}

// A run folder whose generations 0 and 2 kept their best trial (the recorded log, whole and its
// first 50 lines) and 1 did not: the newest kept one plays, a tab opens another.
TEST(ViewEndpoints, ARunFolderOpensItsLastKeptGenerationAndATabOpensAnother) {
  namespace fs = std::filesystem;
  const fs::path run = fs::path(::testing::TempDir()) / "gaitforge-view-run";
  fs::remove_all(run);
  for (const char* gen : {"gen-000", "gen-001", "gen-002"}) fs::create_directories(run / gen);
  fs::copy_file(fixture_log(), run / "gen-000" / kBestLogName);
  {
    std::ifstream in(fixture_log());
    std::ofstream out(run / "gen-002" / kBestLogName);
    std::string line;
    for (int i = 0; i < 50 && std::getline(in, line); ++i) out << line << '\n';
  }
  std::ofstream(run / "gen-000" / kBestFitnessName) << "fitness = 14.5\n";
  std::ofstream(run / "gen-002" / kBestFitnessName) << "fitness = 13.25\nfell = false\n";
  std::ofstream(run / "generations.csv") << "generation,best,mean,worst,best_genome,evaluations,failures,wall_s\n"
                                            "0,14.5,15,16,1,4,0,1\n1,14.5,15,16,1,4,0,1\n2,13.25,14,15,1,4,0,1\n";
  ViewerOptions options;
  options.run_dir = run.string();
  RunningViewer viewer(options);
  Tab tab(viewer.port());
  const std::string overlay = tab.wait_for("overlay");
  EXPECT_TRUE(has(overlay, "\"open\":2,\"generations\":[[0,14.5,true],[1,14.5,false],[2,13.25,true]]")) << overlay;
  EXPECT_TRUE(has(overlay, "[\"fitness\",13.25,false],[\"fell\",0,true]")) << overlay;
  EXPECT_TRUE(has(overlay, "\"trace\":null")) << overlay;  // gen-002 kept no trace
  EXPECT_EQ(number_of(tab.wait_for("status"), "lines"), 50);

  tab.send("open 1");  // kept no log: nothing changes
  tab.send("open x");
  tab.send("open 0");
  const std::string opened = tab.wait_for("overlay", [](const std::string& m) { return has(m, "\"open\":0"); });
  EXPECT_TRUE(has(opened, "[\"fitness\",14.5,false]]")) << opened;
  const std::string status = tab.wait_for("status", [](const std::string& m) { return number_of(m, "lines") == 200; });
  EXPECT_TRUE(has(status, "gen-000")) << status;
  EXPECT_FALSE(tab.wait_for("scene", [](const std::string& m) { return number_of(m, "line") == 0; }).empty());

  fs::remove(run / "gen-000" / kBestLogName);
  fs::remove(run / "gen-002" / kBestLogName);
  auto created = Viewer::create(options);
  ASSERT_FALSE(created.ok());
  EXPECT_TRUE(has(std::string(created.error().message()), "keep_best_logs")) << created.error().message();
  fs::remove_all(run);
}

}  // namespace
}  // namespace gaitforge::view
