// sharksim-cli: everything SharkSim computes, without a window, for scripts and clusters.
#include <CLI/CLI.hpp>

#include <iostream>
#include <new>
#include <stdexcept>

#include "Commands.h"
#include "CommonOptions.h"
#include "SceneCommands.h"
#include "core/Version.h"
#include "core/track/ReadError.h"
#include "core/util/AtomicFile.h"

namespace {

// What the user can fix (exit 2): the input, an output path, the command line. Anything else
// is SharkSim's fault (exit 1).
bool isBadInput(const std::exception& e) {
  return dynamic_cast<const sharksim::ReadError*>(&e) != nullptr ||
         dynamic_cast<const sharksim::OutputError*>(&e) != nullptr ||
         dynamic_cast<const sharksim::cli::UsageError*>(&e) != nullptr ||
         dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sharksim::cli;
  CLI::App app{
      "SharkSim command line: read animal tracks, flag data-quality problems, and "
      "export what the desktop application shows.\nExit status: 0 ok, 2 bad input or "
      "usage, 1 internal error.",
      "sharksim-cli"};
  app.set_version_flag("--version", std::string("sharksim-cli ") + SHARKSIM_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  NamedRunners commands{{"info", addInfoCommand(app)},
                        {"qc", addQcCommand(app)},
                        {"kinematics", addKinematicsCommand(app)},
                        {"model", addModelCommand(app)},
                        {"batch", addBatchCommand(app)}};
  for (auto& scene_command : addSceneCommands(app, argc > 0 ? argv[0] : "sharksim-cli"))
    commands.push_back(std::move(scene_command));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help/version to stdout, errors to stderr
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (const auto& [name, run] : commands)
      if (app.got_subcommand(name)) return run();
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "sharksim-cli: error: not enough memory for this input and command\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "sharksim-cli: error: " << e.what() << "\n";
    return isBadInput(e) ? kExitBadInput : kExitInternal;
  }
}
