#include "app/fault_injection.h"

#include <cmath>
#include <stdexcept>

namespace cox::app {

FaultSpec ParseFaultSpec(const std::string& spec) {
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("--inject-fault '" + spec + "': " + why +
                                " (boat-nan:NAME@T, motion@T, scoring@T or recording@T)");
  };
  const size_t at = spec.rfind('@');
  if (at == std::string::npos) bad("no @T (the sim time it fires at)");
  std::string head = spec.substr(0, at);
  const std::string time = spec.substr(at + 1);
  FaultSpec f;
  try {
    size_t used = 0;
    f.at_s = std::stod(time, &used);
    if (used != time.size()) bad("the time '" + time + "' is not a number");
  } catch (const std::logic_error&) {
    bad("the time '" + time + "' is not a number");
  }
  if (!(std::isfinite(f.at_s) && f.at_s >= 0.0)) bad("the time must be >= 0 s");
  if (head.rfind("boat-nan:", 0) == 0) {
    f.kind = FaultKind::kBoatNan;
    f.boat = head.substr(9);
    if (f.boat.empty()) bad("no boat name after boat-nan:");
  } else if (head == "motion") {
    f.kind = FaultKind::kMotion;
  } else if (head == "scoring") {
    f.kind = FaultKind::kScoring;
  } else if (head == "recording") {
    f.kind = FaultKind::kRecording;
  } else {
    bad("unknown fault '" + head + "'");
  }
  return f;
}

bool FaultInjector::Fire(FaultKind kind, double t_s) {
  bool any = false;
  for (size_t i = 0; i < specs_.size(); ++i) {
    if (!fired_[i] && specs_[i].kind == kind && t_s >= specs_[i].at_s) {
      fired_[i] = true;
      any = true;
    }
  }
  return any;
}

std::vector<std::string> FaultInjector::BoatsDue(double t_s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < specs_.size(); ++i) {
    if (!fired_[i] && specs_[i].kind == FaultKind::kBoatNan && t_s >= specs_[i].at_s) {
      fired_[i] = true;
      out.push_back(specs_[i].boat);
    }
  }
  return out;
}

}  // namespace cox::app
