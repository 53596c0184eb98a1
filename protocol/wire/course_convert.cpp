#include "wire/course_convert.h"

namespace cox::wire {

namespace {

BuoySide ToWire(course::BuoySide s) {
  switch (s) {
    case course::BuoySide::kPort: return BUOY_PORT;
    case course::BuoySide::kStarboard: return BUOY_STARBOARD;
    default: return BUOY_MARK;
  }
}

course::BuoySide FromWire(BuoySide s) {
  switch (s) {
    case BUOY_PORT: return course::BuoySide::kPort;
    case BUOY_STARBOARD: return course::BuoySide::kStarboard;
    default: return course::BuoySide::kMark;
  }
}

}  // namespace

void ToWire(const course::Course& c, Course* out) {
  out->Clear();
  out->set_name(c.name);
  for (const course::Buoy& b : c.buoys) {
    Buoy* w = out->add_buoys();
    w->set_name(b.name);
    w->set_x_m(b.x_m);
    w->set_y_m(b.y_m);
    w->set_side(ToWire(b.side));
  }
}

course::Course FromWire(const Course& c) {
  course::Course out;
  out.name = c.name();
  out.buoys.reserve(static_cast<size_t>(c.buoys_size()));
  for (const Buoy& b : c.buoys()) out.buoys.push_back({b.name(), b.x_m(), b.y_m(), FromWire(b.side())});
  return out;
}

}  // namespace cox::wire
