// Sum-of-Gerstner-waves surface: construction, inversion, height and velocity.

#include "sea/gerstner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "math/units.h"
#include "sea/sincos.h"
#include "sea/spectrum.h"

// Bit-identical seas on every machine: never fuse a*b+c into an FMA (GCC
// contracts by default when the target has FMA, e.g. -march=native).
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace cox::sea {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Waves per vectorised sincos block (stack arrays; any count works in blocks).
constexpr size_t kChunk = 32;
// Height tolerance of the fast inversion (m) and its pass cap (see Height()).
constexpr double kHeightTol_m = 1e-3;
constexpr int kMaxIter = 8;
// Velocity tolerance of the fast inversion (m/s): 1 mm/s, far below any drag that matters.
constexpr double kVelocityTol_mps = 1e-3;

// Nautical FROM direction (deg, clockwise from north) -> propagation unit
// vector in the world frame (x east, y north): a wave from north runs to -y.
void PropagationFrom(double from_deg, double* dx, double* dy) {
  const double a = DegToRad(from_deg);
  *dx = -std::sin(a);
  *dy = -std::cos(a);
}

}  // namespace

// The body lives in Build(): GCC does not apply the fp-contract pragma to
// constructors, and these sums set Q and the solver's stop bounds.
Sea::Sea(const SeaParams& params) : params_(params) { Build(); }

void Sea::Build() {
  Validate(params_);

  // Explicit swell trains: A = H/2, omega = 2 pi/T, deep water k = omega^2/g.
  for (const SwellComponent& s : params_.swell) {
    if (s.height_m <= 0.0) continue;
    WaveComponent c;
    c.amplitude_m = 0.5 * s.height_m;
    c.omega = 2.0 * kPi / s.period_s;
    c.wavenumber = c.omega * c.omega / kGravity_mps2;
    PropagationFrom(s.from_deg, &c.dir_x, &c.dir_y);
    c.phase_rad = s.phase_rad;
    // Swell steepness is the orbit ratio Q (1 = circular orbits, Finch's Q_i).
    c.q = s.steepness;
    waves_.push_back(c);
  }

  // Spectral sea state: resolve Hs/Tp, discretise, share the steepness budget.
  if (params_.sea_state) {
    const SeaStateDef& d = *params_.sea_state;
    hs_m_ = d.hs_m;
    tp_s_ = d.tp_s;
    if (d.wmo_code >= 0) WmoSeaState(d.wmo_code, &hs_m_, &tp_s_);
    std::vector<WaveComponent> comps = DiscretiseSeaState(d, hs_m_, tp_s_);
    // One Q for all components: the largest <= 1 with sum Q k_i A_i <= budget.
    double ka = 0.0;
    for (const WaveComponent& c : comps) ka += c.wavenumber * c.amplitude_m;
    const double q = ka > 0.0 ? std::min(1.0, d.steepness / ka) : 0.0;
    for (WaveComponent& c : comps) {
      c.q = q;
      waves_.push_back(c);
    }
  }

  // Global no-loop condition over swell + sea: sum Q_i k_i A_i <= 1 (Finch 2004).
  double s = 0.0;
  for (const WaveComponent& c : waves_) s += c.q * c.wavenumber * c.amplitude_m;
  if (s > 1.0) {
    for (WaveComponent& c : waves_) c.q /= s;
    s = 1.0;
  }
  steepness_ = s;

  // Hot-loop constants and the summary numbers SeaPatch and physics use.
  double ak2 = 0.0, k_max = 0.0, ak = 0.0, qak2 = 0.0, awk = 0.0, awk2 = 0.0;
  for (const WaveComponent& c : waves_) {
    terms_.push_back({c.wavenumber * c.dir_x, c.wavenumber * c.dir_y, c.omega, c.phase_rad,
                      c.amplitude_m, c.q * c.amplitude_m * c.dir_x, c.q * c.amplitude_m * c.dir_y,
                      c.wavenumber});
    k_max = std::max(k_max, c.wavenumber);
    ak2 += c.amplitude_m * c.wavenumber * c.wavenumber;
    ak += c.amplitude_m * c.wavenumber;
    awk += c.amplitude_m * c.omega * c.wavenumber;
    awk2 += c.amplitude_m * c.omega * c.wavenumber * c.wavenumber;
    qak2 += c.q * c.amplitude_m * c.wavenumber * c.wavenumber;
    kx_.push_back(c.wavenumber * c.dir_x);
    ky_.push_back(c.wavenumber * c.dir_y);
    om_.push_back(c.omega);
    ph_.push_back(c.phase_rad);
  }
  // Polished-height error bound (Taylor remainders of z(x0) and of the Newton
  // step): 0.5 |step|^2 [sum A k^2 + sum A k * sum Q A k^2 / (1 - S)].
  polish_c_ = s < 1.0 ? std::min(1e12, 0.5 * (ak2 + ak * qak2 / (1.0 - s))) : 1e12;
  // Same bound for the orbital velocity (v = sum A omega (...), one more omega per term).
  polish_cv_ = s < 1.0 ? std::min(1e12, 0.5 * (awk2 + awk * qak2 / (1.0 - s))) : 1e12;
  // Surface curvature bound for SeaPatch: a trochoid crest has A k^2/(1 - Q k A)^2,
  // summed as if every crest met. Past S = 0.6 that factor runs to infinity while
  // the bilinear error does not (cusps are points, and crests rarely coincide:
  // measured error / (sum A k^2 h^2/8) stays <= 4.5 up to S = 1), so cap it at
  // 1/(1 - 0.65)^2 = 8.2 (margin over 4.5). SeaPatch tests check < 1 cm at S = 0.9 and 1.
  const double s_cap = std::min(s, 0.65);
  curvature_ = ak2 / ((1.0 - s_cap) * (1.0 - s_cap));
  min_lambda_m_ = k_max > 0.0 ? 2.0 * kPi / k_max : kInf;

  // Peak: the biggest swell, unless the sea state holds more energy.
  // Swell waves come first in waves_; the sea state's m0 = Hs^2/16.
  double best = 0.0;
  size_t i = 0;
  for (const SwellComponent& sw : params_.swell) {
    if (sw.height_m <= 0.0) continue;
    const double e = 0.125 * sw.height_m * sw.height_m;  // A^2/2
    if (e > best) {
      best = e;
      peak_k_ = waves_[i].wavenumber;
    }
    ++i;
  }
  if (hs_m_ > 0.0 && hs_m_ * hs_m_ / 16.0 > best) {
    const double wp = 2.0 * kPi / tp_s_;
    peak_k_ = wp * wp / kGravity_mps2;
  }
}

