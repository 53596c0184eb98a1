#include "app/motion_output.h"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <map>
#include <stdexcept>

namespace cox::app {

namespace {

std::string Label(size_t i, const motion::MotionConfig& c) {
  return fmt::format("motion: platforms[{}] '{}'", i, c.name);
}

}  // namespace

MotionOutput::MotionOutput(boost::asio::io_context& io,
                           const std::vector<motion::MotionConfig>& configs) {
  // Names are how platforms find their boats: one platform per boat.
  std::map<std::string, size_t> by_boat;
  for (size_t i = 0; i < configs.size(); ++i) {
    const motion::MotionConfig& c = configs[i];
    if (c.boat.empty()) continue;
    auto [it, fresh] = by_boat.emplace(c.boat, i);
    if (!fresh) {
      throw std::runtime_error(fmt::format("{}: boat: '{}' already has platform {} '{}'",
                                           Label(i, c), c.boat, it->second,
                                           configs[it->second].name));
    }
  }
  platforms_.reserve(configs.size());
  for (size_t i = 0; i < configs.size(); ++i) {
    const motion::MotionConfig& c = configs[i];
    PlatformSlot p;
    p.config = c;
    try {
      p.cueing = std::make_unique<motion::MotionCueing>(c.washout, c.geometry, c.limits);
      p.command = p.cueing->Neutral();
      if (c.udp.enabled) p.udp = std::make_unique<motion::PlatformUdpSender>(io, c.udp);
    } catch (const std::exception& e) {
      throw std::runtime_error(Label(i, c) + ": " + e.what());
    }
    if (p.udp) {
      spdlog::info("platform '{}' (id {}) -> boat '{}', datagrams to {}:{} at {:g} Hz", c.name,
                   c.udp.platform_id, c.boat, p.udp->remote().address().to_string(),
                   p.udp->remote().port(), c.udp.rate_hz);
    } else {
      spdlog::info("platform '{}' -> boat '{}', no UDP output (udp.enabled false)", c.name, c.boat);
    }
    platforms_.push_back(std::move(p));
  }
}

void MotionOutput::SyncBoats(const physics::World& world) {
  if (platforms_.empty()) return;
  const std::vector<physics::BoatState> boats = world.Boats();
  for (PlatformSlot& p : platforms_) {
    physics::BoatId now = physics::kNoBoat;
    for (const auto& b : boats) {
      if (!p.config.boat.empty() && b.name == p.config.boat) now = b.id;
    }
    if (now == p.boat) continue;
    // A different boat (or none): forget the old boat's motion, keep the
    // platform's commanded pose so it glides instead of jumping.
    p.cueing->ResetWashout(p.state);
    if (now == physics::kNoBoat) {
      spdlog::info("platform '{}': boat '{}' is gone; gliding to neutral", p.config.name,
                   p.config.boat);
    } else {
      spdlog::info("platform '{}' follows boat {} '{}'", p.config.name, now, p.config.boat);
    }
    p.boat = now;
    if (now != physics::kNoBoat) p.boat_resets = world.Boat(now).resets;
  }
}

void MotionOutput::BoatReset(physics::BoatId id) {
  for (PlatformSlot& p : platforms_) {
    if (p.boat == id && id != physics::kNoBoat) p.cueing->ResetWashout(p.state);
  }
}

void MotionOutput::Step(const physics::World& world) {
  const double dt = world.dt_s();
  const double t = world.time_s();
  for (PlatformSlot& p : platforms_) {
    // The boat's head motion, or the rest input while no boat is bound.
    motion::WashoutInput in;
    if (p.boat != physics::kNoBoat && world.HasBoat(p.boat)) {
      const physics::BoatState b = world.Boat(p.boat);
      // The physics reset the boat (a fault or a runaway): forget, glide back.
      if (b.resets != p.boat_resets) {
        p.boat_resets = b.resets;
        p.cueing->ResetWashout(p.state);
      }
      in.specific_force_mps2 = b.specific_force_helm_mps2;
      in.angular_velocity_radps = b.angular_velocity_radps;
    } else {
      in.specific_force_mps2 = {0.0, 0.0, p.config.washout.gravity_mps2};
    }
    p.command = p.cueing->Step(in, dt, p.state);
    if (p.udp) p.udp->Offer(p.command, t);
  }
}

const PlatformSlot* MotionOutput::ForBoat(physics::BoatId id) const {
  if (id == physics::kNoBoat) return nullptr;
  for (const PlatformSlot& p : platforms_) {
    if (p.boat == id) return &p;
  }
  return nullptr;
}

}  // namespace cox::app
