#include "motion/motion_config.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace cox::motion {

namespace {

using nlohmann::json;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
const char* const kTrans[3] = {"surge", "sway", "heave"};
const char* const kRot[3] = {"roll", "pitch", "yaw"};
const char* const kExcursionKeys[kNumAxes] = {"surge_m",  "sway_m",    "heave_m",
                                              "roll_deg", "pitch_deg", "yaw_deg"};

// Reads one JSON object, tracking its dotted path for error messages and
// rejecting keys it was not asked about (a typo must not silently fall back
// to a default).
class Reader {
 public:
  Reader(const json& j, std::string path, const std::string& file)
      : j_(j), path_(std::move(path)), file_(file) {
    if (!j_.is_object()) Fail("", "must be a JSON object");
  }

  void Number(const char* key, double& out, double to_internal = 1.0) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_number()) Fail(key, "must be a number");
    const double d = v->get<double>();
    if (!std::isfinite(d)) Fail(key, "must be finite");
    out = d * to_internal;
  }
  void Bool(const char* key, bool& out) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_boolean()) Fail(key, "must be true or false");
    out = v->get<bool>();
  }
  void String(const char* key, std::string& out) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_string()) Fail(key, "must be a string");
    out = v->get<std::string>();
  }
  template <typename Int>
  void Integer(const char* key, Int& out, long long lo, long long hi) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_number_integer()) Fail(key, "must be an integer");
    const long long n = v->get<long long>();
    if (n < lo || n > hi) {
      Fail(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    out = static_cast<Int>(n);
  }
  /// True when the key is present (read it with Child, Number, ...).
  bool Has(const char* key) { return Find(key) != nullptr; }
  Reader Child(const char* key) { return Reader(*Find(key), Join(key), file_); }

  /// Call last: any key not read is an error.
  void RejectUnknown() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!seen_.count(it.key())) Fail(it.key(), "unknown key");
    }
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& reason) const {
    throw ConfigError(file_, key.empty() ? path_ : Join(key), reason);
  }
  std::string Join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }

 private:
  const json* Find(const char* key) {
    seen_.insert(key);
    auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }

  const json& j_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> seen_;
};

// Runs a struct validator and turns its "FIELD: REASON" into a ConfigError under `r`'s path.
template <typename F>
void Validate(const Reader& r, F&& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    const auto colon = msg.find(": ");
    if (colon == std::string::npos) r.Fail("", msg);
    r.Fail(msg.substr(0, colon), msg.substr(colon + 2));
  }
}

void ReadHighPass(Reader r, HighPassParams& h) {
  r.Number("zeta", h.zeta);
  r.Number("wn_radps", h.wn_radps);
  r.Number("wb_radps", h.wb_radps);
  r.RejectUnknown();
}

void ReadWashout(Reader r, WashoutParams& w) {
  if (r.Has("scale")) {
    Reader s = r.Child("scale");
    for (int i = 0; i < 3; ++i) s.Number(kTrans[i], w.force_scale[i]);
    for (int i = 0; i < 3; ++i) s.Number(kRot[i], w.rate_scale[i]);
    s.RejectUnknown();
  }
  r.Number("specific_force_limit_mps2", w.force_limit_mps2);
  r.Number("angular_rate_limit_degps", w.rate_limit_radps, kDegToRad);
  r.Number("gravity_mps2", w.gravity_mps2);
  if (r.Has("translational_hp")) {
    Reader t = r.Child("translational_hp");
    for (int i = 0; i < 3; ++i) {
      if (t.Has(kTrans[i])) ReadHighPass(t.Child(kTrans[i]), w.translational_hp[i]);
    }
    t.RejectUnknown();
  }
  if (r.Has("tilt")) {
    Reader t = r.Child("tilt");
    t.Bool("enabled", w.tilt.enabled);
    t.Number("zeta", w.tilt.zeta);
    t.Number("wn_radps", w.tilt.wn_radps);
    t.Number("rate_limit_degps", w.tilt.rate_limit_radps, kDegToRad);
    t.Number("limit_deg", w.tilt.limit_rad, kDegToRad);
    t.RejectUnknown();
  }
  if (r.Has("rotational_hp")) {
    Reader t = r.Child("rotational_hp");
    for (int i = 0; i < 3; ++i) {
      if (t.Has(kRot[i])) ReadHighPass(t.Child(kRot[i]), w.rotational_hp[i]);
    }
    t.RejectUnknown();
  }
  r.RejectUnknown();
  Validate(r, [&] { ValidateWashoutParams(w); });
}

