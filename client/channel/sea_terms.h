#pragma once
/// The sea's Gerstner components packed for the sea vertex shader
/// (glsl::kSeaVert in shaders.h, the one home of the drawn sum; the GLSL itself
/// is held to shared/sea by tests/channel/sea_shader_test.cpp).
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

}  // namespace cox::channel
