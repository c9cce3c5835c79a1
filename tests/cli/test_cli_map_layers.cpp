// sharksim-cli render and video with map layers: --layer draws a vector file or a station CSV
// under a lon/lat track, a bad layer is exit status 2 naming the file and writes nothing, and a
// local-metre track says there is no map to put a layer on.
#include <gtest/gtest.h>

#include <filesystem>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

const std::string kSeal = std::string(SHARKSIM_DATA_DIR) + "/bearded_seal_argos_alaska.csv";
const std::string kSample = std::string(SHARKSIM_DATA_DIR) + "/sample_leopard_shark_auv.csv";

TEST(CliMapLayers, StationsAndAVectorLayerDrawUnderTheSeal) {
  const std::string dir = makeTempDir();
  writeFile(dir + "/stations.csv", "name,lon,lat\nRX-1,-168.0,66.0\n\"Cape, north\",-166.2,68.9\n");
  writeFile(dir + "/area.geojson",
            R"({"type":"Feature","properties":{"name":"box"},"geometry":{"type":"Polygon",)"
            R"("coordinates":[[[-170,68],[-166,68],[-166,70],[-170,70],[-170,68]]]}})");
  const std::string with = dir + "/with.png", without = dir + "/without.png";
  const CliResult a =
      runCli({"render", kSeal, "--view", "overview", "--size", "640x360", "--layer",
              dir + "/stations.csv", "--layer", dir + "/area.geojson", "--out", with});
  ASSERT_EQ(a.exit_status, 0) << a.err;
  const CliResult b = runCli({"render", kSeal, "--view", "overview", "--size", "640x360",
                              "--no-land", "--no-graticule", "--out", without});
  ASSERT_EQ(b.exit_status, 0) << b.err;
  // The layers (and the land) change the picture.
  EXPECT_NE(readFile(with), readFile(without));
  EXPECT_GT(readFile(with).size(), 1000u);
}

TEST(CliMapLayers, ABadLayerIsExitTwoNamingTheFileAndWritesNothing) {
  const std::string dir = makeTempDir();
  writeFile(dir + "/bad.geojson", "{ this is not json");
  writeFile(dir + "/bad.csv", "name,lon,lat\nRX-1,abc,66\n");
  for (const std::string& layer : {dir + "/bad.geojson", dir + "/bad.csv", dir + "/missing.kml"}) {
    const std::string out = dir + "/never.png";
    for (const std::string command : {"render", "video"}) {
      const bool video = command == "video";
      const std::string target = video ? dir + "/never.mp4" : out;
      std::vector<std::string> args{command,   kSeal, "--size", "320x180",
                                    "--layer", layer, "--out",  target};
      if (video) args.insert(args.end(), {"--to", "10"});
      const CliResult r = runCli(args);
      EXPECT_EQ(r.exit_status, 2) << command << " " << layer << ": " << r.err;
      EXPECT_NE(r.err.find(layer), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("--layer"), std::string::npos) << r.err;
      EXPECT_FALSE(std::filesystem::exists(target)) << target;
    }
  }
  // The station file's message names its line and column.
  const CliResult r =
      runCli({"render", kSeal, "--layer", dir + "/bad.csv", "--out", dir + "/never.png"});
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
}

TEST(CliMapLayers, ALocalMetreTrackHasNoMapAndSaysSo) {
  const std::string dir = makeTempDir();
  writeFile(dir + "/stations.csv", "name,lon,lat\nRX-1,-121.9,36.6\n");
  const CliResult r = runCli({"render", kSample, "--size", "320x180", "--layer",
                              dir + "/stations.csv", "--out", dir + "/sample.png"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("local metres"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/sample.png"));
}

TEST(CliMapLayers, WithoutLandDataTheRenderSaysWhyAndStillWorks) {
  const std::string dir = makeTempDir();
  setenv("SHARKSIM_NATURAL_EARTH", (dir + "/nowhere.gpkg").c_str(), 1);
  const CliResult r = runCli({"render", kSeal, "--size", "320x180", "--out", dir + "/seal.png"});
  unsetenv("SHARKSIM_NATURAL_EARTH");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("no land"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("qgis-common"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/seal.png"));
}

}  // namespace
}  // namespace sharksim::testing
