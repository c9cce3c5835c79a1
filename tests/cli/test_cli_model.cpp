// sharksim-cli model: the generated rigged shark as .glb, its options and failures.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  if (at + 4 <= b.size()) std::memcpy(&v, b.data() + at, 4);
  return v;
}

// The JSON chunk of a .glb, after checking the header.
nlohmann::json glbJson(const std::string& file) {
  EXPECT_EQ(file.substr(0, 4), "glTF");
  EXPECT_EQ(u32(file, 4), 2u);
  EXPECT_EQ(u32(file, 8), file.size());
  EXPECT_EQ(u32(file, 16), 0x4E4F534Au);
  return nlohmann::json::parse(file.substr(20, u32(file, 12)));
}

TEST(CliModel, WritesARiggedShark) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/shark.glb";
  const CliResult r = runCli({"model", "--out", out});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("vertices"), std::string::npos) << r.out;
  const auto j = glbJson(readFile(out));
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["skins"][0]["joints"].size(), 25u);
  const auto& prim = j["meshes"][0]["primitives"][0];
  for (const char* a : {"POSITION", "NORMAL", "COLOR_0", "JOINTS_0", "WEIGHTS_0"})
    EXPECT_TRUE(prim["attributes"].contains(a)) << a;
  const int position = prim["attributes"]["POSITION"];
  EXPECT_NEAR(j["accessors"][position]["max"][0].get<double>(), 1.0, 0.01);
  EXPECT_GE(j["accessors"][position]["count"].get<int>(), 5000);
  std::filesystem::remove_all(dir);
}

TEST(CliModel, BodyLengthAndVertices) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/big.glb";
  const CliResult r = runCli({"model", "--out", out, "--body-length", "1.5", "--vertices", "5000"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto j = glbJson(readFile(out));
  const int position = j["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  EXPECT_NEAR(j["accessors"][position]["max"][0].get<double>(), 1.5, 0.015);
  EXPECT_NEAR(j["accessors"][position]["count"].get<double>(), 5000, 300);
  std::filesystem::remove_all(dir);
}

TEST(CliModel, BadArgumentsExitTwoAndWriteNothing) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/shark.glb";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"model"},                                          // --out is required
           {"model", "--out", out, "--body-length", "-1"},     // not a length
           {"model", "--out", out, "--body-length", "abc"},    //
           {"model", "--out", out, "--vertices", "10"},        // too coarse to be a shark
           {"model", "--out", out, "--vertices", "99999999"},  // too fine
       }) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_status, 2) << args.back() << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args.back();
  }
  EXPECT_EQ(runCli({"model", "--out", dir + "/no/such/dir/shark.glb"}).exit_status, 2);
  EXPECT_EQ(runCli({"model", "--out", dir}).exit_status, 2) << "a directory";
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "no temporary files left behind";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sharksim::testing
