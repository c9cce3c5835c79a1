// readMatFile layouts, against files written by matio (v5, v5 + zlib, v7.3) and by SciPy
// (tests/data/mat). Error cases: test_mat_reader_errors.cpp.
#include <gtest/gtest.h>
#include <matio.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "MatFixtures.h"
#include "core/track/MatReader.h"
#include "core/track/QcFlags.h"

#ifndef SHARKSIM_TEST_DATA_DIR
#error "SHARKSIM_TEST_DATA_DIR must be the path of tests/data, as a string literal"
#endif

namespace sharksim {
namespace {

namespace fs = std::filesystem;
using testing::cellOfText;
using testing::charMatrix;
using testing::column;
using testing::doubles;
using testing::Format;
using testing::kV5;
using testing::kV5Zlib;
using testing::kV73;
using testing::numeric;
using testing::readWith;
using testing::sampleMatrix;
using testing::structOf;
using testing::text;
using testing::vars;
using testing::writeMat;

TEST(MatReader, ReadsNx4DoubleMatrixV5) {
  const auto path = writeMat("nx4.mat", kV5, vars(sampleMatrix("track", 4)));
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.path, path);
  EXPECT_EQ(file.format, "mat-v5");
  EXPECT_EQ(file.coordinates, CoordinateKind::LocalMetres);
  EXPECT_EQ(file.time_kind, TimeKind::Seconds);
  EXPECT_TRUE(file.has_depth);
  EXPECT_EQ(file.rows_read, 3);
  ASSERT_EQ(file.individuals.size(), 1u);
  EXPECT_EQ(file.individuals[0].individual, "");
  const auto& fixes = file.individuals[0].fixes;
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_EQ(fixes[1].row, 2u);
  EXPECT_EQ(fixes[1].time_s, 1.5);
  EXPECT_EQ(fixes[1].x_m, 11.0);
  EXPECT_EQ(fixes[1].y_m, -6.0);
  EXPECT_EQ(fixes[1].z_m, 2.0);
  EXPECT_EQ(fixes[2].row, 3u);
  EXPECT_TRUE(std::isnan(fixes[2].lon_deg));
}

TEST(MatReader, ReadsNx3SingleMatrixCompressed) {
  const auto path = writeMat("nx3_single.mat", kV5Zlib,
                             vars(numeric<float>("data", MAT_C_SINGLE, MAT_T_SINGLE,
                                                 {0.f, 0.5f, 2.f, 3.f, -1.f, -2.f}, 2, 3)));
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.format, "mat-v5");
  EXPECT_FALSE(file.has_depth);
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[1].time_s, 0.5);
  EXPECT_EQ(fixes[1].x_m, 3.0);
  EXPECT_EQ(fixes[1].y_m, -2.0);
  EXPECT_EQ(fixes[1].z_m, 0.0);
}

TEST(MatReader, ReadsIntegerMatrixV73) {
  const auto path = writeMat("int_v73.mat", kV73,
                             vars(numeric<std::int32_t>("positions", MAT_C_INT32, MAT_T_INT32,
                                                        {5, 6, 7, 8, 9, 10}, 2, 3)));
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.format, "mat-v7.3");
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[0].time_s, 5.0);
  EXPECT_EQ(fixes[1].x_m, 8.0);
  EXPECT_EQ(fixes[1].y_m, 10.0);
}

TEST(MatReader, ReadsTransposedMatrix) {
  // 4 x 5: each column is one fix t, x, y, z.
  std::vector<double> values;
  for (int fix = 0; fix < 5; ++fix) {
    for (double v : {fix * 2.0, fix + 0.25, -fix * 1.0, -0.5 * fix}) values.push_back(v);
  }
  const auto path = writeMat("transposed.mat", kV5Zlib, vars(doubles("track", values, 4, 5)));
  const auto fixes = readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
  ASSERT_EQ(fixes.size(), 5u);
  EXPECT_EQ(fixes[3].row, 4u);
  EXPECT_EQ(fixes[3].time_s, 6.0);
  EXPECT_EQ(fixes[3].x_m, 3.25);
  EXPECT_EQ(fixes[3].y_m, -3.0);
  EXPECT_EQ(fixes[3].z_m, -1.5);
}

