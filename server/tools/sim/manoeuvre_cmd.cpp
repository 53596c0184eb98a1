#include "sim/manoeuvre_cmd.h"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "boat/boat_config.h"
#include "physics/manoeuvre.h"
#include "sim/track_plot.h"

namespace cox::tools {
namespace {

struct Args {
  std::string name;
  std::string boat_file;
  double cube_size_m{0.0};
  double rate_hz{240.0};
  std::string csv;
  std::string plot;
  bool json{false};
  physics::ManoeuvreOptions opt;  ///< swell, wind, held controls
};

void WriteCsv(const physics::ManoeuvreResult& r, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write CSV '" + path + "'");
  f << "t_s,x_m,y_m,z_m,speed_kn,heading_deg,roll_deg,pitch_deg,rpm,throttle,helm_deg,thrust_n,"
       "surface_z_m,fx_helm_mps2,fy_helm_mps2,fz_helm_mps2,p_radps,q_radps,r_radps\n";
  char line[512];
  for (const auto& m : r.samples) {
    std::snprintf(line, sizeof line,
                  "%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.3f,%.1f,%.3f,%.2f,%.1f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f\n",
                  m.t_s, m.x_m, m.y_m, m.z_m, m.speed_kn, m.heading_deg, m.roll_deg, m.pitch_deg,
                  m.rpm, m.throttle, m.helm_deg, m.thrust_n, m.surface_z_m,
                  m.specific_force_helm_mps2.x(), m.specific_force_helm_mps2.y(),
                  m.specific_force_helm_mps2.z(), m.angular_velocity_radps.x(),
                  m.angular_velocity_radps.y(), m.angular_velocity_radps.z());
    f << line;
  }
}

int Run(const Args& a) {
  physics::ManoeuvreOptions opt = a.opt;
  try {
    if (!a.boat_file.empty()) opt.boat = boat::LoadBoatConfig(a.boat_file);
  } catch (const std::exception& e) {
    std::cerr << "coxswain-sim: " << e.what() << "\n";
    return 2;
  }
  opt.rate_hz = a.rate_hz;
  opt.cube_size_m = a.cube_size_m;
  physics::ManoeuvreResult r;
  try {
    r = physics::RunManoeuvre(a.name, opt);
  } catch (const std::exception& e) {
    std::cerr << "coxswain-sim: " << e.what() << "\n";
    return 2;
  }
  try {
    if (!a.csv.empty()) WriteCsv(r, a.csv);
    if (!a.plot.empty()) WriteTrackPlot(r, a.plot);
  } catch (const std::exception& e) {
    std::cerr << "coxswain-sim: " << e.what() << "\n";
    return 2;
  }
  if (a.json) {
    nlohmann::json j;
    j["manoeuvre"] = r.name;
    j["rate_hz"] = a.rate_hz;
    j["cube_size_m"] = a.cube_size_m > 0 ? a.cube_size_m : opt.boat.hull.cube_size_m;
    for (const auto& [k, v] : r.figures) j[k] = v;
    for (const auto& [k, v] : r.series) j[k] = v;
    j["notes"] = r.notes;
    std::cout << j.dump() << "\n";
  } else {
    std::printf("manoeuvre %s  (rate %.0f Hz, cube %.3f m)\n", r.name.c_str(), a.rate_hz,
                a.cube_size_m > 0 ? a.cube_size_m : opt.boat.hull.cube_size_m);
    std::printf("  %-24s %12s\n", "figure", "value");
    for (const auto& [k, v] : r.figures) std::printf("  %-28s %12.3f\n", k.c_str(), v);
    if (!r.series.empty()) {
      // Series side by side, one row per index (the throttle sweep's table).
      size_t rows = 0;
      std::printf("\n ");
      for (const auto& [k, v] : r.series) {
        std::printf(" %20s", k.c_str());
        rows = std::max(rows, v.size());
      }
      std::printf("\n");
      for (size_t i = 0; i < rows; ++i) {
        std::printf(" ");
        for (const auto& [k, v] : r.series) {
          if (i < v.size()) std::printf(" %20.3f", v[i]);
          else std::printf(" %20s", "");
        }
        std::printf("\n");
      }
    }
    for (const auto& n : r.notes) std::printf("  note: %s\n", n.c_str());
  }
  return 0;
}

}  // namespace

void AddManoeuvreCommand(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("manoeuvre", "run a seed 000 manoeuvre headless on calm water");
  cmd->add_option("name", args->name,
                  "float | accel | cruise | brake | turn | hard-turn | throttle-sweep | reverse | "
                  "swell | roll-decay | heave-decay | drift")
      ->required()
      ->check(CLI::IsMember(physics::ManoeuvreNames()));
  cmd->add_option("--boat", args->boat_file, "boat file (JSON); default: the embedded Brio 620")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cube-size", args->cube_size_m, "cube edge in metres (overrides the boat's)")
      ->check(CLI::Range(0.02, 1.0));
  cmd->add_option("--rate", args->rate_hz, "physics rate in Hz")->check(CLI::Range(30.0, 5000.0));
  cmd->add_option("--csv", args->csv, "write the samples (60 Hz) as CSV");
  cmd->add_option("--plot", args->plot, "write the track plot (PNG)");
  cmd->add_flag("--json", args->json, "print one JSON object instead of the table");
  auto& o = args->opt;
  cmd->add_option("--throttle", o.throttle, "held throttle 0..1 (accel, turn, hard-turn, reverse)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--helm", o.helm_deg, "held helm [deg] (turn, hard-turn; default full lock)")
      ->check(CLI::Range(-60.0, 60.0));
  cmd->add_option("--height", o.swell_height_m, "swell height crest to trough [m] (swell, drift; 0 = none)")->capture_default_str()
      ->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--period", o.swell_period_s, "swell period [s] (swell, drift)")->capture_default_str()
      ->check(CLI::Range(1.0, 30.0));
  cmd->add_option("--swell-from", o.swell_from_deg, "where the waves come from [deg] (swell, drift)")->capture_default_str()
      ->check(CLI::Range(0.0, 360.0));
  cmd->add_option("--wmo", o.wmo_code, "a WMO sea state 0..9 as well (drift, swell)")
      ->check(CLI::Range(0, 9));
  cmd->add_option("--wind", o.wind_mps, "mean wind [m/s] (drift)")->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--wind-from", o.wind_from_deg, "where the wind comes from [deg] (drift)")->capture_default_str()
      ->check(CLI::Range(0.0, 360.0));
  cmd->callback([args] {
    const int rc = Run(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cox::tools
