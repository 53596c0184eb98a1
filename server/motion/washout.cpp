#include "motion/washout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "motion/saturation.h"

namespace cox::motion {

namespace {

const char* const kTransNames[3] = {"surge", "sway", "heave"};
const char* const kRotNames[3] = {"roll", "pitch", "yaw"};

void Require(bool ok, const std::string& field, const char* reason) {
  if (!ok) throw std::invalid_argument(field + ": " + reason);
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

void ValidateHighPass(const HighPassParams& h, const std::string& field, bool need_wb) {
  Require(Positive(h.zeta), field + ".zeta", "must be > 0");
  Require(Positive(h.wn_radps), field + ".wn_radps", "must be > 0");
  if (need_wb) {
    Require(Positive(h.wb_radps), field + ".wb_radps",
            "must be > 0 (the third order is what returns a sustained acceleration to neutral)");
  } else {
    Require(NonNegative(h.wb_radps), field + ".wb_radps", "must be >= 0");
  }
}

// Rate-limits `current` toward `target` by at most max_step; sets `limited`.
double RateLimit(double current, double target, double max_step, bool& limited) {
  const double d = target - current;
  if (d > max_step) {
    limited = true;
    return current + max_step;
  }
  if (d < -max_step) {
    limited = true;
    return current - max_step;
  }
  return target;
}

}  // namespace

void ValidateWashoutParams(const WashoutParams& p) {
  for (int i = 0; i < 3; ++i) {
    Require(std::isfinite(p.force_scale[i]) && p.force_scale[i] >= 0.0,
            std::string("scale.") + kTransNames[i], "must be >= 0");
    Require(std::isfinite(p.rate_scale[i]) && p.rate_scale[i] >= 0.0,
            std::string("scale.") + kRotNames[i], "must be >= 0");
    ValidateHighPass(p.translational_hp[i], std::string("translational_hp.") + kTransNames[i],
                     true);
    ValidateHighPass(p.rotational_hp[i], std::string("rotational_hp.") + kRotNames[i], false);
  }
  Require(Positive(p.force_limit_mps2), "specific_force_limit_mps2", "must be > 0");
  Require(Positive(p.rate_limit_radps), "angular_rate_limit_degps", "must be > 0");
  Require(Positive(p.tilt.zeta), "tilt.zeta", "must be > 0");
  Require(Positive(p.tilt.wn_radps), "tilt.wn_radps", "must be > 0");
  Require(Positive(p.tilt.rate_limit_radps), "tilt.rate_limit_degps", "must be > 0");
  Require(Positive(p.tilt.limit_rad) && p.tilt.limit_rad < 1.5, "tilt.limit_deg",
          "must be in (0, 85] deg");
  Require(Positive(p.gravity_mps2), "gravity_mps2", "must be > 0");
}

Washout::Washout(const WashoutParams& params) : params_(params) { ValidateWashoutParams(params_); }

void Washout::Discretise(double dt_s) {
  for (int i = 0; i < 3; ++i) {
    const HighPassParams& t = params_.translational_hp[i];
    translation_[i] =
        DiscreteFilter(TranslationalWashoutSpec(t.zeta, t.wn_radps, t.wb_radps), dt_s);
    const HighPassParams& r = params_.rotational_hp[i];
    rotation_[i] = DiscreteFilter(RotationalWashoutSpec(r.zeta, r.wn_radps, r.wb_radps), dt_s);
  }
  for (auto& lp : tilt_) {
    lp = DiscreteFilter(LowPass2Spec(params_.tilt.zeta, params_.tilt.wn_radps), dt_s);
  }
  dt_s_ = dt_s;
}

WashoutOutput Washout::Step(const WashoutInput& in, double dt_s, WashoutState& state) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("washout dt must be > 0");
  // Why exact equality: the loop runs at a fixed dt; any change re-derives the
  // exact discretisation (a 4x4 exponential per filter, a few microseconds).
  if (dt_s != dt_s_) Discretise(dt_s);
  WashoutOutput out;
  const double g = params_.gravity_mps2;
  const Eigen::Vector3d g_up(0.0, 0.0, g);

  // Reject non-finite input: the rest input lets every channel wash out.
  Eigen::Vector3d f = in.specific_force_mps2;
  Eigen::Vector3d w = in.angular_velocity_radps;
  if (!f.allFinite() || !w.allFinite()) {
    out.flags |= kFlagInputInvalid;
    f = g_up;
    w.setZero();
  }

