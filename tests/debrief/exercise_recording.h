#pragma once
// A real two-boat exercise recorded by the real server (in process, 8x time
// scale): red waits, then goes full throttle; blue circles; the instructor
// ines raises the wind to 25 kn half way. The debrief tests read this file.

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "../recording/temp_dir.h"
#include "app/server.h"
#include "common/connection.h"

namespace cox::testing {

inline constexpr const char* kDebriefToken = "debrief-token";
inline constexpr const char* kDebriefProgram = COXSWAIN_BINARY_DIR "/client/coxswain-debrief";

inline const char* kExerciseScenario = R"({
  "name": "debrief test",
  "environment": {"wind": {"speed_mps": 4.0, "from_deg": 270.0},
                  "sea": {"swell": [{"height_m": 0.4, "period_s": 6.0, "from_deg": 250.0}]}},
  "boats": [
    {"name": "red", "spawn": {"x_m": 0.0, "y_m": 0.0, "heading_deg": 0.0}},
    {"name": "blue", "spawn": {"x_m": 30.0, "y_m": 0.0, "heading_deg": 0.0}}
  ],
  "course": {"name": "corridor", "corridor": {"x_m": -5.0, "y_m": 40.0, "heading_deg": 0.0,
             "buoys_per_line": 6, "line_spacing_m": 20.0, "buoy_spacing_m": 30.0}}
})";

/// Sim times of what happened in the recording.
struct ExerciseTimes {
  double start_s{0};     ///< first State
  double throttle_s{0};  ///< red's throttle went to full (after ~3 s of standing still)
  double wind_s{0};      ///< the wind event
  double end_s{0};       ///< last State
};

/// A server for the debrief tests: in process, loopback, 8x, web port on.
inline app::ServerConfig DebriefServerConfig(const std::string& recordings_dir) {
  app::ServerConfig c;
  c.listen_address = "127.0.0.1";
  c.port = 0;
  c.web_port = 0;
  c.physics_rate_hz = 120;
  c.state_rate_hz = 60;
  c.time_scale = 8.0;
  c.instructor_token = kDebriefToken;
  c.log_level = "warn";
  c.recordings_dir = recordings_dir;
  c.debrief_program = kDebriefProgram;
  // The recorded trainees' claims end with their sessions, so a test may
  // connect a trainee of the same name again without the claim key.
  c.claim_hold_s = 0;
  return c;
}

inline std::unique_ptr<client::Connection> ConnectAs(uint16_t port, wire::Role role,
                                                     const std::string& identity,
                                                     const std::string& boat = "") {
  client::ConnectOptions o;
  o.port = port;
  o.role = role;
  o.identity = identity;
  if (role == wire::ROLE_INSTRUCTOR) o.token = kDebriefToken;
  if (!boat.empty()) o.boat_name = boat;
  return std::make_unique<client::Connection>(o);
}

inline std::shared_ptr<const wire::State> AfterSimS(client::Connection& c, double s) {
  auto now = c.WaitState(0);
  if (!now) return nullptr;
  const double until = now->sim_time_s() + s;
  return c.WaitFor([&](const wire::State& st) { return st.sim_time_s() >= until; }, 30 + s);
}

/// Records the exercise (about 14 sim s) into dir/NAME.coxrec with a running
/// server on `server`; returns the times.
inline ExerciseTimes RecordExercise(app::Server& server, const std::string& name) {
  ExerciseTimes t;
  auto ines = ConnectAs(server.port(), wire::ROLE_INSTRUCTOR, "ines");
  wire::Command load;
  load.mutable_load_scenario()->set_json(kExerciseScenario);
  EXPECT_TRUE(ines->Execute(load).ok());
  auto alice = ConnectAs(server.port(), wire::ROLE_TRAINEE, "alice", "red");
  auto bob = ConnectAs(server.port(), wire::ROLE_TRAINEE, "bob", "blue");
  alice->SendControls(0.0, wire::GEAR_NEUTRAL, 0.0);
  bob->SendControls(0.6, wire::GEAR_FORWARD, 15.0);
  // Let the boats settle from their spawn (a freshly floated hull trims and
  // rocks for a second or two) before the recording starts.
  AfterSimS(*ines, 3.0);
  wire::Command start;
  start.mutable_start_recording()->set_name(name);
  const auto r = ines->Execute(start);
  EXPECT_TRUE(r.ok()) << r.reason();
  t.start_s = AfterSimS(*ines, 0.1)->sim_time_s();
  t.throttle_s = AfterSimS(*ines, 3.0)->sim_time_s();
  alice->SendControls(1.0, wire::GEAR_FORWARD, 0.0);
  t.wind_s = AfterSimS(*ines, 3.0)->sim_time_s();
  wire::Command wind;
  wind.mutable_wind()->set_speed_mps(12.861);  // 25 kn
  EXPECT_TRUE(ines->Execute(wind).ok());
  t.end_s = AfterSimS(*ines, 8.0)->sim_time_s();
  wire::Command stop;
  stop.mutable_stop_recording();
  EXPECT_TRUE(ines->Execute(stop).ok());
  return t;
}

/// One recorded exercise per test program run, shared by its tests.
class ExerciseFile {
 public:
  static const ExerciseFile& Get() {
    static ExerciseFile f;
    return f;
  }
  const std::string& path() const { return path_; }
  const ExerciseTimes& times() const { return times_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  ExerciseFile() {
    dir_ = std::filesystem::temp_directory_path() / ("coxswain-debrief-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    spdlog::set_level(spdlog::level::warn);
    app::Server server(DebriefServerConfig(dir_.string()));
    server.Start();
    times_ = RecordExercise(server, "exercise");
    server.Stop();
    path_ = (dir_ / "exercise.coxrec").string();
  }
  ~ExerciseFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path dir_;
  std::string path_;
  ExerciseTimes times_;
};

/// A program's exit status, stdout and stderr.
struct ProgramRun {
  int status{-1};  ///< exit code; -1 if killed by a signal
  int signal{0};
  std::string out, err;
};

inline ProgramRun RunProgram(const std::string& args, const std::string& scratch) {
  const std::string err_file = scratch + ".stderr";
  const std::string cmd = args + " 2>" + err_file;
  ProgramRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  // The shell reports a signal-killed child as 128 + signal.
  if (WIFEXITED(st)) {
    r.status = WEXITSTATUS(st);
    if (r.status > 128) {
      r.signal = r.status - 128;
      r.status = -1;
    }
  }
  r.err = ReadFileBytes(err_file);
  std::filesystem::remove(err_file);
  return r;
}

}  // namespace cox::testing
