#pragma once
/// Unit conversions and physical constants used across coxswain.
///
/// Conventions (see docs/conventions.md):
///  - World frame: x east, y north, z up (metres). Gravity is -z.
///  - Body/hull frame: x forward, y to port, z up.
///  - Headings and environmental directions are nautical: degrees clockwise
///    from north. Wind and swell directions say where they come FROM.


namespace cox {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity_mps2 = 9.80665;
inline constexpr double kSeaWaterDensity_kgpm3 = 1025.0;
inline constexpr double kAirDensity_kgpm3 = 1.225;

inline constexpr double kMpsPerKnot = 1852.0 / 3600.0;

constexpr double KnotsToMps(double kn) { return kn * kMpsPerKnot; }
constexpr double MpsToKnots(double mps) { return mps / kMpsPerKnot; }
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }
constexpr double RpmToRadps(double rpm) { return rpm * 2.0 * kPi / 60.0; }
constexpr double RadpsToRpm(double radps) { return radps * 60.0 / (2.0 * kPi); }

/// Yaw about the world's +z [rad, counter-clockwise from east] of a nautical
/// heading [deg, clockwise from north]: hull x forward points north at
/// heading 0. The one home of this convention (docs/conventions.md): the
/// physics, the traffic, the channel's scene and renderer all use it.
constexpr double HeadingToYawRad(double heading_deg) { return DegToRad(90.0 - heading_deg); }

}  // namespace cox
