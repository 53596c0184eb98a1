// A scenario's course (buoys), and the drills that name its buoys: parsed,
// or refused with the field.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "course/course.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    (void)cox::course::ParseCourse(j, "fuzz", "course");
  } catch (const cox::course::CourseError&) {
  }
  return 0;
}
