// Moored buoys a trainee would notice: they ride and tilt in the waves, a
// boat hitting one at 10 kn knocks it away and its mooring brings it back,
// and a boat lying against one in a swell neither explodes nor drifts off.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/units.h"
#include "physics/world.h"
#include "launch.h"

namespace cox::physics {
namespace {

sea::SeaParams Swell(double h_m, double period_s) {
  sea::SeaParams p;
  sea::SwellComponent c;
  c.height_m = h_m;
  c.period_s = period_s;
  c.from_deg = 270.0;
  p.swell.push_back(c);
  return p;
}

BoatId Launch(World& w, double x, double y, double heading_deg, double kn) {
  return test_support::Launch(w, "alpha", x, y, heading_deg, kn);
}

TEST(Buoy, RidesAndTiltsInASwellAndStaysOnItsMooring) {
  WorldParams p;
  p.sea = Swell(1.0, 5.0);
  World w(p);
  BuoyDef d;
  d.name = "P1";
  d.x_m = 10.0;
  d.y_m = 20.0;
  w.AddBuoy(d);
  double zmin = 1e9, zmax = -1e9, tilt = 0.0, off = 0.0;
  while (w.time_s() < 30.0) {
    w.Step();
    const BuoyState b = w.Buoys().at(0);
    if (w.time_s() < 5.0) continue;  // settle
    zmin = std::min(zmin, b.position_m.z());
    zmax = std::max(zmax, b.position_m.z());
    tilt = std::max(tilt, b.tilt_deg);
    off = std::max(off, b.offset_m);
  }
  EXPECT_GT(zmax - zmin, 0.6) << "it heaves with the 1 m swell";
  EXPECT_LT(zmax - zmin, 1.4);
  EXPECT_GT(tilt, 1.5) << "it tilts on the wave slopes (max slope 4.6 deg)";
  EXPECT_LT(tilt, 45.0);
  EXPECT_LT(off, 1.0) << "the mooring holds it";
}

TEST(Buoy, BadDefIsRefusedByName) {
  World w;
  BuoyDef d;
  d.name = "S3";
  d.mass_kg = 5000.0;
  try {
    w.AddBuoy(d);
    FAIL() << "a sinking buoy was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("buoy 'S3': mass_kg"), std::string::npos) << e.what();
  }
  EXPECT_EQ(w.buoy_count(), 0u);
}

struct Hit {
  double max_offset_m{0};
  double returned_after_s{-1};  // from the hit until back within 1 m for good
  int events{0};
  double speed_mps{0}, impulse_ns{0};
  std::string other;
};

Hit HitBuoyAt10Kn(const BuoyDef& def) {
  WorldParams p;
  p.rate_hz = 240.0;
  World w(p);
  w.AddBuoy(def);
  // The bow meets the buoy 0.4 m to starboard of its stem, so the boat pushes it aside and passes.
  const BoatId boat = Launch(w, def.x_m - 0.4, def.y_m - 12.0, 0.0, 10.0);
  Hit h;
  double hit_at = -1.0, last_out = -1.0;
  while (w.time_s() < 120.0) {
    w.Step();
    if (hit_at < 0.0 && w.touching_pairs() > 0) hit_at = w.time_s();
    // Once the boat is well past, take it away: the buoy is on its own.
    if (hit_at > 0.0 && w.time_s() > hit_at + 5.0 && w.HasBoat(boat)) w.RemoveBoat(boat);
    const BuoyState b = w.Buoys().at(0);
    h.max_offset_m = std::max(h.max_offset_m, b.offset_m);
    if (b.offset_m > 1.0) last_out = w.time_s();
    for (const ContactEvent& e : w.TakeContacts()) {
      ++h.events;
      h.speed_mps = e.relative_speed_mps;
      h.impulse_ns = e.impulse_ns;
      h.other = e.other_name;
    }
  }
  if (hit_at > 0.0 && last_out > 0.0 && last_out < 119.0) h.returned_after_s = last_out - hit_at;
  return h;
}

TEST(Buoy, KnockedAt10KnItMovesAndItsMooringBringsItBackWithin60s) {
  BuoyDef d;
  d.name = "S4";
  d.x_m = 0.0;
  d.y_m = 40.0;
  const Hit h = HitBuoyAt10Kn(d);
  std::printf("moved %.2f m, back within 1 m after %.1f s, speed %.2f m/s, impulse %.0f N s\n", h.max_offset_m,
              h.returned_after_s, h.speed_mps, h.impulse_ns);
  EXPECT_GT(h.max_offset_m, 1.5) << "the hit moves it";
  ASSERT_GT(h.returned_after_s, 0.0) << "it never came back within 1 m of its mooring";
  EXPECT_LT(h.returned_after_s, 60.0);
  EXPECT_EQ(h.events, 1);
  EXPECT_EQ(h.other, "S4");
  EXPECT_GT(h.speed_mps, 1.0);
  EXPECT_LT(h.speed_mps, KnotsToMps(10.5));
  EXPECT_GT(h.impulse_ns, 100.0);
}

TEST(Buoy, ABoatLyingAgainstABuoyInASwellStaysPut) {
  WorldParams p;
  p.sea = Swell(0.8, 6.0);
  World w(p);
  BuoyDef d;
  d.name = "P2";
  d.x_m = 0.0;
  d.y_m = 0.0;
  w.AddBuoy(d);
  // Beam on, the port tube ~0.2 m from the buoy.
  const BoatId boat = Launch(w, 1.25 + 0.35 + 0.2, -1.0, 0.0, 0.0);
  const Eigen::Vector3d start = w.Boat(boat).position_m;
  double max_speed = 0.0, max_off = 0.0, max_tilt = 0.0;
  while (w.time_s() < 60.0) {
    w.Step();
    const BoatState s = w.Boat(boat);
    const BuoyState b = w.Buoys().at(0);
    max_speed = std::max(max_speed, s.speed_kn);
    max_off = std::max(max_off, b.offset_m);
    max_tilt = std::max(max_tilt, b.tilt_deg);
    ASSERT_TRUE(s.position_m.allFinite() && b.position_m.allFinite());
  }
  const BoatState s = w.Boat(boat);
  const double drift = std::hypot(s.position_m.x() - start.x(), s.position_m.y() - start.y());
  std::printf("boat drift %.2f m, max %.2f kn; buoy max offset %.2f m, tilt %.1f deg\n", drift, max_speed,
              max_off, max_tilt);
  EXPECT_EQ(s.resets, 0);
  EXPECT_LT(max_speed, 3.0);
  EXPECT_LT(drift, 10.0);
  EXPECT_LT(max_off, 2.0);
  EXPECT_LT(max_tilt, 45.0);
}

}  // namespace
}  // namespace cox::physics
