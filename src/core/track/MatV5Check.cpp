#include "core/track/MatV5Check.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <vector>

#include "core/track/MappedFile.h"
#include "core/track/ReadError.h"

namespace sharksim::detail {
namespace {

constexpr std::uint32_t kMiInt8 = 1, kMiInt32 = 5, kMiMatrix = 14, kMiCompressed = 15;
constexpr std::uint32_t kMxCellClass = 1, kMxStructClass = 2, kMxSparseClass = 5;
constexpr std::uint64_t kZlibMaxRatio = 1032;
constexpr std::size_t kInflatePrefix = 64 * 1024;
constexpr int kMaxDepth = 32;  // nested cells and structs
constexpr std::uint64_t kMinMatrixBytes = 40;

struct Bytes {
  const unsigned char* data;
  std::uint64_t size;
};

class Walker {
 public:
  explicit Walker(bool swap) : swap_(swap) {}

  std::uint32_t u32(const unsigned char* p) const {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return swap_ ? __builtin_bswap32(v) : v;
  }

  // Checks the subelements of a matrix whose data is `m` (bounded by `limit` bytes of real
  // content, larger than m.size for an inflated prefix). `base` is m's offset in the file.
  std::optional<std::string> matrix(Bytes m, std::uint64_t limit, std::uint64_t base,
                                    int depth) const {
    if (depth > kMaxDepth) return "matrices nested deeper than 32 at byte " + std::to_string(base);
    // Flags (16), a dimensions tag and two dimensions (16), a name tag (8): every matrix MATLAB,
    // scipy or matio writes has them, empty ones too. matio reads them by position even when
    // the matrix declares less, reading past it (the fuzz target's 4.2 GB 0-byte struct).
    if (limit < kMinMatrixBytes) {
      return "a matrix at byte " + std::to_string(base) + " declares " + std::to_string(limit) +
             " bytes, less than the " + std::to_string(kMinMatrixBytes) +
             " of a matrix header (damaged file)";
    }
    if (auto error = positionalDims(m, limit, base)) return error;
    if (auto error = positionalName(m, limit, base)) return error;
    if (auto error = positionalFieldNames(m, limit, base)) return error;
    std::uint64_t pos = 0;
    int index = 0;
    // Cells and structs: matio reads their values by count (elements, times fields), past the
    // matrix's declared size if need be, so that many must be inside it.
    const std::uint32_t klass = m.size >= 12 ? (u32(m.data + 8) & 0xff) : 0;
    std::uint64_t field_name_length = 0, field_names_bytes = 0, values = 0;
    while (pos + 8 <= m.size) {
      std::uint32_t type = u32(m.data + pos);
      std::uint64_t bytes = u32(m.data + pos + 4);
      std::uint64_t header = 8, padded;
      if (type >> 16) {  // small element: size in the upper half, data in the tag's 4 bytes
        bytes = type >> 16;
        type &= 0xffff;
        if (bytes > 4) return bad(base + pos, bytes, 4);
        header = 0;
        padded = 8;
      } else {
        padded = 8 + ((bytes + 7) / 8) * 8;
      }
      // matio reads the array flags as 8 bytes whatever their tag says, and goes on at 16.
      if (index == 0) padded = 16;
      if (header && bytes > limit - std::min(limit, pos + header)) {
        return bad(base + pos, bytes, limit - std::min(limit, pos + header));
      }
      const unsigned char* payload = m.data + pos + (header ? 8 : 4);
      const std::uint64_t available = m.size - std::min(m.size, pos + (header ? 8 : 4));
      // (The dimensions, the subelement at 16, are checked where matio reads them:
      // positionalDims.)
      if (klass == kMxStructClass && index == 3 && available >= 4) field_name_length = u32(payload);
      if (klass == kMxStructClass && index == 4) field_names_bytes = bytes;
      if (type == kMiMatrix && bytes <= available) {  // a cell's or struct field's value
        if (auto error = matrix({payload, bytes}, bytes, base + pos + 8, depth + 1)) return error;
        ++values;
      }
      pos += padded;
      ++index;
    }
    if (m.size >= limit && (klass == kMxCellClass || klass == kMxStructClass)) {
      const std::uint64_t dims = positionalElements(m, limit);
      const std::uint64_t fields =
          klass == kMxCellClass ? 1
                                : (field_name_length ? field_names_bytes / field_name_length : 0);
      const std::uint64_t expected = dims > limit || fields > limit ? limit + 1 : dims * fields;
      if (values < expected) {
        return std::string("a ") + (klass == kMxCellClass ? "cell array" : "struct") + " at byte " +
               std::to_string(base) + " declares " + std::to_string(expected) +
               " values but holds " + std::to_string(values) + " (damaged file)";
      }
    }
    return std::nullopt;
  }

