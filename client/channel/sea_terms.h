#pragma once
/// The sea's Gerstner components packed for the sea vertex shader, and a C++
/// copy of the shader's displacement so a test can hold the two together.
///
/// The shader works in coordinates relative to a sea origin (the camera's
/// east/north position), so each wave's phase at that origin and time,
/// k_i (d_i . origin) - omega_i t + phi_i, is folded into one constant here in
/// double precision (mod 2 pi): floats then only see local distances, which
/// keeps the surface exact at any sim time and far from the world origin.

#include <Eigen/Core>
#include <vector>

#include "sea/gerstner.h"

namespace cox::channel {

/// Uniform array size of the sea shader. A 16-component spectral sea plus a
/// few swells fits; more are cut, smallest amplitude first.
inline constexpr int kMaxShaderWaves = 64;

struct PackedWaves {
  /// Per wave: (k d_x, k d_y, phase at the origin [rad, in -pi..pi], A [m]).
  std::vector<Eigen::Vector4f> a;
  /// Per wave: (Q A d_x [m], Q A d_y [m], k [rad/m], 0).
  std::vector<Eigen::Vector4f> b;
  int dropped{0};  ///< components beyond kMaxShaderWaves left out
};

/// Packs sea.components() for time t_s and origin (east, north) [m].
PackedWaves PackWaves(const sea::Sea& sea, double t_s, const Eigen::Vector2d& origin_m);

/// The shader's displaced position, relative to the origin, of the rest point
/// `local_m` (relative to the origin), with the level-of-detail fade for a
/// grid spacing of spacing_m (0 = no fade). Same float arithmetic as sea.vert.
Eigen::Vector3f ShaderDisplace(const PackedWaves& w, const Eigen::Vector2f& local_m,
                               float spacing_m = 0.0f);

/// Weight of a wave of wavenumber k on a grid of spacing s: 1 while the
/// wavelength is >= 4 s, fading to 0 at 2 s (a grid cannot carry shorter
/// waves without aliasing into shimmer).
inline float LodWeight(float k, float spacing_m) {
  const float lambda = 6.2831853f / k;
  const float w = 2.0f - 4.0f * spacing_m / lambda;
  return w < 0.0f ? 0.0f : (w > 1.0f ? 1.0f : w);
}

}  // namespace cox::channel
