// A motion-platform config (JSON): platforms, or a ConfigError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "motion/motion_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)cox::motion::ParseMotionConfigs(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const cox::motion::ConfigError&) {
  }
  return 0;
}
