// A boat file (JSON): a config, or a ConfigError naming file, field and
// reason. The hull it asks for is not generated here (that is the hull
// generator's own range check, in ParseBoatConfig).
#include <cstddef>
#include <cstdint>
#include <string>

#include "boat/boat_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)cox::boat::ParseBoatConfigText(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const cox::boat::ConfigError&) {
  }
  return 0;
}
