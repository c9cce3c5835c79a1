// readMatFile error cases: each is a ReadError that names the file and has line 0 (errorOf).
// Layouts: test_mat_reader.cpp.
#include <gtest/gtest.h>
#include <matio.h>

#include <cstddef>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "MatFixtures.h"
#include "core/track/ColumnNames.h"
#include "core/track/MatReader.h"

namespace sharksim {
namespace {

using testing::cellOfText;
using testing::column;
using testing::doubles;
using testing::kV5;
using testing::kV5Zlib;
using testing::kV73;
using testing::readWith;
using testing::sampleMatrix;
using testing::structOf;
using testing::tempPath;
using testing::text;
using testing::Var;
using testing::vars;
using testing::writeMat;

// gtest only (no gmock): the suite links GTest::gtest_main.
::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\"\n  does not contain \"" << part << "\"";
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

// 5 x 3, one non-zero per column (matio copies the data).
Var sparseMatrix(const char* name) {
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
  return Var(Mat_VarCreate(name, MAT_C_SPARSE, MAT_T_DOUBLE, 2, dims, &sparse, 0));
}

TEST(MatReaderErrors, SparseData) {
  const auto path = writeMat("sparse.mat", kV5, vars(sparseMatrix("fixes")));
  EXPECT_TRUE(contains(errorOf(path), "column 'fixes': is sparse; expected a full numeric array"));
}

// A struct is read whole, and matio misreads damaged sparse data (a 647-byte file asked 3.2 GB:
// tests/fuzz/corpus/mat/sparse_field_*), so a sparse field is refused before the struct is read,
// even one that names no track quantity, by its place in the struct.
TEST(MatReaderErrors, ASparseFieldIsRefusedBeforeItsStructIsRead) {
  for (const auto& format : {kV5, kV5Zlib}) {
    const auto path =
        writeMat("sparse_field.mat", format,
                 vars(structOf("track", vars(column("t", {0, 1, 2}), column("x", {0, 1, 2}),
                                             column("y", {0, 1, 2}), sparseMatrix("mask")))));
    const std::string message = errorOf(path);
    EXPECT_TRUE(contains(message,
                         "column 'track.mask': is sparse, and SharkSim reads a struct's "
                         "fields or a cell's elements all at once"))
        << message;
  }
  const std::string found = std::string(SHARKSIM_TEST_DATA_DIR) +
                            "/../fuzz/corpus/mat/sparse_field_index_tag_of_no_type_asks_3.2gb.mat";
  EXPECT_TRUE(contains(errorOf(found), "column 'track.lon': is sparse, and SharkSim reads"));
}

TEST(MatReaderErrors, TwoNamesForOneQuantity) {
  const auto path = writeMat(
      "twice.mat", kV5,
      vars(column("t", {0, 1}), column("time", {0, 1}), column("x", {0, 1}), column("y", {0, 1})));
  EXPECT_TRUE(contains(errorOf(path), "both 't' and 'time' name the same quantity"));
}

}  // namespace
}  // namespace sharksim
