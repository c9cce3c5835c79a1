#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
  for (const std::string sub : {"info", "qc"}) {
    const CliResult r = runCli({sub, "--help"});
    EXPECT_EQ(r.exit_status, 0) << sub;
    EXPECT_NE(r.out.find("FILE"), std::string::npos) << sub << ": " << r.out;
  }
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