Eigen::Vector3d Sea::Displace(double x0, double y0, double t) const {
  // seed 001 eq. 5 with Finch's horizontal displacement.
  double x = x0, y = y0, z = 0.0;
  for (const Term& w : terms_) {
    const double th = w.kx * x0 + w.ky * y0 - w.omega * t + w.phase;
    double s, c;
    SinCos(th, &s, &c);
    x -= w.qax * s;
    y -= w.qay * s;
    z += w.a * c;
  }
  return {x, y, z};
}

template <bool kVelocity>
Sea::Solve Sea::Invert(double x, double y, double t, double tol_m, int max_iter, bool polish,
                       double gx, double gy) const {
  if (terms_.empty()) return {x, y, 0.0, 0.0, 0.0, 0.0};
  // The true rest point lies within |r|/(1-S) of any guess (the map x0 -> x is
  // (1-S)-expanding), so a longer Newton step is an overshoot.
  const double reach = steepness_ < 1.0 ? 1.0 / (1.0 - steepness_) : kInf;
  const size_t n = terms_.size();
  double sn[kChunk], cs[kChunk];
  double x0 = x + gx, y0 = y + gy;
  for (int it = 0;; ++it) {
    // One pass over the waves: displacement, height, Jacobian, height gradient, velocity.
    double dx = 0, dy = 0, z = 0, jxx = 1, jxy = 0, jyy = 1, zx = 0, zy = 0;
    double vx = 0, vy = 0, vz = 0, vxx = 0, vxy = 0, vyx = 0, vyy = 0, vzx = 0, vzy = 0;
    for (size_t base = 0; base < n; base += kChunk) {
      const size_t m = std::min(n - base, kChunk);
      // Phases and sin/cos in a branch-free loop the compiler vectorises.
      for (size_t j = 0; j < m; ++j) {
        const size_t i = base + j;
        SinCos(kx_[i] * x0 + ky_[i] * y0 - om_[i] * t + ph_[i], &sn[j], &cs[j]);
      }
      // Sums in component order, so results do not depend on vector width.
      for (size_t j = 0; j < m; ++j) {
        const Term& w = terms_[base + j];
        const double s = sn[j], c = cs[j];
        dx -= w.qax * s;
        dy -= w.qay * s;
        z += w.a * c;
        jxx -= w.qax * w.kx * c;
        jxy -= w.qax * w.ky * c;
        jyy -= w.qay * w.ky * c;
        zx -= w.a * w.kx * s;
        zy -= w.a * w.ky * s;
        if constexpr (kVelocity) {
          const double ox = w.qax * w.omega, oy = w.qay * w.omega, oz = w.a * w.omega;
          vx += ox * c;
          vy += oy * c;
          vz += oz * s;
          vxx -= ox * w.kx * s;
          vxy -= ox * w.ky * s;
          vyx -= oy * w.kx * s;
          vyy -= oy * w.ky * s;
          vzx += oz * w.kx * c;
          vzy += oz * w.ky * c;
        }
      }
    }
    // Residual: where this particle lands minus where we asked.
    const double rx = x0 + dx - x, ry = y0 + dy - y;
    const double r2 = rx * rx + ry * ry;
    // Newton step J delta = -r (J symmetric 2x2, det >= (1-S)^2 > 0); fixed
    // point x0 <- x - D(x0) if Newton would overshoot or J is singular (S = 1).
    const double det = jxx * jyy - jxy * jxy;
    double sx = -rx, sy = -ry;
    bool newton = false;
    if (det > 1e-9) {
      const double nx = -(jyy * rx - jxy * ry) / det, ny = -(jxx * ry - jxy * rx) / det;
      if (nx * nx + ny * ny <= reach * reach * r2 * 1.0001) {
        sx = nx;
        sy = ny;
        newton = true;
      }
    }
    const double step2 = sx * sx + sy * sy;
    bool done =
        polish ? (newton && polish_c_ * step2 <= tol_m) || r2 <= 1e-18 : r2 <= tol_m * tol_m;
    if constexpr (kVelocity) {
      done = done && (polish_cv_ * step2 <= kVelocityTol_mps || r2 <= 1e-18);
    }
    if (done || it + 1 >= max_iter) {
      // Polish: first-order Newton update of the height (and velocity), so the
      // error is O(step^2) instead of slope * |r|.
      if (polish) {
        z += zx * sx + zy * sy;
        x0 += sx;
        y0 += sy;
        if constexpr (kVelocity) {
          vx += vxx * sx + vxy * sy;
          vy += vyx * sx + vyy * sy;
          vz += vzx * sx + vzy * sy;
        }
      }
      return {x0, y0, z, vx, vy, vz};
    }
    x0 += sx;
    y0 += sy;
  }
}

