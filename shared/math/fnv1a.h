#pragma once
/// A stable 64-bit hash over exact bytes (FNV-1a, the published offset basis
/// and prime): the same values give the same hash in every build and on every
/// run, so a determinism check can compare two worlds or two runs bit for bit.
/// Callers add each field explicitly (never a struct's padding).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace cox {

class Fnv1a {
 public:
  static constexpr uint64_t kOffsetBasis = 14695981039346656037ull;
  static constexpr uint64_t kPrime = 1099511628211ull;

  void Bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= kPrime;
    }
  }
  /// An arithmetic value or enum by its object representation (a double's
  /// bits: -0.0 and 0.0 differ, as they may in what follows).
  template <typename T>
  void Add(T v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "add fields one by one");
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    Bytes(b, sizeof(T));
  }
  void Add(const std::string& s) {
    Add(static_cast<uint64_t>(s.size()));
    Bytes(s.data(), s.size());
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_{kOffsetBasis};
};

}  // namespace cox
