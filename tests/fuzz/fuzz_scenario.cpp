// Scenario JSON as an instructor sends it (LoadScenario{json}) or a file
// holds it: parsed and checked, or refused with a ScenarioError (or a boat
// config error) naming the field; never a crash, a hang or a read out of
// bounds. Boat files it names are not read (no base directory).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/scenario.h"
#include "boat/boat_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)cox::app::ParseScenarioText(text, "fuzz");
  } catch (const cox::app::ScenarioError&) {
  } catch (const cox::boat::ConfigError&) {
  }
  return 0;
}
