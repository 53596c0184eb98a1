// Sea parameters: WMO table, validation naming the field, JSON round trip, fuzz.

#include "sea/sea_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <typeinfo>

#include "sea/gerstner.h"
#include "sea/spectrum.h"

namespace cox::sea {
namespace {

using nlohmann::json;

TEST(SeaParams, WmoCodeGivesHsInsideItsBand) {
  // SPEC section 1 bands.
  const double lo[10] = {0, 0, 0.1, 0.5, 1.25, 2.5, 4, 6, 9, 14};
  const double hi[10] = {0, 0.1, 0.5, 1.25, 2.5, 4, 6, 9, 14, 1e9};
  for (int code = 0; code <= 9; ++code) {
    double hs = -1, tp = -1, blo = -1, bhi = -1;
    WmoSeaState(code, &hs, &tp);
    WmoBand(code, &blo, &bhi);
    EXPECT_GE(hs, lo[code]) << "wmo " << code;
    EXPECT_LE(hs, hi[code]) << "wmo " << code;
    EXPECT_EQ(blo, lo[code]);
    if (code < 9) {
      EXPECT_EQ(bhi, hi[code]);
    }
    // Fully developed PM peak period: ~5 sqrt(Hs).
    EXPECT_NEAR(tp, 4.99 * std::sqrt(hs), 0.01 * std::sqrt(hs) + 1e-12) << "wmo " << code;
    // The Sea built from the code has that Hs.
    SeaParams p;
    SeaStateDef d;
    d.wmo_code = code;
    p.sea_state = d;
    const Sea sea(p);
    EXPECT_EQ(sea.SeaStateHs(), hs);
    EXPECT_EQ(sea.IsCalm(), code == 0);
  }
  double hs = 0, tp = 0;
  WmoSeaState(9, &hs, &tp);
  EXPECT_EQ(hs, 14.0);
  EXPECT_THROW(WmoSeaState(10, &hs, &tp), std::invalid_argument);
  EXPECT_THROW(WmoSeaState(-1, &hs, &tp), std::invalid_argument);
}

SeaParams Example() {
  SeaParams p;
  SwellComponent s;
  s.height_m = 1.5;
  s.period_s = 11.0;
  s.from_deg = 285.0;
  s.steepness = 0.7;
  s.phase_rad = 0.25;
  p.swell.push_back(s);
  SeaStateDef d;
  d.wmo_code = 4;
  d.spectrum = Spectrum::kPiersonMoskowitz;
  d.from_deg = 300;
  d.spreading_deg = 25;
  d.components = 24;
  d.seed = 0xfedcba9876543210ull;  // > 2^63: must survive JSON as unsigned
  d.steepness = 0.6;
  p.sea_state = d;
  p.current_east_mps = 0.3;
  p.current_north_mps = -0.7;
  return p;
}

TEST(SeaParams, JsonRoundTripKeepsTheSameSea) {
  const SeaParams p = Example();
  const json j = p;
  const SeaParams back = j.get<SeaParams>();
  EXPECT_EQ(json(back), j);
  ASSERT_TRUE(back.sea_state.has_value());
  EXPECT_EQ(back.sea_state->seed, p.sea_state->seed);
  EXPECT_EQ(back.sea_state->spectrum, Spectrum::kPiersonMoskowitz);
  // Through text too, and the regenerated surface is identical.
  const SeaParams text = json::parse(j.dump()).get<SeaParams>();
  const Sea a(p), b(text);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(a.Height(1.7 * i, -0.9 * i, 0.3 * i), b.Height(1.7 * i, -0.9 * i, 0.3 * i));
}

TEST(SeaParams, JsonDefaultsAndShortForms) {
  // Minimal documents: only the required fields.
  const SeaParams a = json::parse(R"({"swell":[{"height_m":1,"period_s":8}]})").get<SeaParams>();
  ASSERT_EQ(a.swell.size(), 1u);
  EXPECT_EQ(a.swell[0].steepness, SwellComponent{}.steepness);
  EXPECT_FALSE(a.sea_state.has_value());
  const SeaParams b = json::parse(R"({"sea_state":{"hs_m":2.0}})").get<SeaParams>();
  EXPECT_NEAR(b.sea_state->tp_s, 4.99 * std::sqrt(2.0), 0.02);  // PM default
  const SeaParams c =
      json::parse(R"({"sea_state":{"wmo_code":3,"spectrum":"jonswap"}})").get<SeaParams>();
  EXPECT_EQ(c.sea_state->wmo_code, 3);
  EXPECT_TRUE(json::parse("{}").get<SeaParams>().swell.empty());
}

// Runs f, expects std::invalid_argument whose message names `field`.
template <class F>
void ExpectRejects(F f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "accepted bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
        << "message '" << e.what() << "' does not name " << field;
  }
}

void ExpectJsonRejects(const std::string& text, const std::string& field) {
  ExpectRejects([&] { (void)json::parse(text).get<SeaParams>(); }, field);
}

void ExpectSeaRejects(const SeaParams& p, const std::string& field) {
  ExpectRejects([&] { Sea sea(p); }, field);
}

TEST(SeaParams, BadValuesThrowNamingTheField) {
  // Through the constructor.
  SeaParams p;
  p.swell.push_back({});
  p.swell[0].height_m = -1;
  ExpectSeaRejects(p, "swell[0].height_m");
  p.swell[0] = {};
  p.swell[0].period_s = 0;
  ExpectSeaRejects(p, "swell[0].period_s");
  p.swell[0] = {};
  p.swell[0].steepness = 1.01;
  ExpectSeaRejects(p, "swell[0].steepness");
  p.swell[0] = {};
  p.swell[0].height_m = std::numeric_limits<double>::quiet_NaN();
  ExpectSeaRejects(p, "swell[0].height_m");
  p.swell.clear();
  p.sea_state = SeaStateDef{};
  p.sea_state->wmo_code = 12;
  ExpectSeaRejects(p, "sea_state.wmo_code");
  p.sea_state = SeaStateDef{};
  p.sea_state->components = 0;
  ExpectSeaRejects(p, "sea_state.components");
  p.sea_state->components = 1000;
  ExpectSeaRejects(p, "sea_state.components");
  p.sea_state = SeaStateDef{};
  p.sea_state->steepness = 2;
  ExpectSeaRejects(p, "sea_state.steepness");
  p.sea_state = SeaStateDef{};
  p.sea_state->hs_m = -0.5;
  ExpectSeaRejects(p, "sea_state.hs_m");
  p.sea_state = SeaStateDef{};
  p.sea_state->tp_s = 0;
  ExpectSeaRejects(p, "sea_state.tp_s");
  p.sea_state = SeaStateDef{};
  p.sea_state->spectrum = static_cast<Spectrum>(7);
  ExpectSeaRejects(p, "sea_state.spectrum");
  p.sea_state.reset();
  p.current_east_mps = std::numeric_limits<double>::infinity();
  ExpectSeaRejects(p, "current_east_mps");

  // Through JSON.
  ExpectJsonRejects(R"({"swell":[{"height_m":-1,"period_s":8}]})", "swell[0].height_m");
  ExpectJsonRejects(R"({"swell":[{"height_m":1,"period_s":8},{"height_m":1,"period_s":0}]})",
                    "swell[1].period_s");
  ExpectJsonRejects(R"({"swell":[{"height_m":1,"period_s":8,"steepness":1.5}]})",
                    "swell[0].steepness");
  ExpectJsonRejects(R"({"swell":[{"period_s":8}]})", "swell[0].height_m");
  ExpectJsonRejects(R"({"swell":[{"height_m":"1","period_s":8}]})", "swell[0].height_m");
  ExpectJsonRejects(R"({"swell":[{"height_m":1,"period_s":8,"hieght":2}]})", "swell[0].hieght");
  ExpectJsonRejects(R"({"swell":{"height_m":1}})", "swell");
  ExpectJsonRejects(R"({"sea_state":{"wmo_code":12}})", "sea_state.wmo_code");
  ExpectJsonRejects(R"({"sea_state":{"wmo_code":4.5}})", "sea_state.wmo_code");
  ExpectJsonRejects(R"({"sea_state":{"wmo_code":4,"components":0}})", "sea_state.components");
  ExpectJsonRejects(R"({"sea_state":{"wmo_code":4,"components":1000}})", "sea_state.components");
  ExpectJsonRejects(R"({"sea_state":{"wmo_code":4,"spectrum":"bretschneider"}})",
                    "sea_state.spectrum");
  ExpectJsonRejects(R"({"sea_state":{"wmo_code":4,"steepness":1.2}})", "sea_state.steepness");
  ExpectJsonRejects(R"({"sea_state":{"wmo_code":4,"seed":-3}})", "sea_state.seed");
  ExpectJsonRejects(R"({"sea_state":{"tp_s":6}})", "sea_state");
  ExpectJsonRejects(R"({"sea_state":{"hs_m":1,"tp_s":0}})", "sea_state.tp_s");
  ExpectJsonRejects(R"({"current_east_mps":"fast"})", "current_east_mps");
  ExpectJsonRejects(R"({"currents":1})", "currents");
  ExpectJsonRejects(R"([1,2,3])", "(root)");
}

// A random JSON value: objects favour the real keys so the fuzz reaches deep.
json RandomJson(std::mt19937_64& rng, int depth) {
  static const char* kKeys[] = {
      "swell",    "sea_state", "current_east_mps", "current_north_mps", "height_m", "period_s",
      "from_deg", "steepness", "phase_rad",        "wmo_code",          "hs_m",     "tp_s",
      "spectrum", "gamma",     "spreading_deg",    "components",        "seed",     "junk"};
  const auto pick = [&](uint64_t n) { return rng() % n; };
  switch (pick(depth > 3 ? 6 : 8)) {
    case 0:
      return nullptr;
    case 1:
      return pick(2) == 0;
    case 2:
      return static_cast<int64_t>(rng()) >> pick(64);
    case 3:
      return (Uniform01(rng) - 0.5) * std::pow(10.0, static_cast<double>(pick(12)) - 4.0);
    case 4: {
      static const char* kStr[] = {"jonswap", "pierson_moskowitz", "", "JONSWAP", "\xff\xfe"};
      return std::string(kStr[pick(5)]);
    }
    case 5:
      return rng();  // large unsigned
    case 6: {
      json a = json::array();
      for (uint64_t i = pick(4); i > 0; --i) a.push_back(RandomJson(rng, depth + 1));
      return a;
    }
    default: {
      json o = json::object();
      for (uint64_t i = pick(6); i > 0; --i) o[kKeys[pick(18)]] = RandomJson(rng, depth + 1);
      return o;
    }
  }
}

TEST(SeaParams, FuzzedJsonThrowsCleanlyOrBuildsAFiniteSea) {
  std::mt19937_64 rng(2026);
  int accepted = 0;
  // Mutations of a valid document (one field replaced by anything), random trees and raw bytes.
  const json valid = Example();
  for (int i = 0; i < 3000; ++i) {
    json j;
    switch (i % 3) {
      case 0: {
        j = valid;
        const char* fields[] = {"height_m", "period_s", "steepness", "from_deg"};
        if (rng() % 2) {
          j["swell"][0][fields[rng() % 4]] = RandomJson(rng, 3);
        } else {
          const char* sfields[] = {"wmo_code", "components", "spectrum", "seed", "gamma", "hs_m"};
          j["sea_state"][sfields[rng() % 6]] = RandomJson(rng, 3);
        }
        break;
      }
      case 1:
        j = RandomJson(rng, 0);
        break;
      default: {
        std::string bytes = valid.dump();
        for (int k = 0; k < 3; ++k) bytes[rng() % bytes.size()] = static_cast<char>(rng());
        j = json::parse(bytes, nullptr, /*allow_exceptions=*/false);
        if (j.is_discarded()) continue;
      }
    }
    try {
      const SeaParams p = j.get<SeaParams>();
      const Sea sea(p);
      ++accepted;
      const double z = sea.Height(3.0, 4.0, 5.0);
      ASSERT_TRUE(std::isfinite(z)) << j.dump();
    } catch (const std::invalid_argument&) {
      // The one allowed failure.
    } catch (const std::exception& e) {
      FAIL() << "unexpected " << typeid(e).name() << ": " << e.what() << " for " << j.dump();
    }
  }
  EXPECT_GT(accepted, 50);  // the fuzz must also reach valid documents
}

}  // namespace
}  // namespace cox::sea
