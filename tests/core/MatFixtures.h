// .mat fixtures for the readMatFile tests: matio variables built in memory and written as v5,
// v5 + zlib or v7.3 files to a per-process temporary directory.
#pragma once

#include <gtest/gtest.h>
#include <matio.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/track/MatReader.h"

namespace sharksim::testing {

struct VarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using Var = std::unique_ptr<matvar_t, VarFreer>;

struct Format {
  mat_ft version;
  matio_compression compression;
  const char* expected;
};
inline constexpr Format kV5{MAT_FT_MAT5, MAT_COMPRESSION_NONE, "mat-v5"};
inline constexpr Format kV5Zlib{MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, "mat-v5"};
inline constexpr Format kV73{MAT_FT_MAT73, MAT_COMPRESSION_NONE, "mat-v7.3"};

// Column-major, as MATLAB stores it: `values` lists column 1, then column 2, ...
template <typename T>
Var numeric(const char* name, matio_classes cls, matio_types type, std::vector<T> values,
            std::size_t rows, std::size_t cols) {
  std::size_t dims[2] = {rows, cols};
  return Var(Mat_VarCreate(name, cls, type, 2, dims, values.data(), 0));
}
inline Var doubles(const char* name, std::vector<double> values, std::size_t rows,
                   std::size_t cols) {
  return numeric(name, MAT_C_DOUBLE, MAT_T_DOUBLE, std::move(values), rows, cols);
}
inline Var column(const char* name, std::vector<double> values) {
  const std::size_t n = values.size();
  return doubles(name, std::move(values), n, 1);
}
inline Var text(const char* name, const std::string& value) {
  std::size_t dims[2] = {1, value.size()};
  return Var(
      Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(value.data()), 0));
}
// A blank-padded char matrix, one string per row, as MATLAB's char({...}) makes.
inline Var charMatrix(const char* name, const std::vector<std::string>& rows, std::size_t width) {
  std::vector<char> data(rows.size() * width, ' ');
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) data[i + j * rows.size()] = rows[i][j];
  }
  std::size_t dims[2] = {rows.size(), width};
  return Var(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, data.data(), 0));
}
inline Var cellOfText(const char* name, const std::vector<std::string>& values) {
  std::size_t dims[2] = {values.size(), 1};
  Var cell(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  for (std::size_t i = 0; i < values.size(); ++i) {
    Mat_VarSetCell(cell.get(), static_cast<int>(i), text(nullptr, values[i]).release());
  }
  return cell;
}
inline Var structOf(const char* name, std::vector<Var> fields) {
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

inline std::vector<Var> vars() {
  return {};
}
template <typename... Rest>
std::vector<Var> vars(Var first, Rest... rest) {
  std::vector<Var> out = vars(std::move(rest)...);
  out.insert(out.begin(), std::move(first));
  return out;
}

inline std::string tempPath(const std::string& name) {
  // One directory per process, removed at exit, so parallel runs do not share fixtures.
  static const struct Dir {
    std::filesystem::path path = std::filesystem::path(::testing::TempDir()) /
                                 ("sharksim_mat_" + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  } dir;
  return (dir.path / name).string();
}

inline std::string writeMat(const std::string& name, const Format& format,
                            std::vector<Var> variables) {
  const std::string path = tempPath(name);
  std::filesystem::remove(path);
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, format.version);
  EXPECT_NE(mat, nullptr) << path;
  for (auto& var : variables) EXPECT_EQ(Mat_VarWrite(mat, var.get(), format.compression), 0);
  Mat_Close(mat);
  return path;
}

inline TrackFile readWith(const std::string& path, UpAxis up = UpAxis::Auto) {
  ReadOptions options;
  options.up_axis = up;
  return readMatFile(path, options);
}

// Three fixes as columns t, x, y[, z] (cols 3 or 4): t 0 1.5 3, x 10 11 12, y -5 -6 -7, z 1 2 3.
inline Var sampleMatrix(const char* name, std::size_t cols) {
  std::vector<double> values = {0, 1.5, 3, 10, 11, 12, -5, -6, -7, 1, 2, 3};
  values.resize(3 * cols);
  return doubles(name, values, 3, cols);
}

}  // namespace sharksim::testing
