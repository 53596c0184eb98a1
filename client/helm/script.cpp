#include "helm/script.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cox::helm {

namespace {

wire::Gear ParseGear(const std::string& g, bool* ok) {
  *ok = true;
  if (g == "F" || g == "f" || g == "1" || g == "+1") return wire::GEAR_FORWARD;
  if (g == "N" || g == "n" || g == "0") return wire::GEAR_NEUTRAL;
  if (g == "R" || g == "r" || g == "-1") return wire::GEAR_REVERSE;
  *ok = false;
  return wire::GEAR_NEUTRAL;
}

}  // namespace

std::vector<ScriptLine> ParseScript(const std::string& text, const std::string& source) {
  std::vector<ScriptLine> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    std::string gear;
    ScriptLine s;
    if (!(ls >> s.t_s)) continue;  // blank or comment line
    auto bad = [&](const std::string& why) {
      throw std::invalid_argument(source + ":" + std::to_string(n) + ": " + why);
    };
    if (!(ls >> s.throttle >> gear >> s.helm_deg)) bad("expected 't throttle gear helm'");
    bool ok = false;
    s.gear = ParseGear(gear, &ok);
    if (!ok) bad("gear '" + gear + "' is not F, N or R");
    if (!(s.throttle >= 0 && s.throttle <= 1)) bad("throttle out of range, allowed 0..1");
    if (!(std::abs(s.helm_deg) <= 60)) bad("helm out of range, allowed -60..60 deg");
    if (!std::isfinite(s.t_s) || (!out.empty() && s.t_s < out.back().t_s)) {
      bad("time must be finite and not go backwards");
    }
    out.push_back(s);
  }
  if (out.empty()) throw std::invalid_argument(source + ": no script lines");
  return out;
}

std::vector<ScriptLine> LoadScript(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument(path + ": cannot open the script");
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseScript(ss.str(), path);
}

const ScriptLine* ScriptAt(const std::vector<ScriptLine>& script, double t_s) {
  const ScriptLine* cur = nullptr;
  for (const auto& l : script) {
    if (l.t_s > t_s) break;
    cur = &l;
  }
  return cur;
}

}  // namespace cox::helm
