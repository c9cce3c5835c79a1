// The kinematics plots on the bundled sample: decimation to the plot width, click and drag to
// seek, wheel zoom shared by both plots, PNG and SVG export; and (disabled, run by hand) the
// time to show a million-fix track.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <random>
#include <sstream>

#include "KinematicsPlots.h"
#include "core/sim/KinematicsSeries.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"
#include "core/track/CsvReader.h"
#include "core/track/QualityControl.h"
#include "core/track/TimeParse.h"

namespace sharksim::app {
namespace {

const std::string kSample = std::string(SHARKSIM_DATA_DIR) + "/sample_leopard_shark_auv.csv";

QString outputPath(const QString& name) {
  QDir().mkpath(SHARKSIM_APP_TEST_OUTPUT_DIR);
  return QString(SHARKSIM_APP_TEST_OUTPUT_DIR) + "/" + name;
}

SimulationOptions smallMesh() {
  SimulationOptions options;
  options.mesh_vertices = 3000;
  return options;
}

class KinematicsPlotsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const AnalysisOptions options;
    table_ = new QcTable(analyseIndividual(loadTrackFile(kSample, options), 0, options));
    Simulation sim(*table_, smallMesh());
    series_ = new KinematicsSeries(computeKinematicsSeries(sim, *table_));
  }
  static void TearDownTestSuite() {
    delete series_;
    delete table_;
  }

  void SetUp() override {
    plots_ = std::make_unique<KinematicsPlots>();
    plots_->resize(1100, 560);
    plots_->show();
    QApplication::processEvents();
    plots_->setSeries(*series_, series_->vmax_m_s);
    QApplication::processEvents();
  }

  // The y coordinate of the middle of a view's plot area, in the view's coordinates.
  static int middleY(QtCharts::QChartView* view) {
    return static_cast<int>(view->chart()->plotArea().center().y());
  }

  static QcTable* table_;
  static KinematicsSeries* series_;
  std::unique_ptr<KinematicsPlots> plots_;
};

QcTable* KinematicsPlotsTest::table_ = nullptr;
KinematicsSeries* KinematicsPlotsTest::series_ = nullptr;

TEST_F(KinematicsPlotsTest, SeriesAreDecimatedToThePlotWidth) {
  const int width_px = plots_->plotWidth_px();
  ASSERT_GT(width_px, 800);
  ASSERT_GT(series_->grid_t_s.size(), 4u * static_cast<std::size_t>(width_px));  // 20,000+
  EXPECT_LE(plots_->pathSpeedSeries()->count(), 2 * width_px + 2);
  EXPECT_GE(plots_->pathSpeedSeries()->count(), width_px);
  EXPECT_LE(plots_->tailBeatSeries()->count(), 2 * width_px + 2);
  EXPECT_GT(plots_->fixSpeedSeries()->count(), 0);
  EXPECT_DOUBLE_EQ(plots_->visibleRange().first, series_->start_s);
  EXPECT_DOUBLE_EQ(plots_->visibleRange().second, series_->end_s);
  EXPECT_EQ(plots_->timeAxisTitle(), "time since first fix (min)");  // the sample: 35 min
}

TEST_F(KinematicsPlotsTest, AClickSeeksToTheTimeUnderThePointer) {
  QSignalSpy seeks(plots_.get(), &KinematicsPlots::seekRequested);
  QtCharts::QChartView* view = plots_->speedView();
  const int x_px = 300;
  QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, QPoint(x_px, middleY(view)));
  ASSERT_EQ(seeks.count(), 1);
  const double t_s = seeks.at(0).at(0).toDouble();
  EXPECT_NEAR(t_s, plots_->timeAtX(view->x() + x_px), 1e-9);
  EXPECT_GT(t_s, series_->start_s);
  EXPECT_LT(t_s, series_->end_s);
  EXPECT_EQ(plots_->xAtTime(t_s), view->x() + x_px);

  // The lower plot shares the axis: the same x is the same time.
  QtCharts::QChartView* tail = plots_->tailBeatView();
  QTest::mouseClick(tail->viewport(), Qt::LeftButton, {}, QPoint(x_px, middleY(tail)));
  ASSERT_EQ(seeks.count(), 2);
  EXPECT_NEAR(seeks.at(1).at(0).toDouble(), t_s, 1e-9);
}

