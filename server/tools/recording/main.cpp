// coxswain-recording: inspect recording files (docs/recording.md).
//   coxswain-recording info recordings/20261212-164500-two_boats.coxrec [--json]
// Exit status: 0 readable (also when truncated: says so), 2 not a recording
// (or another format version, or unreadable) or a usage error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "recording/summary.h"

namespace {

using cox::recording::RecordingSummary;

void PrintText(const RecordingSummary& s) {
  const auto& h = s.header;
  std::printf("%s\n", s.path.c_str());
  std::printf("  format %u, %s, started %s, scenario '%s'\n", static_cast<unsigned>(h.version),
              h.server.c_str(), h.started.c_str(), h.scenario.c_str());
  std::printf(
      "  rates: physics %g Hz, state %g Hz, recorded %g States per sim second, time "
      "scale %gx\n",
      h.physics_rate_hz, h.state_rate_hz, h.record_state_rate_hz, h.time_scale);
  std::printf("  sim time %.3f .. %.3f s (%.3f s): %llu States, %llu Events, %llu bytes\n",
              s.sim_start_s, s.sim_end_s, s.duration_s(), static_cast<unsigned long long>(s.states),
              static_cast<unsigned long long>(s.events),
              static_cast<unsigned long long>(s.size_bytes));
  std::string boats;
  for (const auto& b : s.boats) boats += (boats.empty() ? "" : ", ") + b;
  std::printf("  boats: %s\n", boats.empty() ? "none" : boats.c_str());
  if (s.dropped_states > 0) {
    std::printf("  %llu States dropped while recording (the disk did not keep up)\n",
                static_cast<unsigned long long>(s.dropped_states));
  }
  if (s.complete) {
    std::printf("  ended cleanly (end marker)\n");
  } else {
    std::printf("  TRUNCATED (no end marker: the server stopped without closing it)\n  %s\n",
                s.problem.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "coxswain-recording: inspect coxswain recordings (*.coxrec, docs/recording.md).\n"
      "Exit status 0 readable (also when truncated), 2 not a recording or usage error."};
  cli.require_subcommand(1);
  std::string file;
  bool json = false;
  auto* info = cli.add_subcommand("info",
                                  "summary: header, sim time range, boats, counts, "
                                  "whether it ended cleanly or is truncated");
  info->add_option("file", file, "recording file")->required();
  info->add_flag("--json", json, "as JSON");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    const RecordingSummary s = cox::recording::Summarise(file);
    if (json) {
      std::cout << cox::recording::SummaryToJson(s).dump(2) << "\n";
    } else {
      PrintText(s);
    }
    // A truncated file is still readable up to its last whole record.
    if (!s.complete) std::cerr << s.problem << "\n";
    return 0;
  } catch (const cox::recording::RecordingError& e) {
    std::cerr << "coxswain-recording: " << e.what() << "\n";
    return 2;
  }
}
