// Debrief jobs in the real (in-process) server: an instructor's MakeDebrief
// runs the real coxswain-debrief as a background child process, one job at a
// time, queued and cancellable, progress reaching observers; the outputs
// land beside the recording and the web port serves them with HTTP Range
// (206, 416) so a browser's <video> seeks; bad requests are refused with
// the reason and the server goes on.
#include <gtest/gtest.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <map>

#include "exercise_recording.h"

namespace cox::testing {
namespace {

namespace fs = std::filesystem;
namespace beast = boost::beast;
namespace http = beast::http;

struct Reply {
  unsigned status{0};
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
};

Reply Get(uint16_t port, const std::string& target, const std::string& range = "",
          http::verb verb = http::verb::get) {
  boost::asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  http::request<http::empty_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1");
  req.set(http::field::authorization, std::string("Bearer ") + kDebriefToken);  // the outputs are the instructor's
  if (!range.empty()) req.set(http::field::range, range);
  http::write(stream, req);
  beast::flat_buffer buf;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64u << 20);
  if (verb == http::verb::head) parser.skip(true);
  http::read(stream, buf, parser);
  Reply r;
  r.status = parser.get().result_int();
  for (const auto& f : parser.get()) {
    std::string k(f.name_string());
    for (char& c : k) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    r.headers[k] = std::string(f.value());
  }
  r.body = parser.get().body();
  return r;
}

wire::Command Make(const std::string& rec, const std::string& boat, const std::string& camera,
                   double from_s, double to_s, uint32_t w = 320, uint32_t h = 180) {
  wire::Command c;
  auto* m = c.mutable_make_debrief();
  m->set_recording(rec);
  m->set_boat(boat);
  m->set_camera(camera);
  m->set_from_s(from_s);
  m->set_to_s(to_s);
  m->set_width(w);
  m->set_height(h);
  return c;
}

wire::Command CancelCmd(uint64_t id) {
  wire::Command c;
  c.mutable_cancel_debrief()->set_job_id(id);
  return c;
}

const wire::DebriefJob* Job(const wire::DebriefJobs& l, uint64_t id) {
  for (const auto& j : l.jobs()) {
    if (j.id() == id) return &j;
  }
  return nullptr;
}

std::function<bool(const wire::DebriefJobs&)> Status(uint64_t id, wire::DebriefJobStatus s) {
  return [id, s](const wire::DebriefJobs& l) {
    const auto* j = Job(l, id);
    return j && j->status() == s;
  };
}

class DebriefJobsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    spdlog::set_level(spdlog::level::warn);
    server_ = std::make_unique<app::Server>(DebriefServerConfig(dir_.path().string()));
    server_->Start();
    times_ = RecordExercise(*server_, "drill");
    ines_ = ConnectAs(server_->port(), wire::ROLE_INSTRUCTOR, "ines");
    watcher_ = ConnectAs(server_->port(), wire::ROLE_OBSERVER, "console");
  }
  void TearDown() override {
    ines_.reset();
    watcher_.reset();
    if (server_) server_->Stop();
  }
  uint16_t web() const { return static_cast<uint16_t>(server_->web_port()); }

  TempDir dir_;
  std::unique_ptr<app::Server> server_;
  ExerciseTimes times_;
  std::unique_ptr<client::Connection> ines_, watcher_;
};

