// Fuzzing the boat file decoder (STYLE.md: fuzz every decoder): random
// mutations of the default boat must either parse or throw ConfigError, never
// crash or throw anything else.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "boat/boat_config.h"

namespace cox::boat {
namespace {

using nlohmann::json;

/// Every JSON pointer in j (objects and arrays included).
void Pointers(const json& j, const std::string& at, std::vector<std::string>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) Pointers(v, at + "/" + k, out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) Pointers(j[i], at + "/" + std::to_string(i), out);
  }
}

/// A value that is likely to be wrong somewhere: every JSON type, edge numbers.
json RandomValue(std::mt19937& rng) {
  const double inf = std::numeric_limits<double>::infinity();
  static const std::vector<json> kValues = {
      nullptr, true, false, 0, -1, 1, 0.5, -0.5, 1e308, -1e308, 1e-320, 7000, 2.5, 1e9,
      std::nan(""), inf, -inf, "", "rib", "box", "mesh", "literal", "open_water", "x",
      json::array(), json::array({1}), json::array({1, 2}), json::array({1, 2, 3}),
      json::array({json::array({0, 1}), json::array({0, 2})}),
      json::array({json::array({0, 1}), json::array({1, 2})}), json::object(),
      json::object({{"a", 1}}), std::numeric_limits<int64_t>::max(),
      std::numeric_limits<uint64_t>::max()};
  return kValues[std::uniform_int_distribution<size_t>(0, kValues.size() - 1)(rng)];
}

/// Replace, delete or add at a random place; several mutations per case.
json Mutate(json j, std::mt19937& rng) {
  const int n = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int m = 0; m < n; ++m) {
    std::vector<std::string> ptrs;
    Pointers(j, "", ptrs);
    const std::string at = ptrs[std::uniform_int_distribution<size_t>(0, ptrs.size() - 1)(rng)];
    const json::json_pointer p(at);
    const int op = std::uniform_int_distribution<int>(0, 9)(rng);
    if (at.empty()) continue;
    if (op < 6) {
      j[p] = RandomValue(rng);  // replace
    } else if (op < 8) {
      json& parent = j[p.parent_pointer()];
      if (parent.is_object()) parent.erase(p.back());
      if (parent.is_array() && !parent.empty()) parent.erase(parent.size() - 1);
    } else if (j[p].is_object()) {
      j[p]["fuzz_key"] = RandomValue(rng);  // unknown key
    } else if (j[p].is_array()) {
      j[p].push_back(RandomValue(rng));
    }
  }
  return j;
}

TEST(BoatConfigFuzz, MutatedJsonParsesOrThrowsConfigError) {
  std::mt19937 rng(20261212);
  const json base = BoatConfigToJson(DefaultBoatConfig());
  int parsed = 0, refused = 0, built = 0;
  for (int i = 0; i < 3000; ++i) {
    const json j = Mutate(base, rng);
    try {
      const BoatConfig c = ParseBoatConfig(j, "fuzz.json");
      ++parsed;
      // Round trip of whatever parsed.
      EXPECT_EQ(BoatConfigToJson(ParseBoatConfig(BoatConfigToJson(c), "rt")), BoatConfigToJson(c));
      // Build the cheap ones too: BuildHull is part of loading a boat.
      if (c.hull.kind != HullKind::kMesh && c.hull.cube_size_m >= 0.1 && i % 20 == 0) {
        try {
          BuildHull(c);
          ++built;
        } catch (const ConfigError&) {
        }
      }
    } catch (const ConfigError& e) {
      ++refused;
      EXPECT_EQ(e.file(), "fuzz.json");
      EXPECT_FALSE(e.field().empty()) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ConfigError: " << e.what() << "\n" << j.dump();
    }
  }
  // Both outcomes must actually happen, or the fuzzer is not exercising anything.
  EXPECT_GT(parsed, 100);
  EXPECT_GT(refused, 100);
  EXPECT_GT(built, 5);
}

TEST(BoatConfigFuzz, MutatedTextParsesOrThrowsConfigError) {
  std::mt19937 rng(7);
  const std::string base = BoatConfigToJson(DefaultBoatConfig()).dump();
  const std::string alphabet = "{}[]\":,-+.eE0123456789 tfn\\\x01\xff";
  for (int i = 0; i < 3000; ++i) {
    std::string text = base;
    const int n = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int m = 0; m < n; ++m) {
      const size_t pos = std::uniform_int_distribution<size_t>(0, text.size() - 1)(rng);
      const char ch = alphabet[std::uniform_int_distribution<size_t>(0, alphabet.size() - 1)(rng)];
      switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
        case 0: text[pos] = ch; break;
        case 1: text.insert(pos, 1, ch); break;
        default: text.erase(pos, 1); break;
      }
    }
    try {
      ParseBoatConfigText(text, "fuzz.json");
    } catch (const ConfigError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ConfigError: " << e.what() << "\n" << text;
    }
  }
}

}  // namespace
}  // namespace cox::boat