TEST(MatReader, PrefersNamedMatrixOverEarlierOnes) {
  const auto path =
      writeMat("named.mat", kV5,
               vars(doubles("R", {1, 0, 0, 0, 1, 0, 0, 0, 1}, 3, 3), sampleMatrix("Positions", 3)));
  const auto fixes = readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_EQ(fixes[0].x_m, 10.0);
}

TEST(MatReader, TakesFirstMatrixWithThreeOrFourColumns) {
  const auto path = writeMat(
      "first.mat", kV73,
      vars(text("note", "hi"), doubles("scale", {2}, 1, 1), doubles("ab", {1, 2, 3, 4}, 2, 2),
           sampleMatrix("fixes", 4), sampleMatrix("other", 3)));
  const TrackFile file = readWith(path);
  EXPECT_TRUE(file.has_depth);
  EXPECT_EQ(file.individuals.at(0).fixes.at(2).z_m, 3.0);
}

TEST(MatReader, ReadsStructOfLocalVectors) {
  const auto path = writeMat(
      "struct_local.mat", kV5Zlib,
      vars(structOf(
          "s",
          vars(column("Time", {0, 1, 2}),
               numeric<std::int16_t>("x_m", MAT_C_INT16, MAT_T_INT16, {4, 5, 6}, 1, 3),
               column("Y", {7, 8, 9}), column("z", {-1, -2, -3}), text("comment", "ignored")))));
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.coordinates, CoordinateKind::LocalMetres);
  EXPECT_TRUE(file.has_depth);
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_EQ(fixes[2].row, 3u);
  EXPECT_EQ(fixes[2].time_s, 2.0);
  EXPECT_EQ(fixes[2].x_m, 6.0);
  EXPECT_EQ(fixes[2].y_m, 9.0);
  EXPECT_EQ(fixes[2].z_m, -3.0);
}

TEST(MatReader, ReadsStructOfGeographicVectorsWithDepthV73) {
  const auto path = writeMat(
      "struct_geo.mat", kV73,
      vars(structOf("track", vars(column("t", {0, 30}), column("longitude", {-117.25, -117.5}),
                                  column("latitude", {32.75, 33}), column("depth_m", {2.5, 4})))));
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.format, "mat-v7.3");
  EXPECT_EQ(file.coordinates, CoordinateKind::Geographic);
  EXPECT_TRUE(file.has_depth);
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[1].time_s, 30.0);
  EXPECT_EQ(fixes[1].lon_deg, -117.5);
  EXPECT_EQ(fixes[1].lat_deg, 33.0);
  EXPECT_EQ(fixes[1].z_m, -4.0);
  EXPECT_EQ(fixes[1].x_m, 0.0);
}

TEST(MatReader, ReadsTopLevelRowVectors) {
  const auto path =
      writeMat("top.mat", kV5,
               vars(doubles("t", {0, 2, 4}, 1, 3), doubles("easting", {1, 2, 3}, 1, 3),
                    doubles("northing", {5, 6, 7}, 1, 3),
                    doubles("calibration", {1, 2, 3, 4}, 1, 4), sampleMatrix("track", 4)));
  // Named vectors win over a matrix, and a matrix named "track" is no id vector.
  const TrackFile file = readWith(path);
  EXPECT_FALSE(file.has_depth);
  ASSERT_EQ(file.individuals.size(), 1u);
  EXPECT_EQ(file.individuals[0].individual, "");
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_EQ(fixes[1].time_s, 2.0);
  EXPECT_EQ(fixes[1].x_m, 2.0);
  EXPECT_EQ(fixes[1].y_m, 6.0);
}

