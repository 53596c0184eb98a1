#include "physics/hull_forces.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "math/units.h"
#include "physics/exp_neg.h"
#include "physics/submerged_fraction.h"

namespace cox::physics {
namespace {

// Kinematic viscosity of sea water at 15 C (ITTC 2011 fresh/sea water tables).
constexpr double kWaterViscosity_m2ps = 1.19e-6;

// min/max, not branches: the cube loop's clamps go either way from cube to cube.
inline double Clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

// Per-boat constants the cube loop reads, in the body frame.
struct Frame {
  Eigen::Matrix3d R, Rt;
  Eigen::Vector3d v_b, w_b, wind_b, up_b;
};

Frame MakeFrame(const HullKinematics& kin, const Eigen::Vector3d& wind) {
  Frame f;
  f.R = kin.rotation;
  f.Rt = kin.rotation.transpose();
  f.v_b = f.Rt * kin.velocity_mps;
  f.w_b = f.Rt * kin.angular_velocity_radps;
  f.wind_b = f.Rt * wind;
  f.up_b = f.Rt.col(2);
  return f;
}

// Face bit of the face whose outward normal is +axis (sign > 0) or -axis.
inline uint8_t FaceBit(int axis, bool positive) {
  return static_cast<uint8_t>(1u << (2 * axis + (positive ? 0 : 1)));
}

// Water drag on one wet cube, body frame (SPEC §1: normal-pressure laws).
// Pressure acts along the cube's smoothed surface normal n on its facet area:
// near-vertical facets (sides, bow, transom) take the quadratic law (u.n)^2,
// near-horizontal ones (the bottom) |u|(u.n), the law that planes; a facet's
// weights between the two are n_z^2 and 1 - n_z^2, and so is its coefficient
// blend of the per-axis C (Table 2). A facet moving into the water takes the
// full law, a horizontal one moving out a fraction of it (so heave settles).
inline Eigen::Vector3d WaterDrag(const BoatModel& m, const HotCube& hc, const Eigen::Vector3d& u,
                                 double f, double wet, double area, double depth, double cf) {
  const double speed = u.norm();
  if (m.hydro.literal_drag) {
    // Seed 000 eq. 5-6 as printed: every wet exposed face drags along -u.
    const auto& c = m.config.water_drag_coeff;
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const int faces = ((hc.exposed & FaceBit(a, true)) ? 1 : 0) + ((hc.exposed & FaceBit(a, false)) ? 1 : 0);
      sum += c[a] * faces;
    }
    return -0.5 * m.hydro.water_density_kgpm3 * area * f * sum * speed * u;
  }
  if (hc.facet_q <= 0.0f) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d n(hc.nx, hc.ny, hc.nz);
  const double un = u.dot(n);
  const double hz = hc.hz;  // 1 for a horizontal facet, 0 for a vertical one
  const double law = (hz * speed + (1.0 - hz) * std::fabs(un)) * un;
  Eigen::Vector3d out;
  if (un > 0.0) {
    // Leading facet: the full law, pressure into the hull.
    out = -(hc.facet_q * wet * law) * n;
  } else {
    // Trailing facet. A near-horizontal one moving out of the water pulls with
    // a fraction of the law (so heave settles). A near-vertical one (the
    // transom, the aft run) recovers pressure while the water closes in
    // behind it, as round a streamlined body in slow flow, and runs dry -
    // ventilated, no pressure, no suction - once the speed passes 2.5 times
    // the wave speed of its depth sqrt(g d), the transom-clearing Froude
    // number of planing hulls.
    // (1 - (Fn / 2.5)^2, in Fn^2 = u^2 / (g d): no square root in the hot loop.)
    const double fn2 = speed * speed / (kGravity_mps2 * std::max(depth, 0.02));
    const double recover =
        (1.0 - hz) > 0.0 ? m.hydro.pressure_recovery * std::clamp(1.0 - fn2 / 6.25, 0.0, 1.0) : 0.0;
    out = -(hc.facet_q * wet * (m.hydro.trailing_face_factor * hz * law +
                                recover * (1.0 - hz) * un * un)) * n;
  }
  if (cf > 0.0) {
    // Skin friction along the wetted facet, against the tangential flow.
    const Eigen::Vector3d ut = u - un * n;
    out -= (0.5 * m.hydro.water_density_kgpm3 * hc.facet_area * wet * cf * ut.norm()) * ut;
  }
  return out;
}

// Air drag on the dry part of one cube, body frame: quadratic per face normal
// (eq. 4), with the dry areas split at the water line. `wind` may have had
// components zeroed by shadowing.
inline Eigen::Vector3d AirDrag(const BoatModel& m, const Eigen::Vector3d& u, uint8_t exposed,
                               double f, double area) {
  const auto& c = m.config.air_drag_coeff;
  const double q = 0.5 * m.hydro.air_density_kgpm3 * area;
  // Face bits as 0/1 factors (no branches: which face leads changes from
  // cube to cube).
  auto bit = [exposed](int axis, bool positive) {
    return static_cast<double>((exposed >> (2 * axis + (positive ? 0 : 1))) & 1u);
  };
  Eigen::Vector3d out;
  for (int a = 0; a < 2; ++a) {
    const double w = bit(a, u[a] > 0.0) * (1.0 - f);
    out[a] = -q * c[a] * w * u[a] * std::fabs(u[a]);
  }
  const bool up = u[2] > 0.0;
  const double dry = bit(2, up) * (1.0 - Clamp01(up ? 4.0 * f - 3.0 : 4.0 * f));
  out[2] = -q * c[2] * dry * u[2] * std::fabs(u[2]);
  return out;
}

// The sea as the cube loop reads it, from the boat's patch (the world's) or
// straight from the waves (the benchmark's comparison). Surface() gives the
// height and slope at (x, y) and a token for Velocity(), the surface particle
// velocity there (world, incl. the current), asked for only where the water
// can reach the hull; MaxSpeed() bounds every Velocity().
struct PatchSea {
  const sea::SeaPatch& patch;
  using Token = sea::SeaPatch::Cell;
  void Surface(double x, double y, double* h, double* sx, double* sy, Token* t) const {
    patch.Surface(x, y, h, sx, sy, t);
  }
  Eigen::Vector3d Velocity(const Token& t) const { return patch.Velocity(t); }
  double MaxSpeed() const { return patch.MaxSpeed(); }
  double DecayWavenumber() const { return patch.DecayWavenumber(); }
};

struct DirectSea {
  const sea::Sea& sea;
  double t;
  Eigen::Vector3d mean_flow;
  using Token = Eigen::Vector3d;  // the velocity, sampled with the height
  void Surface(double x, double y, double* h, double* sx, double* sy, Token* v) const {
    sea.SurfaceSample(x, y, t, h, v);
    *v -= mean_flow;
    // Slope by central differences over 5 cm (the patch's bilinear slope is
    // over its own cell; both resolve the waves that matter).
    constexpr double kD = 0.025;
    *sx = (sea.Height(x + kD, y, t) - sea.Height(x - kD, y, t)) / (2 * kD);
    *sy = (sea.Height(x, y + kD, t) - sea.Height(x, y - kD, t)) / (2 * kD);
  }
  Eigen::Vector3d Velocity(const Token& v) const { return v; }
  double MaxSpeed() const { return std::numeric_limits<double>::infinity(); }
  double DecayWavenumber() const { return sea.PeakWavenumber(); }
};

// The cube loop, shared by the patch and the direct implementations.
template <class SeaView>
void Accumulate(const BoatModel& m, const HullKinematics& kin, const Eigen::Vector3d& wind,
                const Eigen::Vector3d& current, const uint8_t* shadow, const SeaView& sea,
                HullForces* out) {
  const Frame fr = MakeFrame(kin, wind);
  const double s = m.cube_size_m;
  const double area = s * s;
  const double inv_s = 1.0 / s;
  const double rho_g_vol = m.hydro.water_density_kgpm3 * kGravity_mps2 * s * s * s;
  const Eigen::Vector3d r0 = fr.R.row(0), r1 = fr.R.row(1), r2 = fr.R.row(2);

  // ITTC-57 friction line on the hull's length at the boat's speed through the
  // water (one value per step: Re varies little over the hull).
  double cf = 0.0;
  if (m.hydro.skin_friction) {
    const double re = fr.v_b.norm() * m.length_m / kWaterViscosity_m2ps;
    if (re > 1e5) cf = 0.075 / std::pow(std::log10(re) - 2.0, 2) + m.hydro.roughness_allowance;
  }
  Eigen::Vector3d f_water(0, 0, 0), f_air(0, 0, 0), torque(0, 0, 0);
  double buoy = 0.0, deepest = -1e300;
  // Buoyancy and its torque are summed in the world frame, where the force's
  // direction (-dh/dx, -dh/dy, 1) is known without a rotation per cube; its
  // arm is the centroid's offset from the CoM, R p less half the dry height.
  Eigen::Vector3d buoy_w(0, 0, 0), buoy_torque_w(0, 0, 0);
  const Eigen::Vector3d current_b = fr.Rt * current;
  const double half_s = 0.5 * s;
  const double decay_k = sea.DecayWavenumber();
  const bool run_up_law = m.hydro.run_up && !m.hydro.literal_drag;
  auto add_buoyancy = [&](double f, double ax, double ay, double az, double sx, double sy) {
    const double fb = rho_g_vol * f;
    const double gx = -sx * fb, gy = -sy * fb;
    az -= half_s * (1.0 - f);
    buoy += fb;
    buoy_w += Eigen::Vector3d(gx, gy, fb);
    buoy_torque_w += Eigen::Vector3d(ay * fb - az * gy, az * gx - ax * fb, ax * gy - ay * gx);
  };
  int wet = 0, shadowed = 0;
  for (int i = 0; i < m.cube_count; ++i) {
    const HotCube& hc = m.hot[i];
    const Eigen::Vector3d p(hc.px, hc.py, hc.pz);
    // World position of the cube centre and the surface there.
    const double ax = r0.dot(p), ay = r1.dot(p), az = r2.dot(p);  // R p
    const double wx = kin.com_m.x() + ax;
    const double wy = kin.com_m.y() + ay;
    const double wz = kin.com_m.z() + az;
    double h = 0.0, sx = 0.0, sy = 0.0;
    typename SeaView::Token where;
    sea.Surface(wx, wy, &h, &sx, &sy, &where);
    // Buoyancy acts against the pressure gradient, normal to the local surface
    // (Froude-Krylov: rho g (-dh/dx, -dh/dy, 1) per unit volume): on a wave's
    // slope it pushes the hull along with the water it displaces.
    // Submerged fraction from the water line through the cube (eq. 2's V).
    const double f = SubmergedFraction(h - wz, inv_s);
    deepest = std::max(deepest, h - wz);
    if (hc.exposed == 0) {
      // Interior cube: no face meets air or water, buoyancy only.
      if (f > 0.0) {
        ++wet;
        add_buoyancy(f, ax, ay, az, sx, sy);
      }
      continue;
    }
    const Eigen::Vector3d vc = fr.v_b + fr.w_b.cross(p);
    const Eigen::Vector3d n(hc.nx, hc.ny, hc.nz);
    const double nzw = fr.up_b.x() * hc.nx + fr.up_b.y() * hc.ny + fr.up_b.z() * hc.nz;
    const double zf = wz + fr.up_b.x() * hc.ox + fr.up_b.y() * hc.oy + fr.up_b.z() * hc.oz;
    const double bluff = Clamp01(1.0 - 5.0 * hc.nx);
    // Can the water reach this cube? Only if it is in the water or its facet
    // could wet under the largest run-up (below) any sea velocity here could
    // give: (u.n)+ <= (v_cube.n)+ + max|v_sea|, and the facet's half-span is
    // at most s/2. A cube out of reach gets no water force, exactly as the
    // full test would find; it skips the sea velocity, the wetting and the law.
    bool reach = f > 0.0;
    if (!reach && hc.facet_q > 0.0f) {
      const double un_max = std::max(0.0, vc.dot(n)) + sea.MaxSpeed();
      const double run_max =
          run_up_law ? bluff * (1.0 - nzw * nzw) * un_max * un_max * (0.5 / kGravity_mps2) : 0.0;
      reach = !(h + run_max - zf + half_s < -1e-9);
    }
    Eigen::Vector3d fc(0, 0, 0);
    if (reach) {
      // Surface particle velocity, body axes.
      const Eigen::Vector3d vs_surface_b = fr.Rt * sea.Velocity(where);
      // Wetted share of the facet from where the facet itself lies, not the
      // cube centre: the plane of the staircase it stands for sits s/2 * max|n_a|
      // out from the centre, and spans +-e vertically (at least s/8 so a
      // horizontal facet wets smoothly). This keeps the wetted bottom area, and
      // so the planing lift, the same whatever the cube size.
      double wet_facet = 0.0;
      if (hc.facet_q > 0.0f) {
        const double e = std::max(0.125 * s, 0.5 * s * std::sqrt(std::max(0.0, 1.0 - nzw * nzw)));
        // Run-up: where the hull pushes into the water, the water stops against
        // it and climbs by its stagnation head u_n^2 / 2g (Bernoulli) on the
        // vertical part of the facet, so the facet wets higher than the still
        // surface: the transom going astern pushes its wave and takes water
        // over it; the outer side and tube in a turn carry the water piled
        // against them. Facets that face ahead (the bow, n_x > 0.2) are left
        // out: their entry is fine, the water runs past them, and the wave they
        // raise going ahead is the Table 2 law's own (docs/physics.md).
        double run_up = 0.0;
        if (run_up_law) {
          const double un0 = (vc - vs_surface_b).dot(n);
          if (un0 > 0.0) run_up = bluff * (1.0 - nzw * nzw) * un0 * un0 * (0.5 / kGravity_mps2);
        }
        wet_facet = Clamp01((h + run_up - zf) / (2.0 * e) + 0.5);
      }
      if (f > 0.0 || wet_facet > 0.0) {
        if (f > 0.0) {
          ++wet;
          // Buoyancy at the centroid of the submerged part (eq. 2).
          add_buoyancy(f, ax, ay, az, sx, sy);
        }
        // Water drag against the swell particle velocity (eq. 5): the orbital part
        // decays with depth, the current is uniform with depth.
        const double depth = std::max(0.0, h - wz);
        const Eigen::Vector3d vs_b =
            (vs_surface_b - current_b) * ExpNeg(decay_k * depth) + current_b;
        const Eigen::Vector3d u = vc - vs_b;
        Eigen::Vector3d fw = WaterDrag(m, hc, u, f, wet_facet, area, depth + 0.5 * s, cf);
        // Radiation damping: a facet heaving through the surface makes waves that
        // carry energy away, a pressure rho c w on its waterplane (linear in the
        // vertical velocity w, so small oscillations decay too; docs/physics.md).
        fw -= (hc.rad_q * wet_facet * fr.up_b.dot(u)) * fr.up_b;
        f_water += fw;
        fc += fw;
      }
    }
    if (f < 1.0) {
      // Apparent wind (eq. 3); a shadowed face sees no wind, only its own motion.
      Eigen::Vector3d wind_face = fr.wind_b;
      if (shadow && shadow[i]) {
        const uint8_t sm = shadow[i];
        for (int a = 0; a < 3; ++a) {
          // The face the wind blows onto along this axis faces against it.
          if (sm & FaceBit(a, wind_face[a] < 0.0)) wind_face[a] = 0.0;
        }
        shadowed += __builtin_popcount(sm & hc.exposed);
      }
      const Eigen::Vector3d fa = AirDrag(m, vc - wind_face, hc.exposed, f, area);
      f_air += fa;
      fc += fa;
    }
    torque += p.cross(fc);
  }

  out->buoyancy_n = buoy_w;
  out->water_drag_n = fr.R * f_water;
  out->air_drag_n = fr.R * f_air;
  // Weight of every cube and point mass acts at the CoM (eq. 1 summed exactly).
  const Eigen::Vector3d weight(0, 0, -m.mass_kg * kGravity_mps2);
  out->force_n = out->buoyancy_n + out->water_drag_n + out->air_drag_n + weight;
  out->torque_nm = fr.R * torque + buoy_torque_w;
  out->submerged_volume_m3 = buoy / (m.hydro.water_density_kgpm3 * kGravity_mps2);
  out->draft_m = deepest + 0.5 * s;
  out->wet_cubes = wet;
  out->shadowed_faces = shadowed;
}

}  // namespace

void ComputeHullForces(const BoatModel& model, const HullKinematics& kin,
                       const sea::SeaPatch& sea, const Eigen::Vector3d& wind_mps,
                       const uint8_t* shadow, HullForces* out) {
  Accumulate(model, kin, wind_mps, sea.Current(), shadow, PatchSea{sea}, out);
}

void ComputeHullForcesDirect(const BoatModel& model, const HullKinematics& kin,
                             const sea::Sea& sea, double t, const Eigen::Vector3d& wind_mps,
                             const uint8_t* shadow, HullForces* out) {
  Accumulate(model, kin, wind_mps, sea.Current(), shadow,
             DirectSea{sea, t, sea.SurfaceEulerianMean()}, out);
}

}  // namespace cox::physics