void ReadGeometry(Reader r, StewartGeometry& g) {
  r.Number("base_radius_m", g.base_radius_m);
  r.Number("platform_radius_m", g.platform_radius_m);
  r.Number("base_half_angle_deg", g.base_half_angle_rad, kDegToRad);
  r.Number("platform_half_angle_deg", g.platform_half_angle_rad, kDegToRad);
  r.Number("neutral_height_m", g.neutral_height_m);
  r.Number("min_length_m", g.min_length_m);
  r.Number("max_length_m", g.max_length_m);
  r.RejectUnknown();
  // Building the platform also checks that neutral fits the stroke.
  Validate(r, [&] { StewartPlatform check(g); });
}

void ReadLimits(Reader r, PlatformLimits& l) {
  if (r.Has("excursion")) {
    Reader e = r.Child("excursion");
    for (int i = 0; i < kNumAxes; ++i) {
      e.Number(kExcursionKeys[i], l.excursion[i], i < 3 ? 1.0 : kDegToRad);
    }
    e.RejectUnknown();
  }
  if (r.Has("velocity")) {
    Reader v = r.Child("velocity");
    v.Number("linear_mps", l.linear_velocity_mps);
    v.Number("angular_degps", l.angular_velocity_radps, kDegToRad);
    v.RejectUnknown();
  }
  if (r.Has("acceleration")) {
    Reader a = r.Child("acceleration");
    a.Number("linear_mps2", l.linear_acceleration_mps2);
    a.Number("angular_degps2", l.angular_acceleration_radps2, kDegToRad);
    a.RejectUnknown();
  }
  r.RejectUnknown();
  Validate(r, [&] { ValidatePlatformLimits(l); });
}

void ReadUdp(Reader r, UdpOutputConfig& u) {
  r.Bool("enabled", u.enabled);
  r.String("host", u.host);
  r.Integer("port", u.port, 1, 65535);
  r.Number("rate_hz", u.rate_hz);
  r.Integer("platform_id", u.platform_id, 0, 0xffffffffLL);
  r.RejectUnknown();
  if (u.host.empty()) r.Fail("host", "must not be empty");
  if (!(u.rate_hz > 0.0 && u.rate_hz <= 1000.0)) r.Fail("rate_hz", "must be in (0, 1000]");
}

MotionConfig ReadPlatform(Reader r) {
  MotionConfig c;
  r.String("name", c.name);
  r.String("boat", c.boat);
  if (r.Has("washout")) ReadWashout(r.Child("washout"), c.washout);
  if (r.Has("geometry")) ReadGeometry(r.Child("geometry"), c.geometry);
  if (r.Has("limits")) ReadLimits(r.Child("limits"), c.limits);
  if (r.Has("udp")) ReadUdp(r.Child("udp"), c.udp);
  r.RejectUnknown();
  return c;
}

// Radians to degrees for the file; a value within 1e-9 deg of a whole
// micro-degree is snapped to it so 30 deg prints as 30, not 29.999999999999996.
double Deg(double rad) {
  const double d = rad / kDegToRad, r = std::round(d * 1e6) / 1e6;
  return std::abs(d - r) < 1e-9 ? r : d;
}

