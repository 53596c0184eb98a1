#pragma once
/// Scripted helm input: a text file of lines "t throttle gear helm" where t
/// is sim seconds since the helm's first state, throttle 0..1, gear F/N/R
/// (or 1/0/-1), helm degrees (-60..60, > 0 to starboard). '#' starts a
/// comment. Each line holds until the next one's time.

#include <string>
#include <vector>

#include "coxswain.pb.h"

namespace cox::helm {

struct ScriptLine {
  double t_s{0};
  double throttle{0};
  wire::Gear gear{wire::GEAR_FORWARD};
  double helm_deg{0};
};

/// Parses script text; `source` names it in errors. Throws
/// std::invalid_argument("SOURCE:LINE: reason") for a bad line or times that go backwards.
std::vector<ScriptLine> ParseScript(const std::string& text, const std::string& source);
/// Reads and parses a script file. Throws std::invalid_argument.
std::vector<ScriptLine> LoadScript(const std::string& path);

/// The line in force at time t (the last with t_s <= t); nullptr before the first.
const ScriptLine* ScriptAt(const std::vector<ScriptLine>& script, double t_s);

}  // namespace cox::helm
