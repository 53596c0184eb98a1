#include "sim/washout_cmd.h"

#include <CLI/CLI.hpp>

namespace cox::tools {
void AddWashoutCommand(CLI::App& app) { app.add_subcommand("washout", "motion cueing"); }
}  // namespace cox::tools
