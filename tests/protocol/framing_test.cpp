// Framing: what a peer sees when frames are whole, split, oversized or garbage.
#include "wire/framing.h"

#include <gtest/gtest.h>

#include <random>

namespace cox::wire {
namespace {

ClientMessage HelloMessage() {
  ClientMessage m;
  auto* h = m.mutable_hello();
  h->set_protocol_version(kProtocolVersion);
  h->set_role(ROLE_TRAINEE);
  h->set_identity("alice@helm1");
  h->mutable_claim()->set_boat_name("red");
  return m;
}

TEST(Framing, LengthPrefixIsFourBytesBigEndian) {
  const std::string f = EncodeFrame(std::string(0x010203, 'x'));
  ASSERT_EQ(f.size(), 4u + 0x010203);
  EXPECT_EQ(static_cast<unsigned char>(f[0]), 0x00);
  EXPECT_EQ(static_cast<unsigned char>(f[1]), 0x01);
  EXPECT_EQ(static_cast<unsigned char>(f[2]), 0x02);
  EXPECT_EQ(static_cast<unsigned char>(f[3]), 0x03);
  EXPECT_EQ(ReadFrameLength(reinterpret_cast<const unsigned char*>(f.data())), 0x010203u);
}

TEST(Framing, MessageRoundTripsThroughTheDecoder) {
  const ClientMessage in = HelloMessage();
  const std::string frame = EncodeMessage(in);
  FrameDecoder d;
  d.Feed(frame.data(), frame.size());
  std::string payload;
  ASSERT_EQ(d.Next(&payload), FrameDecoder::Status::kFrame);
  ClientMessage out;
  std::string why;
  ASSERT_TRUE(ParseClientMessage(payload, &out, &why)) << why;
  EXPECT_EQ(out.hello().identity(), "alice@helm1");
  EXPECT_EQ(out.hello().claim().boat_name(), "red");
  EXPECT_EQ(d.Next(&payload), FrameDecoder::Status::kNeedMore);
  EXPECT_FALSE(d.HasPartialFrame());
}

TEST(Framing, FramesSplitAtEveryByteStillDecode) {
  // Three frames fed one byte at a time: what a slow TCP stream looks like.
  std::string stream;
  for (int i = 0; i < 3; ++i) stream += EncodeMessage(HelloMessage());
  FrameDecoder d;
  int frames = 0;
  std::string payload;
  for (char c : stream) {
    d.Feed(&c, 1);
    while (d.Next(&payload) == FrameDecoder::Status::kFrame) ++frames;
  }
  EXPECT_EQ(frames, 3);
  EXPECT_FALSE(d.HasPartialFrame());
}

TEST(Framing, TruncatedFrameIsReportedAsPartial) {
  const std::string frame = EncodeMessage(HelloMessage());
  FrameDecoder d;
  d.Feed(frame.data(), frame.size() - 3);
  std::string payload;
  EXPECT_EQ(d.Next(&payload), FrameDecoder::Status::kNeedMore);
  EXPECT_TRUE(d.HasPartialFrame());
  // A lone partial header counts too.
  FrameDecoder h;
  h.Feed(frame.data(), 2);
  EXPECT_EQ(h.Next(&payload), FrameDecoder::Status::kNeedMore);
  EXPECT_TRUE(h.HasPartialFrame());
}

TEST(Framing, OversizedLengthIsRefusedBeforeBufferingThePayload) {
  FrameDecoder d(1024);
  const unsigned char header[4] = {0x7f, 0xff, 0xff, 0xff};
  d.Feed(reinterpret_cast<const char*>(header), 4);
  std::string payload;
  EXPECT_EQ(d.Next(&payload), FrameDecoder::Status::kOversized);
  EXPECT_EQ(d.oversized_length(), 0x7fffffffu);
  // Sticky: the stream cannot be resynchronised.
  const std::string ok = EncodeMessage(HelloMessage());
  d.Feed(ok.data(), ok.size());
  EXPECT_EQ(d.Next(&payload), FrameDecoder::Status::kOversized);
}

TEST(Framing, FrameAtExactlyTheMaximumIsAccepted) {
  FrameDecoder d(100);
  const std::string f = EncodeFrame(std::string(100, 'a'));
  d.Feed(f.data(), f.size());
  std::string payload;
  EXPECT_EQ(d.Next(&payload), FrameDecoder::Status::kFrame);
  EXPECT_EQ(payload.size(), 100u);
}

TEST(Framing, GarbagePayloadIsMalformedWithAReason) {
  ClientMessage out;
  std::string why;
  const std::string garbage("\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff", 11);
  EXPECT_FALSE(ParseClientMessage(garbage, &out, &why));
  EXPECT_NE(why.find("not a valid ClientMessage"), std::string::npos) << why;
}

TEST(Framing, EmptyPayloadIsMalformed) {
  ClientMessage out;
  std::string why;
  EXPECT_FALSE(ParseClientMessage("", &out, &why));
  EXPECT_NE(why.find("no known message"), std::string::npos) << why;
}

TEST(Framing, RandomStreamsNeverCrashTheDecoder) {
  // A small fuzz loop: random bytes into decoder and parser must only ever
  // yield frames, need-more or oversized, and parse failures with a reason.
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> len(0, 300);
  for (int round = 0; round < 2000; ++round) {
    FrameDecoder d(256);
    std::string chunk(static_cast<size_t>(len(rng)), '\0');
    for (auto& c : chunk) c = static_cast<char>(byte(rng));
    // Make every other round start with a plausible small length.
    if (round % 2 == 0 && chunk.size() >= 4) {
      chunk[0] = chunk[1] = 0;
      chunk[2] = 0;
      chunk[3] = static_cast<char>(chunk.size() - 4);
    }
    d.Feed(chunk.data(), chunk.size());
    std::string payload;
    for (int guard = 0; guard < 100; ++guard) {
      const auto s = d.Next(&payload);
      if (s != FrameDecoder::Status::kFrame) break;
      ClientMessage m;
      std::string why;
      if (!ParseClientMessage(payload, &m, &why)) {
        EXPECT_FALSE(why.empty());
      }
    }
    EXPECT_LE(d.buffered(), chunk.size());
  }
}

TEST(Framing, ErrorAndRefusalCarryCodeAndReason) {
  const ServerMessage e = MakeError(ERROR_OUT_OF_RANGE, "wind speed 80 m/s outside [0, 60]", 7);
  EXPECT_EQ(e.error().code(), ERROR_OUT_OF_RANGE);
  EXPECT_EQ(e.error().request_id(), 7u);
  const ServerMessage r = MakeRefused(REFUSAL_VERSION, "speak version 1");
  EXPECT_EQ(r.refused().server_protocol_version(), kProtocolVersion);
  EXPECT_STREQ(RoleName(ROLE_INSTRUCTOR), "instructor");
}

}  // namespace
}  // namespace cox::wire
