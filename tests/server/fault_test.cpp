// Broken and hostile clients: each is dropped alone, the server and the other clients go on.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tcp_client.hpp"

namespace gaitforge::server::testing {
namespace {

// A well-behaved sync-mode agent; step() is one percept and its (syn).
struct GoodAgent {
  explicit GoodAgent(std::uint16_t port) : client(port) { client.send_frame("(scene rsg/agent/nao/nao.rsg)"); }
  bool step() {
    if (!client.receive(3000ms)) return false;
    client.send_frame("(he1 0.1)(syn)");
    return true;
  }
  bool steps(int n) {
    for (int i = 0; i < n; ++i) {
      if (!step()) return false;
    }
    return true;
  }
  TcpClient client;
};

Settings fault_settings() {
  Settings settings = test_settings();
  settings.network.partial_frame_timeout_s = 0.3;
  settings.network.send_stall_timeout_s = 0.5;
  settings.timing.sync_timeout_s = 0.5;
  settings.network.max_frame_bytes = 64 * 1024;
  return settings;
}

long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(ServerFaults, GarbageBytesDropOnlyThatClient) {
  RunningServer server(fault_settings());
  GoodAgent good(server.agent_port());
  ASSERT_TRUE(good.steps(3));
  TcpClient garbage(server.agent_port());
  const char bytes[] = "\xff\xfe garbage that is no frame at all \x01\x02\x03";
  garbage.send_raw(std::string_view(bytes, sizeof bytes - 1));
  EXPECT_TRUE(garbage.wait_closed());
  TcpClient monitor_garbage(server.monitor_port());
  monitor_garbage.send_raw("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_TRUE(monitor_garbage.wait_closed());
  EXPECT_TRUE(good.steps(20));
}

TEST(ServerFaults, ATwoGibibyteLengthPrefixIsRefusedAtOnce) {
  RunningServer server(fault_settings());
  GoodAgent good(server.agent_port());
  ASSERT_TRUE(good.steps(3));
  TcpClient hostile(server.agent_port());
  hostile.send_raw(std::string("\x80\x00\x00\x00(syn)", 9));
  EXPECT_TRUE(hostile.wait_closed(1000ms));
  EXPECT_TRUE(good.steps(20));
}

TEST(ServerFaults, HalfAFrameThenSilenceOrDisconnect) {
  Settings settings = fault_settings();
  // The good agent sends nothing while this test waits out the partial-frame timeout; a sync
  // timeout well above it keeps a loaded machine from dropping the good agent instead.
  settings.timing.sync_timeout_s = 5.0;
  RunningServer server(settings);
  GoodAgent good(server.agent_port());
  ASSERT_TRUE(good.steps(3));
  {
    TcpClient vanishing(server.agent_port());
    vanishing.send_raw(std::string("\x00\x00\x00\x40(scene rsg/ag", 17));
  }  // closed mid-frame
  TcpClient stalling(server.monitor_port());
  stalling.send_raw(std::string("\x00\x00\x00\x40(playMo", 11));
  EXPECT_TRUE(stalling.wait_closed(3000ms));
  EXPECT_TRUE(good.steps(20));
  EXPECT_EQ(server.stats().agent_connections.load(), 1);
}

TEST(ServerFaults, MalformedSexpressionsAreToleratedAsUpstream) {
  RunningServer server(fault_settings());
  GoodAgent good(server.agent_port());
  ASSERT_TRUE(good.step());
  // A stray ")" ends parsing of the frame, but (syn) before it counts; unknown commands warn.
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(good.client.receive(3000ms).has_value());
    good.client.send_frame("(he1 abc)(bogus 1 2)(syn))((((");
  }
  EXPECT_EQ(server.stats().agent_connections.load(), 1);
}

TEST(ServerFaults, AThousandConnectsAndDisconnectsLeaveNothingBehind) {
  RunningServer server(fault_settings());
  GoodAgent good(server.agent_port());
  ASSERT_TRUE(good.steps(3));
  [[maybe_unused]] const long before_kib = resident_kib();
  for (int i = 0; i < 1000; ++i) {
    TcpClient churn(i % 2 == 0 ? server.agent_port() : server.monitor_port());
    if (i % 4 == 0) churn.send_frame("(scene rsg/agent/nao/nao.rsg)");
    if (i % 10 == 0) {
      ASSERT_TRUE(good.step());
    }
  }
  ASSERT_TRUE(good.steps(10));
  // The last closes may still be on their way; the good agent keeps the cycles going meanwhile.
  for (int i = 0; i < 500 && (server.stats().agent_connections.load() != 1 ||
                              server.stats().monitor_connections.load() != 0); ++i) {
    ASSERT_TRUE(good.step());
  }
  EXPECT_EQ(server.stats().agent_connections.load(), 1);
  EXPECT_EQ(server.stats().monitor_connections.load(), 0);
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(resident_kib() - before_kib, 8 * 1024) << "resident memory grew";
#endif
}

TEST(ServerFaults, AnAgentThatNeverReadsIsDroppedAMonitorIsKeptAndNeitherSlowsAnybody) {
  Settings settings = fault_settings();
  settings.timing.sync = false;  // fast mode: cycles as fast as the CPU allows
  RunningServer server(settings);
  // Small receive buffers, so the server's send queues fill in a few hundred cycles.
  constexpr int kReceiveBuffer = 4096;
  TcpClient never_reads(server.monitor_port(), kReceiveBuffer);
  TcpClient agent_never_reads(server.agent_port(), kReceiveBuffer);
  agent_never_reads.send_frame("(scene rsg/agent/nao/nao.rsg)");
  TcpClient reader(server.agent_port());
  reader.send_frame("(scene rsg/agent/nao/nao.rsg)");
  // The stalled agent goes once its send queue has not moved for the limit; the monitor stays
  // (trainer clients never read); the reader keeps getting every percept meanwhile.
  int received = 0;
  const auto deadline = std::chrono::steady_clock::now() + 40s;  // seconds normally; ASan is slower
  while (server.stats().dropped_clients.load() < 1 && std::chrono::steady_clock::now() < deadline) {
    if (reader.receive(1000ms)) ++received;
  }
  EXPECT_EQ(server.stats().dropped_clients.load(), 1);
  // Not slowed, whatever the machine's speed (sanitisers, load): the reader got percepts from
  // at least a quarter of the cycles run until the drop (nearly all, measured), and the cycles
  // went on through the 0.5 s stall.
  const auto cycles = server.stats().cycles.load();
  EXPECT_GT(received, cycles / 4) << cycles << " cycles";
  EXPECT_GT(received, 100);
  EXPECT_EQ(server.stats().agent_connections.load(), 1);
  EXPECT_EQ(server.stats().monitor_connections.load(), 1);
  EXPECT_TRUE(reader.receive(3000ms).has_value());
}

}  // namespace
}  // namespace gaitforge::server::testing
