#pragma once
/// `coxswain-sim washout`: feeds a synthetic input (step, sine) or a physics
/// manoeuvre through the washout, the limits and the Stewart kinematics, and
/// writes CSV, a PNG plot and a printed summary. Usage: docs/motion.md.

namespace CLI {
class App;
}

namespace cox::tools {

/// Adds the `washout` subcommand to app (its callback runs the whole command).
void AddWashoutCommand(CLI::App& app);

}  // namespace cox::tools
