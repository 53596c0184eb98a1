#pragma once
/// Saturation flags: which limit shaped a platform command this step. A
/// bitmask so one command can report several; it crosses the wire unchanged
/// (the UDP datagram's flags field, docs/motion.md).

#include <cstdint>
#include <string>

namespace cox::motion {

enum SaturationFlag : uint32_t {
  kFlagNone = 0,
  kFlagInputInvalid = 1u << 0,  ///< NaN/inf input replaced by the rest input
  kFlagInputClipped = 1u << 1,  ///< specific force or angular rate clipped by the washout limits
  kFlagTiltRate = 1u << 2,      ///< tilt coordination held back by its rate limit
  kFlagTiltLimit = 1u << 3,     ///< tilt coordination at its angle limit
  kFlagExcursion = 1u << 4,     ///< pose clamped to the excursion limits (seed 000 Table 1)
  kFlagWorkspace = 1u << 5,     ///< pose scaled toward neutral to fit the actuator stroke
  kFlagVelocity = 1u << 6,      ///< commanded pose held back by a velocity limit
  kFlagAcceleration = 1u << 7,  ///< commanded pose held back by an acceleration limit
  kFlagWashoutReset = 1u << 8,  ///< washout state went non-finite and was reset
  kFlagStrokeBrake = 1u << 9,   ///< slowed so braking at the limits still stops inside the stroke
  kFlagStrokeStep = 1u << 10,   ///< backstop, never expected: a step shortened to fit the stroke
};

/// "tilt_rate|excursion" style list of the set flags ("none" when empty).
std::string FlagNames(uint32_t flags);

}  // namespace cox::motion
