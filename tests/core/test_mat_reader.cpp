// readMatFile against files written by matio (v5, v5 + zlib, v7.3) and by SciPy (tests/data/mat).
#include <gtest/gtest.h>
#include <matio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/track/ColumnNames.h"
#include "core/track/MatReader.h"
#include "core/track/QcFlags.h"

#ifndef SHARKSIM_TEST_DATA_DIR
#error "SHARKSIM_TEST_DATA_DIR must be the path of tests/data, as a string literal"
#endif

namespace sharksim {
namespace {

namespace fs = std::filesystem;

// gtest only (no gmock): the suite links GTest::gtest_main.
::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\"\n  does not contain \"" << part << "\"";
}

struct VarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using Var = std::unique_ptr<matvar_t, VarFreer>;

struct Format {
  mat_ft version;
  matio_compression compression;
  const char* expected;
};
const Format kV5{MAT_FT_MAT5, MAT_COMPRESSION_NONE, "mat-v5"};
const Format kV5Zlib{MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, "mat-v5"};
const Format kV73{MAT_FT_MAT73, MAT_COMPRESSION_NONE, "mat-v7.3"};

// Column-major, as MATLAB stores it: `values` lists column 1, then column 2, ...
template <typename T>
Var numeric(const char* name, matio_classes cls, matio_types type, std::vector<T> values,
            std::size_t rows, std::size_t cols) {
  std::size_t dims[2] = {rows, cols};
  return Var(Mat_VarCreate(name, cls, type, 2, dims, values.data(), 0));
}
Var doubles(const char* name, std::vector<double> values, std::size_t rows, std::size_t cols) {
  return numeric(name, MAT_C_DOUBLE, MAT_T_DOUBLE, std::move(values), rows, cols);
}
Var column(const char* name, std::vector<double> values) {
  const std::size_t n = values.size();
  return doubles(name, std::move(values), n, 1);
}
Var text(const char* name, const std::string& value) {
  std::size_t dims[2] = {1, value.size()};
  return Var(
      Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(value.data()), 0));
}
// A blank-padded char matrix, one string per row, as MATLAB's char({...}) makes.
Var charMatrix(const char* name, const std::vector<std::string>& rows, std::size_t width) {
  std::vector<char> data(rows.size() * width, ' ');
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) data[i + j * rows.size()] = rows[i][j];
  }
  std::size_t dims[2] = {rows.size(), width};
  return Var(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, data.data(), 0));
}
Var cellOfText(const char* name, const std::vector<std::string>& values) {
  std::size_t dims[2] = {values.size(), 1};
  Var cell(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  for (std::size_t i = 0; i < values.size(); ++i) {
    Mat_VarSetCell(cell.get(), static_cast<int>(i), text(nullptr, values[i]).release());
  }
  return cell;
}
Var structOf(const char* name, std::vector<Var> fields) {
  std::vector<const char*> names;
  for (const auto& field : fields) names.push_back(field->name);
  names.push_back(nullptr);
  std::size_t dims[2] = {1, 1};
  Var var(Mat_VarCreateStruct2(name, 2, dims, names.data()));
  for (auto& field : fields) {
    Mat_VarSetStructFieldByName(var.get(), field->name, 0, field.get());
    field.release();
  }
  return var;
}

std::vector<Var> vars() {
  return {};
}
template <typename... Rest>
std::vector<Var> vars(Var first, Rest... rest) {
  std::vector<Var> out = vars(std::move(rest)...);
  out.insert(out.begin(), std::move(first));
  return out;
}

std::string tempPath(const std::string& name) {
  // One directory per process, removed at exit, so parallel runs do not share fixtures.
  static const struct Dir {
    fs::path path = fs::path(::testing::TempDir()) / ("sharksim_mat_" + std::to_string(::getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  } dir;
  return (dir.path / name).string();
}

std::string writeMat(const std::string& name, const Format& format, std::vector<Var> variables) {
  const std::string path = tempPath(name);
  fs::remove(path);
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, format.version);
  EXPECT_NE(mat, nullptr) << path;
  for (auto& var : variables) EXPECT_EQ(Mat_VarWrite(mat, var.get(), format.compression), 0);
  Mat_Close(mat);
  return path;
}

TrackFile readWith(const std::string& path, UpAxis up = UpAxis::Auto) {
  ReadOptions options;
  options.up_axis = up;
  return readMatFile(path, options);
}

// The ReadError message of reading `path`; fails the test if nothing is thrown.
std::string errorOf(const std::string& path) {
  try {
    readWith(path);
  } catch (const ReadError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_EQ(error.line(), 0);
    EXPECT_TRUE(contains(error.what(), path));
    return error.what();
  }
  ADD_FAILURE() << "no ReadError for " << path;
  return "";
}

Var sampleMatrix(const char* name, std::size_t cols) {
  std::vector<double> values = {0, 1.5, 3, 10, 11, 12, -5, -6, -7, 1, 2, 3};
  values.resize(3 * cols);
  return doubles(name, values, 3, cols);
}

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
  const std::vector<Fix> fixes =
      readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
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
  const std::vector<Fix> fixes =
      readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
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
  const std::vector<Fix> fixes =
      readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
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
  const std::vector<Fix> fixes =
      readWith(path).individuals.at(0).fixes;  // a copy: the file is a temporary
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

TEST(MatReaderErrors, MissingFile) {
  const std::string path = tempPath("does_not_exist.mat");
  const std::string message = errorOf(path);
  EXPECT_TRUE(contains(message, "cannot open"));
  EXPECT_TRUE(contains(message, "No such file or directory; expected a readable .mat file"));
}

TEST(MatReaderErrors, NotAMatFile) {
  const std::string path = tempPath("not_mat.mat");
  std::ofstream(path) << "t,x,y\n0,1,2\n1,2,3\n";
  EXPECT_TRUE(contains(errorOf(path), "not a MATLAB .mat file; expected a MAT v5, v7 or v7.3"));
  std::ofstream(path, std::ios::trunc).flush();
  EXPECT_TRUE(contains(errorOf(path), "not a MATLAB .mat file: the file is empty"));
  std::ofstream(path, std::ios::binary) << std::string(200, '\x07');
  EXPECT_TRUE(contains(errorOf(path), "not a MATLAB"));
}

TEST(MatReaderErrors, NothingRecognised) {
  std::size_t dims[2] = {1, 2};
  const char* fields[] = {"t", nullptr};
  Var array(Mat_VarCreateStruct2("fixes", 2, dims, fields));
  for (std::size_t i = 0; i < 2; ++i) {
    Mat_VarSetStructFieldByName(array.get(), "t", i, doubles(nullptr, {1.0 * i}, 1, 1).release());
  }
  const auto path =
      writeMat("nothing.mat", kV5,
               vars(text("note", "abc"), doubles("n", {5}, 1, 1),
                    structOf("meta", vars(column("gain", {1, 2}))), std::move(array)));
  const std::string message = errorOf(path);
  EXPECT_TRUE(contains(message, "no numeric matrix or recognised variables"));
  EXPECT_TRUE(contains(message, "note (char 1x3)"));
  EXPECT_TRUE(contains(message, "n (double 1x1)"));
  EXPECT_TRUE(contains(message, "meta (struct 1x1 with fields gain)"));
  EXPECT_TRUE(contains(message, "fixes (struct 1x2 with fields t: a struct array; expected a 1x1"));
  EXPECT_TRUE(contains(message, acceptedNames(ColumnRole::Time)));
  EXPECT_TRUE(contains(message, acceptedNames(ColumnRole::Lat)));
  EXPECT_TRUE(contains(message, "N x 3 (t, x, y) or N x 4 (t, x, y, z)"));
}

TEST(MatReaderErrors, NoVariablesAtAll) {
  EXPECT_TRUE(contains(errorOf(writeMat("empty_file.mat", kV73, vars())), "found no variables"));
}

TEST(MatReaderErrors, IncompleteStructSaysWhatIsMissing) {
  const auto path = writeMat("partial.mat", kV5,
                             vars(structOf("track", vars(column("t", {0, 1}), column("x", {0, 1}))),
                                  doubles("ab", {1, 2}, 1, 2)));
  const std::string message = errorOf(path);
  EXPECT_TRUE(contains(message, "column 'track': struct has fields t, x"));
  EXPECT_TRUE(contains(message, "but no y (" + acceptedNames(ColumnRole::Y) + ") to go with x"));
  const auto top = writeMat("partial_top.mat", kV73,
                            vars(column("lon", {0, 1}), column("latitude_deg", {0, 1})));
  const std::string top_message = errorOf(top);
  EXPECT_TRUE(contains(top_message, "found variables lon but no time (t, time,"));
  EXPECT_TRUE(contains(top_message, "no lat (lat, latitude, location_lat) to go with lon"));
}

TEST(MatReaderErrors, VectorsOfDifferentLengths) {
  const auto path =
      writeMat("lengths.mat", kV5Zlib,
               vars(column("t", {0, 1, 2}), column("x", {0, 1}), column("y", {0, 1, 2})));
  EXPECT_TRUE(contains(errorOf(path), "vectors of different lengths (t has 3, x has 2, y has 3)"));
}

TEST(MatReaderErrors, EmptyMatrixAndEmptyVectors) {
  const auto matrix = writeMat("empty.mat", kV5, vars(doubles("track", {}, 0, 4)));
  EXPECT_TRUE(contains(errorOf(matrix), "column 'track': is empty (0x4); expected an N x 3"));
  const auto vectors =
      writeMat("empty_vectors.mat", kV73,
               vars(structOf("s", vars(column("t", {}), column("x", {}), column("y", {})))));
  EXPECT_TRUE(contains(errorOf(vectors), "the vectors are empty (s.t has 0, s.x has 0"));
}

TEST(MatReaderErrors, WrongNumberOfColumns) {
  const auto named = writeMat(
      "five.mat", kV5,
      vars(doubles("track", std::vector<double>(10, 1.0), 2, 5), sampleMatrix("other", 3)));
  EXPECT_TRUE(contains(errorOf(named),
                       "column 'track': is 2x5: found 5 columns; expected an "
                       "N x 3 (t, x, y) or N x 4 (t, x, y, z) matrix"));
  const auto unnamed = writeMat("two.mat", kV73, vars(doubles("xy", {0, 1, 2, 3, 4, 5}, 3, 2)));
  EXPECT_TRUE(contains(errorOf(unnamed), "column 'xy': is 3x2: found 2 columns; expected"));
}

TEST(MatReaderErrors, NonNumericWhereNumbersAreExpected) {
  const auto field = writeMat("char_time.mat", kV5,
                              vars(structOf("s", vars(cellOfText("t", {"a", "b"}),
                                                      column("x", {0, 1}), column("y", {0, 1})))));
  EXPECT_TRUE(contains(errorOf(field), "column 's.t': expected numbers, found cell 2x1"));
  const auto matrix = writeMat("char_track.mat", kV5Zlib, vars(text("data", "1 2 3")));
  EXPECT_TRUE(contains(errorOf(matrix), "column 'data': expected numbers, found char 1x5"));
  const auto shape =
      writeMat("matrix_time.mat", kV5,
               vars(doubles("t", {0, 1, 2, 3}, 2, 2), column("x", {0, 1}), column("y", {0, 1})));
  EXPECT_TRUE(contains(errorOf(shape), "column 't': is double 2x2; expected a vector"));
}

TEST(MatReaderErrors, ComplexData) {
  std::vector<double> re = {0, 1, 2, 3, 4, 5}, im(6, 1.0);
  mat_complex_split_t split{re.data(), im.data()};
  std::size_t dims[2] = {2, 3};
  Var var(Mat_VarCreate("track", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &split, MAT_F_COMPLEX));
  const auto path = writeMat("complex.mat", kV5Zlib, vars(std::move(var)));
  EXPECT_TRUE(
      contains(errorOf(path), "column 'track': is complex double 2x3; expected real numbers"));
}

TEST(MatReaderErrors, SparseData) {
  // 5 x 3, one non-zero per column.
  std::vector<double> values = {1, 2, 3};
  std::vector<mat_uint32_t> ir = {0, 2, 4}, jc = {0, 1, 2, 3};
  mat_sparse_t sparse{};
  sparse.nzmax = 3;
  sparse.ir = ir.data();
  sparse.nir = 3;
  sparse.jc = jc.data();
  sparse.njc = 4;
  sparse.ndata = 3;
  sparse.data = values.data();
  std::size_t dims[2] = {5, 3};
  Var var(Mat_VarCreate("fixes", MAT_C_SPARSE, MAT_T_DOUBLE, 2, dims, &sparse, 0));
  const auto path = writeMat("sparse.mat", kV5, vars(std::move(var)));
  EXPECT_TRUE(contains(errorOf(path), "column 'fixes': is sparse; expected a full numeric array"));
}

TEST(MatReaderErrors, TwoNamesForOneQuantity) {
  const auto path = writeMat(
      "twice.mat", kV5,
      vars(column("t", {0, 1}), column("time", {0, 1}), column("x", {0, 1}), column("y", {0, 1})));
  EXPECT_TRUE(contains(errorOf(path), "both 't' and 'time' name the same quantity"));
}

}  // namespace
}  // namespace sharksim
