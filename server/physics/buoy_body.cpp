#include "physics/buoy_body.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "math/units.h"
#include "physics/submerged_fraction.h"

namespace cox::physics {
namespace {

constexpr double kRho = 1025.0;           // sea water, kg/m^3
constexpr int kRings = 8;                 // vertical slices of the cylinder
constexpr int kColumns = 5;               // centre + 4 around at 0.6 r
constexpr double kCd = 1.0;               // cylinder drag coefficient (broadside)
constexpr double kHeaveDampingRatio = 0.2;  // linear radiation-like damping of heave
constexpr double kLineDampingRatio = 0.1;   // line's own damping
constexpr double kSlopeProbe_m = 0.5;     // finite-difference step for the surface slope

void Check(const BuoyDef& d) {
  auto bad = [&](const char* f, const char* why) {
    throw std::invalid_argument("buoy '" + d.name + "': " + f + ": " + why);
  };
  if (!(std::isfinite(d.x_m) && std::isfinite(d.y_m))) bad("x_m/y_m", "not a finite position");
  if (!(d.radius_m >= 0.05 && d.radius_m <= 3.0)) bad("radius_m", "out of range, allowed 0.05..3");
  if (!(d.height_m >= 0.1 && d.height_m <= 10.0)) bad("height_m", "out of range, allowed 0.1..10");
  if (!(d.cg_height_m >= 0.0 && d.cg_height_m <= d.height_m)) bad("cg_height_m", "must lie in 0..height_m");
  if (!(d.mooring_depth_m >= 0.5 && d.mooring_depth_m <= 200.0)) {
    bad("mooring_depth_m", "out of range, allowed 0.5..200");
  }
  if (!(d.line_pretension_n >= 0.0 && d.line_pretension_n <= 1e5)) {
    bad("line_pretension_n", "out of range, allowed 0..1e5");
  }
  if (!(d.line_stiffness_npm > 0 && d.line_stiffness_npm <= 1e7)) {
    bad("line_stiffness_npm", "out of range, allowed 0..1e7");
  }
  const double displaced = kRho * kPi * d.radius_m * d.radius_m * d.height_m;
  if (!(d.mass_kg > 0.0 && d.mass_kg < displaced)) bad("mass_kg", "must be > 0 and float (below the cylinder's displaced mass)");
  if (d.mass_kg + d.line_pretension_n / kGravity_mps2 >= 0.9 * displaced) {
    bad("line_pretension_n", "pulls the buoy under (weight + pretension above 90 % of its displacement)");
  }
}

}  // namespace

double BuoyBody::NominalDraft() const {
  const double area = kPi * def_.radius_m * def_.radius_m;
  return (def_.mass_kg * kGravity_mps2 + def_.line_pretension_n) / (kRho * kGravity_mps2 * area);
}

double BuoyBody::LineRestLength() const {
  // Taut at the pretension with the buoy upright at its nominal draft on calm water.
  return (def_.mooring_depth_m - NominalDraft()) - def_.line_pretension_n / def_.line_stiffness_npm;
}

BuoyBody::BuoyBody(BuoyId id, const BuoyDef& def, const sea::Sea& sea, double t_s) : id_(id), def_(def) {
  Check(def);
  // Solid cylinder about its CoM: the ballast concentrates mass low, which the
  // CoM height stands for; the inertia is that of the uniform cylinder.
  const double m = def.mass_kg, r = def.radius_m, h = def.height_m;
  const double ixx = m * (3 * r * r + h * h) / 12.0 + m * std::pow(def.cg_height_m - 0.5 * h, 2);
  inertia_body_ = {ixx, ixx, 0.5 * m * r * r};
  Reset(sea, t_s);
}

void BuoyBody::Reset(const sea::Sea& sea, double t_s) {
  q_.setIdentity();
  v_.setZero();
  w_.setZero();
  const double h = sea.Height(def_.x_m, def_.y_m, t_s);
  // Upright, carrying its weight and the line's pretension at that height.
  const double draft = NominalDraft();
  p_ = {def_.x_m, def_.y_m, h - draft + def_.cg_height_m};
  SampleSea(sea, t_s);
}

void BuoyBody::SampleSea(const sea::Sea& sea, double t_s) {
  const double x = p_.x(), y = p_.y();
  double hx, hy;
  Eigen::Vector3d vx, vy;
  sea.SurfaceSample(x, y, t_s, &h0_, &water_v_);
  sea.SurfaceSample(x + kSlopeProbe_m, y, t_s, &hx, &vx);
  sea.SurfaceSample(x, y + kSlopeProbe_m, t_s, &hy, &vy);
  slope_x_ = (hx - h0_) / kSlopeProbe_m;
  slope_y_ = (hy - h0_) / kSlopeProbe_m;
  sample_x_ = x;
  sample_y_ = y;
  t_sample_ = t_s;
}

Eigen::Matrix3d BuoyBody::InverseInertiaWorld() const {
  const Eigen::Matrix3d R = q_.toRotationMatrix();
  return R * inertia_body_.cwiseInverse().asDiagonal() * R.transpose();
}

void BuoyBody::Step(const sea::Sea& sea, double t_s, double dt_s, bool sample_sea,
                    const Eigen::Vector3d& contact_force_n, const Eigen::Vector3d& contact_torque_nm) {
  if (sample_sea) SampleSea(sea, t_s);
  // The surface plane, carried forward in time by its vertical velocity.
  const double h_now = h0_ + water_v_.z() * (t_s - t_sample_);
  auto surface = [&](double x, double y) {
    return h_now + slope_x_ * (x - sample_x_) + slope_y_ * (y - sample_y_);
  };
  const Eigen::Matrix3d R = q_.toRotationMatrix();
  const Eigen::Vector3d axis = R.col(2);
  const double r = def_.radius_m, hgt = def_.height_m;
  const double area = kPi * r * r;
  const double slice_h = hgt / kRings;
  const double cell_v = area * slice_h / kColumns;  // each sample's share of the volume
  const double cell_a = 2.0 * r * slice_h / kColumns;  // its share of the broadside area
  // Heave damping: a fraction of critical for the waterplane stiffness, spread over the wet samples.
  const double k_heave = kRho * kGravity_mps2 * area;
  const double c_heave = 2.0 * kHeaveDampingRatio * std::sqrt(k_heave * def_.mass_kg);

  Eigen::Vector3d f(0, 0, -def_.mass_kg * kGravity_mps2);
  Eigen::Vector3d tau(0, 0, 0);
  const Eigen::Vector2d ring[kColumns] = {{0, 0}, {0.6, 0}, {-0.6, 0}, {0, 0.6}, {0, -0.6}};
  int wet = 0;
  for (int s = 0; s < kRings; ++s) {
    const double z_b = -def_.cg_height_m + (s + 0.5) * slice_h;  // along the axis from the CoM
    for (int c = 0; c < kColumns; ++c) {
      const Eigen::Vector3d a = R * Eigen::Vector3d(ring[c].x() * r, ring[c].y() * r, z_b);
      const Eigen::Vector3d pw = p_ + a;
      // Submerged fraction of this sample's slice along the vertical.
      const double depth = surface(pw.x(), pw.y()) - pw.z();
      const double span = std::max(1e-3, slice_h * std::fabs(axis.z()) + 2.0 * r * 0.2 * std::hypot(axis.x(), axis.y()));
      const double frac = SubmergedFraction(depth, 1.0 / span);
      if (frac <= 0.0) continue;
      ++wet;
      const Eigen::Vector3d buoy(0, 0, kRho * kGravity_mps2 * cell_v * frac);
      // Drag against the water's motion (quadratic, broadside area).
      const Eigen::Vector3d vrel = v_ + w_.cross(a) - water_v_;
      const Eigen::Vector3d drag = -0.5 * kRho * kCd * cell_a * frac * vrel.norm() * vrel;
      const Eigen::Vector3d fi = buoy + drag;
      f += fi;
      tau += a.cross(fi);
    }
  }
  if (wet > 0) {
    // Linear heave damping at the CoM (radiation stands-in) and a rotational
    // damping for the same reason (a cylinder sheds little roll moment).
    const Eigen::Vector3d vrel = v_ - water_v_;
    f.z() -= c_heave * vrel.z();
    const double c_rot = 2.0 * kHeaveDampingRatio * std::sqrt(k_heave * r * r * inertia_body_.x());
    tau -= c_rot * w_;
  }
  // Mooring: an elastic line from the foot to the sinker, pulling only when stretched.
  const Eigen::Vector3d foot_arm = -axis * def_.cg_height_m;
  const Eigen::Vector3d line = Sinker() - (p_ + foot_arm);
  const double len = line.norm();
  const double rest = LineRestLength();
  tension_ = 0.0;
  if (len > rest && len > 1e-6) {
    const Eigen::Vector3d u = line / len;
    const double c_line = 2.0 * kLineDampingRatio * std::sqrt(def_.line_stiffness_npm * def_.mass_kg);
    const double stretch_rate = -(v_ + w_.cross(foot_arm)).dot(u);
    tension_ = std::max(0.0, def_.line_stiffness_npm * (len - rest) + c_line * stretch_rate);
    const Eigen::Vector3d fl = tension_ * u;
    f += fl;
    tau += foot_arm.cross(fl);
  }
  f += contact_force_n;
  tau += contact_torque_nm;
  // Semi-implicit Euler: velocities first, then the pose with the new velocities.
  v_ += f / def_.mass_kg * dt_s;
  const Eigen::Matrix3d I_w = R * inertia_body_.asDiagonal() * R.transpose();
  w_ += InverseInertiaWorld() * (tau - w_.cross(I_w * w_)) * dt_s;
  p_ += v_ * dt_s;
  const double wn = w_.norm();
  if (wn * dt_s > 1e-12) {
    q_ = Eigen::Quaterniond(Eigen::AngleAxisd(wn * dt_s, w_ / wn)) * q_;
    q_.normalize();
  }
}

BuoyState BuoyBody::State() const {
  BuoyState s;
  s.id = id_;
  s.name = def_.name;
  s.position_m = p_;
  s.orientation = q_;
  s.velocity_mps = v_;
  s.angular_velocity_radps = w_;
  s.tilt_deg = RadToDeg(std::acos(std::clamp(Axis().z(), -1.0, 1.0)));
  s.line_tension_n = tension_;
  s.offset_m = std::hypot(p_.x() - def_.x_m, p_.y() - def_.y_m);
  s.radius_m = def_.radius_m;
  s.height_m = def_.height_m;
  s.cg_height_m = def_.cg_height_m;
  return s;
}

}  // namespace cox::physics
