// Sea parameters: the WMO sea-state table, range checks and JSON.

#include "sea/sea_params.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "math/units.h"

// Bit-identical seas on every machine: never fuse a*b+c into an FMA (GCC
// contracts by default when the target has FMA, e.g. -march=native).
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace cox::sea {
namespace {

// WMO sea-state code table (WMO code 3700), metres. The SPEC bands; 9 is open-ended.
constexpr double kWmoLo[10] = {0.0, 0.0, 0.1, 0.5, 1.25, 2.5, 4.0, 6.0, 9.0, 14.0};
constexpr double kWmoHi[10] = {0.0, 0.1, 0.5, 1.25, 2.5,
                               4.0, 6.0, 9.0, 14.0, std::numeric_limits<double>::infinity()};

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

[[noreturn]] void Fail(const std::string& field, const std::string& reason) {
  throw std::invalid_argument("sea." + field + ": " + reason);
}

// One range check: lo <= v <= hi (NaN fails every comparison, so it is caught too).
void Check(const std::string& field, double v, double lo, double hi, const char* what) {
  if (!(v >= lo && v <= hi)) Fail(field, std::string("must be ") + what + " (got " + Num(v) + ")");
}

// Largest |value| we accept for angles and phases: keeps sin/cos well conditioned.
constexpr double kMaxAngle = 1e6;

}  // namespace

void WmoBand(int code, double* lo_m, double* hi_m) {
  if (code < 0 || code > 9) {
    throw std::invalid_argument("sea.wmo_code: must be 0..9 (got " + std::to_string(code) + ")");
  }
  *lo_m = kWmoLo[code];
  *hi_m = kWmoHi[code];
}

void WmoSeaState(int code, double* hs_m, double* tp_s) {
  double lo = 0, hi = 0;
  WmoBand(code, &lo, &hi);
  // Mid-band height; code 9 is open-ended, so its lower bound (14 m).
  *hs_m = std::isfinite(hi) ? 0.5 * (lo + hi) : lo;
  // Fully developed Pierson-Moskowitz sea: Hs = 0.21 U^2/g and omega_p = 0.877 g/U
  // (Pierson & Moskowitz 1964) give Tp = 2 pi/0.877 * sqrt(Hs/(0.21 g)) ~= 4.99 sqrt(Hs).
  *tp_s = 2.0 * kPi / 0.877 * std::sqrt(*hs_m / (0.21 * kGravity_mps2));
}

const char* SpectrumName(Spectrum s) {
  return s == Spectrum::kPiersonMoskowitz ? "pierson_moskowitz" : "jonswap";
}

void Validate(const SeaParams& p) {
  // Explicit swell trains.
  for (size_t i = 0; i < p.swell.size(); ++i) {
    const SwellComponent& s = p.swell[i];
    const std::string f = "swell[" + std::to_string(i) + "].";
    Check(f + "height_m", s.height_m, 0.0, 50.0, "in [0, 50] m");
    Check(f + "period_s", s.period_s, 0.1, 60.0, "in [0.1, 60] s");
    Check(f + "from_deg", s.from_deg, -kMaxAngle, kMaxAngle, "finite");
    Check(f + "steepness", s.steepness, 0.0, 1.0, "in [0, 1]");
    Check(f + "phase_rad", s.phase_rad, -kMaxAngle, kMaxAngle, "finite");
  }
  // The spectral sea state.
  if (p.sea_state) {
    const SeaStateDef& d = *p.sea_state;
    if (d.wmo_code < -1 || d.wmo_code > 9) {
      Fail("sea_state.wmo_code",
           "must be 0..9, or -1 to use hs_m/tp_s (got " + std::to_string(d.wmo_code) + ")");
    }
    if (d.wmo_code == -1) {
      Check("sea_state.hs_m", d.hs_m, 0.0, 30.0, "in [0, 30] m");
      Check("sea_state.tp_s", d.tp_s, 0.5, 30.0, "in [0.5, 30] s");
    }
    if (d.spectrum != Spectrum::kPiersonMoskowitz && d.spectrum != Spectrum::kJonswap) {
      Fail("sea_state.spectrum", "unknown spectrum");
    }
    Check("sea_state.gamma", d.gamma, 1.0, 10.0, "in [1, 10]");
    Check("sea_state.from_deg", d.from_deg, -kMaxAngle, kMaxAngle, "finite");
    Check("sea_state.spreading_deg", d.spreading_deg, 0.0, 90.0, "in [0, 90] deg");
    if (d.components < 1 || d.components > 256) {
      Fail("sea_state.components", "must be 1..256 (got " + std::to_string(d.components) + ")");
    }
    Check("sea_state.steepness", d.steepness, 0.0, 1.0, "in [0, 1]");
  }
  // A current faster than 10 m/s (~19 kn) is a typo, not a tidal race.
  Check("current_east_mps", p.current_east_mps, -10.0, 10.0, "in [-10, 10] m/s");
  Check("current_north_mps", p.current_north_mps, -10.0, 10.0, "in [-10, 10] m/s");
}

// ---------------------------------------------------------------------------
// JSON

namespace {

using nlohmann::json;

// Rejects keys that are not in `known`: a misspelt field must not silently default.
void OnlyKeys(const json& j, const std::string& where, std::initializer_list<const char*> known) {
  if (!j.is_object()) Fail(where.empty() ? "(root)" : where, "must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) Fail(where + (where.empty() ? "" : ".") + it.key(), "unknown field");
  }
}

// Reads an optional number; `required` makes a missing key an error.
void GetNumber(const json& j, const std::string& where, const char* key, double* out,
               bool required = false) {
  const std::string field = where.empty() ? std::string(key) : where + "." + key;
  auto it = j.find(key);
  if (it == j.end()) {
    if (required) Fail(field, "missing");
    return;
  }
  if (!it->is_number()) Fail(field, "must be a number");
  *out = it->get<double>();
  if (!std::isfinite(*out)) Fail(field, "must be finite");
}

// Reads an optional integer in [lo, hi].
void GetInt(const json& j, const std::string& where, const char* key, int* out, int lo, int hi) {
  const std::string field = where + "." + key;
  auto it = j.find(key);
  if (it == j.end()) return;
  if (!it->is_number_integer()) Fail(field, "must be an integer");
  if (it->is_number_unsigned() ? it->get<uint64_t>() > static_cast<uint64_t>(hi)
                               : (it->get<int64_t>() < lo || it->get<int64_t>() > hi)) {
    Fail(field,
         "must be " + std::to_string(lo) + ".." + std::to_string(hi) + " (got " + it->dump() + ")");
  }
  *out = static_cast<int>(it->get<int64_t>());
}

}  // namespace

void to_json(nlohmann::json& j, const SeaParams& p) {
  j = json::object();
  // Explicit swell.
  json swell = json::array();
  for (const SwellComponent& s : p.swell) {
    swell.push_back({{"height_m", s.height_m},
                     {"period_s", s.period_s},
                     {"from_deg", s.from_deg},
                     {"steepness", s.steepness},
                     {"phase_rad", s.phase_rad}});
  }
  j["swell"] = std::move(swell);
  // Spectral sea state.
  if (p.sea_state) {
    const SeaStateDef& d = *p.sea_state;
    j["sea_state"] = {{"wmo_code", d.wmo_code},
                      {"hs_m", d.hs_m},
                      {"tp_s", d.tp_s},
                      {"spectrum", SpectrumName(d.spectrum)},
                      {"gamma", d.gamma},
                      {"from_deg", d.from_deg},
                      {"spreading_deg", d.spreading_deg},
                      {"components", d.components},
                      {"seed", d.seed},
                      {"steepness", d.steepness}};
  }
  j["current_east_mps"] = p.current_east_mps;
  j["current_north_mps"] = p.current_north_mps;
}

void from_json(const nlohmann::json& j, SeaParams& p) {
  SeaParams out;
  OnlyKeys(j, "", {"swell", "sea_state", "current_east_mps", "current_north_mps"});
  // Explicit swell: height and period are required, the rest defaults.
  if (auto it = j.find("swell"); it != j.end()) {
    if (!it->is_array()) Fail("swell", "must be an array");
    if (it->size() > 64)
      Fail("swell", "at most 64 components (got " + std::to_string(it->size()) + ")");
    for (size_t i = 0; i < it->size(); ++i) {
      const json& c = (*it)[i];
      const std::string w = "swell[" + std::to_string(i) + "]";
      OnlyKeys(c, w, {"height_m", "period_s", "from_deg", "steepness", "phase_rad"});
      SwellComponent s;
      GetNumber(c, w, "height_m", &s.height_m, true);
      GetNumber(c, w, "period_s", &s.period_s, true);
      GetNumber(c, w, "from_deg", &s.from_deg);
      GetNumber(c, w, "steepness", &s.steepness);
      GetNumber(c, w, "phase_rad", &s.phase_rad);
      out.swell.push_back(s);
    }
  }
  // Sea state: a WMO code, or Hs (with Tp defaulting to the PM peak period).
  if (auto it = j.find("sea_state"); it != j.end() && !it->is_null()) {
    const json& c = *it;
    const std::string w = "sea_state";
    OnlyKeys(c, w,
             {"wmo_code", "hs_m", "tp_s", "spectrum", "gamma", "from_deg", "spreading_deg",
              "components", "seed", "steepness"});
    SeaStateDef d;
    if (!c.contains("wmo_code") && !c.contains("hs_m")) Fail(w, "needs wmo_code or hs_m");
    GetInt(c, w, "wmo_code", &d.wmo_code, -1, 9);
    GetNumber(c, w, "hs_m", &d.hs_m);
    if (c.contains("hs_m") && !c.contains("tp_s") && d.hs_m > 0) {
      d.tp_s = 2.0 * kPi / 0.877 * std::sqrt(d.hs_m / (0.21 * kGravity_mps2));
    }
    GetNumber(c, w, "tp_s", &d.tp_s);
    if (auto s = c.find("spectrum"); s != c.end()) {
      if (!s->is_string()) Fail(w + ".spectrum", "must be a string");
      const std::string name = s->get<std::string>();
      if (name == "pierson_moskowitz") {
        d.spectrum = Spectrum::kPiersonMoskowitz;
      } else if (name == "jonswap") {
        d.spectrum = Spectrum::kJonswap;
      } else {
        Fail(w + ".spectrum",
             "unknown spectrum '" + name + "' (expected pierson_moskowitz or jonswap)");
      }
    }
    GetNumber(c, w, "gamma", &d.gamma);
    GetNumber(c, w, "from_deg", &d.from_deg);
    GetNumber(c, w, "spreading_deg", &d.spreading_deg);
    GetInt(c, w, "components", &d.components, 1, 256);
    if (auto s = c.find("seed"); s != c.end()) {
      if (!s->is_number_integer() || (!s->is_number_unsigned() && s->get<int64_t>() < 0)) {
        Fail(w + ".seed", "must be a non-negative integer");
      }
      d.seed = s->get<uint64_t>();
    }
    GetNumber(c, w, "steepness", &d.steepness);
    out.sea_state = d;
  }
  // Current.
  GetNumber(j, "", "current_east_mps", &out.current_east_mps);
  GetNumber(j, "", "current_north_mps", &out.current_north_mps);
  Validate(out);
  p = std::move(out);
}

}  // namespace cox::sea
