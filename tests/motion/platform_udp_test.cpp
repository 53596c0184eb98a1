// Platform datagrams: the documented byte layout, a decoder that rejects
// anything else, and a real loopback round trip at the configured rate.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "motion/motion_cueing.h"
#include "motion_udp/platform_datagram.h"
#include "motion_udp/platform_udp_sender.h"

namespace cox::motion {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;

PlatformCommand SampleCommand() {
  PlatformCommand c;
  c.pose = {0.01, -0.02, 0.03, 0.1, -0.2, 0.3};
  c.lengths_m = {0.91, 0.92, 0.93, 0.94, 0.95, 0.96};
  c.flags = kFlagTiltRate | kFlagWorkspace;
  return c;
}

TEST(PlatformDatagram, LayoutIsTheDocumentedLittleEndianOne) {
  const PlatformDatagram d = MakePlatformDatagram(SampleCommand(), 7, 0x01020304u, 12.5);
  const auto b = EncodePlatformDatagram(d);
  ASSERT_EQ(b.size(), 80u);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data()), 4), "COXP");
  EXPECT_EQ(b[4], 1);  // version, low byte first
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 80);  // size
  EXPECT_EQ(b[8], 7);   // platform id
  EXPECT_EQ(b[12], 0x04);
  EXPECT_EQ(b[15], 0x01);
  double t;
  std::memcpy(&t, b.data() + 16, 8);  // this host is little-endian (x86-64)
  EXPECT_EQ(t, 12.5);
  float roll;
  std::memcpy(&roll, b.data() + 24 + 3 * 4, 4);
  EXPECT_EQ(roll, 0.1f);
  float l6;
  std::memcpy(&l6, b.data() + 48 + 5 * 4, 4);
  EXPECT_EQ(l6, 0.96f);
  EXPECT_EQ(b[72], kFlagTiltRate | kFlagWorkspace);
  for (int i = 76; i < 80; ++i) EXPECT_EQ(b[i], 0);
}

TEST(PlatformDatagram, DecodeRoundTripsAndRejectsMalformed) {
  const PlatformDatagram d = MakePlatformDatagram(SampleCommand(), 2, 99, 3.25);
  auto b = EncodePlatformDatagram(d);
  PlatformDatagram out;
  ASSERT_EQ(DecodePlatformDatagram(b.data(), b.size(), out), DecodeStatus::kOk);
  EXPECT_EQ(out.sequence, 99u);
  EXPECT_EQ(out.sim_time_s, 3.25);
  EXPECT_EQ(out.pose, d.pose);
  EXPECT_EQ(out.lengths_m, d.lengths_m);
  EXPECT_EQ(out.flags, d.flags);
  EXPECT_EQ(DecodePlatformDatagram(b.data(), 79, out), DecodeStatus::kWrongSize);
  auto bad = b;
  bad[0] ^= 1;
  EXPECT_EQ(DecodePlatformDatagram(bad.data(), bad.size(), out), DecodeStatus::kBadMagic);
  bad = b;
  bad[4] = 2;
  EXPECT_EQ(DecodePlatformDatagram(bad.data(), bad.size(), out), DecodeStatus::kBadVersion);
  bad = b;
  bad[6] = 81;
  EXPECT_EQ(DecodePlatformDatagram(bad.data(), bad.size(), out), DecodeStatus::kBadDeclaredSize);
}

TEST(PlatformDatagram, FuzzedBytesNeverCrashTheDecoder) {
  std::mt19937 rng(5);
  std::vector<uint8_t> buf(200);
  const auto good = EncodePlatformDatagram(MakePlatformDatagram(SampleCommand(), 1, 1, 1));
  int ok = 0;
  for (int n = 0; n < 20000; ++n) {
    const size_t len = rng() % buf.size();
    for (auto& v : buf) v = static_cast<uint8_t>(rng());
    if (n % 2) std::memcpy(buf.data(), good.data(), std::min(len, good.size()));
    PlatformDatagram out;
    ok += DecodePlatformDatagram(buf.data(), len, out) == DecodeStatus::kOk;
  }
  EXPECT_GT(ok, 0);  // the half that keep the header do decode when 80 bytes long
}