json HighPassJson(const HighPassParams& h) {
  return {{"zeta", h.zeta}, {"wn_radps", h.wn_radps}, {"wb_radps", h.wb_radps}};
}

}  // namespace

std::vector<MotionConfig> ParseMotionConfigs(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e99999
    throw ConfigError(file, "(json)", e.what());
  }
  std::vector<MotionConfig> out;
  if (j.is_object() && j.contains("platforms")) {
    const json& list = j["platforms"];
    if (!list.is_array() || list.empty()) {
      throw ConfigError(file, "platforms", "must be a non-empty array");
    }
    if (j.size() != 1) {
      throw ConfigError(file, "(top level)", "no other key may sit beside \"platforms\"");
    }
    for (size_t i = 0; i < list.size(); ++i) {
      out.push_back(ReadPlatform(Reader(list[i], "platforms[" + std::to_string(i) + "]", file)));
    }
  } else {
    out.push_back(ReadPlatform(Reader(j, "", file)));
  }
  return out;
}

std::vector<MotionConfig> LoadMotionConfigs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "(file)", "cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseMotionConfigs(ss.str(), path);
}

MotionConfig LoadMotionConfig(const std::string& path) {
  std::vector<MotionConfig> all = LoadMotionConfigs(path);
  if (all.size() != 1) {
    throw ConfigError(path, "platforms",
                      "expected exactly one platform, found " + std::to_string(all.size()));
  }
  return all.front();
}

json ToJson(const MotionConfig& c) {
  const WashoutParams& w = c.washout;
  json scale, thp, rhp, exc;
  for (int i = 0; i < 3; ++i) {
    scale[kTrans[i]] = w.force_scale[i];
    scale[kRot[i]] = w.rate_scale[i];
    thp[kTrans[i]] = HighPassJson(w.translational_hp[i]);
    rhp[kRot[i]] = HighPassJson(w.rotational_hp[i]);
  }
  for (int i = 0; i < kNumAxes; ++i) {
    exc[kExcursionKeys[i]] = i < 3 ? c.limits.excursion[i] : Deg(c.limits.excursion[i]);
  }
  const StewartGeometry& g = c.geometry;
  return {
      {"name", c.name},
      {"boat", c.boat},
      {"washout",
       {{"scale", scale},
        {"specific_force_limit_mps2", w.force_limit_mps2},
        {"angular_rate_limit_degps", Deg(w.rate_limit_radps)},
        {"gravity_mps2", w.gravity_mps2},
        {"translational_hp", thp},
        {"tilt",
         {{"enabled", w.tilt.enabled},
          {"zeta", w.tilt.zeta},
          {"wn_radps", w.tilt.wn_radps},
          {"rate_limit_degps", Deg(w.tilt.rate_limit_radps)},
          {"limit_deg", Deg(w.tilt.limit_rad)}}},
        {"rotational_hp", rhp}}},
      {"geometry",
       {{"base_radius_m", g.base_radius_m},
        {"platform_radius_m", g.platform_radius_m},
        {"base_half_angle_deg", Deg(g.base_half_angle_rad)},
        {"platform_half_angle_deg", Deg(g.platform_half_angle_rad)},
        {"neutral_height_m", g.neutral_height_m},
        {"min_length_m", g.min_length_m},
        {"max_length_m", g.max_length_m}}},
      {"limits",
       {{"excursion", exc},
        {"velocity",
         {{"linear_mps", c.limits.linear_velocity_mps},
          {"angular_degps", Deg(c.limits.angular_velocity_radps)}}},
        {"acceleration",
         {{"linear_mps2", c.limits.linear_acceleration_mps2},
          {"angular_degps2", Deg(c.limits.angular_acceleration_radps2)}}}}},
      {"udp",
       {{"enabled", c.udp.enabled},
        {"host", c.udp.host},
        {"port", c.udp.port},
        {"rate_hz", c.udp.rate_hz},
        {"platform_id", c.udp.platform_id}}},
  };
}

}  // namespace cox::motion