TEST(MatReader, DatenumIsAbsoluteTime) {
  const auto path = writeMat(
      "datenum.mat", kV5Zlib,
      vars(column("datenum", {719529.0, 738000.25}), column("lon", {1, 2}), column("lat", {3, 4})));
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.time_kind, TimeKind::UtcDateTime);
  EXPECT_EQ(file.coordinates, CoordinateKind::Geographic);
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[0].time_s, 0.0);
  EXPECT_EQ(fixes[1].time_s, 1595916000.0);  // 2020-07-28T06:00:00Z
}

TEST(MatReader, NumericIdsSplitIndividualsInOrderOfAppearance) {
  const auto path = writeMat(
      "ids_numeric.mat", kV5,
      vars(structOf("data", vars(column("t", {0, 1, 2, 3, 4}), column("x", {0, 1, 2, 3, 4}),
                                 column("y", {0, 0, 0, 0, 0}), column("id", {9, 9, 7, 9, 7})))));
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.rows_read, 5);
  ASSERT_EQ(file.individuals.size(), 2u);
  EXPECT_EQ(file.individuals[0].individual, "9");
  EXPECT_EQ(file.individuals[1].individual, "7");
  ASSERT_EQ(file.individuals[0].fixes.size(), 3u);
  EXPECT_EQ(file.individuals[0].fixes[2].row, 4u);
  EXPECT_EQ(file.individuals[0].fixes[2].x_m, 3.0);
  ASSERT_EQ(file.individuals[1].fixes.size(), 2u);
  EXPECT_EQ(file.individuals[1].fixes[0].row, 3u);
  EXPECT_EQ(file.findIndividual("7"), 1);
}

TEST(MatReader, CellIdsV73AndCharMatrixIds) {
  const auto cell_path =
      writeMat("ids_cell.mat", kV73,
               vars(column("t", {0, 1, 2}), column("x", {0, 1, 2}), column("y", {0, 1, 2}),
                    cellOfText("individual_local_identifier", {"Leo", "Tri", "Leo"}),
                    cellOfText("tag_local_identifier", {"a", "b", "c"})));
  const TrackFile cell = readWith(cell_path);
  ASSERT_EQ(cell.individuals.size(), 2u);
  EXPECT_EQ(cell.individuals[0].individual, "Leo");
  EXPECT_EQ(cell.individuals[1].individual, "Tri");
  EXPECT_EQ(cell.individuals[0].fixes.at(1).row, 3u);

  for (const Format& format : {kV5, kV5Zlib, kV73}) {
    const auto char_path =
        writeMat("ids_char.mat", format,
                 vars(structOf("s", vars(column("t", {0, 1, 2}), column("x", {0, 1, 2}),
                                         column("y", {0, 1, 2}),
                                         charMatrix("animal", {"ab", "c", "ab"}, 3)))));
    const TrackFile chars = readWith(char_path);
    EXPECT_EQ(chars.format, format.expected);
    ASSERT_EQ(chars.individuals.size(), 2u);
    EXPECT_EQ(chars.individuals[0].individual, "ab");
    EXPECT_EQ(chars.individuals[1].individual, "c");
  }
}

TEST(MatReader, SingleTextIdNamesTheOnlyIndividual) {
  // MATLAB stores char as UTF-16 code units; "L\u00e9o" must come back as UTF-8.
  const std::vector<std::uint16_t> utf16 = {'L', 0xE9, 'o'};
  for (const Format& format : {kV5, kV5Zlib, kV73}) {
    const auto path =
        writeMat("id_text.mat", format,
                 vars(column("t", {0, 1}), column("x", {0, 1}), column("y", {0, 1}),
                      numeric<std::uint16_t>("track", MAT_C_CHAR, MAT_T_UINT16, utf16, 1, 3)));
    const TrackFile file = readWith(path);
    ASSERT_EQ(file.individuals.size(), 1u);
    EXPECT_EQ(file.individuals[0].individual, "L\xC3\xA9o");
    EXPECT_EQ(file.individuals[0].fixes.size(), 2u);
  }
}

