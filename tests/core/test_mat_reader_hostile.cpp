// Damaged .mat files (issue 14): declared sizes the file cannot hold are refused before matio
// allocates them, naming the byte; the files are built from valid ones by the damage fuzzing
// found (truncation, a huge name tag, huge dimensions), uncompressed and compressed.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "MatFixtures.h"
#include "core/track/MatReader.h"

namespace sharksim {
namespace {

using testing::kV5;
using testing::kV5Zlib;
using testing::readWith;
using testing::sampleMatrix;
using testing::tempPath;
using testing::vars;
using testing::writeMat;

std::vector<unsigned char> bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string write(const std::string& name, const std::vector<unsigned char>& bytes) {
  const std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path;
}

void put32(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v) {
  std::memcpy(b.data() + at, &v, 4);
}

std::uint32_t get32(const std::vector<unsigned char>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

std::string errorOf(const std::string& path) {
  try {
    readWith(path);
  } catch (const ReadError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
    return error.what();
  }
  ADD_FAILURE() << "no ReadError for " << path;
  return "";
}

// How much the process's peak resident set grew while `read` ran, in kB: a damaged file may
// cost at most the reader memory rule's 300 MB (docs/reliability.md).
constexpr long kReaderBudgetKb = 300 * 1024;
template <class Read>
long peakGrowthKb(Read read) {
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  read();
  getrusage(RUSAGE_SELF, &after);
  return after.ru_maxrss - before.ru_maxrss;
}

// An input the fuzz target found (tests/fuzz/corpus/mat/NAME) is refused with `message`, within
// the reader memory rule.
void expectCorpusFileRefusedCheaply(const std::string& name, const std::string& message) {
  const std::string path = std::string(SHARKSIM_TEST_DATA_DIR) + "/../fuzz/corpus/mat/" + name;
  EXPECT_LT(peakGrowthKb([&] { EXPECT_NE(errorOf(path).find(message), std::string::npos); }),
            kReaderBudgetKb);
}

// Uncompressed v5: 128-byte header, then the matrix element at 128 whose subelements are array
// flags (8 + 8 bytes), dimensions (8 + 8), the name, then the data.
std::vector<unsigned char> validV5() {
  return bytesOf(writeMat("valid.mat", kV5, vars(sampleMatrix("track", 3))));
}

TEST(MatReaderHostile, ATruncatedFileIsRefusedNotReadAsMemory) {
  const std::vector<unsigned char> valid = validV5();
  ASSERT_GT(valid.size(), 200u);
  ASSERT_EQ(get32(valid, 128), 14u);  // miMATRIX
  EXPECT_NO_THROW(readWith(write("whole.mat", valid)));
  std::vector<unsigned char> cut(valid.begin(), valid.begin() + 200);
  const std::string message = errorOf(write("cut.mat", cut));
  EXPECT_NE(message.find("truncated or damaged: the variable at byte 128"), std::string::npos)
      << message;
}

TEST(MatReaderHostile, AHugeNameTagIsRefusedBeforeMatioAllocatesIt) {
  std::vector<unsigned char> b = validV5();
  // The name subelement's tag: after the matrix tag (8), flags (16) and dims (16).
  const std::size_t name_tag = 128 + 8 + 16 + 16;
  const std::uint32_t type = get32(b, name_tag);
  const bool small = (type >> 16) != 0;
  ASSERT_TRUE(small || type == 1u) << type;  // miINT8, small or not
  put32(b, name_tag, 1u);
  put32(b, name_tag + 4, 0xfffffff0u);
  const std::string message = errorOf(write("name.mat", b));
  EXPECT_NE(message.find("declares 4294967280 bytes"), std::string::npos) << message;
}

TEST(MatReaderHostile, DimensionsBeyondTheDataAreRefused) {
  std::vector<unsigned char> b = validV5();
  const std::size_t dims = 128 + 8 + 16 + 8;  // the dimensions' data
  ASSERT_EQ(get32(b, dims), 3u);              // 3 x 3
  put32(b, dims, 1u);
  put32(b, dims + 4, 838860801u);  // 1 x 838,860,801
  const std::string message = errorOf(write("dims.mat", b));
  EXPECT_NE(message.find("declares 838860801 elements"), std::string::npos) << message;
}

TEST(MatReaderHostile, CompressedVariablesAreCheckedToo) {
  const std::vector<unsigned char> valid =
      bytesOf(writeMat("valid_z.mat", kV5Zlib, vars(sampleMatrix("track", 3))));
  ASSERT_EQ(get32(valid, 128), 15u);  // miCOMPRESSED
  EXPECT_NO_THROW(readWith(write("whole_z.mat", valid)));
  std::vector<unsigned char> cut(valid.begin(), valid.end() - 20);
  EXPECT_NE(errorOf(write("cut_z.mat", cut)).find("truncated or damaged"), std::string::npos);
}

// Found by the fuzz target: 20 bytes without a v5 header made matio read a MATLAB v4 header
// and allocate 1.95 GB (tests/fuzz/corpus/mat/v4_header_asks_2gb.mat).
TEST(MatReaderHostile, NoV5HeaderIsRefusedBeforeMatioReadsAV4One) {
  const std::vector<unsigned char> b{0,   0,   0,   0,   'T', '(', 'e', 'x', 'a', 'c',
                                     't', '_', 'd', 'u', 'p', 'l', 'i', 'c', 'a', 't'};
  EXPECT_LT(peakGrowthKb([&] {
              EXPECT_NE(errorOf(write("v4.mat", b)).find("not a MATLAB .mat file"),
                        std::string::npos);
            }),
            kReaderBudgetKb);
}

// Found by the fuzz target in CI: a v5 header whose version bytes are damaged makes matio read
// the file as MATLAB v4 after all, and allocate 543 MB for the name its first bytes declare.
TEST(MatReaderHostile, AHeaderOfAnotherVersionIsRefusedBeforeMatioReadsItAsV4) {
  std::vector<unsigned char> b = validV5();
  b[124] = 't';
  b[125] = 'o';
  EXPECT_NE(errorOf(write("version.mat", b))
                .find("damaged MAT-file header: its version (bytes 124-125) is 0x6f74, where MAT "
                      "v5 and v7 files have 0x0100 and v7.3 files 0x0200"),
            std::string::npos);
  expectCorpusFileRefusedCheaply("v5_header_version_damaged_asks_543mb.mat",
                                 "its version (bytes 124-125) is 0x6f74");
}

// Found by the fuzz target while checking the fixes above: a struct whose name tag declares 64
// bytes more than its name. matio reads the field-names tag where the name ends (plus the 8 of
// the field-name-length tag), not where the walk of the tags found it, and allocated the 512 MB
// that tag declared.
TEST(MatReaderHostile, AStructsFieldNamesTagIsCheckedWhereMatioReadsIt) {
  expectCorpusFileRefusedCheaply("struct_field_names_tag_after_a_long_name_asks_512mb.mat",
                                 "the element at byte 256 declares 536870950 bytes");
}

// Found by the fuzz target from seed 42: a struct declaring 48 bytes, its header alone, whose
// field-names tag lies past its end and declares 3 GB. matio read it there anyway, as 95 million
// fields of 32 bytes: a Release build reached 3 GB and 14 s on this 512-byte file.
TEST(MatReaderHostile, AStructsFieldNamesMustLieInsideIt) {
  expectCorpusFileRefusedCheaply("struct_field_names_past_its_end_asks_3gb.mat",
                                 "a struct at byte 136 declares 48 bytes, too few for its field "
                                 "names");
}

// Found by the fuzz target in CI: "track" twice, the second complete and checked, the first a
// struct whose sparse field's indices are typed as doubles, so that matio takes the next tag from
// the data, 1 GB. matio read the first of the name (tests/fuzz/make_named_twice.py).
TEST(MatReaderHostile, AVariableNamedTwiceIsRefusedBeforeMatioReadsTheOtherOne) {
  expectCorpusFileRefusedCheaply("variable_named_twice_sparse_indices_as_doubles_asks_1gb.mat",
                                 "column 'track': appears twice in the file");
}

// Found by the fuzz target: a v5 file with HDF5's signature at byte 512 was taken for v7.3 and
// not walked, and matio (which goes by the version field) read its damaged tags.
TEST(MatReaderHostile, TheVersionFieldNotASignatureDecidesV73) {
  const std::string path =
      std::string(SHARKSIM_TEST_DATA_DIR) + "/../fuzz/corpus/mat/v5_with_hdf5_signature.mat";
  std::string message;
  try {
    readWith(path);
  } catch (const ReadError& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("declares 4294967048 bytes"), std::string::npos) << message;
}

// Found by the fuzz target on a clean clone: a struct declaring 0 bytes, whose header matio
// reads by position anyway; its field-names tag asked 4.2 GB of a Release build.
TEST(MatReaderHostile, AMatrixSmallerThanItsOwnHeaderIsRefused) {
  expectCorpusFileRefusedCheaply("zero_byte_struct_asks_4.2gb.mat",
                                 "declares 0 bytes, less than the 40 of a matrix header");
}

// Found by the fuzz target in CI: a dimensions tag that is not miINT32 makes matio read no
// dimensions and take the 8 bytes after the tag as the name tag, whose length it allocates
// (1.6 GB) before reading. The walker, which follows the tags, saw a valid matrix.
TEST(MatReaderHostile, ANameTagWhereMatioLooksForItIsCheckedNotWhereTheTagsSay) {
  std::vector<unsigned char> b = validV5();
  const std::size_t dims_tag = 128 + 8 + 16;
  ASSERT_EQ(get32(b, dims_tag), 5u);     // miINT32
  put32(b, dims_tag, 47u);               // no such type: matio skips the dimensions
  put32(b, dims_tag + 4, 4u);            // one dimension, 1: within the matrix
  put32(b, dims_tag + 8, 1u);            // what matio now reads as the name tag: miINT8...
  put32(b, dims_tag + 12, 0x60000001u);  // ...of 1,610,612,737 bytes
  EXPECT_NE(errorOf(write("name_at_24.mat", b)).find("declares 1610612744 bytes"),
            std::string::npos);
  expectCorpusFileRefusedCheaply("name_tag_where_dims_were_asks_1.6gb.mat",
                                 "the element at byte 160 declares 1610612744 bytes");
}

// The checks refuse by size, so a damaged file costs no memory: reading each stays far under
// 300 MB (the reader memory rule of docs/reliability.md).
TEST(MatReaderHostile, DamagedFilesCostNoMemory) {
  std::vector<unsigned char> b = validV5();
  put32(b, 128 + 8 + 16 + 8, 1u);
  put32(b, 128 + 8 + 16 + 12, 838860801u);
  const std::string path = write("dims_mem.mat", b);
  EXPECT_LT(peakGrowthKb([&] { EXPECT_THROW(readWith(path), ReadError); }), kReaderBudgetKb);
}

// The memory rule (docs/formats.md): what a .mat's variables hold as doubles may be at most
// 16 MiB plus 8 times the file's size. A 2.5 KB v7.3 file whose HDF5 chunks were never written
// declares 3 x 100,000,000 doubles, which HDF5 reads as fill values: 12 GB and 47 s before.
TEST(MatReaderHostile, AV73FileOfUnwrittenChunksIsRefusedBeforeHdf5ReadsIt) {
  const std::string path = std::string(SHARKSIM_TEST_DATA_DIR) +
                           "/../fuzz/corpus/mat/v73_unwritten_chunks_asks_12gb.mat";
  std::string error;
  const long growth_kb = peakGrowthKb([&] { error = errorOf(path); });
  EXPECT_NE(error.find("column 't': holds more than SharkSim reads from a file of 2456 bytes"),
            std::string::npos)
      << error;
  EXPECT_LT(growth_kb, kReaderBudgetKb);
}

// zlib compresses zeros about 1000:1, so 3,000,000 fixes of zeros fit in 70 KB; below the
// budget the same data reads (16 MiB + 8 x 11 KB holds 500,000 fixes of t, x, y).
TEST(MatReaderHostile, ACompressedFileIsReadUpToTheBudgetAndRefusedBeyondIt) {
  auto zeros = [](std::size_t fixes, const std::string& name) {
    std::vector<double> t(fixes);
    for (std::size_t i = 0; i < fixes; ++i) t[i] = static_cast<double>(i % 2);  // compresses too
    return writeMat(name, kV5Zlib,
                    vars(testing::column("t", t), testing::column("x", std::vector<double>(fixes)),
                         testing::column("y", std::vector<double>(fixes))));
  };
  const std::string small = zeros(500000, "zeros_500k.mat");
  const std::string large = zeros(3000000, "zeros_3m.mat");
  EXPECT_LT(std::filesystem::file_size(large), 1u << 20);
  EXPECT_EQ(readWith(small).individuals.at(0).fixes.size(), 500000u);
  const std::string error = errorOf(large);
  EXPECT_NE(error.find("holds more than SharkSim reads from a file of"), std::string::npos)
      << error;
  EXPECT_NE(error.find("at most 16 MiB plus 8 times the file's size"), std::string::npos);
}

}  // namespace
}  // namespace sharksim
