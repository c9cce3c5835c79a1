// Large files are parsed in two halves by two threads; the result must equal the one-thread
// parse (forced here with skip_bad_rows, which always takes the sequential path).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>

#include "TestFiles.h"
#include "core/track/CsvTokenizer.h"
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

// A large file's scan for NUL bytes runs in two halves: a NUL in either half, or two NULs, one in
// each, is the first one, named by its line.
TEST(CsvParallel, ANulInEitherHalfOfALargeFileIsTheFirstNamedByLine) {
  TempDir dir;
  const std::string clean = largeCsv(300000);
  const std::size_t mid_line = clean.find('\n', clean.size() / 2) + 1;  // a line in the 2nd half
  const std::size_t early_line = clean.find('\n', 200000) + 1;          // past the 64 KiB probe
  const auto lineOf = [&](std::size_t at) {
    return 1 + static_cast<std::int64_t>(std::count(clean.begin(), clean.begin() + at, '\n'));
  };
  struct Case {
    std::vector<std::size_t> nuls;
    std::size_t first;
  };
  for (const Case& c : {Case{{mid_line}, mid_line}, Case{{early_line}, early_line},
                        Case{{early_line, mid_line}, early_line}}) {
    std::string text = clean;
    for (std::size_t at : c.nuls) text[at] = '\0';
    const std::string path = dir.file("nul.csv", text);
    try {
      readTrackFile(path);
      FAIL() << "expected a ReadError";
    } catch (const ReadError& e) {
      EXPECT_EQ(e.line(), lineOf(c.first));
      EXPECT_NE(std::string(e.what()).find("NUL byte at character 1"), std::string::npos)
          << e.what();
    }
  }
}

// The line counts that size and number the halves: sixteen bytes at a time, with byte-lane
// counters that must be emptied before they wrap (a buffer of nothing but newlines) and tails
// that are not a whole block, at every alignment.
TEST(CsvParallel, NewlineCountsEqualStdCountAtEveryAlignmentAndDensity) {
  std::mt19937 random(7);
  for (const double density : {0.0, 0.03, 0.5, 1.0}) {
    std::bernoulli_distribution newline(density);
    std::string text(20000, 'x');
    for (char& c : text) c = newline(random) ? '\n' : static_cast<char>('0' + random() % 10);
    for (std::size_t offset = 0; offset < 17; ++offset) {
      for (const std::size_t length : {std::size_t{0}, std::size_t{15}, std::size_t{16},
                                       std::size_t{4079}, std::size_t{4096}, std::size_t{19983}}) {
        const char* begin = text.data() + offset;
        const auto expected = static_cast<std::size_t>(std::count(begin, begin + length, '\n'));
        EXPECT_EQ(detail::countNewlines(begin, begin + length), expected)
            << "density " << density << ", offset " << offset << ", length " << length;
      }
    }
  }
  const std::string all_newlines(100000, '\n');
  EXPECT_EQ(detail::countNewlines(all_newlines.data(), all_newlines.data() + all_newlines.size()),
            100000u);
}

}  // namespace
}  // namespace sharksim