TEST_F(KinematicsPlotsTest, DraggingSeeksAlongAndClampsToTheTrack) {
  QSignalSpy seeks(plots_.get(), &KinematicsPlots::seekRequested);
  QWidget* viewport = plots_->speedView()->viewport();
  const int y = middleY(plots_->speedView());
  QTest::mousePress(viewport, Qt::LeftButton, {}, QPoint(200, y));
  for (int x : {400, 600, 2}) {
    QMouseEvent move(QEvent::MouseMove, QPointF(x, y), Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(viewport, &move);
  }
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, QPoint(2, y));
  ASSERT_EQ(seeks.count(), 4);
  EXPECT_LT(seeks.at(0).at(0).toDouble(), seeks.at(1).at(0).toDouble());
  EXPECT_LT(seeks.at(1).at(0).toDouble(), seeks.at(2).at(0).toDouble());
  EXPECT_DOUBLE_EQ(seeks.at(3).at(0).toDouble(), series_->start_s);  // left of the plot area
}

TEST_F(KinematicsPlotsTest, WheelZoomNarrowsBothPlotsAroundThePointer) {
  QSignalSpy ranges(plots_.get(), &KinematicsPlots::visibleRangeChanged);
  QtCharts::QChartView* view = plots_->tailBeatView();
  const QPoint at(500, middleY(view));
  const double t_at_s = plots_->timeAtX(view->x() + at.x());
  const double full_s = series_->end_s - series_->start_s;
  for (int i = 0; i < 3; ++i) {
    QWheelEvent wheel(QPointF(at), QPointF(view->viewport()->mapToGlobal(at)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &wheel);
  }
  EXPECT_EQ(ranges.count(), 3);
  const auto [t0_s, t1_s] = plots_->visibleRange();
  EXPECT_NEAR(t1_s - t0_s, full_s * 0.8 * 0.8 * 0.8, 1e-6 * full_s);
  EXPECT_NEAR(plots_->timeAtX(view->x() + at.x()), t_at_s, 1e-6 * full_s);
  // One range for both plots, in the axis unit (minutes for the sample).
  EXPECT_DOUBLE_EQ(plots_->speedTimeAxis()->min(), plots_->tailBeatTimeAxis()->min());
  EXPECT_DOUBLE_EQ(plots_->speedTimeAxis()->max(), plots_->tailBeatTimeAxis()->max());
  EXPECT_NEAR(plots_->tailBeatTimeAxis()->min() * 60.0, t0_s, 1e-9);
  EXPECT_NEAR(plots_->tailBeatTimeAxis()->max() * 60.0, t1_s, 1e-9);
  // Re-decimated to the new range: inner points inside it, still about two per column.
  const QVector<QPointF> points = plots_->pathSpeedSeries()->pointsVector();
  EXPECT_LE(points.size(), 2 * plots_->plotWidth_px() + 2);
  for (int i = 1; i + 1 < points.size(); ++i) {
    EXPECT_GE(points[i].x() * 60.0, t0_s - 1e-9);
    EXPECT_LE(points[i].x() * 60.0, t1_s + 1e-9);
  }
  QImage zoomed = plots_->grab().toImage();
  zoomed.save(outputPath("kinematics_plots_zoomed.png"));

  QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, at);
  EXPECT_DOUBLE_EQ(plots_->visibleRange().first, series_->start_s);
  EXPECT_DOUBLE_EQ(plots_->visibleRange().second, series_->end_s);
}

TEST_F(KinematicsPlotsTest, StretchesFasterThanVmaxAreShaded) {
  EXPECT_EQ(plots_->illegalShading()->upperSeries()->count(), 0);  // the sample stays below 2 m/s
  QcTable slow = *table_;
  slow.options.vmax_m_s = 0.9;
  Simulation sim(slow, smallMesh());
  KinematicsSeries series = computeKinematicsSeries(sim, slow);
  ASSERT_FALSE(series.illegal.empty());
  const std::size_t intervals = series.illegal.size();
  plots_->setSeries(std::move(series), 0.9);
  const int points = plots_->illegalShading()->upperSeries()->count();
  EXPECT_GT(points, 0);
  EXPECT_EQ(points % 4, 0);  // a rectangle per stretch, stretches within a pixel merged
  EXPECT_LE(points, 4 * static_cast<int>(intervals));
  QApplication::processEvents();
  plots_->grab().toImage().save(outputPath("kinematics_plots_vmax_0.9.png"));
}

