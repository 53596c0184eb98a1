#pragma once
/// Fault injection for the tests of the loop's barriers (realtime_loop.cpp):
/// compiled into every build, off unless the server is started with
/// `--inject-fault SPEC` (repeatable; docs/server.md "Fault barriers"). Each
/// spec fires once, at the first loop tick at or after its sim time:
///
///   boat-nan:NAME@T   the boat NAME's velocity becomes NaN (a real broken
///                     state: its next step's contract check fires)
///   motion@T          motion cueing throws on its next step
///   scoring@T         the drills' update throws once
///   recording@T       the recorder throws on the next State it is offered
///                     while a recording is in progress
///
/// Never for production: a server with injected faults says so at start.

#include <string>
#include <vector>

namespace cox::app {

enum class FaultKind { kBoatNan, kMotion, kScoring, kRecording };

struct FaultSpec {
  FaultKind kind{FaultKind::kMotion};
  std::string boat;  ///< kBoatNan: the boat's name
  double at_s{0};    ///< sim time [s] it fires at (>= 0)
};

/// Parses one spec. Throws std::invalid_argument naming the spec and what is wrong.
FaultSpec ParseFaultSpec(const std::string& spec);

class FaultInjector {
 public:
  FaultInjector() = default;
  explicit FaultInjector(std::vector<FaultSpec> specs) : specs_(std::move(specs)), fired_(specs_.size(), false) {}
  bool empty() const { return specs_.empty(); }
  /// True once for each spec of this kind whose time has come (t >= at_s).
  bool Fire(FaultKind kind, double t_s);
  /// The boats whose boat-nan spec fires now (each once).
  std::vector<std::string> BoatsDue(double t_s);

 private:
  std::vector<FaultSpec> specs_;
  std::vector<bool> fired_;
};

}  // namespace cox::app