  // Scaling and limiting of the departure from rest (a 50 g spike becomes 0.5 g).
  Eigen::Vector3d f_dev = f - g_up;
  for (int i = 0; i < 3; ++i) {
    const double lim = params_.force_limit_mps2;
    const double v = params_.force_scale[i] * f_dev[i];
    f_dev[i] = std::clamp(v, -lim, lim);
    if (f_dev[i] != v) out.flags |= kFlagInputClipped;
    const double rl = params_.rate_limit_radps;
    const double r = params_.rate_scale[i] * w[i];
    w[i] = std::clamp(r, -rl, rl);
    if (w[i] != r) out.flags |= kFlagInputClipped;
  }
  const Eigen::Vector3d f_s = g_up + f_dev;

  // Translational channel on the platform's inertial acceleration demand
  // a = R(beta) f_s + g_vec (Reid & Nahon), third-order high-pass, double integration.
  const PlatformPose prev = state.pose;
  const Eigen::Matrix3d r_prev = AttitudeRotation(prev);
  const Eigen::Vector3d a_demand = r_prev * f_s - g_up;
  Eigen::Vector3d pos;
  for (int i = 0; i < 3; ++i) {
    pos[i] = translation_[i].Step(state.translation[i], a_demand[i]);
    out.velocity_mps[i] = translation_[i].Derivative(state.translation[i], 2, a_demand[i]);
    out.acceleration_mps2[i] = translation_[i].Derivative(state.translation[i], 3, a_demand[i]);
  }

  // Tilt coordination: low-passed sustained body force -> gravity-vector tilt.
  // f_x = g sin(pitch) (bow up pushes back into the seat), f_y = g sin(roll).
  if (params_.tilt.enabled) {
    const double fx_lp = tilt_[0].Step(state.tilt_lp[0], f_s.x());
    const double fy_lp = tilt_[1].Step(state.tilt_lp[1], f_s.y());
    const double lim = params_.tilt.limit_rad;
    double pitch_target = std::asin(std::clamp(fx_lp / g, -1.0, 1.0));
    double roll_target = std::asin(std::clamp(fy_lp / g, -1.0, 1.0));
    if (std::abs(pitch_target) > lim || std::abs(roll_target) > lim) out.flags |= kFlagTiltLimit;
    pitch_target = std::clamp(pitch_target, -lim, lim);
    roll_target = std::clamp(roll_target, -lim, lim);
    const double max_step = params_.tilt.rate_limit_radps * dt_s;
    bool rate_limited = false;
    state.tilt_pitch_rad = RateLimit(state.tilt_pitch_rad, pitch_target, max_step, rate_limited);
    state.tilt_roll_rad = RateLimit(state.tilt_roll_rad, roll_target, max_step, rate_limited);
    if (rate_limited) out.flags |= kFlagTiltRate;
  }

  // Rotational channel: body rates -> attitude rates at the platform attitude,
  // second-order high-pass, integration to angles.
  const Eigen::Vector3d rates = AttitudeRates(w, prev.roll_rad, prev.pitch_rad);
  Eigen::Vector3d ang;
  for (int i = 0; i < 3; ++i) ang[i] = rotation_[i].Step(state.rotation[i], rates[i]);

  out.pose = PlatformPose{
      pos.x(), pos.y(), pos.z(), state.tilt_roll_rad + ang.x(), state.tilt_pitch_rad + ang.y(),
      ang.z()};
  out.tilt_roll_rad = state.tilt_roll_rad;
  out.tilt_pitch_rad = state.tilt_pitch_rad;

  // Never carry a non-finite state forward (cannot happen with finite, clipped
  // input and stable filters; this is the internal-invariant backstop).
  if (!IsFinite(out.pose) || !out.acceleration_mps2.allFinite()) {
    state = WashoutState{};
    const uint32_t flags = out.flags | kFlagWashoutReset;
    out = WashoutOutput{};
    out.flags = flags;
  }
  // Felt specific force on the platform: its acceleration minus gravity, in its frame.
  out.felt_specific_force_mps2 =
      AttitudeRotation(out.pose).transpose() * (out.acceleration_mps2 + g_up);
  state.pose = out.pose;
  ++state.steps;
  return out;
}

}  // namespace cox::motion
