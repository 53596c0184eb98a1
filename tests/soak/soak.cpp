// soak: the real coxswain-server for a long run at a high time scale, with
// clients connecting and leaving at random (seeded) and an instructor
// changing wind, sea, squalls and boats, recording on (issue 14, "Soak").
//
// It samples the server's resident memory (/proc/PID/status VmRSS) and the
// States a monitoring observer receives every second, and at the end writes
// DIR/soak.json (the summary: RSS slope by a least-squares fit, States per
// second, the longest gap between States, the loop's catch-up events, what
// the clients did), DIR/samples.csv and DIR/soak.svg (RSS and States/s over
// time). Exit 0 when there was no crash, no stall (no gap over --max-gap),
// the RSS slope stayed under --max-rss-slope and the recording reads back
// complete; 1 otherwise, saying why. docs/testing.md has the figures.
//
//   soak --sim-hours 2 --time-scale 40 --seed 1 --out out/soak     # the long form
//   soak --wall-seconds 180 --seed 1 --out build/.../soak          # the ctest form

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/connection.h"
#include "instructor/command_line.h"
#include "recording/reader.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

/// A program run as a child, its output into a log.
class Proc {
 public:
  Proc(const std::vector<std::string>& argv, const std::string& log) {
    pid_ = fork();
    if (pid_ == 0) {
      if (FILE* f = std::fopen(log.c_str(), "a")) {
        dup2(fileno(f), 1);
        dup2(fileno(f), 2);
      }
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Proc() { Stop(SIGKILL); }
  Proc(const Proc&) = delete;
  Proc& operator=(const Proc&) = delete;
  /// Sends `sig` and reaps; the exit code (-signal if killed by one).
  int Stop(int sig = SIGTERM) {
    if (pid_ <= 0) return code_;
    kill(pid_, sig);
    int st = 0;
    waitpid(pid_, &st, 0);
    pid_ = -1;
    code_ = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
    return code_;
  }
  /// True while running; false once it has exited by itself (*code set).
  bool Alive(int* code) {
    if (pid_ <= 0) return false;
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == 0) return true;
    pid_ = -1;
    code_ = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
    *code = code_;
    return false;
  }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_{-1};
  int code_{0};
};

long RssKiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

int FreePort() {
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::acceptor a(ioc, {boost::asio::ip::make_address("127.0.0.1"), 0});
  return a.local_endpoint().port();
}

struct Sample {
  double wall_s{0}, sim_s{0};
  long rss_kib{0};
  double states_per_s{0};
  uint32_t clients{0};
  uint64_t behind_events{0};
  double jitter_p99_us{0};
};

/// Least-squares slope of y over x.
double Slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  if (n < 2) return 0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double d = n * sxx - sx * sx;
  return d == 0 ? 0 : (n * sxy - sx * sy) / d;
}

