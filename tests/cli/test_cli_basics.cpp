#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "CliRunner.h"
#include "core/Version.h"

namespace sharksim::testing {
namespace {

TEST(CliBasics, VersionPrintsProjectVersion) {
  const CliResult r = runCli({"--version"});
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_NE(r.out.find(SHARKSIM_VERSION), std::string::npos) << r.out;
}

TEST(CliBasics, HelpOnEverySubcommand) {
  for (const std::string sub : {"info", "qc", "kinematics", "render", "video"}) {
    const CliResult r = runCli({sub, "--help"});
    EXPECT_EQ(r.exit_status, 0) << sub;
    EXPECT_NE(r.out.find("FILE"), std::string::npos) << sub << ": " << r.out;
  }
  // render and video are sharksim-cli-render's: their help is the real one, options and all.
  EXPECT_NE(runCli({"render", "--help"}).out.find("--size"), std::string::npos);
  EXPECT_NE(runCli({"video", "--help"}).out.find("--fps"), std::string::npos);
  const CliResult top = runCli({"--help"});
  for (const char* sub : {"info", "qc", "kinematics", "model", "render", "video"})
    EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
}

// What a command prints with stdout and stderr together, through the shell.
std::string shellOutput(const std::string& command) {
  std::string out;
  const std::unique_ptr<FILE, int (*)(FILE*)> pipe(
      ::popen(("{ " + command + "; } 2>&1").c_str(), "r"), ::pclose);
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

// sharksim-cli starts in milliseconds because it loads neither VTK nor GDAL (nor Qt): only
// render and video, handed to sharksim-cli-render, need them (docs/performance.md).
TEST(CliBasics, TheCoreCommandsLoadNeitherVtkNorGdal) {
  const std::string libs = shellOutput("LD_DEBUG=libs " + std::string(SHARKSIM_CLI) + " info " +
                                       dataFile("sample_leopard_shark_auv.csv") + " --json");
  ASSERT_NE(libs.find("libGeographicLib"), std::string::npos) << "no LD_DEBUG output: " << libs;
  EXPECT_EQ(libs.find("libvtk"), std::string::npos);
  EXPECT_EQ(libs.find("libgdal"), std::string::npos);
  EXPECT_EQ(libs.find("libQt5"), std::string::npos);
  EXPECT_NE(libs.find("\"fixes\""), std::string::npos);  // and info still ran
}

// Without sharksim-cli-render beside it, render says what is missing (exit 1: an installation
// fault, not the user's input) instead of failing to start.
TEST(CliBasics, RenderWithoutItsHelperProgramSaysWhatIsMissing) {
  const std::filesystem::path dir = makeTempDir();
  const std::filesystem::path alone = dir / "sharksim-cli";
  std::filesystem::copy_file(SHARKSIM_CLI, alone);
  const std::string out =
      shellOutput(alone.string() + " render " + dataFile("sample_leopard_shark_auv.csv") +
                  " --out " + (dir / "x.png").string() + "; echo exit=$?");
  EXPECT_NE(out.find("needs sharksim-cli-render"), std::string::npos) << out;
  EXPECT_NE(out.find((dir / "sharksim-cli-render").string()), std::string::npos) << out;
  EXPECT_NE(out.find("exit=1"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST(CliBasics, NoSubcommandIsUsageError) {
  const CliResult r = runCli({});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_FALSE(r.err.empty());
}

TEST(CliBasics, UnknownOptionIsUsageError) {
  const CliResult r = runCli({"info", "--no-such-option", "x.csv"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("no-such-option"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sharksim::testing
