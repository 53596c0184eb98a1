// The recording format held to bytes written by hand (issue 18 item 6), not
// only to its own encoders: a committed format-version-1 file made byte by
// byte from docs/recording.md (tests/recording/fixtures/make_v1.py: its own
// varints, zlib's CRC-32, no server code) must read back exactly, in this
// build and every later one; its bytes edited by hand (a damaged record, a
// torn tail, another version) must be found as the docs say.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "recording/reader.h"
#include "temp_dir.h"
#include "wire/framing.h"

namespace cox::testing {
namespace {

using recording::Record;
using recording::RecordingReader;
using recording::RecordType;

const std::string kFixture =
    std::string(COXSWAIN_SOURCE_DIR) + "/tests/recording/fixtures/v1_two_states.coxrec";

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// CRC-32 (IEEE 802.3, reflected 0xEDB88320), bit by bit: the docs' checksum,
// written here independently of the recorder's.
uint32_t Crc32(const std::string& b) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char x : b) {
    c ^= x;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

uint32_t Be32(const std::string& b, size_t at) {
  return (uint32_t{static_cast<uint8_t>(b[at])} << 24) | (uint32_t{static_cast<uint8_t>(b[at + 1])} << 16) |
         (uint32_t{static_cast<uint8_t>(b[at + 2])} << 8) | uint32_t{static_cast<uint8_t>(b[at + 3])};
}

void PutBe32(std::string* b, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) (*b)[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xFF);
}

TEST(RecordingFixtureV1, TheCommittedVersion1FileReadsBackExactly) {
  RecordingReader r(kFixture);
  const auto& h = r.header();
  EXPECT_EQ(h.version, 1);
  EXPECT_EQ(h.name, "v1_two_states.coxrec");
  EXPECT_EQ(h.server, "coxswain-server 0.1.0");
  EXPECT_EQ(h.started, "2026-12-21T12:00:00.000Z");
  EXPECT_EQ(h.sim_time_s, 100.0);
  EXPECT_EQ(h.physics_rate_hz, 240.0);
  EXPECT_EQ(h.state_rate_hz, 60.0);
  EXPECT_EQ(h.record_state_rate_hz, 30.0);
  EXPECT_EQ(h.scenario, "fixture");
  EXPECT_EQ(h.parent, "");

  Record rec;
  ASSERT_TRUE(r.Next(&rec));
  EXPECT_EQ(rec.type, RecordType::kState);
  EXPECT_EQ(rec.sim_time_s, 100.0);
  EXPECT_EQ(rec.offset, r.data_offset());
  wire::ServerMessage m;
  ASSERT_TRUE(m.ParseFromArray(rec.payload().data(), static_cast<int>(rec.payload().size())));
  ASSERT_TRUE(m.has_state());
  EXPECT_EQ(m.state().tick(), 7u);
  ASSERT_EQ(m.state().boats_size(), 1);
  EXPECT_EQ(m.state().boats(0).name(), "red");
  EXPECT_EQ(m.state().boats(0).position_m().x(), 10.5);
  EXPECT_EQ(m.state().boats(0).position_m().y(), -4.25);

  ASSERT_TRUE(r.Next(&rec));
  EXPECT_EQ(rec.type, RecordType::kEvent);
  EXPECT_EQ(rec.sim_time_s, 100.02);
  ASSERT_TRUE(m.ParseFromArray(rec.payload().data(), static_cast<int>(rec.payload().size())));
  ASSERT_TRUE(m.has_event());
  EXPECT_EQ(m.event().who(), "server");
  EXPECT_EQ(m.event().what(), "joined");
  EXPECT_EQ(m.event().new_value(), "trainee tess (session 4)");
  EXPECT_EQ(m.event().boat_id(), 1u);

  ASSERT_TRUE(r.Next(&rec));
  EXPECT_EQ(rec.type, RecordType::kState);
  EXPECT_DOUBLE_EQ(rec.sim_time_s, 100.0 + 1.0 / 30.0);
  ASSERT_TRUE(m.ParseFromArray(rec.payload().data(), static_cast<int>(rec.payload().size())));
  EXPECT_EQ(m.state().tick(), 9u);
  EXPECT_EQ(m.state().boats(0).position_m().x(), 10.75);

  EXPECT_FALSE(r.Next(&rec)) << "the end marker ends the iteration";
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.problem(), "");
  EXPECT_EQ(r.records(), 3u);
  const auto end = nlohmann::json::parse(r.end_payload());
  EXPECT_EQ(end.at("states"), 2);
  EXPECT_EQ(end.at("events"), 1);
  EXPECT_EQ(end.at("boats"), nlohmann::json::array({"red"}));
}

