// File > Add map layer in the window: a layer is drawn under a lon/lat track at once, kept for
// that track when it is opened again, and a bad file is an error naming it that changes nothing.
#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <fstream>

#include "MainWindow.h"
#include "WindowTestSupport.h"
#include "render/MapLayerActors.h"
#include "render/PlaybackScene.h"

namespace sharksim::app {
namespace {

using namespace window_test;

void writeText(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString()) << text;
}

TEST_F(MainWindowTest, AMapLayerIsDrawnAndRememberedForItsTrack) {
  QSettings().remove("map_layers");
  ASSERT_TRUE(window_->openFile(kSeals));
  // The land is there from the start: Natural Earth for the seal's region.
  EXPECT_GT(window_->scene()->mapLayers().landTriangles(), 1000u);
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 0u);
  QTemporaryDir dir;
  const QString stations = dir.filePath("stations.csv");
  writeText(stations, "name,lon,lat\nRX-1,-168.0,66.0\nRX-2,-166.0,68.0\n");
  ASSERT_TRUE(window_->addMapLayer(stations)) << window_->lastError().toStdString();
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 2u);
  // Opened again (another file in between), the seal comes back with its layer.
  ASSERT_TRUE(window_->openFile(kSample));
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 0u);
  ASSERT_TRUE(window_->openFile(kSeals));
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 2u);
  // Removed, and gone the next time too.
  window_->removeMapLayers();
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 0u);
  ASSERT_TRUE(window_->openFile(kSeals));
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 0u);
}

TEST_F(MainWindowTest, ABadMapLayerIsAnErrorNamingItAndTheMapStaysAsItWas) {
  QSettings().remove("map_layers");
  ASSERT_TRUE(window_->openFile(kSeals));
  QTemporaryDir dir;
  const QString good = dir.filePath("good.csv");
  writeText(good, "name,lon,lat\nRX-1,-168.0,66.0\n");
  ASSERT_TRUE(window_->addMapLayer(good));
  const QString bad = dir.filePath("bad.geojson");
  writeText(bad, "{ not json");
  EXPECT_FALSE(window_->addMapLayer(bad));
  EXPECT_TRUE(window_->lastError().contains(bad)) << window_->lastError().toStdString();
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 1u);
  // A remembered layer that has since gone bad is left out with an error; the track opens.
  writeText(good, "name,lon,lat\nRX-1,abc,66.0\n");
  EXPECT_TRUE(window_->openFile(kSeals));
  EXPECT_TRUE(window_->lastError().contains("line 2")) << window_->lastError().toStdString();
  EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 0u);
  // A local-metre track has no map to put a layer on.
  ASSERT_TRUE(window_->openFile(kSample));
  EXPECT_FALSE(window_->addMapLayer(good));
  EXPECT_TRUE(window_->lastError().contains("local metres")) << window_->lastError().toStdString();
  QSettings().remove("map_layers");
}

}  // namespace
}  // namespace sharksim::app

namespace sharksim::app {
namespace {

using namespace window_test;

// Not a map layer, but the same dock: a QC preset that does not fit the track says so beside
// the flag counts, and the seal's does not.
TEST_F(MainWindowTest, APresetThatDoesNotFitIsSaidBesideTheFlagCounts) {
  ASSERT_TRUE(window_->openFile(kDataDir + "/atlantic_storm_tracks_hurdat2.csv", "Nadine_2012"));
  auto* counts = window_->findChild<QLabel*>("flagCountsLabel");
  ASSERT_NE(counts, nullptr);
  EXPECT_TRUE(counts->text().contains("Warning: the argos-marine-mammal preset flags 83 of 89"))
      << counts->text().toStdString();
  EXPECT_TRUE(counts->text().contains("--vmax"));
  ASSERT_TRUE(window_->openFile(kSeals));
  EXPECT_FALSE(counts->text().contains("Warning")) << counts->text().toStdString();
}

}  // namespace
}  // namespace sharksim::app
