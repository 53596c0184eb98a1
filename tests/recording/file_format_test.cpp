// The recording file: writer -> reader round trip, torn tails at every byte,
// damage, files that are not recordings, names, the State decimation.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <random>
#include <vector>

#include "recording/reader.h"
#include "recording/state_decimator.h"
#include "recording/summary.h"
#include "recording/writer.h"
#include "temp_dir.h"
#include "wire/framing.h"

namespace cox::testing {
namespace {

using recording::Record;
using recording::RecordingReader;
using recording::RecordType;

std::shared_ptr<const std::string> StateFrame(double t, const std::vector<std::string>& boats) {
  wire::ServerMessage m;
  auto* s = m.mutable_state();
  s->set_sim_time_s(t);
  s->set_recording("test.coxrec");
  for (size_t i = 0; i < boats.size(); ++i) {
    auto* b = s->add_boats();
    b->set_id(static_cast<uint32_t>(i + 1));
    b->set_name(boats[i]);
    b->mutable_position_m()->set_x(t * 10);
  }
  return std::make_shared<const std::string>(wire::EncodeMessage(m));
}

std::shared_ptr<const std::string> EventFrame(double t, const std::string& what) {
  wire::ServerMessage m;
  m.mutable_event()->set_what(what);
  m.mutable_event()->set_sim_time_s(t);
  return std::make_shared<const std::string>(wire::EncodeMessage(m));
}

recording::RecordingHeader Header() {
  recording::RecordingHeader h;
  h.server = "coxswain-server test";
  h.started = recording::IsoTime(recording::UnixNowMs());
  h.physics_rate_hz = 240;
  h.state_rate_hz = 60;
  h.record_state_rate_hz = 30;
  h.scenario = "two boats";
  return h;
}

/// Collects the writer's reports (they arrive on its thread).
struct Reports {
  std::mutex mu;
  std::condition_variable cv;
  std::vector<recording::WriterReport> got;
  recording::RecordingWriter::ReportFn Fn() {
    return [this](recording::WriterReport r) {
      std::lock_guard lock(mu);
      got.push_back(std::move(r));
      cv.notify_all();
    };
  }
  recording::WriterReport Wait(recording::WriterReport::Kind kind) {
    std::unique_lock lock(mu);
    recording::WriterReport out;
    cv.wait_for(lock, std::chrono::seconds(10), [&] {
      for (auto& r : got) {
        if (r.kind == kind) {
          out = r;
          return true;
        }
      }
      return false;
    });
    return out;
  }
};

/// A file of `n` records (every third an Event), built without the writer.
std::string FileBytes(int n, bool end_marker, std::vector<uint64_t>* starts = nullptr) {
  std::string bytes = recording::EncodeHeader(Header());
  recording::SummaryBuilder b;
  for (int i = 0; i < n; ++i) {
    const double t = i / 30.0;
    const bool event = i % 3 == 2;
    auto f = event ? EventFrame(t, "wind") : StateFrame(t, {"red", "blue"});
    if (starts) starts->push_back(bytes.size());
    bytes += *f;
    bytes += recording::EncodeTrailer(*f, event ? RecordType::kEvent : RecordType::kState, t);
    b.Add(event ? RecordType::kEvent : RecordType::kState, t, std::string_view(*f).substr(4));
  }
  if (end_marker)
    bytes += recording::EncodeEndRecord(recording::EndMarkerJson(b.summary()), n / 30.0);
  return bytes;
}

/// Reads to the end; the number of State/Event records.
int CountRecords(RecordingReader& r) {
  Record rec;
  int n = 0;
  while (r.Next(&rec)) ++n;
  return n;
}

TEST(RecordingFile, WriterThenReaderGiveBackEveryFrameInOrder) {
  TempDir dir;
  Reports reports;
  std::vector<std::shared_ptr<const std::string>> sent;
  {
    recording::RecordingWriter w(reports.Fn());
    w.Open(dir.path().string(), "drill", Header(), false, 7);
    const auto opened = reports.Wait(recording::WriterReport::Kind::kOpened);
    ASSERT_EQ(opened.tag, 7u) << opened.error;
    EXPECT_EQ(opened.path, dir.File("drill.coxrec"));
    for (int i = 0; i < 90; ++i) {
      const double t = 10.0 + i / 30.0;
      if (i % 10 == 0) {
        sent.push_back(EventFrame(t, "wind"));
        w.PushEvent(sent.back(), t);
      }
      sent.push_back(StateFrame(
          t, i < 45 ? std::vector<std::string>{"red"} : std::vector<std::string>{"red", "blue"}));
      ASSERT_TRUE(w.PushState(sent.back(), t));
    }
    // Live summary while open, then the end marker on Close.
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    const auto live = w.Live();
    ASSERT_TRUE(live);
    EXPECT_EQ(live->states, 90u);
    w.Close(8);
    const auto closed = reports.Wait(recording::WriterReport::Kind::kClosed);
    EXPECT_EQ(closed.tag, 8u);
    EXPECT_TRUE(closed.summary.complete);
    EXPECT_FALSE(w.Live());
  }
  RecordingReader r(dir.File("drill.coxrec"));
  EXPECT_EQ(r.header().scenario, "two boats");
  EXPECT_EQ(r.header().name, "drill.coxrec");
  EXPECT_DOUBLE_EQ(r.header().record_state_rate_hz, 30);
  Record rec;
  size_t i = 0;
  while (r.Next(&rec)) {
    ASSERT_LT(i, sent.size());
    EXPECT_EQ(rec.frame, *sent[i]) << "record " << i;
    wire::ServerMessage m;
    std::string why;
    ASSERT_TRUE(wire::ParseServerMessage(rec.payload(), &m, &why)) << why;
    EXPECT_EQ(rec.type, m.has_state() ? RecordType::kState : RecordType::kEvent);
    ++i;
  }
  EXPECT_EQ(i, sent.size());
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.problem(), "");
  // Both summaries agree: the full scan and the end marker.
  for (const auto& s : {recording::Summarise(r.path()), recording::QuickSummary(r.path())}) {
    EXPECT_EQ(s.states, 90u);
    EXPECT_EQ(s.events, 9u);
    EXPECT_NEAR(s.duration_s(), 89 / 30.0, 1e-9);
    EXPECT_DOUBLE_EQ(s.sim_start_s, 10.0);
    EXPECT_EQ(s.boats, (std::vector<std::string>{"red", "blue"}));
    EXPECT_TRUE(s.complete);
    EXPECT_EQ(s.size_bytes, ReadFileBytes(r.path()).size());
  }
}

TEST(RecordingFile, NeverReplacesAFileAndNumbersAutomaticNames) {
  TempDir dir;
  WriteFileBytes(dir.File("taken.coxrec"), "precious");
  Reports reports;
  recording::RecordingWriter w(reports.Fn());
  w.Open(dir.path().string(), "taken", Header(), false, 1);
  const auto failed = reports.Wait(recording::WriterReport::Kind::kOpenFailed);
  EXPECT_TRUE(failed.name_taken) << failed.error;
  EXPECT_EQ(ReadFileBytes(dir.File("taken.coxrec")), "precious");
  w.Open(dir.path().string(), "taken", Header(), true, 2);
  EXPECT_EQ(reports.Wait(recording::WriterReport::Kind::kOpened).path, dir.File("taken-2.coxrec"));
}

TEST(RecordingFile, ADiskThatLagsLosesStatesButNeverEvents) {
  TempDir dir;
  Reports reports;
  // A queue of ~10 States: a burst far faster than the writer drains overflows it.
  recording::WriterOptions o;
  o.max_queued_state_bytes = 10 * StateFrame(0, {"red"})->size();
  recording::RecordingWriter w(reports.Fn(), o);
  w.Open(dir.path().string(), "burst", Header(), false, 1);
  ASSERT_EQ(reports.Wait(recording::WriterReport::Kind::kOpened).tag, 1u);
  uint64_t accepted = 0;
  for (int i = 0; i < 1000; ++i) {
    accepted += w.PushState(StateFrame(i / 30.0, {"red"}), i / 30.0);
    if (i % 10 == 0) w.PushEvent(EventFrame(i / 30.0, "wind"), i / 30.0);
  }
  w.Close(2);
  const auto closed = reports.Wait(recording::WriterReport::Kind::kClosed);
  EXPECT_EQ(closed.summary.events, 100u);
  EXPECT_EQ(closed.summary.states, accepted);
  EXPECT_EQ(closed.summary.dropped_states, 1000 - accepted);
  EXPECT_GT(closed.summary.dropped_states, 900u);
  EXPECT_EQ(w.dropped_states(), 1000 - accepted);
  // The file says so too.
  const auto s = recording::Summarise(dir.File("burst.coxrec"));
  EXPECT_EQ(s.events, 100u);
  EXPECT_EQ(s.dropped_states, 1000 - accepted);
}

TEST(RecordingFile, TornTailAtEveryByteOfTheLastRecordKeepsEveryEarlierRecord) {
  TempDir dir;
  std::vector<uint64_t> starts;
  const std::string whole = FileBytes(12, false, &starts);
  const uint64_t last = starts.back();
  const std::string path = dir.File("torn.coxrec");
  for (uint64_t cut = last; cut < whole.size(); ++cut) {
    WriteFileBytes(path, whole.substr(0, cut));
    RecordingReader r(path);
    ASSERT_EQ(CountRecords(r), 11) << "cut at " << cut;
    EXPECT_FALSE(r.complete());
    EXPECT_EQ(r.problem(), path + ": truncated at byte " + std::to_string(last) +
                               " after 11 records (sim time 0.333 s); the rest is readable");
    const auto s = recording::QuickSummary(path);
    EXPECT_FALSE(s.complete);
    EXPECT_EQ(s.states + s.events, 11u);
    EXPECT_EQ(s.problem, r.problem());
  }
  // Cut exactly after the last record: all 12 are there, but no end marker.
  WriteFileBytes(path, whole);
  RecordingReader r(path);
  EXPECT_EQ(CountRecords(r), 12);
  EXPECT_NE(r.problem().find("truncated at byte " + std::to_string(whole.size())),
            std::string::npos)
      << r.problem();
}

TEST(RecordingFile, AFlippedBitEndsTheReadablePartAtTheRecordBeforeIt) {
  TempDir dir;
  std::vector<uint64_t> starts;
  std::string bytes = FileBytes(9, true, &starts);
  bytes[starts[5] + 10] ^= 0x04;
  const std::string path = dir.File("flipped.coxrec");
  WriteFileBytes(path, bytes);
  RecordingReader r(path);
  EXPECT_EQ(CountRecords(r), 5);
  EXPECT_EQ(r.cause(), "record checksum mismatch (damage)");
  EXPECT_NE(r.problem().find("truncated at byte " + std::to_string(starts[5]) + " after 5 records"),
            std::string::npos);
  // The full scan sees the damage that the end marker alone would hide.
  EXPECT_FALSE(recording::Summarise(path).complete);
}

TEST(RecordingFile, OtherFilesAreRefusedClearly) {
  TempDir dir;
  const auto error_of = [&](const std::string& name, const std::string& bytes) {
    const std::string path = dir.File(name);
    WriteFileBytes(path, bytes);
    try {
      RecordingReader r(path);
    } catch (const recording::RecordingError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("text.coxrec", "hello, this is not it\n"),
            dir.File("text.coxrec") + ": not a coxswain recording");
  EXPECT_EQ(error_of("empty.coxrec", ""), dir.File("empty.coxrec") + ": not a coxswain recording");
  std::string v2 = FileBytes(3, true);
  v2[7] = 2;
  EXPECT_EQ(error_of("v2.coxrec", v2),
            dir.File("v2.coxrec") + ": format version 2, this build reads 1");
  std::string damaged = FileBytes(3, true);
  damaged[20] ^= 1;
  EXPECT_EQ(error_of("hdr.coxrec", damaged),
            dir.File("hdr.coxrec") + ": not a coxswain recording (damaged header: checksum)");
  EXPECT_THROW(RecordingReader(dir.File("missing.coxrec")), recording::RecordingError);
  // Random bytes behind a good magic never throw past the header or loop.
  std::string noise = recording::EncodeHeader(Header());
  for (int i = 0; i < 5000; ++i) noise.push_back(static_cast<char>((i * 7919) % 251));
  const std::string path = dir.File("noise.coxrec");
  WriteFileBytes(path, noise);
  RecordingReader r(path);
  Record rec;
  EXPECT_FALSE(r.Next(&rec));
  EXPECT_NE(r.problem().find("after 0 records"), std::string::npos);
}

TEST(RecordingFile, FuzzedFilesNeverThrowPastTheHeaderNorReadAnythingNotWritten) {
  // Mutations of a good file (flipped bytes, cuts, spliced garbage, huge
  // lengths): the reader either refuses the header or reads a prefix of the
  // records that were written, byte for byte, and stops with a message.
  TempDir dir;
  std::vector<uint64_t> starts;
  const std::string good = FileBytes(20, true, &starts);
  std::vector<Record> original;
  {
    const std::string path = dir.File("good.coxrec");
    WriteFileBytes(path, good);
    RecordingReader r(path);
    Record rec;
    while (r.Next(&rec)) original.push_back(rec);
  }
  std::mt19937 rng(4242);
  const std::string path = dir.File("fuzz.coxrec");
  for (int round = 0; round < 1500; ++round) {
    std::string bytes = good;
    std::uniform_int_distribution<size_t> at(0, bytes.size() - 1);
    switch (round % 4) {
      case 0:  // a few flipped bytes anywhere
        for (int i = 0; i < 1 + round % 5; ++i)
          bytes[at(rng)] ^= static_cast<char>(1 + rng() % 255);
        break;
      case 1:  // cut anywhere
        bytes.resize(at(rng));
        break;
      case 2: {  // garbage spliced in at a record boundary
        const size_t b = starts[rng() % starts.size()];
        std::string junk(rng() % 64, '\0');
        for (auto& c : junk) c = static_cast<char>(rng());
        bytes.insert(b, junk);
        break;
      }
      default: {  // an absurd length at a record boundary
        const size_t b = starts[rng() % starts.size()];
        bytes[b] = static_cast<char>(0x7f);
      }
    }
    WriteFileBytes(path, bytes);
    try {
      RecordingReader r(path);
      Record rec;
      size_t n = 0;
      while (r.Next(&rec)) {
        ASSERT_LT(n, original.size()) << "round " << round;
        // A damaged record that still passes its CRC is (almost) impossible.
        EXPECT_EQ(rec.frame, original[n].frame) << "round " << round << " record " << n;
        ++n;
      }
      EXPECT_TRUE(r.complete() || !r.problem().empty()) << "round " << round;
    } catch (const recording::RecordingError& e) {
      EXPECT_NE(std::string(e.what()).find("fuzz.coxrec: "), std::string::npos);
    }
  }
}

TEST(RecordingFile, SeekReturnsToARecordSeenBefore) {
  TempDir dir;
  const std::string path = dir.File("seek.coxrec");
  WriteFileBytes(path, FileBytes(10, true));
  RecordingReader r(path);
  Record rec;
  std::vector<Record> all;
  while (r.Next(&rec)) all.push_back(rec);
  ASSERT_EQ(all.size(), 10u);
  r.Seek(all[6].offset);
  ASSERT_TRUE(r.Next(&rec));
  EXPECT_EQ(rec.frame, all[6].frame);
  EXPECT_DOUBLE_EQ(rec.sim_time_s, all[6].sim_time_s);
}

TEST(RecordingNames, OnlySafeFileNames) {
  EXPECT_TRUE(recording::ValidRecordingName("drill-1_2026.12"));
  EXPECT_FALSE(recording::ValidRecordingName(""));
  EXPECT_FALSE(recording::ValidRecordingName("../etc/passwd"));
  EXPECT_FALSE(recording::ValidRecordingName("a/b"));
  EXPECT_FALSE(recording::ValidRecordingName(".hidden"));
  EXPECT_FALSE(recording::ValidRecordingName("with space"));
  EXPECT_FALSE(recording::ValidRecordingName(std::string(101, 'a')));
  EXPECT_EQ(recording::WithExtension("x"), "x.coxrec");
  EXPECT_EQ(recording::WithExtension("x.coxrec"), "x.coxrec");
  // 2026-12-12 16:45:07.250 UTC.
  const int64_t ms = 1797093907250;
  EXPECT_EQ(recording::AutoRecordingName(ms, "two boats/ferry"), "20261212-164507-two_boats_ferry");
  EXPECT_EQ(recording::AutoRecordingName(ms, ""), "20261212-164507-exercise");
  EXPECT_EQ(recording::IsoTime(ms), "2026-12-12T16:45:07.250Z");
  EXPECT_EQ(recording::ParseIsoTime("2026-12-12T16:45:07.250Z"), ms);
}

TEST(StateDecimator, ThirtyOfSixtyPerSimSecondNoneWhilePausedAllWhenSparse) {
  recording::StateDecimator d(30);
  int taken = 0;
  for (int i = 0; i < 600; ++i) taken += d.Take(i / 60.0 + (i % 2 ? 0.002 : -0.002));
  EXPECT_EQ(taken, 300);
  // Paused: the same sim time over and over.
  int paused = 0;
  for (int i = 0; i < 60; ++i) paused += d.Take(10.0);
  EXPECT_LE(paused, 1);
  // Fast-forward: States 1/15 s apart are all kept.
  recording::StateDecimator sparse(30);
  int kept = 0;
  for (int i = 0; i < 100; ++i) kept += sparse.Take(i / 15.0);
  EXPECT_EQ(kept, 100);
}

}  // namespace
}  // namespace cox::testing