// The framing the docs give, checked on the file's bytes: magic, version,
// header length, header CRC; each record L, payload, type, time, L, CRC.
TEST(RecordingFixtureV1, TheFilesBytesAreTheDocumentedLayout) {
  const std::string b = Bytes(kFixture);
  ASSERT_EQ(b.size(), 629u);
  EXPECT_EQ(b.substr(0, 6), "COXREC");
  EXPECT_EQ(b[6], 0);
  EXPECT_EQ(b[7], 1);
  const uint32_t hl = Be32(b, 8);
  EXPECT_EQ(Be32(b, 12 + hl), Crc32(b.substr(0, 12 + hl)));
  size_t at = 12 + hl + 4;
  const uint8_t types[] = {1, 2, 1, 3};
  for (uint8_t type : types) {
    const uint32_t l = Be32(b, at);
    EXPECT_EQ(static_cast<uint8_t>(b[at + 4 + l]), type);
    EXPECT_EQ(Be32(b, at + 13 + l), l) << "the repeated length";
    EXPECT_EQ(Be32(b, at + 17 + l), Crc32(b.substr(at, 17 + l)));
    at += l + 21;
  }
  EXPECT_EQ(at, b.size());
}

TEST(RecordingFixtureV1, ADamagedRecordEndsTheReadablePartThereAndSaysSo) {
  TempDir dir;
  std::string b = Bytes(kFixture);
  const size_t first = 12 + Be32(b, 8) + 4;
  const size_t second = first + Be32(b, first) + 21;
  b[second + 10] ^= 0x01;  // one bit of the Event's payload
  const std::string path = (dir.path() / "damaged.coxrec").string();
  std::ofstream(path, std::ios::binary) << b;
  RecordingReader r(path);
  Record rec;
  ASSERT_TRUE(r.Next(&rec));
  EXPECT_EQ(rec.type, RecordType::kState);
  EXPECT_FALSE(r.Next(&rec));
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.cause(), "record checksum mismatch (damage)");
  EXPECT_NE(r.problem().find("truncated at byte " + std::to_string(second) + " after 1 records"),
            std::string::npos)
      << r.problem();
  EXPECT_NE(r.problem().find("the rest is readable"), std::string::npos);
}

TEST(RecordingFixtureV1, ATornTailReadsUpToTheLastWholeRecord) {
  TempDir dir;
  std::string b = Bytes(kFixture);
  const size_t first = 12 + Be32(b, 8) + 4;
  const size_t third = first + Be32(b, first) + 21 + Be32(b, first + Be32(b, first) + 21) + 21;
  b.resize(third + 7);  // the crash came inside the second State
  const std::string path = (dir.path() / "torn.coxrec").string();
  std::ofstream(path, std::ios::binary) << b;
  RecordingReader r(path);
  Record rec;
  int n = 0;
  while (r.Next(&rec)) ++n;
  EXPECT_EQ(n, 2);
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.cause(), "file ends inside a record");
  EXPECT_DOUBLE_EQ(r.last_sim_time_s(), 100.02);
}

TEST(RecordingFixtureV1, AnotherFormatVersionIsRefusedNamingBoth) {
  TempDir dir;
  std::string b = Bytes(kFixture);
  b[7] = 2;
  const uint32_t hl = Be32(b, 8);
  PutBe32(&b, 12 + hl, Crc32(b.substr(0, 12 + hl)));  // a sound header of version 2
  const std::string path = (dir.path() / "v2.coxrec").string();
  std::ofstream(path, std::ios::binary) << b;
  try {
    RecordingReader r(path);
    FAIL() << "read a version 2 file";
  } catch (const recording::RecordingError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": format version 2, this build reads 1");
  }
}

}  // namespace
}  // namespace cox::testing
