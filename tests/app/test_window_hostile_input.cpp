// The window against every hostile input of issue 14: each bad track, map layer and export path
// is one error naming the file (a dialog when dialogs are on), and the window keeps the track
// it had, whole; no export ever replaces an input, a device or a directory.
#include <sys/stat.h>
#include <unistd.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "MainWindow.h"
#include "QcTableModel.h"
#include "WindowTestSupport.h"
#include "core/sim/TrackLoader.h"
#include "render/MapLayerActors.h"
#include "render/PlaybackScene.h"

namespace sharksim::app {
namespace {

using namespace window_test;

const QString kCorpus = QStringLiteral(SHARKSIM_TEST_DATA_DIR) + "/../fuzz/corpus";

void writeBytes(const QString& path, const std::string& bytes) {
  std::ofstream(path.toStdString(), std::ios::binary) << bytes;
}

QByteArray digest(const QString& path) {
  return QCryptographicHash::hash(readAll(path), QCryptographicHash::Sha256);
}

// What the core says of a file: its reader's or analysis's message, empty when it opens.
std::string coreError(const QString& path) {
  try {
    TrackFile file = loadTrackFile(QFile::encodeName(path).toStdString(), AnalysisOptions{});
    for (std::size_t i = 0; i < file.individuals.size(); ++i) {
      (void)takeAndAnalyseIndividual(file, i, AnalysisOptions{});
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The hostile tracks: the fuzz corpus (every finding, plus seeds that are valid) and the
// reproducers that are not files one can check in.
std::vector<QString> hostileTracks(const QTemporaryDir& dir) {
  std::vector<QString> files;
  for (const QString& sub : {QStringLiteral("csv"), QStringLiteral("mat")}) {
    const QDir corpus(kCorpus + "/" + sub);
    for (const QString& name : corpus.entryList(QDir::Files, QDir::Name)) {
      files.push_back(corpus.filePath(name));
    }
  }
  const QString fifo = dir.filePath("fifo.csv");
  EXPECT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
  files.push_back(fifo);
  files.push_back("/dev/zero");
  files.push_back(dir.path());
  files.push_back(dir.filePath("missing.csv"));
  writeBytes(dir.filePath("empty.csv"), "");
  files.push_back(dir.filePath("empty.csv"));
  std::string nul = "t,x,y\n0,0,0\n1,1";
  nul += '\0';
  nul += "1\n";
  writeBytes(dir.filePath("nul.csv"), nul);
  files.push_back(dir.filePath("nul.csv"));
  const QByteArray mat = readAll(kCorpus + "/mat/scipy_matrix_v5.mat");
  writeBytes(dir.filePath("truncated.mat"), mat.left(mat.size() * 2 / 3).toStdString());
  files.push_back(dir.filePath("truncated.mat"));
  writeBytes(dir.filePath("no_fix_used.csv"), "t,x,y\n0,nan,0\n1,nan,1\n");
  files.push_back(dir.filePath("no_fix_used.csv"));
  return files;
}

TEST_F(MainWindowTest, EveryHostileTrackIsOneErrorNamingItAndTheTrackStays) {
  QTemporaryDir dir;
  int refused = 0;
  for (const QString& file : hostileTracks(dir)) {
    SCOPED_TRACE(file.toStdString());
    ASSERT_TRUE(window_->openFile(kSample)) << window_->lastError().toStdString();
    const std::string expected = coreError(file);
    QStringList errors;
    const auto connection = QObject::connect(window_.get(), &MainWindow::errorOccurred,
                                             [&](const QString& message) { errors << message; });
    const bool opened = window_->openFile(file);
    QObject::disconnect(connection);
    if (!expected.empty()) {
      ++refused;
      EXPECT_FALSE(opened);
      ASSERT_EQ(errors.size(), 1);
      EXPECT_EQ(errors.first().toStdString(), expected);
    }
    if (!opened) {
      // One message, naming the file; the sample still there, whole.
      ASSERT_EQ(errors.size(), 1);
      EXPECT_TRUE(errors.first().contains(file) || errors.first().contains("no fix"))
          << errors.first().toStdString();
      ASSERT_NE(window_->table(), nullptr);
      EXPECT_EQ(window_->table()->size(), 678u);
      EXPECT_EQ(window_->qcModel()->rowCount(), 11);
    } else {
      EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
      ASSERT_NE(window_->table(), nullptr);
    }
  }
  // The corpus's 7 CSVs are correct results (huge values flagged invalid, bytes that are not
  // UTF-8, a header cell saying MATLAB), as are its 2 scipy files and no_fix_used.csv, whose
  // QC is fine and whose path the window reports as missing.
  EXPECT_GE(refused, 14) << "the sweep lost its hostile files";
}

TEST_F(MainWindowTest, BadMapLayersAreErrorsAndTheMapStays) {
  ASSERT_TRUE(window_->openFile(kSeals));
  const std::size_t land = window_->scene()->mapLayers().landTriangles();
  QTemporaryDir dir;
  writeBytes(dir.filePath("junk.geojson"), "{\"type\": \"FeatureCollection\", \"features\": [");
  writeBytes(dir.filePath("stations.csv"), "name,lon,lat\nRX-1,-168.0,nonsense\n");
  const QString fifo = dir.filePath("fifo.gpkg");
  ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
  const std::vector<QString> layers = {
      dir.filePath("junk.geojson"), dir.filePath("stations.csv"),        fifo, dir.path(),
      dir.filePath("missing.shp"),  kCorpus + "/mat/scipy_matrix_v5.mat"};
  for (const QString& layer : layers) {
    SCOPED_TRACE(layer.toStdString());
    EXPECT_FALSE(window_->addMapLayer(layer));
    EXPECT_TRUE(window_->lastError().contains(layer)) << window_->lastError().toStdString();
    EXPECT_EQ(window_->scene()->mapLayers().userFeatures(), 0u);
    EXPECT_EQ(window_->scene()->mapLayers().landTriangles(), land);
    ASSERT_NE(window_->table(), nullptr);
    EXPECT_EQ(window_->table()->size(), 9701u);
  }
}

// Every export to every bad place: the opened track itself, a directory, a device, a FIFO, a
// folder that does not exist. Each fails with its path named; nothing is replaced or written.
TEST_F(MainWindowTest, ExportsToBadPathsAreErrorsAndReplaceNothing) {
  QTemporaryDir dir;
  const QString track = dir.filePath("track.csv");
  ASSERT_TRUE(QFile::copy(kSample, track));
  ASSERT_TRUE(window_->openFile(track)) << window_->lastError().toStdString();
  const QByteArray track_digest = digest(track);
  const QString fifo = dir.filePath("fifo.png");
  ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
  struct stat null_before {};
  ASSERT_EQ(::stat("/dev/null", &null_before), 0);
  const std::vector<QString> targets = {track, dir.path(), "/dev/null", fifo,
                                        dir.filePath("no/such/folder/out.png")};
  using Export = std::function<bool(const QString&)>;
  const std::vector<std::pair<const char*, Export>> exports = {
      {"QC CSV", [&](const QString& p) { return window_->exportQcCsv(p); }},
      {"kinematics CSV", [&](const QString& p) { return window_->exportKinematicsCsv(p); }},
      {"screenshot", [&](const QString& p) { return window_->saveScreenshot(p, QSize(320, 200)); }},
      {"plots", [&](const QString& p) { return window_->exportPlots(p); }},
      {"video",
       [&](const QString& p) {
         return window_->exportVideo(p, 0.0, 1.0, 10.0, 1.0, QSize(160, 96));
       }},
  };
  for (const auto& [name, run] : exports) {
    for (const QString& target : targets) {
      SCOPED_TRACE(std::string(name) + " to " + target.toStdString());
      EXPECT_FALSE(run(target));
      EXPECT_TRUE(window_->lastError().contains(target)) << window_->lastError().toStdString();
      EXPECT_EQ(window_->table()->size(), 678u);
    }
  }
  EXPECT_EQ(digest(track), track_digest);
  struct stat null_after {};
  ASSERT_EQ(::stat("/dev/null", &null_after), 0);
  EXPECT_TRUE(S_ISCHR(null_after.st_mode));
  EXPECT_EQ(null_after.st_ino, null_before.st_ino);
  // Nothing left beside them: the track, the FIFO, and no temporary.
  struct stat fifo_after {};
  ASSERT_EQ(::stat(QFile::encodeName(fifo).constData(), &fifo_after), 0);
  EXPECT_TRUE(S_ISFIFO(fifo_after.st_mode));
  EXPECT_EQ(QDir(dir.path())
                .entryList(QDir::AllEntries | QDir::System | QDir::NoDotAndDotDot | QDir::Hidden),
            QStringList({"fifo.png", "track.csv"}));
}

}  // namespace
}  // namespace sharksim::app