double Sea::Height(double x, double y, double t) const {
  // Stop when the polished error bound polish_c_ |step|^2 is <= 1 mm (a tenth of
  // the 1 cm budget). From the guess x0 = x that takes 1-2 passes (one pass =
  // one sincos per wave; measured: WMO 1-7 never needed a third); 8 caps
  // near-cusp points of S -> 1 seas, where Newton steps get rejected and the
  // fixed point (contraction rate S) takes over. Tests measure the worst error.
  return Invert<false>(x, y, t, kHeightTol_m, kMaxIter, true).z;
}

double Sea::HeightReference(double x, double y, double t) const {
  // Tight solve (1e-9 m) and no polish: the reference the tests compare to.
  return Invert<false>(x, y, t, 1e-9, 500, false).z;
}

Eigen::Vector3d Sea::VelocityAt(double x0, double y0, double t, double depth_m) const {
  // Orbital velocity of each wave at rest point (x0, y0), decayed as exp(k z).
  double vx = 0, vy = 0, vz = 0;
  for (const Term& w : terms_) {
    const double th = w.kx * x0 + w.ky * y0 - w.omega * t + w.phase;
    double s, c;
    SinCos(th, &s, &c);
    const double e = std::exp(w.k * depth_m) * w.omega;
    vx += w.qax * e * c;
    vy += w.qay * e * c;
    vz += w.a * e * s;
  }
  return {vx, vy, vz};
}

Eigen::Vector3d Sea::ParticleVelocity(const Eigen::Vector3d& p, double t) const {
  if (terms_.empty()) return Current();
  const Solve s = Invert<false>(p.x(), p.y(), t, kHeightTol_m, kMaxIter, true);
  // Depth below the local surface; above the surface the surface value holds.
  // One exact pass at the polished rest point keeps v(z) continuous at z = eta.
  const double depth = std::min(0.0, p.z() - s.z);
  return VelocityAt(s.x0, s.y0, t, depth) + Current();
}

void Sea::SurfaceSample(double x, double y, double t, double* height_m,
                        Eigen::Vector3d* velocity_mps) const {
  // Height and velocity both polished from the same final pass.
  const Solve s = Invert<true>(x, y, t, kHeightTol_m, kMaxIter, true);
  *height_m = s.z;
  *velocity_mps = Eigen::Vector3d(s.vx, s.vy, s.vz) + Current();
}

void Sea::SurfaceSample(double x, double y, double t, double* height_m,
                        Eigen::Vector3d* velocity_mps, Eigen::Vector2d* rest_offset_m) const {
  const Solve s =
      Invert<true>(x, y, t, kHeightTol_m, kMaxIter, true, rest_offset_m->x(), rest_offset_m->y());
  *height_m = s.z;
  *velocity_mps = Eigen::Vector3d(s.vx, s.vy, s.vz) + Current();
  *rest_offset_m = Eigen::Vector2d(s.x0 - x, s.y0 - y);
}

Eigen::Vector3d Sea::Current() const {
  return {params_.current_east_mps, params_.current_north_mps, 0.0};
}

Eigen::Vector3d Sea::SurfaceEulerianMean() const {
  // At fixed x the phase advances unevenly (dt = (1 - k Q A cos th) dth / omega),
  // so the mean of u = Q A omega cos th over a period is -1/2 k omega (Q A)^2.
  Eigen::Vector3d m(0, 0, 0);
  for (const Term& w : terms_) {
    const double qa2 = w.qax * w.qax + w.qay * w.qay;
    const double qa = std::sqrt(qa2);
    if (qa <= 0.0) continue;
    const double u = -0.5 * w.k * w.omega * qa2;
    m.x() += u * w.qax / qa;
    m.y() += u * w.qay / qa;
  }
  return m;
}

double Sea::MinWavelength() const { return min_lambda_m_; }

double Sea::PeakWavenumber() const { return peak_k_; }

}  // namespace cox::sea
