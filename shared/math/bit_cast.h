#pragma once
/// The bits of one trivially copyable value as another of the same size
/// (C++20's std::bit_cast; the project builds as C++17 because Simbody's
/// headers do not compile as C++20). memcpy of a fixed size compiles to a move.

#include <cstring>
#include <type_traits>
#include "math/bit_cast.h"

namespace cox {

template <class To, class From>
To BitCast(const From& from) {
  static_assert(sizeof(To) == sizeof(From), "BitCast needs types of the same size");
  static_assert(std::is_trivially_copyable_v<To> && std::is_trivially_copyable_v<From>,
                "BitCast needs trivially copyable types");
  To to;
  std::memcpy(&to, &from, sizeof to);
  return to;
}

}  // namespace cox