TEST(MatReader, UpAxisYSwapsYAndZ) {
  const auto path = writeMat("y_up.mat", kV5, vars(sampleMatrix("track", 4)));
  const Fix y_up = readWith(path, UpAxis::Y).individuals.at(0).fixes.at(0);
  EXPECT_EQ(y_up.y_m, 1.0);
  EXPECT_EQ(y_up.z_m, -5.0);
  const Fix automatic = readWith(path, UpAxis::Auto).individuals.at(0).fixes.at(0);
  EXPECT_EQ(automatic.y_m, -5.0);
  EXPECT_EQ(automatic.z_m, 1.0);
  const Fix z_up = readWith(path, UpAxis::Z).individuals.at(0).fixes.at(0);
  EXPECT_EQ(z_up.z_m, 1.0);
}

TEST(MatReader, NanValuesPassThrough) {
  const double nan = std::nan("");
  const auto path =
      writeMat("nan.mat", kV5Zlib, vars(doubles("track", {0, 1, 2, nan, 4, 5, 6, nan, 8}, 3, 3)));
  const auto fixes = readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_TRUE(std::isnan(fixes[0].x_m));
  EXPECT_TRUE(std::isnan(fixes[1].y_m));
  EXPECT_EQ(fixes[2].y_m, 8.0);
}

TEST(MatReader, VisibleAndOutlierFieldsSetSourceFlags) {
  const double nan = std::nan("");
  const auto path =
      writeMat("flags.mat", kV5,
               vars(structOf("s", vars(column("t", {0, 1, 2}), column("x", {0, 1, 2}),
                                       column("y", {0, 1, 2}), column("visible", {1, 0, nan}),
                                       column("manually_marked_outlier", {0, 0, 1})))));
  const auto fixes = readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
  ASSERT_EQ(fixes.size(), 3u);
  EXPECT_EQ(fixes[0].flags, 0u);
  EXPECT_EQ(fixes[1].flags, static_cast<std::uint32_t>(kNotVisible));
  EXPECT_EQ(fixes[2].flags, static_cast<std::uint32_t>(kMarkedOutlier));
}

TEST(MatReader, NeverWritesToTheInput) {
  const auto path = writeMat("readonly.mat", kV5Zlib, vars(sampleMatrix("track", 3)));
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const auto before = fs::last_write_time(path);
  EXPECT_EQ(readWith(path).rows_read, 3);
  EXPECT_EQ(fs::last_write_time(path), before);
  fs::permissions(path, fs::perms::owner_write, fs::perm_options::add);
}

TEST(MatReader, ReadsScipyStruct) {
  const std::string path = SHARKSIM_TEST_DATA_DIR "/mat/scipy_struct_v5.mat";
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.format, "mat-v5");
  EXPECT_EQ(file.coordinates, CoordinateKind::Geographic);
  EXPECT_TRUE(file.has_depth);
  EXPECT_EQ(file.rows_read, 6);
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 6u);
  EXPECT_EQ(fixes[1].row, 2u);
  EXPECT_EQ(fixes[1].time_s, 60.0);
  EXPECT_EQ(fixes[1].lon_deg, -117.2495);
  EXPECT_EQ(fixes[1].lat_deg, 32.8504);
  EXPECT_EQ(fixes[1].z_m, -2.0);
  EXPECT_TRUE(std::isnan(fixes[2].z_m));
  EXPECT_EQ(fixes[5].time_s, 300.0);
  EXPECT_EQ(fixes[5].z_m, -1.0);
}

TEST(MatReader, ReadsScipyMatrix) {
  const std::string path = SHARKSIM_TEST_DATA_DIR "/mat/scipy_matrix_v5.mat";
  const TrackFile file = readWith(path);
  EXPECT_EQ(file.format, "mat-v5");
  const auto& fixes = file.individuals.at(0).fixes;
  ASSERT_EQ(fixes.size(), 5u);
  EXPECT_EQ(fixes[3].row, 4u);
  EXPECT_EQ(fixes[3].time_s, 4.5);
  EXPECT_EQ(fixes[3].x_m, 3.75);
  EXPECT_EQ(fixes[3].y_m, 1.5);
  EXPECT_EQ(fixes[3].z_m, -2.5);
}

}  // namespace
}  // namespace sharksim
