#include "physics/boat_snapshot.h"

#include <cstring>
#include <string>

namespace cox::physics {
namespace {

// A new field in these structs must join VisitFields (boat_snapshot.h), or
// the hash and == cannot see it. A structured binding names exactly as many
// names as the struct has fields, so these stop the build when a field is
// added and not counted here (and, by the comment, not listed there).
[[maybe_unused]] void FieldCounts(const BoatSnapshot& s) {
  [[maybe_unused]] const auto& [time, q, com, w, v, udot_valid, udot, dynamics, grid] = s;  // 9
  [[maybe_unused]] const auto& [controls, failures, engine, running, drive, accel, ang, resets] =
      s.dynamics;                                                           // 8
  [[maybe_unused]] const auto& [throttle, gear, helm] = s.dynamics.controls;  // 3
  [[maybe_unused]] const auto& [stop, power, jammed, jam] = s.dynamics.failures;  // 4
  [[maybe_unused]] const auto& [omega, thrust, load, torque, fraction] = s.dynamics.engine;  // 5
  [[maybe_unused]] const auto& [valid, t0, cx, cy, half] = s.sea_grid;  // 5
}

// Collects the exact bytes VisitFields reads.
struct ByteSink {
  std::string bytes;
  template <typename T>
  void Add(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    bytes.append(b, sizeof(T));
  }
};

std::string BytesOf(const BoatSnapshot& s) {
  ByteSink sink;
  VisitFields(s, sink);
  return std::move(sink.bytes);
}

}  // namespace

bool operator==(const BoatSnapshot& a, const BoatSnapshot& b) { return BytesOf(a) == BytesOf(b); }

uint64_t HashBoatSnapshot(const BoatSnapshot& s) {
  Fnv1a h;
  HashInto(h, s);
  return h.value();
}

}  // namespace cox::physics
