#pragma once
/// Compares secrets (the instructor token, claim keys) in time independent
/// of where they differ, so a guesser learns nothing from how fast a wrong
/// one is refused. Empty never matches a non-empty secret.

#include <string_view>

namespace cox::net {

inline bool SameSecret(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  }
  return diff == 0;
}

}  // namespace cox::net
