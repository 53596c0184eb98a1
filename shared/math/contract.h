#pragma once
/// Release-mode contract checks (the middle of STYLE.md's three error tiers,
/// after Drake's DRAKE_DEMAND): an internal invariant the code relies on,
/// checked in every build type. A broken one throws ContractViolation naming
/// the check, the condition and the source line; the real-time loop's
/// barriers (server/app/realtime_loop.cpp) turn it into a boat reset or a
/// subsystem switched off, with an Event saying why: never std::terminate.
///
///   COX_DEMAND(q.norm() > 0.5, "boat orientation is a rotation");
///
/// For invariants only: bad input from a user or a file keeps its own error
/// (naming the file, field and reason) at load time.

#include <stdexcept>
#include <string>

namespace cox {

/// An internal invariant that did not hold ("contract violated: WHAT (COND) at FILE:LINE").
class ContractViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] inline void ContractFailed(const char* what, const char* cond, const char* file,
                                        int line) {
  // The file's name alone: the build tree's absolute paths say nothing to a reader.
  std::string f(file);
  const size_t slash = f.find_last_of('/');
  if (slash != std::string::npos) f.erase(0, slash + 1);
  throw ContractViolation(std::string("contract violated: ") + what + " (" + cond + ") at " + f +
                          ":" + std::to_string(line));
}
}  // namespace detail

}  // namespace cox

/// Throws cox::ContractViolation unless `cond` holds, in every build type.
/// `what` is a string literal saying what the invariant means.
#define COX_DEMAND(cond, what)                                              \
  do {                                                                      \
    if (!(cond)) ::cox::detail::ContractFailed(what, #cond, __FILE__, __LINE__); \
  } while (false)