TEST_F(DebriefJobsTest, AnInstructorsVideoIsMadeBesideTheRecordingAndServedWithRanges) {
  const double from = times_.start_s + 1.0;
  const auto r = ines_->Execute(Make("drill.coxrec", "red", "chase", from, from + 2.0));
  ASSERT_TRUE(r.ok()) << r.reason();
  // Observers (the console) see it queued, running with progress, then done.
  bool saw_running = false;
  const auto done = watcher_->WaitDebriefJobs([&](const wire::DebriefJobs& l) {
    const auto* j = Job(l, 1);
    if (j && j->status() == wire::DEBRIEF_RUNNING) saw_running = true;
    return j && (j->status() == wire::DEBRIEF_DONE || j->status() == wire::DEBRIEF_FAILED);
  }, 180);
  ASSERT_TRUE(done);
  const auto& job = *Job(*done, 1);
  ASSERT_EQ(job.status(), wire::DEBRIEF_DONE) << job.error();
  EXPECT_TRUE(saw_running);
  EXPECT_EQ(job.who().find("ines") != std::string::npos, true) << job.who();
  EXPECT_EQ(job.request_id(), r.request_id());
  EXPECT_EQ(job.folder(), "debrief/drill-red-chase-1/");
  for (const char* f : {"video.mp4", "track.png", "telemetry.png", "states.csv", "summary.json"}) {
    EXPECT_NE(std::find(job.files().begin(), job.files().end(), f), job.files().end()) << f;
    EXPECT_TRUE(fs::is_regular_file(dir_.path() / "debrief" / "drill-red-chase-1" / f)) << f;
  }
  const std::string mp4 = ReadFileBytes((dir_.path() / "debrief/drill-red-chase-1/video.mp4").string());
  ASSERT_GT(mp4.size(), 1000u);
  const std::string size = std::to_string(mp4.size());
  const std::string url = "/debrief/drill-red-chase-1/video.mp4";

  // The whole file, saying it takes ranges.
  Reply whole = Get(web(), url);
  EXPECT_EQ(whole.status, 200u);
  EXPECT_EQ(whole.headers["content-type"], "video/mp4");
  EXPECT_EQ(whole.headers["accept-ranges"], "bytes");
  EXPECT_EQ(whole.body, mp4);
  // A part: 206 with exactly those bytes.
  Reply part = Get(web(), url, "bytes=100-599");
  EXPECT_EQ(part.status, 206u);
  EXPECT_EQ(part.headers["content-range"], "bytes 100-599/" + size);
  EXPECT_EQ(part.headers["content-length"], "500");
  EXPECT_EQ(part.body, mp4.substr(100, 500));
  // From an offset to the end, and the last n bytes (what players ask for).
  Reply tail = Get(web(), url, "bytes=1000-");
  EXPECT_EQ(tail.status, 206u);
  EXPECT_EQ(tail.body, mp4.substr(1000));
  Reply last = Get(web(), url, "bytes=-64");
  EXPECT_EQ(last.status, 206u);
  EXPECT_EQ(last.body, mp4.substr(mp4.size() - 64));
  Reply head = Get(web(), url, "bytes=0-9", http::verb::head);
  EXPECT_EQ(head.status, 206u);
  EXPECT_EQ(head.headers["content-length"], "10");
  // Past the end: 416 with the size.
  Reply past = Get(web(), url, "bytes=" + size + "-");
  EXPECT_EQ(past.status, 416u);
  EXPECT_EQ(past.headers["content-range"], "bytes */" + size);
  // The plots and the summary; nothing outside the folder.
  EXPECT_EQ(Get(web(), "/debrief/drill-red-chase-1/track.png").headers["content-type"], "image/png");
  EXPECT_EQ(Get(web(), "/debrief/drill-red-chase-1/summary.json").status, 200u);
  EXPECT_EQ(Get(web(), "/debrief/drill-red-chase-1/nothing.mp4").status, 404u);
  EXPECT_EQ(Get(web(), "/debrief/../drill.coxrec").status, 400u);
  EXPECT_EQ(Get(web(), "/debrief/drill-red-chase-1/..%2f..%2fdrill.coxrec").status, 400u);
  // The recordings themselves take ranges too (a download can resume).
  EXPECT_EQ(Get(web(), "/recordings/drill.coxrec", "bytes=0-5").body, "COXREC");
}