TEST_F(KinematicsPlotsTest, TheCursorMovesWithoutTouchingTheData) {
  const QVector<QPointF> before = plots_->pathSpeedSeries()->pointsVector();
  const auto range = plots_->visibleRange();
  for (double t_s = 0.0; t_s < 600.0; t_s += 1.0 / 60.0) plots_->setCursorTime(t_s);
  EXPECT_EQ(plots_->pathSpeedSeries()->pointsVector(), before);
  EXPECT_EQ(plots_->visibleRange(), range);
  EXPECT_NEAR(plots_->cursorTime(), 600.0, 0.02);
}

TEST_F(KinematicsPlotsTest, ExportsAPngOfTheAskedSize) {
  plots_->setCursorTime(900.0);
  plots_->grab().toImage().save(outputPath("kinematics_plots_sample.png"));
  const QString path = outputPath("kinematics_plots_export_900x480.png");
  QFile::remove(path);
  QString error;
  ASSERT_TRUE(plots_->exportPng(path, QSize(900, 480), &error)) << error.toStdString();
  EXPECT_EQ(QImage(path).size(), QSize(900, 480));
  EXPECT_FALSE(plots_->exportPng("/no/such/dir/plots.png", QSize(900, 480), &error));
  EXPECT_TRUE(error.contains("/no/such/dir/plots.png")) << error.toStdString();
  // The window's plots kept their size and range.
  EXPECT_EQ(plots_->size(), QSize(1100, 560));
  EXPECT_DOUBLE_EQ(plots_->visibleRange().second, series_->end_s);
}

TEST_F(KinematicsPlotsTest, ExportsAnSvg) {
  QTemporaryDir dir;
  const QString path = dir.filePath("plots.svg");
  QString error;
  ASSERT_TRUE(plots_->exportSvg(path, &error)) << error.toStdString();
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QByteArray svg = file.readAll();
  EXPECT_TRUE(svg.startsWith("<?xml")) << svg.left(80).toStdString();
  EXPECT_TRUE(svg.contains("<svg"));
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{"plots.svg"});  // no leftovers
  EXPECT_FALSE(plots_->exportSvg("/no/such/dir/plots.svg", &error));
  EXPECT_TRUE(error.contains("/no/such/dir/plots.svg"));
}

// A QC toggle that makes the path faster than vmax adds "faster than vmax" to the legend: it
// used to be drawn over "path speed" (Qt Charts' legend is not laid out again while the plot
// area is fixed). The legend is a label: its entries wrap and never overlap.
TEST_F(KinematicsPlotsTest, TheLegendMakesRoomForFasterThanVmax) {
  QLabel* legend = plots_->legend();
  EXPECT_FALSE(legend->text().contains("faster than vmax"));
  QcTable slow = *table_;
  slow.options.vmax_m_s = 0.9;
  Simulation sim(slow, smallMesh());
  plots_->setSeries(computeKinematicsSeries(sim, slow), 0.9);
  QApplication::processEvents();
  EXPECT_TRUE(legend->text().contains("faster than vmax"));
  EXPECT_TRUE(legend->text().contains("vmax 0.9 m/s"));
  // Laid out whole, above the speed plot, at the plots' width and at a narrow one.
  for (int width : {1100, 380}) {
    plots_->resize(width, 560);
    QApplication::processEvents();
    EXPECT_GE(legend->height(), legend->heightForWidth(legend->width())) << width;
    EXPECT_LE(legend->geometry().bottom(), plots_->speedView()->geometry().top()) << width;
  }
  EXPECT_GE(legend->height(), 2 * legend->fontMetrics().height());  // wrapped at 380 px
  plots_->grab().toImage().save(outputPath("kinematics_plots_legend_380.png"));
}

