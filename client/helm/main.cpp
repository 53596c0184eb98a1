// coxswain-helm: a trainee's helm station. Claims a boat and sends throttle,
// gear and helm at a fixed rate from the keyboard, a joystick, a script or
// the waypoint autopilot; prints its boat's state.
#include <string>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "common/connection.h"
#include "helm/autopilot.h"
#include "helm/claim_file.h"
#include "helm/inputs.h"
#include "helm/script.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

const cox::wire::BoatState* FindBoat(const cox::wire::State& s, uint32_t id) {
  for (const auto& b : s.boats()) {
    if (b.id() == id) return &b;
  }
  return nullptr;
}

/// What the console's warning lights would show ("" = none): docs/casualties.md.
std::string Warnings(const cox::wire::BoatState& b) {
  std::string w;
  auto add = [&w](const std::string& s) { w += (w.empty() ? "" : "; ") + s; };
  const auto& f = b.failures();
  if (f.engine_stop()) {
    add("ENGINE STOPPED (" + f.stop_cause() + ")");
  } else if (b.engine_stopped()) {
    add("engine stopped: shift to neutral to restart");
  }
  if (f.power_fraction() > 0.0 && f.power_fraction() < 1.0) {
    add("ENGINE POWER LOW (" + std::to_string(static_cast<int>(f.power_fraction() * 100.0 + 0.5)) + " %)");
  }
  if (f.steering_jammed()) add("STEERING JAMMED");
  return w;
}

