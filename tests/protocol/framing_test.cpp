#include <gtest/gtest.h>

#include "gaitforge/protocol/framing.hpp"

namespace gaitforge::protocol {
namespace {

std::string framed(std::initializer_list<std::string_view> payloads) {
  std::string out;
  for (std::string_view p : payloads) append_frame(p, out);
  return out;
}

std::vector<std::string> drain(FrameDecoder& decoder) {
  std::vector<std::string> frames;
  while (auto f = decoder.next()) frames.emplace_back(*f);
  return frames;
}

TEST(protocol_framing, PrefixIsBigEndianPayloadLength) {
  std::string out;
  append_frame(std::string(0x010203, 'x'), out);
  ASSERT_EQ(out.size(), 4u + 0x010203u);
  EXPECT_EQ(out.substr(0, 4), std::string("\x00\x01\x02\x03", 4));
}

TEST(protocol_framing, DecodesSeveralFramesFromOneChunk) {
  FrameDecoder decoder;
  decoder.feed(framed({"(syn)", "", "(he1 0)"}));
  EXPECT_EQ(drain(decoder), (std::vector<std::string>{"(syn)", "", "(he1 0)"}));
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
  EXPECT_FALSE(decoder.failed());
}

TEST(protocol_framing, ReassemblesAByteAtATime) {
  const std::string stream = framed({"(time (now 0.82))", "(GS (t 0.00) (pm BeforeKickOff))"});
  FrameDecoder decoder;
  std::vector<std::string> frames;
  for (char c : stream) {
    decoder.feed(std::string_view(&c, 1));
    for (auto f : drain(decoder)) frames.push_back(f);
  }
  EXPECT_EQ(frames, (std::vector<std::string>{"(time (now 0.82))", "(GS (t 0.00) (pm BeforeKickOff))"}));
  EXPECT_EQ(decoder.consumed_bytes(), stream.size());
}

TEST(protocol_framing, FrameAtTheLimitPassesOneByteMoreFails) {
  FrameDecoder decoder(16);
  decoder.feed(framed({std::string(16, 'a')}));
  EXPECT_EQ(drain(decoder).size(), 1u);
  decoder.feed(framed({std::string(17, 'b')}));
  EXPECT_TRUE(drain(decoder).empty());
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().offset(), 20u);  // the second prefix starts after 4 + 16 bytes
}

TEST(protocol_framing, HugePrefixFailsWithoutWaitingOrAllocating) {
  FrameDecoder decoder;
  decoder.feed(std::string("\x80\x00\x00\x00", 4));  // 2 GiB
  EXPECT_FALSE(decoder.next().has_value());
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error().offset(), 0u);
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
  decoder.feed(framed({"(syn)"}));  // a failed stream stays failed
  EXPECT_FALSE(decoder.next().has_value());
}

TEST(protocol_framing, TruncatedFrameWaitsForTheRest) {
  const std::string stream = framed({"(beam -3 0 0)"});
  FrameDecoder decoder;
  decoder.feed(std::string_view(stream).substr(0, stream.size() - 1));
  EXPECT_FALSE(decoder.next().has_value());
  EXPECT_FALSE(decoder.failed());
  EXPECT_EQ(decoder.buffered_bytes(), stream.size() - 1);
  decoder.feed(std::string_view(stream).substr(stream.size() - 1));
  EXPECT_EQ(drain(decoder), std::vector<std::string>{"(beam -3 0 0)"});
}

}  // namespace
}  // namespace gaitforge::protocol