TEST_F(DebriefJobsTest, JobsRunOneAtATimeQueuedAndCancellable) {
  // A long one (the whole exercise at 640x360, helm), then two short ones.
  ASSERT_TRUE(ines_->Execute(Make("drill.coxrec", "red", "helm", 0, 0, 640, 360)).ok());
  ASSERT_TRUE(ines_->Execute(Make("drill.coxrec", "blue", "top", times_.start_s, times_.start_s + 1)).ok());
  ASSERT_TRUE(ines_->Execute(Make("drill.coxrec", "blue", "chase", times_.start_s, times_.start_s + 1)).ok());
  // A queued job is cancelled at once.
  ASSERT_TRUE(ines_->Execute(CancelCmd(3)).ok());
  ASSERT_TRUE(watcher_->WaitDebriefJobs(Status(3, wire::DEBRIEF_CANCELLED), 10));
  // One at a time: while the first runs, the second waits.
  const auto running = watcher_->WaitDebriefJobs([](const wire::DebriefJobs& l) {
    const auto* j = Job(l, 1);
    return j && j->status() == wire::DEBRIEF_RUNNING && j->phase() == "video";
  }, 60);
  ASSERT_TRUE(running);
  EXPECT_EQ(Job(*running, 2)->status(), wire::DEBRIEF_QUEUED);
  // Cancelling the running job stops its child and removes its outputs.
  ASSERT_TRUE(ines_->Execute(CancelCmd(1)).ok());
  const auto cancelled = watcher_->WaitDebriefJobs(Status(1, wire::DEBRIEF_CANCELLED), 30);
  ASSERT_TRUE(cancelled);
  EXPECT_FALSE(fs::exists(dir_.path() / "debrief" / "drill-red-helm-1"));
  // Then the next one runs to the end.
  const auto second = watcher_->WaitDebriefJobs([](const wire::DebriefJobs& l) {
    const auto* j = Job(l, 2);
    return j && (j->status() == wire::DEBRIEF_DONE || j->status() == wire::DEBRIEF_FAILED);
  }, 120);
  ASSERT_TRUE(second);
  EXPECT_EQ(Job(*second, 2)->status(), wire::DEBRIEF_DONE) << Job(*second, 2)->error();
  EXPECT_TRUE(fs::is_regular_file(dir_.path() / "debrief" / "drill-blue-top-1" / "video.mp4"));
  // A finished job cannot be cancelled; the list holds every job.
  const auto again = ines_->Execute(CancelCmd(2));
  EXPECT_FALSE(again.ok());
  EXPECT_NE(again.reason().find("finished already"), std::string::npos) << again.reason();
  const auto list = watcher_->ListDebriefs();
  ASSERT_TRUE(list);
  EXPECT_EQ(list->jobs_size(), 3);
}

TEST_F(DebriefJobsTest, BadRequestsAreRefusedWithTheReasonAndTheServerGoesOn) {
  struct Case {
    wire::Command cmd;
    wire::ErrorCode code;
    std::string says;
  } cases[] = {
      {Make("nothing.coxrec", "", "chase", 0, 0), wire::ERROR_NOT_FOUND, "no recording 'nothing.coxrec'"},
      {Make("../drill.coxrec", "", "chase", 0, 0), wire::ERROR_INVALID, "not a recording's file name"},
      {Make("drill.coxrec", "", "bow", 0, 0), wire::ERROR_INVALID, "camera 'bow'"},
      {Make("drill.coxrec", "", "chase", 20, 10), wire::ERROR_OUT_OF_RANGE, "from_s < to_s"},
      {Make("drill.coxrec", "", "chase", 0, 0, 641, 360), wire::ERROR_OUT_OF_RANGE, "must be even"},
      {Make("drill.coxrec", "", "chase", 0, 0, 3840, 2160), wire::ERROR_OUT_OF_RANGE, "1920x1080"},
      {CancelCmd(99), wire::ERROR_NOT_FOUND, "no job 99"},
  };
  for (auto& c : cases) {
    const auto r = ines_->Execute(c.cmd);
    EXPECT_FALSE(r.ok()) << c.says;
    EXPECT_EQ(r.code(), c.code) << r.reason();
    EXPECT_NE(r.reason().find(c.says), std::string::npos) << r.reason();
  }
  // Only an instructor makes videos; trainees do not even see the list.
  const auto r = watcher_->Execute(Make("drill.coxrec", "", "chase", 0, 0));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.code(), wire::ERROR_UNAUTHORISED);
  auto trainee = ConnectAs(server_->port(), wire::ROLE_TRAINEE, "bob", "blue");
  wire::ClientMessage ask;
  ask.mutable_list_debriefs();
  trainee->Send(ask);
  const auto err = trainee->WaitError(5);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->code(), wire::ERROR_UNAUTHORISED);
  // An unknown boat is found by coxswain-debrief: the job fails saying so.
  ASSERT_TRUE(ines_->Execute(Make("drill.coxrec", "green", "chase", 0, 0)).ok());
  const auto failed = watcher_->WaitDebriefJobs(Status(1, wire::DEBRIEF_FAILED), 60);
  ASSERT_TRUE(failed);
  EXPECT_NE(Job(*failed, 1)->error().find("no boat 'green' in the recording (boats: red, blue)"),
            std::string::npos) << Job(*failed, 1)->error();
  EXPECT_FALSE(fs::exists(dir_.path() / "debrief" / "drill-green-chase-1"));
  // Nothing else changed: no job was queued by the refusals, the loop goes on.
  EXPECT_EQ(watcher_->ListDebriefs()->jobs_size(), 1);
  EXPECT_TRUE(AfterSimS(*ines_, 0.5));
}

}  // namespace
}  // namespace cox::testing
