/// coxswain-sim: headless tools on the physics and the motion cueing.
///   coxswain-sim manoeuvre NAME [--boat F] [--cube-size M] [--rate HZ] [--csv F] [--plot F] [--json]
///   coxswain-sim washout ...            (see --help)

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "sim/manoeuvre_cmd.h"
#include "sim/washout_cmd.h"

int main(int argc, char** argv) {
  CLI::App app{"coxswain-sim: headless physics and motion-cueing runs"};
  app.require_subcommand(1);
  std::string level = "warn";
  app.add_option("--log-level", level, "trace|debug|info|warn|error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app.parse_complete_callback([&] { spdlog::set_level(spdlog::level::from_str(level)); });
  cox::tools::AddManoeuvreCommand(app);
  cox::tools::AddWashoutCommand(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