/// Two stacked line charts (RSS in MiB, States/s) over wall minutes, as SVG.
std::string Svg(const std::vector<Sample>& s, double fit_from_s, double slope_kib_per_s, double fit_b) {
  const double w = 900, h = 260, left = 70, right = 20, top = 30;
  const double tmax = s.empty() ? 1 : std::max(1.0, s.back().wall_s);
  std::ostringstream out;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << 2 * h + 40
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  auto panel = [&](double y0, const std::string& title, auto value, const std::string& colour, bool fit) {
    double lo = 1e300, hi = -1e300;
    for (const auto& p : s) {
      lo = std::min(lo, value(p));
      hi = std::max(hi, value(p));
    }
    if (s.empty()) lo = 0, hi = 1;
    lo = std::min(lo, 0.0);
    if (hi <= lo) hi = lo + 1;
    hi += (hi - lo) * 0.05;
    const double pw = w - left - right, ph = h - top - 30;
    auto X = [&](double t) { return left + pw * t / tmax; };
    auto Y = [&](double v) { return y0 + top + ph * (1 - (v - lo) / (hi - lo)); };
    out << "<text x='" << left << "' y='" << y0 + 18 << "' font-weight='bold'>" << title << "</text>\n";
    out << "<rect x='" << left << "' y='" << y0 + top << "' width='" << pw << "' height='" << ph
        << "' fill='none' stroke='#888'/>\n";
    for (int k = 0; k <= 4; ++k) {
      const double v = lo + (hi - lo) * k / 4;
      out << "<text x='" << left - 6 << "' y='" << Y(v) + 4 << "' text-anchor='end'>" << std::lround(v)
          << "</text>\n";
      const double t = tmax * k / 4;
      out << "<text x='" << X(t) << "' y='" << y0 + top + ph + 16 << "' text-anchor='middle'>"
          << std::round(t / 6.0) / 10.0 << " min</text>\n";
    }
    out << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.5' points='";
    for (const auto& p : s) out << X(p.wall_s) << "," << Y(value(p)) << " ";
    out << "'/>\n";
    if (fit) {
      const double a = fit_b / 1024.0, b = slope_kib_per_s / 1024.0;  // MiB, MiB/s
      out << "<line x1='" << X(fit_from_s) << "' y1='" << Y(a + b * fit_from_s) << "' x2='" << X(tmax) << "' y2='"
          << Y(a + b * tmax) << "' stroke='black' stroke-dasharray='5,4'/>\n";
    }
  };
  panel(0, "server RSS [MiB] (dashed: least-squares fit after warm-up)",
        [](const Sample& p) { return static_cast<double>(p.rss_kib) / 1024.0; }, "#c0392b", true);
  panel(h + 20, "States per second received by an observer", [](const Sample& p) { return p.states_per_s; },
        "#2471a3", false);
  out << "</svg>\n";
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cox;
  CLI::App cli{"soak: the real coxswain-server under random clients and instructor changes, recording on"};
  double sim_hours = 2, time_scale = 40, wall_limit_s = 0, max_gap_s = 3, max_slope = 2.0;
  double warmup_fraction = 0.25;
  int physics_rate = 120, max_helms = 4, max_observers = 12;
  unsigned seed = 1;
  std::string out_dir = "soak-out";
  cli.add_option("--sim-hours", sim_hours, "stop after this much sim time (2)");
  cli.add_option("--time-scale", time_scale, "server --time-scale (40)");
  cli.add_option("--wall-seconds", wall_limit_s, "stop after this much wall time, whichever comes first (0 = none)");
  cli.add_option("--physics-rate", physics_rate, "server --physics-rate (120)");
  cli.add_option("--seed", seed, "seed of the random clients and changes (1)");
  cli.add_option("--out", out_dir, "folder for soak.json, samples.csv, soak.svg, logs, the recording");
  cli.add_option("--max-gap", max_gap_s, "a stall: no State for this many wall seconds (3)");
  cli.add_option("--max-rss-slope", max_slope,
                 "fail above this RSS slope after warm-up [MiB per wall minute] (2)");
  cli.add_option("--warmup", warmup_fraction, "fraction of the run left out of the fit (0.25)");
  cli.add_option("--max-helms", max_helms, "helm processes at most at once (4)");
  cli.add_option("--max-observers", max_observers, "observer connections at most at once (12)");
  CLI11_PARSE(cli, argc, argv);

  fs::remove_all(out_dir);
  fs::create_directories(out_dir + "/logs");
  const std::string bin = COXSWAIN_BINARY_DIR;
  const int port = FreePort();
  const std::string ready = out_dir + "/ready.json";
  std::printf("soak: seed %u, time scale %.0f, physics %d Hz, target %.2f sim h%s; out %s\n", seed, time_scale,
              physics_rate, sim_hours,
              wall_limit_s > 0 ? (", at most " + std::to_string(static_cast<int>(wall_limit_s)) + " s wall").c_str() : "",
              out_dir.c_str());
  std::fflush(stdout);
  setenv("COXSWAIN_TOKEN", "soak-token", 1);
  Proc server({bin + "/server/coxswain-server", "--listen", "127.0.0.1", "--port", std::to_string(port), "--no-web",
               "--record", "--recordings-dir", out_dir + "/rec", "--scenario",
               std::string(COXSWAIN_SOURCE_DIR) + "/deploy/scenarios/two_boats.json", "--physics-rate",
               std::to_string(physics_rate), "--time-scale", std::to_string(time_scale), "--ready-file", ready,
               "--log-level", "info"},
              out_dir + "/logs/server.log");
  for (int i = 0; i < 600 && !fs::exists(ready); ++i) std::this_thread::sleep_for(50ms);
  if (!fs::exists(ready)) {
    std::fprintf(stderr, "soak: the server did not start (see %s/logs/server.log)\n", out_dir.c_str());
    return 1;
  }

  // The monitor: an observer counting States and the longest gap between them.
  std::mutex mu;
  uint64_t states_total = 0;
  Clock::time_point last_state = Clock::now();
  double max_gap = 0;
  auto connect = [&](wire::Role role, const std::string& id, client::StateCallback cb = {}) {
    client::ConnectOptions o;
    o.port = static_cast<uint16_t>(port);
    o.role = role;
    o.identity = id;
    if (role == wire::ROLE_INSTRUCTOR) {
      o.token = "soak-token";
      o.software = "coxswain-instructor soak";
    }
    return std::make_unique<client::Connection>(o, std::move(cb));
  };
  std::unique_ptr<client::Connection> monitor, instructor;
  try {
    monitor = connect(wire::ROLE_OBSERVER, "soak-monitor", [&](const wire::State&, uint64_t) {
      std::lock_guard lock(mu);
      const auto now = Clock::now();
      max_gap = std::max(max_gap, std::chrono::duration<double>(now - last_state).count());
      last_state = now;
      ++states_total;
    });
    instructor = connect(wire::ROLE_INSTRUCTOR, "soak-instructor");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "soak: %s\n", e.what());
    return 1;
  }
  {
    std::lock_guard lock(mu);
    last_state = Clock::now();
    max_gap = 0;
  }

  std::mt19937 rng(seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  std::vector<std::unique_ptr<client::Connection>> observers;
  struct Helm {
    std::unique_ptr<Proc> proc;
    std::string boat;
  };
  std::vector<Helm> helms;
  std::map<std::string, int> did;  // what happened, counted
  std::vector<std::string> refusals;
  int next_id = 0;
  auto run = [&](const std::vector<std::string>& words) {
    instructor::Parsed p = instructor::ParseCommand(words);
    if (p.boat_name) {
      auto st = instructor->LatestState();
      uint32_t id = 0;
      if (st) {
        for (const auto& b : st->boats()) {
          if (b.name() == *p.boat_name) id = b.id();
        }
      }
      if (id == 0) return;
      if (p.command.has_remove_boat()) p.command.mutable_remove_boat()->set_boat_id(id);
    }
    const auto r = instructor->Execute(p.command, 30.0);
    ++did[words[0]];
    if (!r.ok()) {
      ++did[words[0] + " refused"];
      if (refusals.size() < 20) refusals.push_back(words[0] + ": " + r.reason());
    }
  };
  auto boats_now = [&] {
    std::vector<std::string> names;
    if (auto st = instructor->LatestState()) {
      for (const auto& b : st->boats()) names.push_back(b.name());
    }
    return names;
  };

  std::vector<Sample> samples;
  const auto t0 = Clock::now();
  auto next_sample = t0 + 1s;
  auto next_action = t0 + 500ms;
  uint64_t states_at_last = 0;
  double sim0 = -1, sim_now = 0;
  std::string failure;
  uint64_t behind0 = 0, behind_now = 0;
  double jitter_max = 0;
  for (;;) {
    const auto now = Clock::now();
    const double wall_s = std::chrono::duration<double>(now - t0).count();
    int code = 0;
    if (!server.Alive(&code)) {
      failure = "the server exited (code " + std::to_string(code) + ") during the soak";
      break;
    }
    if (monitor->closed()) {
      failure = "the server closed the monitor's connection";
      break;
    }
    if (auto st = monitor->LatestState()) {
      if (sim0 < 0) {
        sim0 = st->sim_time_s();
        behind0 = st->loop().behind_events();
      }
      sim_now = st->sim_time_s() - sim0;
      behind_now = st->loop().behind_events() - behind0;
    }
    if (sim_now >= sim_hours * 3600.0) break;
    if (wall_limit_s > 0 && wall_s >= wall_limit_s) break;
    {
      std::lock_guard lock(mu);
      const double gap = std::chrono::duration<double>(now - last_state).count();
      max_gap = std::max(max_gap, gap);
    }
    if (now >= next_sample) {
      next_sample += 1s;
      Sample s;
      s.wall_s = wall_s;
      s.sim_s = sim_now;
      s.rss_kib = RssKiB(server.pid());
      {
        std::lock_guard lock(mu);
        s.states_per_s = static_cast<double>(states_total - states_at_last);
        states_at_last = states_total;
      }
      if (auto st = monitor->LatestState()) {
        s.clients = st->loop().clients();
        s.jitter_p99_us = st->loop().tick_jitter_p99_us();
        jitter_max = std::max(jitter_max, s.jitter_p99_us);
      }
      s.behind_events = behind_now;
      samples.push_back(s);
      if (samples.size() % 30 == 0) {
        std::printf("soak: %5.0f s wall, %6.0f s sim, RSS %6.1f MiB, %3.0f States/s, %u clients, %zu helms\n",
                    wall_s, sim_now, static_cast<double>(s.rss_kib) / 1024.0, s.states_per_s, s.clients,
                    helms.size());
        std::fflush(stdout);
      }
    }
    if (now >= next_action) {
      next_action = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(uni(0.3, 1.5)));
      const double r = uni(0, 1);
      try {
        if (r < 0.16) {  // an observer connects
          if (observers.size() < static_cast<size_t>(max_observers)) {
            observers.push_back(connect(wire::ROLE_OBSERVER, "obs" + std::to_string(++next_id)));
            ++did["observer joins"];
          }
        } else if (r < 0.30) {  // an observer leaves
          if (!observers.empty()) {
            observers.erase(observers.begin() + static_cast<long>(pick(observers.size())));
            ++did["observer leaves"];
          }
        } else if (r < 0.42) {  // a helm starts on a boat nobody steers
          auto names = boats_now();
          std::vector<std::string> free;
          for (const auto& n : names) {
            if (std::none_of(helms.begin(), helms.end(), [&](const Helm& h) { return h.boat == n; })) {
              free.push_back(n);
            }
          }
          if (!free.empty() && helms.size() < static_cast<size_t>(max_helms)) {
            const std::string boat = free[pick(free.size())];
            const std::string id = "trainee" + std::to_string(++next_id);
            const int a = static_cast<int>(uni(50, 300));
            helms.push_back({std::make_unique<Proc>(
                                 std::vector<std::string>{bin + "/client/coxswain-helm", "-q", "-p", std::to_string(port),
                                                          "-i", id, "-b", boat, "--claim-file",
                                                          out_dir + "/logs/" + id + ".key", "--autopilot",
                                                          "0," + std::to_string(a) + ":" + std::to_string(a) + "," +
                                                              std::to_string(a) + ":0,0",
                                                          "--loop", "--speed", std::to_string(uni(5, 30))},
                                 out_dir + "/logs/helms.log"),
                             boat});
            ++did["helm joins"];
          }
        } else if (r < 0.52) {  // a helm leaves: quit, or killed -9
          if (!helms.empty()) {
            const size_t i = pick(helms.size());
            const bool nine = uni(0, 1) < 0.5;
            helms[i].proc->Stop(nine ? SIGKILL : SIGTERM);
            helms.erase(helms.begin() + static_cast<long>(i));
            ++did[nine ? "helm killed -9" : "helm quits"];
          }
        } else if (r < 0.64) {
          run({"wind", "--speed", std::to_string(uni(0, 35)), "--from", std::to_string(uni(0, 359)), "--gust",
               std::to_string(uni(0, 8))});
        } else if (r < 0.74) {
          run({"swell", "--sea-state", std::to_string(pick(6)), "--from", std::to_string(uni(0, 359))});
        } else if (r < 0.82) {
          if (uni(0, 1) < 0.6) {
            run({"squall", "--from", std::to_string(uni(0, 359)), "--wind", std::to_string(uni(15, 45)), "--in",
                 std::to_string(uni(20, 200))});
          } else {
            run({"squall", "clear"});
          }
        } else if (r < 0.91) {  // a boat spawned (at most 6 in the world)
          if (boats_now().size() < 6) {
            run({"spawn", "boat" + std::to_string(++next_id), "--x", std::to_string(uni(-400, 400)), "--y",
                 std::to_string(uni(-400, 400)), "--heading", std::to_string(uni(0, 359))});
          }
        } else {  // a spawned boat removed (red and blue stay)
          std::vector<std::string> spawned;
          for (const auto& n : boats_now()) {
            if (n != "red" && n != "blue") spawned.push_back(n);
          }
          if (!spawned.empty()) run({"remove", spawned[pick(spawned.size())]});
        }
      } catch (const std::exception& e) {
        ++did["client errors"];
        if (refusals.size() < 20) refusals.push_back(std::string("client: ") + e.what());
      }
    }
    std::this_thread::sleep_for(20ms);
  }

  // The end: clients go, the server stops cleanly, the recording reads back.
  const double wall_total = std::chrono::duration<double>(Clock::now() - t0).count();
  for (auto& h : helms) h.proc->Stop(SIGTERM);
  helms.clear();
  observers.clear();
  monitor.reset();
  instructor.reset();
  const int server_code = failure.empty() ? server.Stop(SIGTERM) : server.Stop(SIGKILL);
  if (failure.empty() && server_code != 0) failure = "the server exited with code " + std::to_string(server_code);
  uint64_t rec_states = 0;
  bool rec_complete = false;
  std::string rec_problem;
  try {
    for (const auto& e : fs::directory_iterator(out_dir + "/rec")) {
      if (e.path().extension() != ".coxrec") continue;
      recording::RecordingReader rr(e.path().string());
      recording::Record rec;
      while (rr.Next(&rec)) rec_states += rec.type == recording::RecordType::kState ? 1 : 0;
      rec_complete = rr.complete();
      rec_problem = rr.problem();
    }
  } catch (const std::exception& e) {
    rec_problem = e.what();
  }
  if (failure.empty() && !rec_complete) failure = "the recording is not complete: " + rec_problem;

  // RSS slope after warm-up.
  std::vector<double> xs, ys;
  const double fit_from = wall_total * warmup_fraction;
  for (const auto& s : samples) {
    if (s.wall_s >= fit_from && s.rss_kib > 0) {
      xs.push_back(s.wall_s);
      ys.push_back(static_cast<double>(s.rss_kib));
    }
  }
  const double slope_kib_s = Slope(xs, ys);
  double mean_x = 0, mean_y = 0;
  for (size_t i = 0; i < xs.size(); ++i) mean_x += xs[i] / static_cast<double>(xs.size()), mean_y += ys[i] / static_cast<double>(xs.size());
  const double intercept = mean_y - slope_kib_s * mean_x;
  const double slope_mib_min = slope_kib_s * 60.0 / 1024.0;
  const double sim_rate = wall_total > 0 ? sim_now / wall_total : 0;
  const double slope_mib_sim_h = sim_rate > 0 ? slope_kib_s / sim_rate * 3600.0 / 1024.0 : 0;
  double sps_min = 1e9, sps_sum = 0;
  long rss_first = samples.empty() ? 0 : samples.front().rss_kib, rss_max = 0;
  for (const auto& s : samples) {
    if (&s != &samples.front() && &s != &samples.back()) sps_min = std::min(sps_min, s.states_per_s);
    sps_sum += s.states_per_s;
    rss_max = std::max(rss_max, s.rss_kib);
  }
  if (samples.size() < 3) sps_min = 0;
  {
    std::lock_guard lock(mu);
    if (failure.empty() && max_gap > max_gap_s) {
      failure = "stall: no State for " + std::to_string(max_gap) + " s";
    }
  }
  if (failure.empty() && xs.size() >= 10 && slope_mib_min > max_slope) {
    failure = "RSS grows " + std::to_string(slope_mib_min) + " MiB per minute after warm-up (limit " +
              std::to_string(max_slope) + ")";
  }
  if (failure.empty() && samples.size() < 10) failure = "fewer than 10 samples";

  nlohmann::json j;
  j["seed"] = seed;
  j["time_scale"] = time_scale;
  j["physics_rate_hz"] = physics_rate;
  j["wall_s"] = wall_total;
  j["sim_s"] = sim_now;
  j["sim_per_wall"] = sim_rate;
  j["rss_first_mib"] = static_cast<double>(rss_first) / 1024.0;
  j["rss_last_mib"] = samples.empty() ? 0.0 : static_cast<double>(samples.back().rss_kib) / 1024.0;
  j["rss_max_mib"] = static_cast<double>(rss_max) / 1024.0;
  j["rss_slope_mib_per_wall_min"] = slope_mib_min;
  j["rss_slope_mib_per_sim_hour"] = slope_mib_sim_h;
  j["rss_fit_from_wall_s"] = fit_from;
  j["states_per_s_mean"] = samples.empty() ? 0.0 : sps_sum / static_cast<double>(samples.size());
  j["states_per_s_min"] = sps_min;
  j["states_total"] = states_total;
  j["max_gap_between_states_s"] = max_gap;
  j["loop_behind_events"] = behind_now;
  j["tick_jitter_p99_us_max"] = jitter_max;
  j["recording_states"] = rec_states;
  j["recording_complete"] = rec_complete;
  j["actions"] = did;
  j["refusals_first_20"] = refusals;
  j["server_exit_code"] = server_code;
  j["ok"] = failure.empty();
  j["failure"] = failure;
  std::ofstream(out_dir + "/soak.json") << j.dump(2) << "\n";
  {
    std::ofstream csv(out_dir + "/samples.csv");
    csv << "wall_s,sim_s,rss_kib,states_per_s,clients,behind_events,tick_jitter_p99_us\n";
    for (const auto& s : samples) {
      csv << s.wall_s << "," << s.sim_s << "," << s.rss_kib << "," << s.states_per_s << "," << s.clients << ","
          << s.behind_events << "," << s.jitter_p99_us << "\n";
    }
  }
  std::ofstream(out_dir + "/soak.svg") << Svg(samples, fit_from, slope_kib_s, intercept);
  std::printf("soak: %.0f s wall, %.0f s sim (%.1fx), RSS %.1f -> %.1f MiB (max %.1f), slope %+.3f MiB/min "
              "(%+.2f MiB per sim hour), States/s mean %.1f min %.0f, longest gap %.2f s, %llu catch-ups; "
              "recording %llu States %s\n",
              wall_total, sim_now, sim_rate, static_cast<double>(rss_first) / 1024.0,
              samples.empty() ? 0.0 : static_cast<double>(samples.back().rss_kib) / 1024.0,
              static_cast<double>(rss_max) / 1024.0, slope_mib_min, slope_mib_sim_h,
              samples.empty() ? 0.0 : sps_sum / static_cast<double>(samples.size()), sps_min, max_gap,
              static_cast<unsigned long long>(behind_now), static_cast<unsigned long long>(rec_states),
              rec_complete ? "complete" : "INCOMPLETE");
  std::printf("soak: %s; %s/soak.json, samples.csv, soak.svg\n", failure.empty() ? "ok" : ("FAILED: " + failure).c_str(),
              out_dir.c_str());
  return failure.empty() ? 0 : 1;
}
