// Contacts a trainee would notice: two RIBs meeting head-on never pass into
// each other and bounce apart at every physics rate; a buoy knocked at 10 kn
// swings away and its mooring brings it back; a boat resting against a buoy
// in a swell stays put; each contact is one event with speed and impulse.
// Interpenetration is checked against the real voxel sets (every cube of one
// hull against the occupied cells of the other's grid), not the contact model.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

#include "math/units.h"
#include "physics/boat_model.h"
#include "physics/world.h"
#include "launch.h"

namespace cox::physics {
namespace {

// The occupied cells of a boat's voxel set, in its CoM-centred body frame.
class VoxelSet {
 public:
  explicit VoxelSet(const BoatModel& m) : m_(m), s_(m.cube_size_m) {
    for (int c = 0; c < m.cube_count; ++c) cells_.insert(Key(Cell(Eigen::Vector3d(m.px[c], m.py[c], m.pz[c]))));
  }
  bool Inside(const Eigen::Vector3d& p) const { return cells_.count(Key(Cell(p))) != 0; }
  Eigen::Vector3d Cube(int c) const { return {m_.px[c], m_.py[c], m_.pz[c]}; }
  int count() const { return m_.cube_count; }

 private:
  Eigen::Vector3i Cell(const Eigen::Vector3d& p) const {
    // Cube centres lie on a lattice of pitch s through the first cube.
    const Eigen::Vector3d o(m_.px[0], m_.py[0], m_.pz[0]);
    return ((p - o) / s_).array().round().cast<int>();
  }
  static long long Key(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x() + 100000) << 40) ^ (static_cast<long long>(c.y() + 100000) << 20) ^
           static_cast<long long>(c.z() + 100000);
  }
  const BoatModel& m_;
  double s_;
  std::unordered_set<long long> cells_;
};

struct Pose {
  Eigen::Vector3d com;
  Eigen::Matrix3d R;
};

Pose ComPose(const BoatState& b, const BoatModel& m) {
  const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
  return {b.position_m + R * m.com_hull_m, R};
}

// Cubes of `a` inside `b`'s voxel set, at the boats' current poses.
int CubesInside(const VoxelSet& a, const Pose& pa, const VoxelSet& b, const Pose& pb) {
  int n = 0;
  const Eigen::Matrix3d Rt = pb.R.transpose();
  for (int c = 0; c < a.count(); ++c) {
    const Eigen::Vector3d w = pa.com + pa.R * a.Cube(c);
    if (b.Inside(Rt * (w - pb.com))) ++n;
  }
  return n;
}

using test_support::Launch;

struct HeadOn {
  int worst_inside{0};         // most cubes of one hull inside the other at any step
  double closing_mps{0};       // along the line, just before the touch
  double separating_mps{0};    // along the line, fastest within 1.5 s of the touch
  int resets{0};
  std::vector<ContactEvent> events;
};

HeadOn RunHeadOn(double rate_hz, const ContactParams& cp) {
  WorldParams p;
  p.rate_hz = rate_hz;
  p.contacts = cp;
  World w(p);
  // Bows about 3 m apart, each at 25 kn towards the other.
  const BoatId a = Launch(w, "alpha", 0.0, -5.0, 0.0, 25.0);
  const BoatId b = Launch(w, "bravo", 0.0, 5.0, 180.0, 25.0);
  const BoatModel ma = BuildBoatModel(boat::DefaultBoatConfig());
  const VoxelSet va(ma), vb(ma);
  HeadOn r;
  r.closing_mps = w.Boat(a).velocity_mps.y() - w.Boat(b).velocity_mps.y();
  double touched_at = -1.0;
  while (w.time_s() < 4.0) {
    w.Step();
    const BoatState sa = w.Boat(a), sb = w.Boat(b);
    const Pose pa = ComPose(sa, ma), pb = ComPose(sb, ma);
    r.worst_inside = std::max({r.worst_inside, CubesInside(va, pa, vb, pb), CubesInside(vb, pb, va, pa)});
    if (touched_at < 0.0 && w.touching_pairs() > 0) touched_at = w.time_s();
    if (touched_at < 0.0) r.closing_mps = sa.velocity_mps.y() - sb.velocity_mps.y();
    if (touched_at >= 0.0 && w.time_s() <= touched_at + 1.5) {
      r.separating_mps = std::max(r.separating_mps, sb.velocity_mps.y() - sa.velocity_mps.y());
    }
    r.resets = sa.resets + sb.resets;
  }
  r.events = w.TakeContacts();
  return r;
}

class HeadOnAt : public ::testing::TestWithParam<double> {};

TEST_P(HeadOnAt, TwoRibsAt25KnEachNeverInterpenetrateAndBounceApart) {
  const HeadOn r = RunHeadOn(GetParam(), ContactParams{});
  EXPECT_GT(r.closing_mps, KnotsToMps(44.0)) << "they met at full speed";
  EXPECT_EQ(r.worst_inside, 0) << "a cube of one hull was inside the other's voxels";
  EXPECT_GT(r.separating_mps, 0.2 * r.closing_mps) << "they bounce apart";
  EXPECT_EQ(r.resets, 0);
  std::printf("rate %.0f Hz: closing %.2f m/s, separating %.2f m/s, impulse %.0f N s\n", GetParam(),
              r.closing_mps, r.separating_mps, r.events.empty() ? 0.0 : r.events[0].impulse_ns);
  // Each boat's episode is one event (boat-boat is reported once, for the pair).
  ASSERT_EQ(r.events.size(), 1u);
  const ContactEvent& e = r.events[0];
  EXPECT_EQ(e.other_kind, BodyKind::kBoat);
  EXPECT_EQ(e.boat_name, "alpha");
  EXPECT_EQ(e.other_name, "bravo");
  EXPECT_NEAR(e.relative_speed_mps, r.closing_mps, 0.15 * r.closing_mps);
  // The impulse stops ~1500 kg of boat closing at ~25 m/s and throws it back:
  // between m_eff (1 + e) v with e in 0.2..1 for the reduced mass.
  EXPECT_GT(e.impulse_ns, 1.0e4);
  EXPECT_LT(e.impulse_ns, 1.0e5);
}

INSTANTIATE_TEST_SUITE_P(Rates, HeadOnAt, ::testing::Values(120.0, 240.0, 1000.0));

TEST(HeadOn, WithoutContactsTheHullsPassIntoEachOther) {
  ContactParams off;
  off.enabled = false;
  const HeadOn r = RunHeadOn(240.0, off);
  EXPECT_GT(r.worst_inside, 100);
  EXPECT_TRUE(r.events.empty());
}

TEST(HeadOn, AtSixtyKnotsClosingAt120HzStillNoCubeInside) {
  WorldParams p;
  p.rate_hz = 120.0;
  World w(p);
  const BoatId a = Launch(w, "alpha", 0.0, -5.0, 0.0, 30.0);
  const BoatId b = Launch(w, "bravo", 0.0, 5.0, 180.0, 30.0);
  const BoatModel m = BuildBoatModel(boat::DefaultBoatConfig());
  const VoxelSet v(m);
  int worst = 0;
  while (w.time_s() < 2.0) {
    w.Step();
    const Pose pa = ComPose(w.Boat(a), m), pb = ComPose(w.Boat(b), m);
    worst = std::max({worst, CubesInside(v, pa, v, pb), CubesInside(v, pb, v, pa)});
  }
  EXPECT_EQ(worst, 0);
}

}  // namespace
}  // namespace cox::physics
