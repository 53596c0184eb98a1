// Boat files: every field round-trips, missing fields keep their defaults, and
// every bad value is refused naming the file, the field and the reason.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "boat/boat_config.h"

namespace cox::boat {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string Deploy(const std::string& name) {
  return std::string(COXSWAIN_SOURCE_DIR) + "/deploy/boats/" + name;
}

/// The ConfigError that parsing `j` throws (fails the test if none).
ConfigError ErrorOf(const json& j, const std::string& file = "test.json") {
  try {
    ParseBoatConfig(j, file);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << j.dump();
  return ConfigError("", "", "");
}

/// Default JSON with one value replaced at a JSON pointer ("/engine/k1_nm").
json With(const std::string& pointer, const json& value) {
  json j = BoatConfigToJson(DefaultBoatConfig());
  j[json::json_pointer(pointer)] = value;
  return j;
}

void ExpectBad(const std::string& pointer, const json& value, const std::string& field,
               const std::string& reason_part = "") {
  const ConfigError e = ErrorOf(With(pointer, value));
  EXPECT_EQ(e.file(), "test.json") << pointer;
  EXPECT_EQ(e.field(), field) << pointer << " = " << value.dump() << ": " << e.what();
  if (!reason_part.empty()) {
    EXPECT_NE(std::string(e.what()).find(reason_part), std::string::npos) << e.what();
  }
}

/// Same keys everywhere and numbers equal to 1e-9 (files are written rounded).
void ExpectJsonNear(const json& a, const json& b, const std::string& at = "") {
  if (a.is_number() && b.is_number()) {
    EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-9) << at;
    return;
  }
  ASSERT_EQ(a.type_name(), std::string(b.type_name())) << at;
  if (a.is_object()) {
    for (const auto& [k, v] : b.items()) EXPECT_TRUE(a.contains(k)) << at << "/" << k << " missing";
    for (const auto& [k, v] : a.items()) {
      ASSERT_TRUE(b.contains(k)) << at << "/" << k << " unexpected";
      ExpectJsonNear(v, b.at(k), at + "/" + k);
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << at;
    for (size_t i = 0; i < a.size(); ++i) ExpectJsonNear(a[i], b[i], at + "/" + std::to_string(i));
  } else {
    EXPECT_EQ(a, b) << at;
  }
}

TEST(BoatConfigJson, EmptyObjectIsTheDefaultBoat) {
  const BoatConfig c = ParseBoatConfig(json::object(), "empty.json");
  EXPECT_EQ(c.source, "empty.json");
  json expected = BoatConfigToJson(DefaultBoatConfig());
  EXPECT_EQ(BoatConfigToJson(c), expected);
}

TEST(BoatConfigJson, RoundTripsEveryField) {
  BoatConfig c = DefaultBoatConfig();
  c.name = "Test boat";
  c.hull.kind = HullKind::kBox;
  c.hull.cube_size_m = 0.12;
  c.hull.rib.length_m = 7.1;
  c.hull.rib.sole_height_m = 0.22;
  c.hull.box.height_m = 0.7;
  c.hull.mesh.path = "hulls/x.stl";
  c.hull.mesh.scale = 0.001;
  c.point_masses = {{"fuel", 120.0, Eigen::Vector3d(1.5, 0.0, 0.3)}};
  c.engine.torque_curve = PiecewiseLinear({{1000, 80}, {6000, 420}});
  c.engine.k2 = 1.5;
  c.engine.max_rpm = 6300;
  c.propeller.mode = PropulsionMode::kLiteral;
  c.propeller.kq = PiecewiseLinear({{0, 0.1}, {1.5, 0.0}});
  c.propeller.thrust_scale = 1.3;
  c.air_drag_coeff = Eigen::Vector3d(7, 2, 5);
  c.helix_point_m = Eigen::Vector3d(0.06, 0.0, 0.1);
  c.propeller_depth_m = 0.55;
  c.helm_point_m = Eigen::Vector3d(2.0, -0.3, 1.7);
  c.hydro.literal_drag = true;
  c.hydro.skin_friction = false;
  c.hydro.roughness_allowance = 0.001;
  c.hydro.trailing_face_factor = 0.25;
  c.hydro.pressure_recovery = 0.5;
  c.hydro.run_up = false;
  c.hydro.propeller_ventilation_m = 0.1;

  const json j = BoatConfigToJson(c);
  const BoatConfig back = ParseBoatConfig(j, "rt.json");
  EXPECT_EQ(BoatConfigToJson(back), j);
  EXPECT_EQ(back.name, "Test boat");
  EXPECT_EQ(back.hull.kind, HullKind::kBox);
  EXPECT_DOUBLE_EQ(back.hull.box.cube_size_m, 0.12);
  EXPECT_DOUBLE_EQ(back.hull.rib.length_m, 7.1);
  EXPECT_EQ(back.hull.mesh.path, "hulls/x.stl");
  ASSERT_EQ(back.point_masses.size(), 1u);
  EXPECT_EQ(back.point_masses[0].name, "fuel");
  EXPECT_EQ(back.engine.torque_curve.points(), c.engine.torque_curve.points());
  EXPECT_EQ(back.propeller.mode, PropulsionMode::kLiteral);
  EXPECT_TRUE(back.helm_point_m.isApprox(c.helm_point_m));
  EXPECT_TRUE(back.hydro.literal_drag);
  EXPECT_FALSE(back.hydro.skin_friction);
  EXPECT_FALSE(back.hydro.run_up);
  EXPECT_DOUBLE_EQ(back.hydro.roughness_allowance, 0.001);
  EXPECT_DOUBLE_EQ(back.hydro.trailing_face_factor, 0.25);
  EXPECT_DOUBLE_EQ(back.hydro.pressure_recovery, 0.5);
  EXPECT_DOUBLE_EQ(back.hydro.propeller_ventilation_m, 0.1);
  // And through text.
  EXPECT_EQ(BoatConfigToJson(ParseBoatConfigText(j.dump(2), "t")), j);
}

// The water laws' options (docs/boat-config.md "hydro"): each bad value is
// refused with its key and the file named, word for word.
TEST(BoatConfigJson, BadHydroValuesNameTheKeyAndTheFile) {
  auto message = [](const std::string& text) {
    try {
      ParseBoatConfigText(text, "boats/fast.json");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(R"({"hydro": {"trailing_face_factor": 1.5}})"),
            "boats/fast.json: hydro.trailing_face_factor: must be between 0 and 1 (got 1.5)");
  EXPECT_EQ(message(R"({"hydro": {"pressure_recovery": -0.1}})"),
            "boats/fast.json: hydro.pressure_recovery: must be between 0 and 1 (got -0.1)");
  EXPECT_EQ(message(R"({"hydro": {"roughness_allowance": 0.05}})"),
            "boats/fast.json: hydro.roughness_allowance: must be at most 0.01");
  EXPECT_EQ(message(R"({"hydro": {"roughness_allowance": -1}})"),
            "boats/fast.json: hydro.roughness_allowance: must be >= 0 (got -1)");
  EXPECT_EQ(message(R"({"hydro": {"propeller_ventilation_m": 2}})"),
            "boats/fast.json: hydro.propeller_ventilation_m: must be at most 0.5");
  EXPECT_EQ(message(R"({"hydro": {"literal_drag": 1}})"),
            "boats/fast.json: hydro.literal_drag: must be true or false, not number");
  EXPECT_EQ(message(R"({"hydro": {"skin_friction": "no"}})"),
            "boats/fast.json: hydro.skin_friction: must be true or false, not string");
  const std::string typo = message(R"({"hydro": {"literal": true}})");
  EXPECT_EQ(typo.rfind("boats/fast.json: hydro.literal: ", 0), 0u) << typo;
  EXPECT_EQ(message(R"({"hydro": true})").rfind("boats/fast.json: hydro: ", 0), 0u);
  // Good values are taken, the others keep their defaults.
  const BoatConfig c =
      ParseBoatConfigText(R"({"hydro": {"literal_drag": true, "skin_friction": false}})", "f.json");
  EXPECT_TRUE(c.hydro.literal_drag);
  EXPECT_FALSE(c.hydro.skin_friction);
  EXPECT_TRUE(c.hydro.run_up);
  EXPECT_DOUBLE_EQ(c.hydro.trailing_face_factor, 0.3);
}

TEST(BoatConfigJson, MissingFieldsKeepDefaults) {
  const BoatConfig c = ParseBoatConfig(json::parse(R"({"engine": {"k1_nm": 25}})"), "f.json");
  EXPECT_DOUBLE_EQ(c.engine.k1_nm, 25.0);
  EXPECT_DOUBLE_EQ(c.engine.inertia, DefaultBoatConfig().engine.inertia);
  EXPECT_EQ(c.point_masses.size(), DefaultBoatConfig().point_masses.size());
}

TEST(BoatConfigJson, UnknownKeysAreErrorsAtEveryLevel) {
  ExpectBad("/engin", json::object(), "engin", "unknown key");
  ExpectBad("/engine/k_1", 3, "engine.k_1", "unknown key");
  ExpectBad("/hull/rib/lenght_m", 6.0, "hull.rib.lenght_m", "unknown key");
  ExpectBad("/point_masses/0/mass", 6.0, "point_masses[0].mass", "unknown key");
}

TEST(BoatConfigJson, BadNumbersNameTheField) {
  ExpectBad("/hull/rib/rigid_density_kgpm3", -500, "hull.rib.rigid_density_kgpm3", "> 0");
  ExpectBad("/hull/rib/inflatable_density_kgpm3", 0, "hull.rib.inflatable_density_kgpm3");
  ExpectBad("/hull/box/density_kgpm3", -1, "hull.box.density_kgpm3");
  ExpectBad("/hull/mesh/density_kgpm3", 0, "hull.mesh.density_kgpm3");
  ExpectBad("/hull/cube_size_m", 0, "hull.cube_size_m");
  ExpectBad("/hull/cube_size_m", -0.1, "hull.cube_size_m");
  ExpectBad("/hull/cube_size_m", 0.01, "hull.cube_size_m", "0.02");
  ExpectBad("/hull/cube_size_m", 1.5, "hull.cube_size_m");
  ExpectBad("/hull/cube_size_m", std::nan(""), "hull.cube_size_m", "finite");
  ExpectBad("/engine/inertia", 0, "engine.inertia");
  ExpectBad("/engine/k2", -2, "engine.k2");
  ExpectBad("/engine/max_rpm", 500, "engine.max_rpm", "idle_rpm");
  ExpectBad("/propeller/wake_fraction", 1.0, "propeller.wake_fraction");
  ExpectBad("/propeller/diameter_m", -0.36, "propeller.diameter_m");
  ExpectBad("/propeller/gear_ratio", 0, "propeller.gear_ratio");
  ExpectBad("/air_drag_coeff/1", -1, "air_drag_coeff[1]");
  ExpectBad("/helix_point_m/2", std::nan(""), "helix_point_m[2]");
  ExpectBad("/point_masses/1/mass_kg", -80, "point_masses[1].mass_kg");
  ExpectBad("/propeller_depth_m", -0.5, "propeller_depth_m");
}

TEST(BoatConfigJson, WrongTypesNameTheField) {
  ExpectBad("/hull/cube_size_m", "0.1", "hull.cube_size_m", "number");
  ExpectBad("/hull/cube_size_m", true, "hull.cube_size_m", "number");
  ExpectBad("/hull/cube_size_m", nullptr, "hull.cube_size_m", "number");
  ExpectBad("/engine", 3, "engine", "object");
  ExpectBad("/name", 7, "name", "string");
  ExpectBad("/helm_point_m", json::array({1, 2}), "helm_point_m", "3 numbers");
  ExpectBad("/point_masses", json::object(), "point_masses", "array");
  ExpectBad("/point_masses/0", 5, "point_masses[0]", "object");
  ExpectBad("/engine/torque_curve", "flat", "engine.torque_curve", "array");
  ExpectBad("/engine/torque_curve/1", json::array({2000}), "engine.torque_curve[1]", "[x, y]");
  ExpectBad("/propeller/kt/0/1", "x", "propeller.kt[0][1]", "number");
  EXPECT_EQ(ErrorOf(json::array()).field(), "<top>");
}

TEST(BoatConfigJson, BadCurvesNameThePoint) {
  ExpectBad("/engine/torque_curve", json::array(), "engine.torque_curve", "no points");
  ExpectBad("/engine/torque_curve/2/0", 1000, "engine.torque_curve[2]", "increasing");
  ExpectBad("/engine/steering_x/1/0", -60, "engine.steering_x[1]", "increasing");
  ExpectBad("/engine/torque_curve/0/1", -5, "engine.torque_curve[0][1]", ">= 0");
}

TEST(BoatConfigJson, UnknownEnumStringsAreRefused) {
  ExpectBad("/hull/kind", "catamaran", "hull.kind", "\"rib\"");
  ExpectBad("/propeller/mode", "openwater", "propeller.mode", "\"open_water\"");
  ExpectBad("/hull/kind", 1, "hull.kind", "string");
}

TEST(BoatConfigJson, MeshHullNeedsAPath) {
  ExpectBad("/hull/kind", "mesh", "hull.mesh.path", "mesh file");
}

TEST(BoatConfigJson, NotJsonIsAConfigError) {
  try {
    ParseBoatConfigText("{\"name\": ", "broken.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "broken.json");
    EXPECT_EQ(e.field(), "<json>");
  }
}

TEST(BoatConfigJson, MissingFileIsAConfigError) {
  try {
    LoadBoatConfig("/nonexistent/boat.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/boat.json");
    EXPECT_EQ(e.field(), "<file>");
  }
}

TEST(BoatConfigJson, MeshPathIsCheckedBesideTheBoatFile) {
  const fs::path dir = fs::temp_directory_path() / "coxswain_boat_test_mesh_path";
  fs::create_directories(dir / "hulls");
  fs::copy_file(std::string(COXSWAIN_SOURCE_DIR) + "/tests/data/prism_v.stl", dir / "hulls/v.stl",
                fs::copy_options::overwrite_existing);
  const std::string good = (dir / "good.json").string(), bad = (dir / "bad.json").string();
  std::ofstream(good) << R"({"hull": {"kind": "mesh", "cube_size_m": 0.05,
                             "mesh": {"path": "hulls/v.stl"}},
                             "helix_point_m": [0.05, 0, 0.4]})";
  std::ofstream(bad) << R"({"hull": {"kind": "mesh", "mesh": {"path": "v.stl"}}})";
  const BoatConfig c = LoadBoatConfig(good);
  EXPECT_EQ(c.hull.mesh.path, "hulls/v.stl") << "kept as written";
  EXPECT_GT(BuildHull(c).cubes.size(), 100u);
  try {
    LoadBoatConfig(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.field(), "hull.mesh.path");
  }
}

TEST(BoatConfigJson, DeployedBrio620IsTheFullDefaultBoat) {
  const BoatConfig c = LoadBoatConfig(Deploy("brio620.json"));
  EXPECT_EQ(c.source, Deploy("brio620.json"));
  // Every field is written out, and equals the embedded default.
  std::ifstream in(Deploy("brio620.json"));
  const json file = json::parse(in);
  ExpectJsonNear(file, BoatConfigToJson(DefaultBoatConfig()));
  if (HasFailure()) {
    // Defaults changed in code: the file to copy over deploy/boats/brio620.json.
    const std::string expected = std::string(COXSWAIN_BINARY_DIR) + "/brio620.expected.json";
    std::ofstream(expected) << BoatConfigToJson(DefaultBoatConfig()).dump(2) << "\n";
    ADD_FAILURE() << "deploy/boats/brio620.json differs from DefaultBoatConfig(); see " << expected;
  }
  EXPECT_GT(BuildHull(c).cubes.size(), 1000u);
}

TEST(BoatConfigJson, EveryDeployedBoatLoadsAndBuilds) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(std::string(COXSWAIN_SOURCE_DIR) + "/deploy/boats")) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const BoatConfig c = LoadBoatConfig(entry.path().string());
    const hull::VoxelHull h = BuildHull(c);
    EXPECT_GT(h.Mass(), 300.0);
    ++n;
  }
  EXPECT_GE(n, 2);
}

}  // namespace
}  // namespace cox::boat
