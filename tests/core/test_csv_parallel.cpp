// Large files are parsed in two halves by two threads; the result must equal the one-thread
// parse (forced here with skip_bad_rows, which always takes the sequential path).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "TestFiles.h"
#include "core/track/TrackReader.h"

namespace sharksim {
namespace {

using testing::TempDir;

std::string largeCsv(std::size_t rows, std::size_t bad_row = 0) {
  std::ostringstream s;
  s << "id,t,x,y\n";
  for (std::size_t i = 0; i < rows; ++i) {
    // A, then B, then A again in the second half: individuals must merge across the split.
    const char* id = i < rows / 3 ? "A" : (i < 2 * rows / 3 ? "B" : "A");
    s << id << "," << i * 2.5 << "," << (i % 1000) * 0.001 << ",";
    if (i == bad_row && bad_row != 0) {
      s << "oops\n";
    } else {
      s << -static_cast<double>(i) << "\n";
    }
  }
  return s.str();
}

TEST(CsvParallel, EqualsSequentialParse) {
  TempDir dir;
  const std::string path = dir.file("large.csv", largeCsv(300000));
  ASSERT_GT(std::filesystem::file_size(path), 5u << 20);
  const TrackFile parallel = readTrackFile(path);
  ReadOptions sequential_options;
  sequential_options.skip_bad_rows = true;
  const TrackFile sequential = readTrackFile(path, sequential_options);
  EXPECT_EQ(parallel.rows_read, 300000);
  ASSERT_EQ(parallel.individuals.size(), 2u);
  ASSERT_EQ(sequential.individuals.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& a = parallel.individuals[k];
    const auto& b = sequential.individuals[k];
    EXPECT_EQ(a.individual, b.individual);
    ASSERT_EQ(a.fixes.size(), b.fixes.size());
    for (std::size_t i = 0; i < a.fixes.size(); ++i) {
      ASSERT_EQ(a.fixes[i].row, b.fixes[i].row) << i;
      ASSERT_EQ(a.fixes[i].time_s, b.fixes[i].time_s) << i;
      ASSERT_EQ(a.fixes[i].x_m, b.fixes[i].x_m) << i;
      ASSERT_EQ(a.fixes[i].y_m, b.fixes[i].y_m) << i;
    }
  }
  EXPECT_EQ(parallel.individuals[0].individual, "A");
  EXPECT_EQ(parallel.individuals[0].fixes.size(), 200000u);
  EXPECT_EQ(parallel.individuals[0].fixes.back().row, 300001u);
}

TEST(CsvParallel, ErrorInTheSecondHalfNamesTheRightLine) {
  TempDir dir;
  const std::string path = dir.file("large.csv", largeCsv(300000, 250000));
  try {
    readTrackFile(path);
    FAIL() << "expected a ReadError";
  } catch (const ReadError& e) {
    EXPECT_EQ(e.line(), 250002);  // header is line 1, row i is line i + 2
    EXPECT_EQ(e.column(), "y");
  }
}

}  // namespace
}  // namespace sharksim
