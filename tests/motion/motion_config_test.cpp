// Motion config files: every key reads back, and every mistake names the
// file, the field and the reason.
#include "motion/motion_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

namespace cox::motion {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseMotionConfigs(text, "test.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MotionConfig, EmptyObjectGivesTheDocumentedDefaults) {
  const auto all = ParseMotionConfigs("{}", "test.json");
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(ToJson(all[0]), ToJson(MotionConfig{}));
  EXPECT_DOUBLE_EQ(all[0].washout.translational_hp[0].wn_radps, 4.0);
  EXPECT_DOUBLE_EQ(all[0].limits.excursion[kRoll], 25.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(all[0].udp.rate_hz, 100.0);
}

TEST(MotionConfig, EveryKeyRoundTripsThroughJson) {
  MotionConfig c;
  c.name = "bay-2";
  c.boat = "trainee-2";
  c.washout.force_scale = {0.7, 0.6, 0.5};
  c.washout.rate_scale = {0.9, 0.8, 0.3};
  c.washout.translational_hp[2] = {0.9, 6.0, 2.0};
  c.washout.tilt.rate_limit_radps = 4 * M_PI / 180;
  c.washout.rotational_hp[2] = {1.0, 0.5, 0.2};
  c.geometry.neutral_height_m = 0.8;
  c.geometry.max_length_m = 1.3;
  c.limits.excursion[kYaw] = 0.4;
  c.limits.angular_acceleration_radps2 = 5.0;
  c.udp = {true, "10.0.0.7", 9100, 120.0, 3};
  const nlohmann::json j = ToJson(c);
  const auto back = ParseMotionConfigs(j.dump(), "rt.json");
  ASSERT_EQ(back.size(), 1u);
  // Degrees <-> radians may cost an ulp; compare the JSON at 1e-12.
  const nlohmann::json jb = ToJson(back[0]);
  EXPECT_EQ(jb["boat"], "trainee-2");
  EXPECT_EQ(jb["udp"]["port"], 9100);
  EXPECT_NEAR(jb["washout"]["tilt"]["rate_limit_degps"].get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(back[0].washout.rotational_hp[2].wb_radps, 0.2, 1e-15);
  EXPECT_NEAR(back[0].limits.excursion[kYaw], 0.4, 1e-12);
  EXPECT_EQ(back[0].udp.platform_id, 3u);
}

TEST(MotionConfig, PlatformListAssignsBoats) {
  const auto all = ParseMotionConfigs(
      R"({"platforms": [{"name": "a", "boat": "alpha"}, {"name": "b", "boat": "bravo",
          "udp": {"enabled": true, "port": 7601}}]})",
      "two.json");
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].boat, "alpha");
  EXPECT_EQ(all[1].boat, "bravo");
  EXPECT_EQ(all[1].udp.port, 7601);
}

TEST(MotionConfig, ErrorsNameFileFieldAndReason) {
  EXPECT_EQ(ErrorOf(R"({"washout": {"tilt": {"zeta": -1}}})"),
            "test.json: washout.tilt.zeta: must be > 0");
  EXPECT_EQ(ErrorOf(R"({"washout": {"translational_hp": {"sway": {"wb_radps": 0}}}})"),
            "test.json: washout.translational_hp.sway.wb_radps: must be > 0 (the third order is "
            "what returns a sustained acceleration to neutral)");
  EXPECT_EQ(ErrorOf(R"({"washout": {"tilt": {"rate_limit_degs": 3}}})"),
            "test.json: washout.tilt.rate_limit_degs: unknown key");
  EXPECT_EQ(ErrorOf(R"({"geometry": {"max_length_m": "long"}})"),
            "test.json: geometry.max_length_m: must be a number");
  EXPECT_EQ(ErrorOf(R"({"geometry": {"min_length_m": 1.0, "max_length_m": 0.9}})"),
            "test.json: geometry.max_length_m: must exceed min_length_m");
  EXPECT_EQ(ErrorOf(R"({"limits": {"excursion": {"roll_deg": 0}}})"),
            "test.json: limits.excursion.roll_deg: must be > 0");
  EXPECT_EQ(ErrorOf(R"({"udp": {"port": 70000}})"), "test.json: udp.port: must be in 1..65535");
  EXPECT_EQ(ErrorOf(R"({"udp": {"rate_hz": 0}})"), "test.json: udp.rate_hz: must be in (0, 1000]");
  EXPECT_EQ(ErrorOf(R"({"platforms": [{}, {"limits": {"velocity": {"linear_mps": -2}}}]})"),
            "test.json: platforms[1].limits.velocity.linear_mps: must be > 0");
  EXPECT_EQ(ErrorOf(R"({"washout": 3})"), "test.json: washout: must be a JSON object");
  EXPECT_NE(ErrorOf(R"({"washout": )").find("test.json: (json): "), std::string::npos);
  const std::string geo = ErrorOf(R"({"geometry": {"neutral_height_m": 2.0}})");
  EXPECT_EQ(geo.rfind("test.json: geometry.neutral_height_m: ", 0), 0u) << geo;
}

TEST(MotionConfig, MissingFileIsAConfigErrorNamingIt) {
  try {
    LoadMotionConfig("/nonexistent/motion.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/motion.json");
  }
}

TEST(MotionConfig, DeployExamplesLoad) {
  const std::filesystem::path dir = std::filesystem::path(COXSWAIN_SOURCE_DIR) / "deploy/motion";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    EXPECT_NO_THROW(LoadMotionConfigs(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(MotionConfig, FuzzedTextNeverCrashesOnlyThrowsConfigError) {
  const std::string base = ToJson(MotionConfig{}).dump();
  uint32_t seed = 1;
  for (int n = 0; n < 2000; ++n) {
    std::string t = base;
    for (int k = 0; k < 3; ++k) {
      seed = seed * 1664525u + 1013904223u;
      t[seed % t.size()] = static_cast<char>((seed >> 16) & 0x7f);
    }
    try {
      ParseMotionConfigs(t, "fuzz.json");
    } catch (const ConfigError&) {
    }
  }
}

}  // namespace
}  // namespace cox::motion
