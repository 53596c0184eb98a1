#pragma once
/// Internal to the manoeuvres: one boat in a world of its own, stepped with
/// controls and sampled at 60 Hz, and the small measurements they share.

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "physics/manoeuvre.h"
#include "physics/world.h"

namespace cox::physics::manoeuvres {

inline constexpr double kSampleRate_hz = 60.0;  // what is kept of each run (the state rate)
inline const Controls kIdle{0.0, Gear::kNeutral, 0.0};
inline const Controls kFull{1.0, Gear::kForward, 0.0};

// One boat in a calm world, stepped and sampled.
class Runner {
 public:
  explicit Runner(const ManoeuvreOptions& opt, sea::SeaParams sea = {}, WindParams wind = {}) {
    WorldParams wp;
    wp.rate_hz = opt.rate_hz;
    wp.sea = std::move(sea);
    wp.wind = wind;
    world_ = std::make_unique<World>(wp);
    BoatDef def;
    def.name = "trainee";
    def.config = opt.boat;
    if (opt.cube_size_m > 0.0) def.config.hull.cube_size_m = opt.cube_size_m;
    def.spawn.heading_deg = 0.0;  // due north: the track runs up the y axis
    def.controls = {0.0, Gear::kNeutral, 0.0};
    id_ = world_->AddBoat(def);
    every_ = std::max(1, static_cast<int>(std::lround(opt.rate_hz / kSampleRate_hz)));
  }

  /// Steps for `seconds` (or until `stop` says so) with `controls` applied each step.
  void RunWith(double seconds, const std::function<Controls(const BoatState&)>& controls,
               const std::function<bool(const BoatState&)>& stop = nullptr) {
    const double end = world_->time_s() + seconds;
    while (world_->time_s() < end - 0.5 * world_->dt_s()) {
      const BoatState s = world_->Boat(id_);
      world_->SetControls(id_, controls(s));
      world_->Step();
      if (++count_ % every_ == 0) Record();
      if (stop && stop(world_->Boat(id_))) break;
    }
  }
  void Run(double seconds, Controls c, const std::function<bool(const BoatState&)>& stop = nullptr) {
    RunWith(seconds, [c](const BoatState&) { return c; }, stop);
  }

  BoatState Now() const { return world_->Boat(id_); }
  World& world() { return *world_; }
  BoatId id() const { return id_; }
  double time() const { return world_->time_s(); }
  std::vector<ManoeuvreSample>& samples() { return samples_; }
  int resets() const { return Now().resets; }

 private:
  void Record() {
    const BoatState s = world_->Boat(id_);
    ManoeuvreSample m;
    m.t_s = world_->time_s();
    m.x_m = s.position_m.x();
    m.y_m = s.position_m.y();
    m.z_m = s.position_m.z();
    m.speed_kn = s.speed_kn;
    {
      const double h = s.heading_deg * M_PI / 180.0;
      m.surge_kn = (s.velocity_mps.x() * std::sin(h) + s.velocity_mps.y() * std::cos(h)) * 3600.0 / 1852.0;
    }
    m.heading_deg = s.heading_deg;
    m.roll_deg = s.roll_deg;
    m.pitch_deg = s.pitch_deg;
    m.rpm = s.engine_rpm;
    m.throttle = s.controls.throttle;
    m.helm_deg = s.controls.helm_deg;
    m.thrust_n = s.thrust_n;
    m.surface_z_m = world_->sea().Height(s.position_m.x(), s.position_m.y(), m.t_s);
    m.specific_force_helm_mps2 = s.specific_force_helm_mps2;
    m.angular_velocity_radps = s.angular_velocity_radps;
    samples_.push_back(m);
  }

  std::unique_ptr<World> world_;
  BoatId id_{kNoBoat};
  int every_{4};
  long count_{0};
  std::vector<ManoeuvreSample> samples_;
};


/// Signed heading change from prev to now, in (-180, 180].
double Unwrap(double prev, double now);

/// Mean of `get` over the samples of the last `seconds`.
double MeanOverLast(const std::vector<ManoeuvreSample>& s, double now, double seconds,
                    const std::function<double(const ManoeuvreSample&)>& get);

/// Least-squares circle through the (x, y) of samples [from, to) (Kasa's
/// algebraic fit); returns the diameter, 0 if fewer than 3 points.
double FitCircleDiameter(const std::vector<ManoeuvreSample>& s, size_t from, size_t to,
                         Eigen::Vector2d* centre = nullptr);

/// Length overall of the manoeuvre's boat from its voxel hull [m].
double BoatLength_m(const ManoeuvreOptions& opt);

/// Throttle that holds `target_kn` in steady running (approached from above).
double ThrottleFor(const ManoeuvreOptions& opt, double target_kn);

/// Damping ratio and period from the successive extrema of a decaying signal
/// x(t) about `rest` (logarithmic decrement of half cycles); extrema below
/// `floor` are noise and end the count. Returns false with fewer than 2.
bool LogDecrement(const std::vector<double>& t, const std::vector<double>& x, double rest,
                  double floor, double* zeta, double* period_s);

// The manoeuvres by family (manoeuvre_*.cpp).
ManoeuvreResult Float(const ManoeuvreOptions& opt);
ManoeuvreResult Accel(const ManoeuvreOptions& opt);
ManoeuvreResult Cruise(const ManoeuvreOptions& opt);
ManoeuvreResult Brake(const ManoeuvreOptions& opt);
ManoeuvreResult Turn(const ManoeuvreOptions& opt);
ManoeuvreResult HardTurn(const ManoeuvreOptions& opt);
ManoeuvreResult ThrottleSweep(const ManoeuvreOptions& opt);
ManoeuvreResult Reverse(const ManoeuvreOptions& opt);
ManoeuvreResult Swell(const ManoeuvreOptions& opt);
ManoeuvreResult RollDecay(const ManoeuvreOptions& opt);
ManoeuvreResult HeaveDecay(const ManoeuvreOptions& opt);
ManoeuvreResult Drift(const ManoeuvreOptions& opt);

}  // namespace cox::physics::manoeuvres