const char* GearName(cox::wire::Gear g) {
  return g == cox::wire::GEAR_FORWARD ? "F" : g == cox::wire::GEAR_REVERSE ? "R" : "N";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cox;
  CLI::App cli{"coxswain-helm: steer one boat on a coxswain-server.\n"
               "Keyboard: w/s throttle, a/d helm, f/n/r gear, space stop, q quit."};
  client::ConnectOptions o;
  o.role = wire::ROLE_TRAINEE;
  o.software = "coxswain-helm";
  std::string boat, script_path, joystick, autopilot;
  double speed_kn = 10, rate_hz = 50, duration_s = 0, print_hz = 2;
  bool loop = false, quiet = false;
  cli.add_option("--host", o.host, "server host (127.0.0.1)");
  cli.add_option("-p,--port", o.port, "server TCP port (7700)");
  cli.add_option("-b,--boat", boat, "boat to claim, by id or name (default: the one this identity held)");
  cli.add_option("-i,--identity", o.identity, "who you are; a reconnect with it gets the boat back")
      ->required();
  auto* src = cli.add_option_group("input", "where the controls come from (default: keyboard)");
  src->add_option("--script", script_path, "script file of 't throttle gear helm' lines (sim time)");
  src->add_option("--joystick", joystick, "Linux joystick device, e.g. /dev/input/js0");
  src->add_option("--autopilot", autopilot, "waypoints x1,y1:x2,y2:... (metres east,north)");
  src->require_option(0, 1);
  cli.add_option("--speed", speed_kn, "autopilot speed [kn] (10)")->check(CLI::Range(0.0, 60.0));
  cli.add_flag("--loop", loop, "autopilot: go round the waypoints forever");
  double arrive_m = 12.0;
  cli.add_option("--arrive", arrive_m, "autopilot: a waypoint is reached within this many metres (12)")
      ->check(CLI::Range(1.0, 100.0));
  cli.add_option("--rate", rate_hz, "controls per second, 30..60 (50)")->check(CLI::Range(30.0, 60.0));
  cli.add_option("--duration", duration_s, "stop after this many wall seconds (0 = until q / Ctrl-C)");
  cli.add_option("--print-rate", print_hz, "state lines per second (2; 0 = none)");
  cli.add_flag("-q,--quiet", quiet, "print nothing but errors");
  std::string claim_file;
  cli.add_option("--claim-file", claim_file,
                 "where the boat's claim key is kept, so a restarted helm gets the boat back "
                 "(default ~/.local/state/coxswain/claims/HOST_PORT_IDENTITY.key)");
  CLI11_PARSE(cli, argc, argv);
  if (claim_file.empty()) claim_file = helm::DefaultClaimFile(o.host, o.port, o.identity);
  o.claim_key = helm::ReadClaimKey(claim_file);

  // The boat claim: a number is an id, anything else a name.
  if (!boat.empty()) {
    char* end = nullptr;
    const unsigned long id = std::strtoul(boat.c_str(), &end, 10);
    if (end && *end == '\0') {
      o.boat_id = static_cast<uint32_t>(id);
    } else {
      o.boat_name = boat;
    }
  }
  // Inputs first, so a bad script fails before we claim a boat.
  std::vector<helm::ScriptLine> script;
  std::optional<helm::Autopilot> pilot;
  std::unique_ptr<helm::JoystickInput> stick;
  std::unique_ptr<helm::KeyboardInput> keys;
  try {
    if (!script_path.empty()) {
      script = helm::LoadScript(script_path);
    } else if (!autopilot.empty()) {
      helm::AutopilotGains g;
      g.loop = loop;
      g.arrive_radius_m = arrive_m;
      pilot.emplace(helm::ParseWaypoints(autopilot), speed_kn, g);
    } else if (!joystick.empty()) {
      stick = std::make_unique<helm::JoystickInput>(joystick);
    } else {
      keys = std::make_unique<helm::KeyboardInput>();
    }
  } catch (const std::exception& e) {
    std::cerr << "coxswain-helm: " << e.what() << "\n";
    return 2;
  }

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    client::Connection c(o);
    const uint32_t my = c.welcome().boat_id();
    if (const std::string why = helm::WriteClaimKey(claim_file, c.welcome().claim_key()); !why.empty()) {
      std::fprintf(stderr, "coxswain-helm: warning: %s; a restarted helm will not get boat %u back\n",
                   why.c_str(), my);
    }
    if (!quiet) {
      std::printf("coxswain-helm: steering boat %u '%s' as %s\n", my, c.welcome().boat_name().c_str(),
                  o.identity.c_str());
    }
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    const auto start = Clock::now();
    auto next = start;
    auto next_print = start;
    std::optional<double> t0;
    int code = 0;
    const std::string my_name = c.welcome().boat_name();
    bool present = true;
    std::string last_warning;
    while (!g_stop) {
      if (duration_s > 0 && Clock::now() - start >= std::chrono::duration<double>(duration_s)) break;
      if (c.closed()) {
        for (const auto& e : c.TakeErrors()) std::cerr << "coxswain-helm: server: " << e.reason() << "\n";
        std::cerr << "coxswain-helm: the server closed the connection\n";
        code = 4;
        break;
      }
      auto st = c.LatestState();
      const wire::BoatState* me = st ? FindBoat(*st, my) : nullptr;
      // The boat may leave the world (removed, or not in a scenario the
      // instructor loads); one of the same name comes back with the same id
      // and this helm steers it again.
      if (st && !me && present) {
        std::fprintf(stderr, "coxswain-helm: boat %u '%s' is gone from the world (removed, or not in "
                     "the scenario loaded); waiting for a boat of that name\n", my, my_name.c_str());
        present = false;
      } else if (me && !present) {
        std::fprintf(stderr, "coxswain-helm: boat %u '%s' is back; steering it\n", my, my_name.c_str());
        present = true;
      }
      // Controls from the chosen input.
      helm::HelmControls hc;
      bool send = true;
      if (!script.empty()) {
        if (st && !t0) t0 = st->sim_time_s();
        const helm::ScriptLine* l = st ? helm::ScriptAt(script, st->sim_time_s() - *t0) : nullptr;
        if (l) {
          hc.throttle = l->throttle;
          hc.gear = l->gear;
          hc.helm_deg = l->helm_deg;
        } else {
          send = false;
        }
      } else if (pilot) {
        if (me) {
          helm::AutopilotOutput a = pilot->Update(
              {me->position_m().x(), me->position_m().y(), me->heading_deg(), me->speed_kn()},
              st->sim_time_s());
          hc.throttle = a.throttle;
          hc.helm_deg = a.helm_deg;
        } else {
          send = false;
        }
      } else if (stick) {
        hc = stick->Poll();
      } else {
        hc = keys->Poll();
        if (hc.quit) break;
      }
      if (send && present) c.SendControls(hc.throttle, hc.gear, hc.helm_deg);
      for (const auto& e : c.TakeErrors()) std::cerr << "coxswain-helm: server: " << e.reason() << "\n";
      // The instructor's messages: always shown, even with --quiet.
      for (const auto& t : c.TakeTextMessages()) {
        std::printf("MESSAGE from %s: %s\n", t.from().c_str(), t.text().c_str());
        std::fflush(stdout);
      }
      // Engine and steering warnings, as a RIB's console shows them: printed
      // when they change, even with --quiet.
      if (me) {
        const std::string w = Warnings(*me);
        if (w != last_warning) {
          std::printf("%s\n", w.empty() ? "WARNING cleared: engine and steering normal" : ("WARNING: " + w).c_str());
          std::fflush(stdout);
          last_warning = w;
        }
      }
      // The boat's state, now and then.
      if (!quiet && print_hz > 0 && me && Clock::now() >= next_print) {
        std::printf("t=%8.2f  x=%8.1f y=%8.1f  hdg=%5.1f  %5.1f kn  %5.0f rpm  thr=%.2f %s helm=%+5.1f\n",
                    st->sim_time_s(), me->position_m().x(), me->position_m().y(), me->heading_deg(),
                    me->speed_kn(), me->engine_rpm(), me->throttle(), GearName(me->gear()),
                    me->helm_deg());
        std::fflush(stdout);
        next_print += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / print_hz));
        if (next_print < Clock::now()) next_print = Clock::now();
      }
      next += period;
      std::this_thread::sleep_until(next);
    }
    // Leave the boat idling, not at full throttle.
    if (!c.closed()) c.SendControls(0.0, wire::GEAR_NEUTRAL, 0.0);
    return code;
  } catch (const client::ConnectError& e) {
    std::cerr << "coxswain-helm: " << e.what() << "\n";
    return 3;
  }
}
