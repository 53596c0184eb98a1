#include "channel/sea_terms.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include "math/units.h"

namespace cox::channel {

PackedWaves PackWaves(const sea::Sea& sea, double t_s, const Eigen::Vector2d& origin_m) {
  const std::vector<sea::WaveComponent>& c = sea.components();
  // Keep the largest kMaxShaderWaves amplitudes (the order does not matter to a sum).
  std::vector<size_t> order(c.size());
  std::iota(order.begin(), order.end(), size_t{0});
  PackedWaves out;
  if (order.size() > static_cast<size_t>(kMaxShaderWaves)) {
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t i, size_t j) { return c[i].amplitude_m > c[j].amplitude_m; });
    out.dropped = static_cast<int>(order.size()) - kMaxShaderWaves;
    order.resize(kMaxShaderWaves);
    std::sort(order.begin(), order.end());
  }
  const double two_pi = 2.0 * cox::kPi;
  for (size_t i : order) {
    const sea::WaveComponent& w = c[i];
    const double kx = w.wavenumber * w.dir_x, ky = w.wavenumber * w.dir_y;
    // gerstner.cpp: theta = kx x0 + ky y0 - omega t + phi, split at the origin.
    double ph = kx * origin_m.x() + ky * origin_m.y() - w.omega * t_s + w.phase_rad;
    ph = std::remainder(ph, two_pi);
    out.a.emplace_back(static_cast<float>(kx), static_cast<float>(ky), static_cast<float>(ph),
                       static_cast<float>(w.amplitude_m));
    out.b.emplace_back(static_cast<float>(w.q * w.amplitude_m * w.dir_x),
                       static_cast<float>(w.q * w.amplitude_m * w.dir_y),
                       static_cast<float>(w.wavenumber), 0.0f);
  }
  return out;
}

}  // namespace cox::channel