// Receives every datagram waiting on the socket (non-blocking), for up to `wait`.
std::vector<PlatformDatagram> Drain(udp::socket& rx, size_t want, std::chrono::milliseconds wait) {
  std::vector<PlatformDatagram> got;
  const auto until = std::chrono::steady_clock::now() + wait;
  std::array<uint8_t, 512> buf{};
  while (got.size() < want && std::chrono::steady_clock::now() < until) {
    boost::system::error_code ec;
    udp::endpoint from;
    const size_t n = rx.receive_from(asio::buffer(buf), from, 0, ec);
    if (ec == asio::error::would_block) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    if (ec) {
      ADD_FAILURE() << ec.message();
      break;
    }
    PlatformDatagram d;
    EXPECT_EQ(DecodePlatformDatagram(buf.data(), n, d), DecodeStatus::kOk);
    got.push_back(d);
  }
  return got;
}

TEST(PlatformUdpSender, LoopbackRoundTripAt100HzFromA240HzFeed) {
  asio::io_context io;
  udp::socket rx(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));  // ephemeral port
  rx.non_blocking(true);
  UdpOutputConfig cfg;
  cfg.enabled = true;
  cfg.host = "127.0.0.1";
  cfg.port = rx.local_endpoint().port();
  cfg.rate_hz = 100.0;
  cfg.platform_id = 42;
  PlatformUdpSender tx(io, cfg);

  // Two seconds of a 240 Hz step loop; poses change every step.
  const double dt = 1.0 / 240.0;
  PlatformCommand c = SampleCommand();
  std::vector<PlatformDatagram> got;
  for (int k = 0; k < 480; ++k) {
    c.pose.x_m = 1e-4 * k;
    tx.Offer(c, k * dt);
    if (k % 24 == 23) {  // read as we go so the socket buffer never fills
      auto part = Drain(rx, 1000, std::chrono::milliseconds(2));
      got.insert(got.end(), part.begin(), part.end());
    }
  }
  auto rest = Drain(rx, 200 - got.size(), std::chrono::milliseconds(500));
  got.insert(got.end(), rest.begin(), rest.end());

  EXPECT_EQ(tx.stats().sent, 200u) << "2 s at 100 Hz";
  EXPECT_EQ(tx.stats().offered, 480u);
  ASSERT_EQ(got.size(), 200u);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].platform_id, 42u);
    EXPECT_EQ(got[i].sequence, i);
    // Each datagram carries the first step at or after its 10 ms slot.
    EXPECT_GE(got[i].sim_time_s, 0.01 * i - 1e-9);
    EXPECT_LT(got[i].sim_time_s, 0.01 * i + dt);
    EXPECT_NEAR(got[i].pose[0], 1e-4 * std::lround(got[i].sim_time_s / dt), 1e-7);
    EXPECT_EQ(got[i].lengths_m[2], 0.93f);
  }
}

TEST(PlatformUdpSender, SlowFeedSendsEveryStepAndResetRestartsTheSchedule) {
  asio::io_context io;
  udp::socket rx(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  UdpOutputConfig cfg;
  cfg.port = rx.local_endpoint().port();
  PlatformUdpSender tx(io, cfg);
  const PlatformCommand c = SampleCommand();
  for (int k = 0; k < 60; ++k) EXPECT_TRUE(tx.Offer(c, k / 60.0)) << k;  // 60 Hz < 100 Hz
  EXPECT_TRUE(tx.Offer(c, 0.0)) << "sim time went back: send at once";
  EXPECT_FALSE(tx.Offer(c, 0.004));
}

TEST(PlatformUdpSender, UnresolvableHostIsAnErrorNamingTheField) {
  asio::io_context io;
  UdpOutputConfig cfg;
  cfg.host = "no-such-host.invalid";
  try {
    PlatformUdpSender tx(io, cfg);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("udp.host: cannot resolve 'no-such-host.invalid'", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace cox::motion
