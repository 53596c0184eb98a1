// The recording keys of the server config and the coxswain-server flags.
#include "app/config.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../net/test_server.h"
#include "temp_dir.h"

namespace cox::testing {
namespace {

TEST(RecordingConfig, DefaultsKeysAndAFolderRelativeToTheConfigFile) {
  const app::ServerConfig d;
  EXPECT_EQ(d.recordings_dir, "recordings");
  EXPECT_FALSE(d.record_on_start);
  EXPECT_DOUBLE_EQ(d.record_state_rate_hz, 30);
  TempDir dir;
  WriteFileBytes(
      dir.File("server.json"),
      R"({"recordings_dir": "rec", "record_on_start": true, "record_state_rate_hz": 20})");
  const app::ServerConfig c = app::LoadServerConfig(dir.File("server.json"));
  EXPECT_EQ(c.recordings_dir, dir.File("rec"));
  EXPECT_TRUE(c.record_on_start);
  EXPECT_DOUBLE_EQ(c.record_state_rate_hz, 20);
  try {
    app::ParseServerConfig(nlohmann::json::parse(R"({"record_state_rate_hz": 0})"), "cfg.json");
    ADD_FAILURE() << "a rate of 0 was accepted";
  } catch (const app::ConfigFileError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.json: record_state_rate_hz: out of range"),
              std::string::npos)
        << e.what();
  }
}

TEST(RecordingConfig, FlagsOverrideTheFile) {
  const auto r = Shell(COXSWAIN_BINARY_DIR
                       "/server/coxswain-server --recordings-dir /tmp/x --record --record-rate 15 "
                       "--print-config");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["recordings_dir"], "/tmp/x");
  EXPECT_EQ(j["record_on_start"], true);
  EXPECT_EQ(j["record_state_rate_hz"], 15.0);
}

}  // namespace
}  // namespace cox::testing
