#pragma once
/// The one serialisable description of the sea. The same SeaParams (including
/// the seed) and the same time give the same surface on every machine: the
/// server streams only these parameters and clients regenerate the surface.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace cox::sea {

/// One explicit swell train (a single Gerstner wave).
struct SwellComponent {
  double height_m{1.0};        ///< crest-to-trough height H (amplitude = H/2), >= 0
  double period_s{8.0};        ///< wave period T, > 0; deep water: omega^2 = g k
  double from_deg{0.0};        ///< nautical direction the swell comes FROM (0 = from north)
  double steepness{0.5};       ///< Gerstner steepness Q in [0,1]; 0 = pure sinusoid
  double phase_rad{0.0};       ///< initial phase
};

enum class Spectrum { kPiersonMoskowitz, kJonswap };

/// A sea state: Hs and Tp (or a WMO code that sets them), discretised into
/// `components` Gerstner waves from a spectrum with directional spreading.
struct SeaStateDef {
  int wmo_code{-1};            ///< 0..9 sets hs_m/tp_s from the WMO table; -1 = use hs_m/tp_s
  double hs_m{1.0};            ///< significant wave height, >= 0
  double tp_s{6.0};            ///< peak period, > 0
  Spectrum spectrum{Spectrum::kJonswap};
  double gamma{3.3};           ///< JONSWAP peak enhancement (sigma 0.07 / 0.09)
  double from_deg{0.0};        ///< mean direction the waves come FROM
  double spreading_deg{30.0};  ///< directional spread (std-dev-like half width), 0 = long-crested
  int components{16};          ///< number of Gerstner components, 1..256
  uint64_t seed{1};            ///< random phases and directions
  double steepness{0.5};       ///< total Gerstner steepness budget in [0,1]
};

struct SeaParams {
  std::vector<SwellComponent> swell;    ///< explicit components (may be empty)
  std::optional<SeaStateDef> sea_state; ///< plus a spectral sea, if set
  double current_east_mps{0.0};         ///< uniform current, world x
  double current_north_mps{0.0};        ///< uniform current, world y
};

/// WMO sea-state code 0..9 -> significant height (the mid-band value of the
/// WMO table; 9 gives 14 m) and a peak period from the fully developed
/// Pierson-Moskowitz relation. Throws std::invalid_argument outside 0..9.
void WmoSeaState(int code, double* hs_m, double* tp_s);
/// WMO code band [lo, hi] in metres (9: [14, inf)).
void WmoBand(int code, double* lo_m, double* hi_m);

/// Checks every field against its documented range. Throws
/// std::invalid_argument("sea.FIELD: REASON (got VALUE)") for the first bad one.
void Validate(const SeaParams& p);

/// Spectrum name used in JSON: "pierson_moskowitz" or "jonswap".
const char* SpectrumName(Spectrum s);

/// JSON (de)serialisation. from_json throws std::invalid_argument naming the
/// field and reason for a missing/invalid value. Required: swell[i].height_m
/// and swell[i].period_s; in sea_state either wmo_code or hs_m (tp_s then
/// defaults to the Pierson-Moskowitz peak period). Everything else defaults to
/// the struct's value; unknown keys are rejected (they are usually typos).
/// from_json also runs Validate().
void to_json(nlohmann::json& j, const SeaParams& p);
void from_json(const nlohmann::json& j, SeaParams& p);

}  // namespace cox::sea
