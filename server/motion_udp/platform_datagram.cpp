#include "motion_udp/platform_datagram.h"

#include <cstring>
#include "math/bit_cast.h"

namespace cox::motion {

namespace {

// Little-endian writers and readers, byte by byte (host-independent).
void Put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
void Put16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void Put64(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t Get32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p[i]) << (8 * i);
  return v;
}
uint16_t Get16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint64_t Get64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

}  // namespace

PlatformDatagram MakePlatformDatagram(const PlatformCommand& cmd, uint32_t platform_id,
                                      uint32_t sequence, double sim_time_s) {
  PlatformDatagram d;
  d.platform_id = platform_id;
  d.sequence = sequence;
  d.sim_time_s = sim_time_s;
  const Vector6d pose = ToVector(cmd.pose);
  for (int i = 0; i < 6; ++i) {
    d.pose[i] = static_cast<float>(pose[i]);
    d.lengths_m[i] = static_cast<float>(cmd.lengths_m[i]);
  }
  d.flags = cmd.flags;
  return d;
}

std::array<uint8_t, kPlatformDatagramSize> EncodePlatformDatagram(const PlatformDatagram& d) {
  std::array<uint8_t, kPlatformDatagramSize> b{};
  uint8_t* p = b.data();
  Put32(p + 0, kPlatformDatagramMagic);
  Put16(p + 4, kPlatformDatagramVersion);
  Put16(p + 6, static_cast<uint16_t>(kPlatformDatagramSize));
  Put32(p + 8, d.platform_id);
  Put32(p + 12, d.sequence);
  Put64(p + 16, cox::BitCast<uint64_t>(d.sim_time_s));
  for (int i = 0; i < 6; ++i) {
    Put32(p + 24 + 4 * i, cox::BitCast<uint32_t>(d.pose[i]));
    Put32(p + 48 + 4 * i, cox::BitCast<uint32_t>(d.lengths_m[i]));
  }
  Put32(p + 72, d.flags);
  Put32(p + 76, 0);  // reserved
  return b;
}

const char* ToString(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kWrongSize:
      return "wrong datagram size";
    case DecodeStatus::kBadMagic:
      return "bad magic";
    case DecodeStatus::kBadVersion:
      return "unsupported version";
    case DecodeStatus::kBadDeclaredSize:
      return "declared size does not match";
  }
  return "?";
}

DecodeStatus DecodePlatformDatagram(const uint8_t* data, size_t size, PlatformDatagram& out) {
  if (size != kPlatformDatagramSize || data == nullptr) return DecodeStatus::kWrongSize;
  if (Get32(data) != kPlatformDatagramMagic) return DecodeStatus::kBadMagic;
  if (Get16(data + 4) != kPlatformDatagramVersion) return DecodeStatus::kBadVersion;
  if (Get16(data + 6) != kPlatformDatagramSize) return DecodeStatus::kBadDeclaredSize;
  PlatformDatagram d;
  d.platform_id = Get32(data + 8);
  d.sequence = Get32(data + 12);
  d.sim_time_s = cox::BitCast<double>(Get64(data + 16));
  for (int i = 0; i < 6; ++i) {
    d.pose[i] = cox::BitCast<float>(Get32(data + 24 + 4 * i));
    d.lengths_m[i] = cox::BitCast<float>(Get32(data + 48 + 4 * i));
  }
  d.flags = Get32(data + 72);
  out = d;
  return DecodeStatus::kOk;
}

}  // namespace cox::motion
