#include "wire/sea_convert.h"

namespace cox::wire {

void ToWire(const sea::SwellComponent& in, SwellComponent* out) {
  out->set_height_m(in.height_m);
  out->set_period_s(in.period_s);
  out->set_from_deg(in.from_deg);
  out->set_steepness(in.steepness);
  out->set_phase_rad(in.phase_rad);
}

sea::SwellComponent FromWire(const SwellComponent& in) {
  sea::SwellComponent c;
  c.height_m = in.height_m();
  c.period_s = in.period_s();
  c.from_deg = in.from_deg();
  c.steepness = in.steepness();
  c.phase_rad = in.phase_rad();
  return c;
}

void ToWire(const sea::SeaStateDef& in, SeaState* out) {
  out->set_wmo_code(in.wmo_code);
  out->set_hs_m(in.hs_m);
  out->set_tp_s(in.tp_s);
  out->set_spectrum(in.spectrum == sea::Spectrum::kJonswap ? SPECTRUM_JONSWAP
                                                           : SPECTRUM_PIERSON_MOSKOWITZ);
  out->set_gamma(in.gamma);
  out->set_from_deg(in.from_deg);
  out->set_spreading_deg(in.spreading_deg);
  out->set_components(in.components);
  out->set_seed(in.seed);
  out->set_steepness(in.steepness);
}

sea::SeaStateDef FromWire(const SeaState& in) {
  sea::SeaStateDef s;
  s.wmo_code = in.wmo_code();
  s.hs_m = in.hs_m();
  s.tp_s = in.tp_s();
  s.spectrum = in.spectrum() == SPECTRUM_PIERSON_MOSKOWITZ ? sea::Spectrum::kPiersonMoskowitz
                                                            : sea::Spectrum::kJonswap;
  s.gamma = in.gamma();
  s.from_deg = in.from_deg();
  s.spreading_deg = in.spreading_deg();
  s.components = in.components();
  s.seed = in.seed();
  s.steepness = in.steepness();
  return s;
}

void ToWire(const sea::SeaParams& in, SeaParams* out) {
  out->Clear();
  for (const auto& c : in.swell) ToWire(c, out->add_swell());
  if (in.sea_state) ToWire(*in.sea_state, out->mutable_sea_state());
  out->set_current_east_mps(in.current_east_mps);
  out->set_current_north_mps(in.current_north_mps);
}

sea::SeaParams FromWire(const SeaParams& in) {
  sea::SeaParams p;
  for (const auto& c : in.swell()) p.swell.push_back(FromWire(c));
  // Message presence (not field values) says whether a spectral sea is set.
  if (in.has_sea_state()) p.sea_state = FromWire(in.sea_state());
  p.current_east_mps = in.current_east_mps();
  p.current_north_mps = in.current_north_mps();
  return p;
}

}  // namespace cox::wire
