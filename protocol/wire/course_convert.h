#pragma once
/// course::Course <-> wire::Course (the buoys of the scenario's course).

#include "course/course.h"
#include "coxswain.pb.h"

namespace cox::wire {

void ToWire(const course::Course& c, Course* out);
course::Course FromWire(const Course& c);

}  // namespace cox::wire
