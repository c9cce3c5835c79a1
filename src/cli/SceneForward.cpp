// sharksim-cli's render and video: the whole command line, as the user typed it after the
// command's name, goes to sharksim-cli-render, which replaces this process (exec), so its
// output, exit status and signals are the command's own.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>

#include "CommonOptions.h"
#include "SceneCommands.h"

namespace sharksim::cli {
namespace {

constexpr const char* kSceneProgram = "sharksim-cli-render";

// Beside this program (the build tree, bin/), or in the installed libexec/sharksim.
std::vector<std::filesystem::path> sceneProgramPlaces() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path dir = self.parent_path();
  return {dir / kSceneProgram, dir.parent_path() / "libexec" / "sharksim" / kSceneProgram};
}

int forward(const std::string& argv0, const std::string& command,
            const std::vector<std::string>& rest) {
  std::vector<std::string> words{argv0, command};
  words.insert(words.end(), rest.begin(), rest.end());
  std::vector<char*> argv;
  argv.reserve(words.size() + 1);
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  std::string looked;
  for (const std::filesystem::path& program : sceneProgramPlaces()) {
    std::cout.flush();
    ::execv(program.c_str(), argv.data());  // returns only on failure
    looked += (looked.empty() ? "" : ", ") + program.string() + " (" + std::strerror(errno) + ")";
  }
  std::cerr << "sharksim-cli: error: " << command << " needs " << kSceneProgram
            << ", which draws the scene; not found or not runnable: " << looked << "\n";
  return kExitInternal;
}

Runner addForward(CLI::App& app, const std::string& name, const char* help,
                  const std::string& argv0) {
  CLI::App* command = app.add_subcommand(name, help);
  // Every word after the name, --help included, is sharksim-cli-render's to read.
  command->prefix_command();
  command->set_help_flag();
  return [command, name, argv0] { return forward(argv0, name, command->remaining()); };
}

}  // namespace

NamedRunners addSceneCommands(CLI::App& app, const std::string& argv0) {
  return {{"render", addForward(app, "render", kRenderHelp, argv0)},
          {"video", addForward(app, "video", kVideoHelp, argv0)}};
}

}  // namespace sharksim::cli
