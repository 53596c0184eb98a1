#pragma once
/// `coxswain-sim manoeuvre NAME`: runs one seed 000 manoeuvre headless and
/// prints a table (or one JSON object with --json), with optional CSV and PNG.

namespace CLI {
class App;
}

namespace cox::tools {

void AddManoeuvreCommand(CLI::App& app);

}  // namespace cox::tools