 private:
  // matio reads a matrix's header by position, whatever its tags say: array flags at 8, the
  // dimensions' byte count at 20 and the dimensions from 24. The same checks on those words
  // (the fuzz target found a dimensions tag of another type that matio read anyway).
  std::optional<std::string> positionalDims(Bytes m, std::uint64_t limit,
                                            std::uint64_t base) const {
    if (m.size < 24) return std::nullopt;
    const bool sparse = (u32(m.data + 8) & 0xff) == kMxSparseClass;
    const std::uint64_t dims_bytes = u32(m.data + 20);
    if (dims_bytes > limit - std::min<std::uint64_t>(limit, 24)) {
      return bad(base + 16, dims_bytes, limit - std::min<std::uint64_t>(limit, 24));
    }
    if (sparse) return std::nullopt;
    const std::uint64_t elements = positionalElements(m, limit);
    if (elements > limit) {
      return "a matrix at byte " + std::to_string(base) + " declares " + std::to_string(elements) +
             " elements in " + std::to_string(limit) + " bytes (damaged file)";
    }
    return std::nullopt;
  }

  // matio allocates a name as long as the name tag says before reading it, and finds that tag
  // where it stopped reading the dimensions: at 24 when the dimensions tag is not miINT32 (it
  // then reads no dimensions), else after them, padded to 8 (the fuzz target's 1.6 GB name).
  // A compressed stream reads them only for miINT32 in the tag's low half, padded from bytes.
  std::optional<std::string> positionalName(Bytes m, std::uint64_t limit,
                                            std::uint64_t base) const {
    if (m.size < 24) return std::nullopt;
    for (const std::uint64_t pos : nameTagPositions(m)) {
      if (pos + 8 > m.size || u32(m.data + pos) != kMiInt8) continue;
      const std::uint64_t name_bytes = padded8(u32(m.data + pos + 4));
      const std::uint64_t left = limit - std::min(limit, pos + 8);
      if (name_bytes > left) return bad(base + pos, name_bytes, left);
    }
    return std::nullopt;
  }

  // A struct's field names: matio reads the field-name-length tag right after the name, takes
  // its second word as the length whatever the tag's form, and reads the field-names tag 8
  // bytes on, allocating what that tag declares before reading it (512 MB for a 745-byte file
  // the fuzz target made, whose name tag was 64 bytes longer than its name: the tags that
  // followed it were no longer where the walk found them).
  std::optional<std::string> positionalFieldNames(Bytes m, std::uint64_t limit,
                                                  std::uint64_t base) const {
    if (m.size < 24 || (u32(m.data + 8) & 0xff) != kMxStructClass) return std::nullopt;
    for (const std::uint64_t name_at : nameTagPositions(m)) {
      if (name_at + 8 > m.size) continue;
      const bool full_name = u32(m.data + name_at) == kMiInt8;
      const std::uint64_t after_name =
          name_at + 8 + (full_name ? padded8(u32(m.data + name_at + 4)) : 0);
      const std::uint64_t names_at = after_name + 8;
      // Both tags belong inside the struct, and matio reads them there whatever size the struct
      // declares: a 48-byte struct whose field-names tag, past its end, declared 3 GB (95
      // million fields of 32 bytes) took a Release build to 3 GB and 14 s (found by the fuzz
      // target from seed 42).
      if (names_at + 8 > limit) {
        return "a struct at byte " + std::to_string(base) + " declares " + std::to_string(limit) +
               " bytes, too few for its field names (damaged file)";
      }
      if (names_at + 8 > m.size || u32(m.data + names_at) != kMiInt8) continue;
      const std::uint64_t names_bytes = u32(m.data + names_at + 4);
      const std::uint64_t left = limit - std::min(limit, names_at + 8);
      if (names_bytes > left) return bad(base + names_at, names_bytes, left);
    }
    return std::nullopt;
  }

  // Where matio reads a matrix's name tag (positionalName): one or two candidates.
  std::vector<std::uint64_t> nameTagPositions(Bytes m) const {
    const std::uint32_t dims_type = u32(m.data + 16);
    const std::uint64_t dims_bytes = u32(m.data + 20);
    std::vector<std::uint64_t> at{dims_type == kMiInt32 ? 24 + padded8(dims_bytes / 4 * 4) : 24};
    if ((dims_type & 0xffff) == kMiInt32) at.push_back(24 + padded8(dims_bytes));
    return at;
  }

  static std::uint64_t padded8(std::uint64_t bytes) { return (bytes + 7) / 8 * 8; }

  // The product of the dimensions where matio reads them (more than `limit` once it passes it).
  std::uint64_t positionalElements(Bytes m, std::uint64_t limit) const {
    if (m.size < 24) return 0;
    const std::uint64_t dims_bytes = u32(m.data + 20);
    std::uint64_t elements = 1;
    for (std::uint64_t k = 0; k + 4 <= dims_bytes && 24 + k + 4 <= m.size; k += 4) {
      const std::uint64_t d = u32(m.data + 24 + k);
      elements = elements > limit ? elements : elements * d;
    }
    return elements;
  }

