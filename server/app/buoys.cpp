#include "app/buoys.h"

namespace cox::app {

void PlaceBuoys(physics::World& world, const course::Course& course) {
  for (const physics::BuoyState& b : world.Buoys()) world.RemoveBuoy(b.id);
  for (const course::Buoy& c : course.buoys) {
    physics::BuoyDef d;
    d.name = c.name;
    d.x_m = c.x_m;
    d.y_m = c.y_m;
    world.AddBuoy(d);
  }
}

void BuoysToWire(const physics::World& world, wire::State* out) {
  uint32_t index = 0;
  for (const physics::BuoyState& b : world.Buoys()) {
    wire::BuoyPose* w = out->add_buoys();
    w->set_index(index++);
    w->set_name(b.name);
    const Eigen::Vector3d axis = b.orientation * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d foot = b.position_m - axis * b.cg_height_m;
    w->mutable_position_m()->set_x(foot.x());
    w->mutable_position_m()->set_y(foot.y());
    w->mutable_position_m()->set_z(foot.z());
    w->mutable_orientation()->set_w(b.orientation.w());
    w->mutable_orientation()->set_x(b.orientation.x());
    w->mutable_orientation()->set_y(b.orientation.y());
    w->mutable_orientation()->set_z(b.orientation.z());
    w->set_tilt_deg(b.tilt_deg);
    w->set_offset_m(b.offset_m);
    w->set_radius_m(b.radius_m);
    w->set_height_m(b.height_m);
  }
}

}  // namespace cox::app
