#pragma once
/// The binary datagram a motion-platform controller receives, one per
/// output tick (docs/motion.md "UDP datagram"). Little-endian, packed,
/// 80 bytes, version 1:
///
///   offset size type  field
///        0    4 u32   magic 0x50584F43 (the bytes "COXP")
///        4    2 u16   version (1)
///        6    2 u16   size of the whole datagram in bytes (80)
///        8    4 u32   platform_id (config udp.platform_id)
///       12    4 u32   sequence number, +1 per datagram, wraps at 2^32
///       16    8 f64   sim time [s]
///       24   24 f32x6 pose: x, y, z [m], roll, pitch, yaw [rad] (platform_pose.h signs)
///       48   24 f32x6 actuator lengths l1..l6 [m] (stewart.h leg order)
///       72    4 u32   saturation flags (saturation.h bits)
///       76    4 u32   reserved, 0
///
/// Encoding is byte by byte (no struct casts), so it is the same on any host.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "motion/motion_cueing.h"

namespace cox::motion {

inline constexpr uint32_t kPlatformDatagramMagic = 0x50584F43u;  // "COXP" little-endian
inline constexpr uint16_t kPlatformDatagramVersion = 1;
inline constexpr size_t kPlatformDatagramSize = 80;

/// The decoded content of one datagram.
struct PlatformDatagram {
  uint32_t platform_id{0};
  uint32_t sequence{0};
  double sim_time_s{0.0};
  std::array<float, 6> pose{};       ///< x, y, z [m], roll, pitch, yaw [rad]
  std::array<float, 6> lengths_m{};  ///< l1..l6
  uint32_t flags{0};
};

/// The datagram for a command.
PlatformDatagram MakePlatformDatagram(const PlatformCommand& cmd, uint32_t platform_id,
                                      uint32_t sequence, double sim_time_s);

std::array<uint8_t, kPlatformDatagramSize> EncodePlatformDatagram(const PlatformDatagram& d);

enum class DecodeStatus { kOk, kWrongSize, kBadMagic, kBadVersion, kBadDeclaredSize };
const char* ToString(DecodeStatus s);

/// Decodes `size` bytes; anything but exactly one well-formed version-1
/// datagram is rejected with the reason (out is untouched then).
DecodeStatus DecodePlatformDatagram(const uint8_t* data, size_t size, PlatformDatagram& out);

}  // namespace cox::motion