  static std::string bad(std::uint64_t at, std::uint64_t declared, std::uint64_t left) {
    return "truncated or damaged: the element at byte " + std::to_string(at) + " declares " +
           std::to_string(declared) + " bytes, but only " + std::to_string(left) + " can follow it";
  }

  bool swap_;
};

// Up to kInflatePrefix bytes of a compressed element.
std::vector<unsigned char> inflatePrefix(const unsigned char* data, std::uint64_t size) {
  std::vector<unsigned char> out(kInflatePrefix);
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return {};
  z.next_in = const_cast<unsigned char*>(data);
  z.avail_in = static_cast<uInt>(std::min<std::uint64_t>(size, UINT32_MAX));
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  inflate(&z, Z_SYNC_FLUSH);  // a damaged stream just gives a shorter prefix
  out.resize(out.size() - z.avail_out);
  inflateEnd(&z);
  return out;
}

}  // namespace

bool hasMatHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[128];
  if (!in.read(header, sizeof header)) return false;
  return (header[126] == 'I' && header[127] == 'M') || (header[126] == 'M' && header[127] == 'I');
}

std::optional<std::string> checkMatV5Structure(const std::string& path) {
  // Mapped, not read: a 100 MB .mat would otherwise be held twice while matio reads it.
  std::optional<MappedFile> mapped;
  try {
    mapped.emplace(path, false);
  } catch (const ReadError&) {
    return std::nullopt;  // matio says why it cannot open it
  }
  const Bytes file{reinterpret_cast<const unsigned char*>(mapped->data()), mapped->size()};
  if (file.size < 128) return std::nullopt;  // matio will say it is not a .mat file
  const bool little = file.data[126] == 'I' && file.data[127] == 'M';
  const bool big = file.data[126] == 'M' && file.data[127] == 'I';
  if (!little && !big) return std::nullopt;  // not v5 (v4, or v7.3's HDF5 after its header)
  // The version decides, as it does for matio: 0x0200 is v7.3 (HDF5, not walked), 0x0100 is
  // v5, whatever follows (the fuzz target made a v5 file with HDF5's signature). matio reads
  // any other as MATLAB v4, whose 20-byte header it trusts (543 MB for a v5 file whose version
  // bytes were damaged, the fuzz target found).
  const unsigned version =
      big ? (file.data[124] << 8 | file.data[125]) : (file.data[125] << 8 | file.data[124]);
  if (version == 0x0200) return std::nullopt;
  if (version != 0x0100) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%04x", version);
    return std::string("damaged MAT-file header: its version (bytes 124-125) is ") + hex +
           ", where MAT v5 and v7 files have 0x0100 and v7.3 files 0x0200";
  }
  const Walker walker(big);
  std::uint64_t pos = 128;
  const std::uint64_t size = file.size;
  while (pos + 8 <= size) {
    const std::uint32_t type = walker.u32(file.data + pos);
    const std::uint64_t bytes = walker.u32(file.data + pos + 4);
    const std::uint64_t left = size - pos - 8;
    if (bytes > left) {
      return "truncated or damaged: the variable at byte " + std::to_string(pos) + " declares " +
             std::to_string(bytes) + " bytes, but the file has " + std::to_string(left) +
             " after it";
    }
    const unsigned char* payload = file.data + pos + 8;
    if (type == kMiMatrix) {
      if (auto error = walker.matrix({payload, bytes}, bytes, pos + 8, 0)) return error;
    } else if (type == kMiCompressed) {
      const std::vector<unsigned char> head = inflatePrefix(payload, bytes);
      if (head.size() >= 8 && walker.u32(head.data()) == kMiMatrix) {
        const std::uint64_t declared = walker.u32(head.data() + 4);
        // matio's own compressed structs declare more than their stream inflates to, so the
        // bound is zlib's ratio even for a stream inflated whole.
        const std::uint64_t bound = bytes * kZlibMaxRatio;
        if (declared > bound) {
          return "truncated or damaged: the compressed variable at byte " + std::to_string(pos) +
                 " declares " + std::to_string(declared) + " bytes, more than its " +
                 std::to_string(bytes) + " compressed bytes can hold";
        }
        const Bytes inner{head.data() + 8, std::min<std::uint64_t>(head.size() - 8, declared)};
        if (auto error = walker.matrix(inner, declared, pos + 8, 0)) return error;
      }
    }
    pos += 8 + (type == kMiCompressed ? bytes : ((bytes + 7) / 8) * 8);
  }
  return std::nullopt;
}

}  // namespace sharksim::detail
