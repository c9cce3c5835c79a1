// Subcommands of sharksim-cli. Each registers its options and returns the function to run.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace sharksim::cli {

using Runner = std::function<int()>;

Runner addInfoCommand(CLI::App& app);
Runner addQcCommand(CLI::App& app);
Runner addKinematicsCommand(CLI::App& app);
Runner addModelCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addVideoCommand(CLI::App& app);
Runner addBatchCommand(CLI::App& app);

}  // namespace sharksim::cli