// After the window grows, the plots are white to their new right edge: the chart's own
// background kept its first size and left a grey band.
TEST_F(KinematicsPlotsTest, EnlargedPlotsArePaintedToTheirEdge) {
  plots_->resize(1600, 700);
  QApplication::processEvents();
  QtCharts::QChartView* view = plots_->speedView();
  const QImage image = view->grab().toImage().convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(image.width(), view->width());
  int grey = 0;
  for (int x = image.width() * 3 / 4; x < image.width(); ++x) {
    for (int y = 1; y < 8; ++y) grey += image.pixel(x, y) != qRgb(255, 255, 255);
  }
  EXPECT_EQ(grey, 0) << "unpainted band at the right of the enlarged plot";
  image.save(outputPath("kinematics_plots_enlarged.png"));
}

TEST_F(KinematicsPlotsTest, AbsoluteTimesAreLabelledWithDates) {
  EXPECT_EQ(plots_->tailBeatTimeAxis()->categoriesLabels().first(), "0");
  const double epoch = *parseUtcDateTime("2011-06-16T22:55:10Z");
  KinematicsSeries days = *series_;  // the sample's curves, as if over 290 days
  const double stretch = 290.0 * 86400.0 / (days.end_s - days.start_s);
  for (double* t : {&days.start_s, &days.end_s}) *t *= stretch;
  for (auto* times : {&days.grid_t_s, &days.fix_t_s})
    for (double& t : *times) t *= stretch;
  plots_->setSeries(days, days.vmax_m_s, true, epoch);
  QApplication::processEvents();
  EXPECT_EQ(plots_->timeAxisTitle(), "date (UTC)");
  const QStringList labels = plots_->tailBeatTimeAxis()->categoriesLabels();
  EXPECT_TRUE(labels.contains("Jan 2012")) << labels.join(", ").toStdString();
  EXPECT_TRUE(labels.contains("Oct")) << labels.join(", ").toStdString();
  EXPECT_EQ(plots_->speedTimeAxis()->categoriesLabels(), labels);  // grid lines line up
  plots_->grab().toImage().save(outputPath("kinematics_plots_dates.png"));
  // Zoomed to two days: hours, the date where a day begins.
  plots_->setVisibleRange(100.0 * 86400.0, 102.0 * 86400.0);
  const QStringList hours = plots_->tailBeatTimeAxis()->categoriesLabels();
  ASSERT_GE(hours.size(), 3);
  EXPECT_TRUE(hours.first().contains("Sep")) << hours.join(", ").toStdString();
  EXPECT_TRUE(hours.contains("12:00")) << hours.join(", ").toStdString();
}

TEST_F(KinematicsPlotsTest, ExportedPlotsAreTitled) {
  plots_->setTitle("sample_leopard_shark_auv.csv");
  const QString path = outputPath("kinematics_plots_titled.png");
  ASSERT_TRUE(plots_->exportPng(path, QSize(900, 480)));
  const QImage image = QImage(path).convertToFormat(QImage::Format_RGB32);
  int dark = 0;
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < image.width(); ++x) dark += qGray(image.pixel(x, y)) < 100;
  }
  EXPECT_GT(dark, 100) << "no title over the exported plots";
  EXPECT_FALSE(plots_->findChild<QLabel*>("plotsTitle")->isVisible());  // not in the window
  QTemporaryDir dir;
  ASSERT_TRUE(plots_->exportSvg(dir.filePath("plots.svg")));
  QFile svg(dir.filePath("plots.svg"));
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  EXPECT_TRUE(svg.readAll().contains("sample_leopard_shark_auv.csv"));
}

TEST_F(KinematicsPlotsTest, NothingToExportWithoutATrack) {
  KinematicsPlots empty;
  QString error;
  EXPECT_FALSE(empty.exportPng(outputPath("empty.png"), QSize(400, 300), &error));
  EXPECT_FALSE(error.isEmpty());
}

}  // namespace
}  // namespace sharksim::app

#if defined(__SANITIZE_ADDRESS__)
// Qt's platform plugins keep their allocations to exit; ctest lists the tests by running this
// binary, outside the test environment that turns leak checks off for GUI tests.
extern "C" const char* __asan_default_options() {
  return "detect_leaks=0";
}
#endif

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Pure widgets: without an X display the offscreen platform does as well.
  const char* display = std::getenv("DISPLAY");
  if ((display == nullptr || *display == '\0') && std::getenv("QT_QPA_PLATFORM") == nullptr) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  }
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
