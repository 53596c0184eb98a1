/// Boat files: JSON <-> BoatConfig. Keys, units and defaults: docs/boat-config.md.
/// Missing keys keep DefaultBoatConfig()'s value; unknown keys are an error at
/// every level, so a typo never silently falls back to a default.

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "boat/boat_config.h"
#include "files/bounded_read.h"
#include "boat/json_fields.h"

namespace cox::boat {
namespace {

using nlohmann::json;

// Enum spellings in boat files.
constexpr const char* kHullKinds[] = {"rib", "box", "mesh"};
constexpr const char* kModes[] = {"open_water", "literal"};
constexpr const char* kThrottleLaws[] = {"air", "torque"};

void ParseRib(const JsonObject& o, hull::RibDef& d) {
  o.AllowOnly({"length_m", "beam_m", "tube_diameter_m", "deadrise_deg", "hull_depth_m",
               "sole_height_m", "tube_height_m", "tube_aft_m", "bottom_thickness_m",
               "rigid_density_kgpm3", "inflatable_density_kgpm3"});
  o.Number("length_m", d.length_m, Rule::kPositive);
  o.Number("beam_m", d.beam_m, Rule::kPositive);
  o.Number("tube_diameter_m", d.tube_diameter_m, Rule::kPositive);
  o.Number("deadrise_deg", d.deadrise_deg, Rule::kNonNegative);
  o.Number("hull_depth_m", d.hull_depth_m, Rule::kPositive);
  o.Number("sole_height_m", d.sole_height_m, Rule::kPositive);
  o.Number("tube_height_m", d.tube_height_m, Rule::kPositive);
  o.Number("tube_aft_m", d.tube_aft_m, Rule::kNonNegative);
  o.Number("bottom_thickness_m", d.bottom_thickness_m, Rule::kPositive);
  o.Number("rigid_density_kgpm3", d.rigid_density_kgpm3, Rule::kPositive);
  o.Number("inflatable_density_kgpm3", d.inflatable_density_kgpm3, Rule::kPositive);
}

void ParseBox(const JsonObject& o, hull::BoxDef& d) {
  o.AllowOnly({"length_m", "beam_m", "height_m", "density_kgpm3"});
  o.Number("length_m", d.length_m, Rule::kPositive);
  o.Number("beam_m", d.beam_m, Rule::kPositive);
  o.Number("height_m", d.height_m, Rule::kPositive);
  o.Number("density_kgpm3", d.density_kgpm3, Rule::kPositive);
}

void ParseMesh(const JsonObject& o, hull::MeshVoxelDef& d) {
  o.AllowOnly({"path", "scale", "density_kgpm3"});
  o.String("path", d.path);  // required only when the kind is "mesh"
  o.Number("scale", d.scale, Rule::kPositive);
  o.Number("density_kgpm3", d.density_kgpm3, Rule::kPositive);
}

/// The string at key must be one of `names`; returns its index.
template <size_t N>
int Enum(const JsonObject& o, const char* key, const char* const (&names)[N], int current) {
  if (!o.Has(key)) return current;
  std::string s;
  o.String(key, s);
  std::string list;
  for (size_t i = 0; i < N; ++i) {
    if (s == names[i]) return int(i);
    list += std::string(i ? ", " : "") + "\"" + names[i] + "\"";
  }
  o.Fail(o.Field(key), "unknown value \"" + s + "\"; one of " + list);
}

void ParseHull(const JsonObject& o, HullConfig& h) {
  o.AllowOnly({"kind", "cube_size_m", "rib", "box", "mesh"});
  h.kind = HullKind(Enum(o, "kind", kHullKinds, int(h.kind)));
  o.Number("cube_size_m", h.cube_size_m, Rule::kCubeSize);
  if (o.Has("rib")) ParseRib(o.Child("rib"), h.rib);
  if (o.Has("box")) ParseBox(o.Child("box"), h.box);
  if (o.Has("mesh")) ParseMesh(o.Child("mesh"), h.mesh);
  // One cube size for whichever kind is built.
  h.rib.cube_size_m = h.box.cube_size_m = h.mesh.cube_size_m = h.cube_size_m;
  if (h.kind == HullKind::kMesh && h.mesh.path.empty()) {
    o.Fail(o.Field("mesh") + ".path", "a mesh hull needs the mesh file (relative to the boat file)");
  }
}

std::vector<PointMass> ParsePointMasses(const json& v, const std::string& field,
                                        const std::string& file) {
  if (!v.is_array()) throw ConfigError(file, field, std::string("must be an array, not ") + v.type_name());
  std::vector<PointMass> out;
  for (size_t i = 0; i < v.size(); ++i) {
    const JsonObject o(v[i], field + "[" + std::to_string(i) + "]", file);
    o.AllowOnly({"name", "mass_kg", "position_m"});
    PointMass p;
    p.name = "mass " + std::to_string(i);
    o.String("name", p.name);
    if (!o.Has("mass_kg")) o.Fail(o.Field("mass_kg"), "required");
    if (!o.Has("position_m")) o.Fail(o.Field("position_m"), "required");
    o.Number("mass_kg", p.mass_kg, Rule::kNonNegative);
    o.Vector3("position_m", p.position_m);
    out.push_back(p);
  }
  return out;
}

void ParseEngine(const JsonObject& o, EngineConfig& e) {
  o.AllowOnly({"torque_curve", "k1_nm", "k2", "k3", "inertia", "throttle_law",
               "throttle_progression", "idle_air", "idle_rpm", "max_rpm", "max_steering_deg", "steering_rate_degps",
               "helix_efficiency", "differential_ratio", "advance_ratio_coeff", "steering_x",
               "steering_y"});
  o.Curve("torque_curve", e.torque_curve, Rule::kNonNegative);
  o.Number("k1_nm", e.k1_nm, Rule::kNonNegative);
  o.Number("k2", e.k2, Rule::kNonNegative);
  o.Number("k3", e.k3, Rule::kNonNegative);
  o.Number("inertia", e.inertia, Rule::kPositive);
  e.throttle_law = ThrottleLaw(Enum(o, "throttle_law", kThrottleLaws, int(e.throttle_law)));
  o.Number("throttle_progression", e.throttle_progression, Rule::kPositive);
  o.Number("idle_air", e.idle_air, Rule::kUnit);
  o.Number("idle_rpm", e.idle_rpm, Rule::kPositive);
  o.Number("max_rpm", e.max_rpm, Rule::kPositive);
  if (!(e.max_rpm > e.idle_rpm)) {
    o.Fail(o.Field("max_rpm"), "must be above idle_rpm (" + std::to_string(e.idle_rpm) + ")");
  }
  o.Number("max_steering_deg", e.max_steering_deg, Rule::kPositive);
  if (e.max_steering_deg > 90.0) o.Fail(o.Field("max_steering_deg"), "must be at most 90");
  o.Number("steering_rate_degps", e.steering_rate_degps, Rule::kPositive);
  o.Curve("helix_efficiency", e.helix_efficiency, Rule::kNonNegative);
  o.Number("differential_ratio", e.differential_ratio, Rule::kPositive);
  o.Number("advance_ratio_coeff", e.advance_ratio_coeff, Rule::kNonNegative);
  o.Curve("steering_x", e.steering_x);
  o.Curve("steering_y", e.steering_y);
}

std::vector<FoilConfig> ParseFoils(const json& a, const std::string& source) {
  if (!a.is_array()) throw ConfigError(source, "foils", "must be an array of foils");
  std::vector<FoilConfig> out;
  for (size_t i = 0; i < a.size(); ++i) {
    const JsonObject o(a[i], "foils[" + std::to_string(i) + "]", source);
    o.AllowOnly({"name", "top_m", "span_m", "chord_m", "stall_deg", "steered", "drag_coeff"});
    FoilConfig f;
    f.name = "foil " + std::to_string(i);
    o.String("name", f.name, true);
    if (!o.Has("top_m")) o.Fail(o.Field("top_m"), "required");
    o.Vector3("top_m", f.top_m);
    o.Number("span_m", f.span_m, Rule::kPositive);
    o.Number("chord_m", f.chord_m, Rule::kPositive);
    o.Number("stall_deg", f.stall_deg, Rule::kPositive);
    if (f.stall_deg > 60.0) o.Fail(o.Field("stall_deg"), "must be at most 60");
    if (o.Has("steered")) {
      if (!o.Raw("steered").is_boolean()) o.Fail(o.Field("steered"), "must be true or false");
      f.steered = o.Raw("steered").get<bool>();
    }
    o.Number("drag_coeff", f.drag_coeff, Rule::kNonNegative);
    out.push_back(f);
  }
  return out;
}

void ParseHydro(const JsonObject& o, HydroConfig& h) {
  o.AllowOnly({"literal_drag", "skin_friction", "roughness_allowance", "trailing_face_factor",
               "pressure_recovery", "run_up", "propeller_ventilation_m"});
  o.Bool("literal_drag", h.literal_drag);
  o.Bool("skin_friction", h.skin_friction);
  o.Number("roughness_allowance", h.roughness_allowance, Rule::kNonNegative);
  if (h.roughness_allowance > 0.01) o.Fail(o.Field("roughness_allowance"), "must be at most 0.01");
  o.Number("trailing_face_factor", h.trailing_face_factor, Rule::kUnit);
  o.Number("pressure_recovery", h.pressure_recovery, Rule::kUnit);
  o.Bool("run_up", h.run_up);
  o.Number("propeller_ventilation_m", h.propeller_ventilation_m, Rule::kNonNegative);
  if (h.propeller_ventilation_m > 0.5) o.Fail(o.Field("propeller_ventilation_m"), "must be at most 0.5");
}

void ParsePropeller(const JsonObject& o, PropellerConfig& p) {
  o.AllowOnly({"mode", "diameter_m", "gear_ratio", "wake_fraction", "reverse_efficiency",
               "reverse_torque_factor", "thrust_scale", "kt", "kq"});
  p.mode = PropulsionMode(Enum(o, "mode", kModes, int(p.mode)));
  o.Number("diameter_m", p.diameter_m, Rule::kPositive);
  o.Number("gear_ratio", p.gear_ratio, Rule::kPositive);
  o.Number("wake_fraction", p.wake_fraction, Rule::kBelowOne);
  o.Number("reverse_efficiency", p.reverse_efficiency, Rule::kUnit);
  o.Number("reverse_torque_factor", p.reverse_torque_factor, Rule::kUnit);
  o.Number("thrust_scale", p.thrust_scale, Rule::kPositive);
  o.Curve("kt", p.kt);
  o.Curve("kq", p.kq);
}

json CurveJson(const PiecewiseLinear& c) {
  json a = json::array();
  for (const auto& [x, y] : c.points()) a.push_back({x, y});
  return a;
}

json VecJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

BoatConfig ParseBoatConfig(const json& j, const std::string& source) {
  BoatConfig c = DefaultBoatConfig();
  c.source = source;
  const JsonObject o(j, "", source);
  o.AllowOnly({"name", "hull", "point_masses", "engine", "propeller", "air_drag_coeff",
               "water_drag_coeff", "foils", "hydro", "radiation_damping_mps", "helix_point_m",
               "propeller_depth_m", "helm_point_m"});
  o.String("name", c.name);
  if (o.Has("hull")) ParseHull(o.Child("hull"), c.hull);
  if (o.Has("point_masses")) {
    c.point_masses = ParsePointMasses(o.Raw("point_masses"), "point_masses", source);
  }
  if (o.Has("engine")) ParseEngine(o.Child("engine"), c.engine);
  if (o.Has("propeller")) ParsePropeller(o.Child("propeller"), c.propeller);
  o.Vector3("air_drag_coeff", c.air_drag_coeff, Rule::kNonNegative);
  o.Vector3("water_drag_coeff", c.water_drag_coeff, Rule::kNonNegative);
  if (o.Has("foils")) c.foils = ParseFoils(o.Raw("foils"), source);
  if (o.Has("hydro")) ParseHydro(o.Child("hydro"), c.hydro);
  o.Number("radiation_damping_mps", c.radiation_damping_mps, Rule::kNonNegative);
  o.Vector3("helix_point_m", c.helix_point_m);
  o.Number("propeller_depth_m", c.propeller_depth_m, Rule::kNonNegative);
  o.Vector3("helm_point_m", c.helm_point_m);
  return c;
}

BoatConfig ParseBoatConfigText(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw ConfigError(source, "<json>", std::string("not valid JSON: ") + e.what());
  }
  return ParseBoatConfig(j, source);
}

BoatConfig LoadBoatConfig(const std::string& path) {
  // A client may name a boat file (SpawnBoat, a scenario): only a regular
  // file of at most kMaxBoatFileBytes, opened without blocking.
  std::string text;
  if (const std::string why = files::ReadBounded(path, kMaxBoatFileBytes, &text); !why.empty()) {
    throw ConfigError(path, "<file>", why);
  }
  BoatConfig c = ParseBoatConfigText(text, path);
  // A mesh is looked for beside the boat file: say so now, not at spawn time.
  if (c.hull.kind == HullKind::kMesh) {
    namespace fs = std::filesystem;
    fs::path mesh(c.hull.mesh.path);
    if (mesh.is_relative()) mesh = fs::path(path).parent_path() / mesh;
    std::error_code ec;
    if (!fs::is_regular_file(mesh, ec)) {
      throw ConfigError(path, "hull.mesh.path",
                        "no such file: " + mesh.lexically_normal().string() +
                            " (paths are relative to the boat file's folder)");
    }
  }
  return c;
}

json BoatConfigToJson(const BoatConfig& c) {
  const hull::RibDef& r = c.hull.rib;
  json hull = {
      {"kind", kHullKinds[int(c.hull.kind)]},
      {"cube_size_m", c.hull.cube_size_m},
      {"rib",
       {{"length_m", r.length_m}, {"beam_m", r.beam_m}, {"tube_diameter_m", r.tube_diameter_m},
        {"deadrise_deg", r.deadrise_deg}, {"hull_depth_m", r.hull_depth_m},
        {"sole_height_m", r.sole_height_m}, {"tube_height_m", r.tube_height_m},
        {"tube_aft_m", r.tube_aft_m}, {"bottom_thickness_m", r.bottom_thickness_m},
        {"rigid_density_kgpm3", r.rigid_density_kgpm3},
        {"inflatable_density_kgpm3", r.inflatable_density_kgpm3}}},
      {"box",
       {{"length_m", c.hull.box.length_m}, {"beam_m", c.hull.box.beam_m},
        {"height_m", c.hull.box.height_m}, {"density_kgpm3", c.hull.box.density_kgpm3}}},
  };
  hull["mesh"] = {{"path", c.hull.mesh.path}, {"scale", c.hull.mesh.scale},
                  {"density_kgpm3", c.hull.mesh.density_kgpm3}};
  json masses = json::array();
  for (const PointMass& p : c.point_masses) {
    masses.push_back({{"name", p.name}, {"mass_kg", p.mass_kg}, {"position_m", VecJson(p.position_m)}});
  }
  const EngineConfig& e = c.engine;
  const PropellerConfig& p = c.propeller;
  json foils = json::array();
  for (const FoilConfig& f : c.foils) {
    foils.push_back({{"name", f.name}, {"top_m", VecJson(f.top_m)}, {"span_m", f.span_m},
                     {"chord_m", f.chord_m}, {"stall_deg", f.stall_deg}, {"steered", f.steered},
                     {"drag_coeff", f.drag_coeff}});
  }
  return {
      {"name", c.name},
      {"hull", hull},
      {"point_masses", masses},
      {"engine",
       {{"torque_curve", CurveJson(e.torque_curve)}, {"k1_nm", e.k1_nm}, {"k2", e.k2},
        {"k3", e.k3}, {"inertia", e.inertia}, {"throttle_law", kThrottleLaws[int(e.throttle_law)]},
        {"throttle_progression", e.throttle_progression}, {"idle_air", e.idle_air},
        {"idle_rpm", e.idle_rpm}, {"max_rpm", e.max_rpm}, {"max_steering_deg", e.max_steering_deg},
        {"steering_rate_degps", e.steering_rate_degps},
        {"helix_efficiency", CurveJson(e.helix_efficiency)},
        {"differential_ratio", e.differential_ratio},
        {"advance_ratio_coeff", e.advance_ratio_coeff}, {"steering_x", CurveJson(e.steering_x)},
        {"steering_y", CurveJson(e.steering_y)}}},
      {"propeller",
       {{"mode", kModes[int(p.mode)]}, {"diameter_m", p.diameter_m}, {"gear_ratio", p.gear_ratio},
        {"wake_fraction", p.wake_fraction}, {"reverse_efficiency", p.reverse_efficiency},
        {"reverse_torque_factor", p.reverse_torque_factor},
        {"thrust_scale", p.thrust_scale}, {"kt", CurveJson(p.kt)}, {"kq", CurveJson(p.kq)}}},
      {"air_drag_coeff", VecJson(c.air_drag_coeff)},
      {"water_drag_coeff", VecJson(c.water_drag_coeff)},
      {"foils", foils},
      {"hydro",
       {{"literal_drag", c.hydro.literal_drag}, {"skin_friction", c.hydro.skin_friction},
        {"roughness_allowance", c.hydro.roughness_allowance},
        {"trailing_face_factor", c.hydro.trailing_face_factor},
        {"pressure_recovery", c.hydro.pressure_recovery}, {"run_up", c.hydro.run_up},
        {"propeller_ventilation_m", c.hydro.propeller_ventilation_m}}},
      {"radiation_damping_mps", c.radiation_damping_mps},
      {"helix_point_m", VecJson(c.helix_point_m)},
      {"propeller_depth_m", c.propeller_depth_m},
      {"helm_point_m", VecJson(c.helm_point_m)},
  };
}

}  // namespace cox::boat
