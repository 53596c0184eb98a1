#include "physics/foil.h"

#include <algorithm>
#include <cmath>

#include "math/units.h"

namespace cox::physics {
namespace {

// Past the stall the lift falls to the flat plate's within this many radians
// (6 degrees): the separated flow takes over gradually, not in one step, so
// the force stays continuous and the integrator does not chatter at the stall.
constexpr double kStallBlend_rad = 6.0 * M_PI / 180.0;
// Flat-plate normal force coefficient C_N = 1.2 sin(alpha) (Hoerner, plates
// of aspect ratio 1-4 in water).
constexpr double kFlatPlateCn = 1.2;

}  // namespace

FoilCoefficients FoilCoeffs(double alpha, double ar, double stall, double skin) {
  alpha = std::clamp(alpha, 0.0, 0.5 * M_PI);
  // Helmbold: dC_L/dalpha = 2 pi A / (2 + sqrt(A^2 + 4)), which tends to
  // pi A / 2 (slender wing) for small A and 2 pi for large A.
  const double slope = 2.0 * M_PI * ar / (2.0 + std::sqrt(ar * ar + 4.0));
  auto attached = [&](double a) {
    const double cl = slope * std::sin(a) * std::cos(a);
    return FoilCoefficients{cl, skin + cl * cl / (M_PI * std::max(ar, 0.05))};
  };
  auto plate = [&](double a) {
    const double cn = kFlatPlateCn * std::sin(a);
    return FoilCoefficients{cn * std::cos(a), skin + cn * std::sin(a)};
  };
  if (alpha <= stall) return attached(alpha);
  const double s = std::min(1.0, (alpha - stall) / kStallBlend_rad);
  const FoilCoefficients a = attached(stall), p = plate(alpha);
  // Blend from the lift at the stall into the plate; drag takes the larger.
  return {a.lift + s * (p.lift - a.lift), std::max(a.drag, p.drag)};
}

std::vector<FoilModel> BuildFoils(const std::vector<boat::FoilConfig>& foils,
                                  const Eigen::Vector3d& com_hull_m) {
  std::vector<FoilModel> out;
  for (const auto& f : foils) {
    FoilModel m;
    m.name = f.name;
    m.top_m = f.top_m - com_hull_m;
    m.span_m = f.span_m;
    m.chord_m = f.chord_m;
    m.stall_rad = DegToRad(f.stall_deg);
    m.steered = f.steered;
    m.drag_coeff = f.drag_coeff;
    out.push_back(m);
  }
  return out;
}

FoilForce ComputeFoilForce(const FoilModel& foil, const Eigen::Matrix3d& R,
                           const Eigen::Vector3d& com, const Eigen::Vector3d& v_com,
                           const Eigen::Vector3d& w, const Eigen::Vector3d& drive_dir_b,
                           const sea::SeaPatch& sea, double rho) {
  FoilForce out;
  // Wetted span: from the tip up to the water line (the hull above is its end plate).
  const Eigen::Vector3d top_w = com + R * foil.top_m;
  const Eigen::Vector3d span_w = R.col(2) * foil.span_m;  // top -> tip is -span_w
  const Eigen::Vector3d tip_w = top_w - span_w;
  double h = 0.0;
  Eigen::Vector3d v_orbital;
  sea.Lookup(tip_w.x(), tip_w.y(), &h, &v_orbital);
  const double dz = top_w.z() - tip_w.z();
  const double wet = dz > 1e-6 ? std::clamp((h - tip_w.z()) / dz, 0.0, 1.0) : 0.0;
  out.wet = wet;
  if (wet <= 0.0) return out;
  const double wet_span = wet * foil.span_m;
  // Centre of pressure: mid wetted span on the quarter-chord line.
  const Eigen::Vector3d cp_b = foil.top_m - Eigen::Vector3d(0, 0, foil.span_m - 0.5 * wet_span);
  const Eigen::Vector3d r_w = R * cp_b;
  // Foil velocity through the water, body frame (orbital velocity at the surface
  // value: the foils are within a metre of it, where the decay is small).
  const Eigen::Vector3d u = R.transpose() * (v_com + w.cross(r_w) - v_orbital);
  // Chord direction: forward, or along the drive when steered.
  const Eigen::Vector3d t = foil.steered ? drive_dir_b : Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d n(-t.y(), t.x(), 0.0);  // to port of the chord
  // Flow in the foil's plane (the spanwise part does not make lift).
  const Eigen::Vector3d up(u.x(), u.y(), 0.0);
  const double speed = up.norm();
  if (speed < 1e-3) return out;
  const double un = up.dot(n), ut = up.dot(t);
  const double alpha = std::atan2(std::fabs(un), std::fabs(ut));
  out.alpha_deg = RadToDeg(std::atan2(un, std::fabs(ut)));
  // End plate at the root (the hull bottom): the effective aspect ratio doubles.
  const double ar = 2.0 * wet_span / foil.chord_m;
  const FoilCoefficients c = FoilCoeffs(alpha, ar, foil.stall_rad, foil.drag_coeff);
  out.stalled = alpha > foil.stall_rad;
  const double q = 0.5 * rho * speed * speed * wet_span * foil.chord_m;
  // Drag along the flow (against the motion); lift across it, pushing back
  // against the foil's sideways motion.
  const Eigen::Vector3d drag_dir = -up / speed;
  Eigen::Vector3d lift_dir = -(un >= 0 ? 1.0 : -1.0) * n;
  lift_dir -= lift_dir.dot(drag_dir) * drag_dir;
  const double ln = lift_dir.norm();
  if (ln > 1e-9) lift_dir /= ln;
  const Eigen::Vector3d f_b = q * (c.lift * lift_dir + c.drag * drag_dir);
  out.force_n = R * f_b;
  out.torque_nm = r_w.cross(out.force_n);
  return out;
}

}  // namespace cox::physics
