// A recording downloads from the web port: GET /recordings/NAME.coxrec is
// the file from the recordings folder as an attachment; names that could
// leave the folder are refused and missing ones are 404.
#include <gtest/gtest.h>

#include "web/static_files.h"
#include "web_test.h"

namespace cox::testing {
namespace {

namespace http = beast::http;

/// The cookie the console sets when the instructor logs in.
const std::pair<std::string, std::string> kCookie{"Cookie", std::string("theme=dark; cox_token=") + kToken};

class RecordingDownloadTest : public WebTest {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("coxswain-recdl-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    app::ServerConfig c;
    c.recordings_dir = dir_.string();
    StartWebServer(true, 4.0, c);
  }
  void TearDown() override {
    WebTest::TearDown();
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
};

TEST_F(RecordingDownloadTest, ARecordingDownloadsAsTheFileOnDisk) {
  wire::Command start;
  start.mutable_start_recording()->set_name("drill");
  const auto r = Run(start);
  ASSERT_TRUE(r.ok()) << r.reason();
  AfterSim(2.0);
  wire::Command stop;
  stop.mutable_stop_recording();
  ASSERT_TRUE(Run(stop).ok());

  const auto got = HttpRequest(web_port(), http::verb::get, "/recordings/drill.coxrec", kCookie);
  EXPECT_EQ(got.status, 200u);
  EXPECT_EQ(got.content_type, "application/octet-stream");
  EXPECT_EQ(got.content_disposition, "attachment; filename=\"drill.coxrec\"");
  std::ifstream in(dir_ / "drill.coxrec", std::ios::binary);
  const std::string disk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_GT(disk.size(), 1000u);
  EXPECT_EQ(got.body, disk);
  EXPECT_EQ(got.body.substr(0, 6), "COXREC");
  // HEAD: the size only.
  const auto head = HttpRequest(web_port(), http::verb::head, "/recordings/drill.coxrec", kCookie);
  EXPECT_EQ(head.content_length, std::to_string(disk.size()));
  EXPECT_TRUE(head.body.empty());
}

TEST_F(RecordingDownloadTest, ARecordingNeedsTheInstructorToken) {
  wire::Command start;
  start.mutable_start_recording()->set_name("secret");
  ASSERT_TRUE(Run(start).ok());
  AfterSim(1.0);
  wire::Command stop;
  stop.mutable_stop_recording();
  ASSERT_TRUE(Run(stop).ok());
  // Nothing, a wrong cookie, a wrong bearer: 401 and not one byte of the file.
  for (const auto& h : std::vector<std::pair<std::string, std::string>>{
           {}, {"Cookie", "cox_token=guess"}, {"Authorization", "Bearer guess"},
           {"Cookie", std::string("cox_token=") + kToken + "x"}}) {
    const auto r = HttpRequest(web_port(), http::verb::get, "/recordings/secret.coxrec", h);
    EXPECT_EQ(r.status, 401u) << h.first << ": " << h.second;
    EXPECT_EQ(r.body.find("COXREC"), std::string::npos);
    EXPECT_NE(r.body.find("instructor token"), std::string::npos) << r.body;
  }
  // The listing over the wire is for the instructor too.
  // The bearer form works for scripts (curl -H "Authorization: Bearer ...").
  const auto ok = HttpRequest(web_port(), http::verb::get, "/recordings/secret.coxrec",
                              {"Authorization", std::string("Bearer ") + kToken});
  EXPECT_EQ(ok.status, 200u);
  EXPECT_EQ(ok.body.substr(0, 6), "COXREC");
}

TEST_F(RecordingDownloadTest, NamesThatCouldLeaveTheFolderAreRefused) {
  for (const char* t : {"/recordings/..%2fserver.json", "/recordings/../index.html",
                        "/recordings/.hidden.coxrec", "/recordings/a%20b.coxrec",
                        "/recordings/drill.txt", "/recordings/"}) {
    const auto r = HttpRequest(web_port(), http::verb::get, t, kCookie);
    EXPECT_EQ(r.status, 400u) << t;
    EXPECT_NE(r.body.find("NAME.coxrec"), std::string::npos) << t << ": " << r.body;
  }
  const auto missing = HttpRequest(web_port(), http::verb::get, "/recordings/none.coxrec", kCookie);
  EXPECT_EQ(missing.status, 404u);
  EXPECT_NE(missing.body.find("no recording none.coxrec"), std::string::npos) << missing.body;
  EXPECT_TRUE(web::IsRecordingName("2026-12-12_drill-2.coxrec"));
  EXPECT_FALSE(web::IsRecordingName(".coxrec"));
}

}  // namespace
}  // namespace cox::testing
