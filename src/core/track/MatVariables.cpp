#include "core/track/MatVariables.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>

#include "core/track/ReadError.h"

namespace sharksim::detail {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& column,
                       const std::string& detail) {
  throw ReadError(path, 0, column, detail);
}

std::string lowerCase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string numberText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

void appendUtf8(std::string& out, std::uint32_t code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | ((code >> 12) & 0x0F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// Row `row` of a column-major char array, without MATLAB's blank padding of char matrices.
std::string charRow(const matvar_t& var, std::size_t row) {
  const std::size_t rows = var.dims[0];
  std::string out;
  if (var.data == nullptr) return out;
  if (var.data_type == MAT_T_UTF8 && rows == 1) {
    // matio keeps UTF-8 as bytes while dims count characters, so take the bytes as they are.
    out.assign(static_cast<const char*>(var.data), var.nbytes);
  } else {
    const std::size_t unit = var.data_size == 2 || var.data_size == 4 ? var.data_size : 1;
    const std::size_t cols = elementCount(var) / (rows == 0 ? 1 : rows);
    for (std::size_t j = 0; j < cols; ++j) {
      const std::size_t k = row + j * rows;
      if ((k + 1) * unit > var.nbytes) break;
      if (unit == 2) {
        appendUtf8(out, static_cast<const std::uint16_t*>(var.data)[k]);
      } else if (unit == 4) {
        appendUtf8(out, static_cast<const std::uint32_t*>(var.data)[k]);
      } else {
        appendUtf8(out, static_cast<const unsigned char*>(var.data)[k]);
      }
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '\0')) out.pop_back();
  return out;
}

template <typename T>
std::vector<double> widened(const void* data, std::size_t count) {
  const T* values = static_cast<const T*>(data);
  return std::vector<double>(values, values + count);
}

}  // namespace

int slotFromName(std::string_view name) {
  if (lowerCase(name) == "datenum") return kDatenum;
  const ColumnRole role = columnRoleFromName(name);
  // A role added to ColumnNames after ManualOutlier has no slot here until this reader uses it.
  if (role == ColumnRole::None || slotOf(role) >= kDatenum) return -1;
  return slotOf(role);
}

bool isPreferredName(std::string_view name) {
  const std::string key = lowerCase(name);
  return key == "track" || key == "tracks" || key == "data" || key == "positions" ||
         key == "position";
}

bool isNumeric(const matvar_t& var) {
  return var.class_type >= MAT_C_DOUBLE && var.class_type <= MAT_C_UINT64;
}
bool isMatrixLike(const matvar_t& var) {
  return isNumeric(var) || var.class_type == MAT_C_SPARSE || var.class_type == MAT_C_EMPTY;
}

std::size_t elementCount(const matvar_t& var) {
  if (var.rank <= 0 || var.dims == nullptr) return 0;
  std::size_t count = 1;
  for (int i = 0; i < var.rank; ++i) count *= var.dims[i];
  return count;
}

namespace {

std::uint64_t saturatingAdd(std::uint64_t a, std::uint64_t b) {
  std::uint64_t sum = 0;
  return __builtin_add_overflow(a, b, &sum) ? UINT64_MAX : sum;
}

std::uint64_t saturatingMultiply(std::uint64_t a, std::uint64_t b) {
  std::uint64_t product = 0;
  return __builtin_mul_overflow(a, b, &product) ? UINT64_MAX : product;
}

// The members Mat_VarRead5 (matio 1.5.23, mat5.c) reads after a struct or cell, visited exactly
// as it visits them: the nelems x num_fields fields of a struct whose nbytes, data_size and data
// are set, the nelems elements of a cell whose data is set, null entries skipped. Walking matio's
// own arrays, not the getters, keeps the checks on what matio will read: a struct whose field
// names failed to read keeps its fields, which the getters by name never reach.
template <typename Visit>
void forEachMemberMatioReads(const matvar_t& var, Visit visit) {
  if (var.rank == 0 || var.dims == nullptr || var.data == nullptr) return;
  std::size_t nelems = 1;
  for (int i = 0; i < var.rank; ++i) {
    if (__builtin_mul_overflow(nelems, var.dims[i], &nelems)) return;  // matio stops there too
  }
  std::size_t count = 0;
  if (var.class_type == MAT_C_STRUCT) {
    const unsigned fields = Mat_VarGetNumberOfFields(const_cast<matvar_t*>(&var));
    if (fields == 0 || var.nbytes == 0 || var.data_size == 0) return;
    if (__builtin_mul_overflow(nelems, static_cast<std::size_t>(fields), &count)) return;
  } else if (var.class_type == MAT_C_CELL) {
    count = nelems;
  }
  const auto* const* members = static_cast<const matvar_t* const*>(var.data);
  for (std::size_t i = 0; i < count; ++i) {
    if (members[i] != nullptr && !visit(*members[i], i)) return;
  }
}

std::uint64_t bytesOnceRead(const matvar_t& info, std::uint64_t stop_above, int depth) {
  constexpr std::uint64_t kPerVariable = sizeof(matvar_t) + 64;  // matio's bookkeeping
  std::uint64_t count = 1;
  for (int i = 0; i < info.rank && info.dims != nullptr; ++i) {
    count = saturatingMultiply(count, info.dims[i]);
  }
  if (info.rank <= 0 || info.dims == nullptr) count = 0;
  if (depth > 32) return UINT64_MAX;  // deeper than any track; MatV5Check refuses it too
  std::uint64_t total = kPerVariable;
  if (info.class_type == MAT_C_STRUCT) {
    const unsigned fields = Mat_VarGetNumberOfFields(const_cast<matvar_t*>(&info));
    total = saturatingAdd(total, saturatingMultiply(saturatingMultiply(count, fields), 8));
  } else if (info.class_type == MAT_C_CELL) {
    total = saturatingAdd(total, saturatingMultiply(count, 8));
  } else {
    total = saturatingAdd(total, saturatingMultiply(count, sizeof(double)));
  }
  forEachMemberMatioReads(info, [&](const matvar_t& member, std::size_t) {
    total = saturatingAdd(total, bytesOnceRead(member, stop_above, depth + 1));
    return total <= stop_above;
  });
  return total;
}

}  // namespace

std::uint64_t bytesOnceRead(const matvar_t& info, std::uint64_t stop_above) {
  return bytesOnceRead(info, stop_above, 0);
}

namespace {

// A member's place after its parent's: ".lon" or "(2).lon" for a struct's field (or ".field 3"
// where matio could not read the names), "{2}" for a cell's element.
std::string memberPlace(const matvar_t& parent, std::size_t index) {
  if (parent.class_type == MAT_C_CELL) return "{" + std::to_string(index + 1) + "}";
  auto& var = const_cast<matvar_t&>(parent);  // matio's getters take non-const pointers
  const auto fields = static_cast<std::size_t>(Mat_VarGetNumberOfFields(&var));
  const std::size_t element = index / fields, field = index % fields;
  char* const* names = Mat_VarGetStructFieldnames(&var);
  const std::string name = names != nullptr && names[field] != nullptr
                               ? std::string(names[field])
                               : "field " + std::to_string(field + 1);
  return (elementCount(parent) > 1 ? "(" + std::to_string(element + 1) + ")" : "") + "." + name;
}

std::string sparseMemberOf(const matvar_t& info, const std::string& path, int depth) {
  if (info.class_type == MAT_C_SPARSE) return path;
  if (depth > 32) return "";  // MatV5Check refuses deeper nesting
  std::string found;
  forEachMemberMatioReads(info, [&](const matvar_t& member, std::size_t index) {
    found = sparseMemberOf(member, path + memberPlace(info, index), depth + 1);
    return found.empty();
  });
  return found;
}

}  // namespace

std::string sparseMemberOf(const matvar_t& info) {
  if (info.class_type != MAT_C_STRUCT && info.class_type != MAT_C_CELL) return "";
  return sparseMemberOf(info, info.name != nullptr ? info.name : "", 0);
}

bool isVector(const matvar_t& var) {
  return var.rank == 2 && var.dims != nullptr && (var.dims[0] <= 1 || var.dims[1] <= 1);
}

std::string dimsText(const matvar_t& var) {
  std::string out;
  for (int i = 0; i < var.rank && var.dims != nullptr; ++i) {
    if (i > 0) out += 'x';
    out += std::to_string(var.dims[i]);
  }
  return out.empty() ? "0x0" : out;
}

std::string className(const matvar_t& var) {
  static constexpr std::array<const char*, 18> kNames{
      "empty",  "cell",   "struct",          "object",       "char",   "sparse", "double",
      "single", "int8",   "uint8",           "int16",        "uint16", "int32",  "uint32",
      "int64",  "uint64", "function handle", "opaque object"};
  std::string name = var.class_type >= 0 && var.class_type < static_cast<int>(kNames.size())
                         ? kNames[var.class_type]
                         : "unknown class";
  if (var.isLogical) name = "logical";
  if (var.isComplex) name = "complex " + name;
  return name + " " + dimsText(var);
}

std::vector<std::string> fieldNames(matvar_t& var) {
  std::vector<std::string> out;
  const unsigned count = Mat_VarGetNumberOfFields(&var);
  char* const* names = Mat_VarGetStructFieldnames(&var);
  for (unsigned i = 0; names != nullptr && i < count; ++i) {
    out.emplace_back(names[i] ? names[i] : "");
  }
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string describe(matvar_t& var) {
  std::string out = std::string(var.name) + " (" + className(var);
  if (var.class_type == MAT_C_STRUCT) out += " with fields " + joined(fieldNames(var));
  if (var.class_type == MAT_C_STRUCT && elementCount(var) != 1) {
    out += ": a struct array; expected a 1x1 struct of vectors (in MATLAB: t = [s.t]', ...)";
  }
  // MATLAB tables, datetimes and strings are MCOS objects, which matio cannot decode.
  if (var.class_type == MAT_C_OBJECT || var.class_type == MAT_C_OPAQUE) {
    out += ": tables, datetime and string arrays cannot be read, convert them to numbers/cellstr";
  }
  return out + ")";
}

std::vector<double> numbers(const matvar_t& var, const std::string& path,
                            const std::string& label) {
  if (var.class_type == MAT_C_EMPTY) return {};
  if (var.class_type == MAT_C_SPARSE) {
    fail(path, label, "is sparse; expected a full numeric array (save full(...) instead)");
  }
  if (!isNumeric(var)) fail(path, label, "expected numbers, found " + className(var));
  if (var.isComplex) fail(path, label, "is " + className(var) + "; expected real numbers");
  const std::size_t count = elementCount(var);
  if (count == 0) return {};
  if (var.data == nullptr || var.data_size != static_cast<int>(Mat_SizeOfClass(var.class_type))) {
    fail(path, label, "data could not be read (damaged file or unsupported data)");
  }
  // clang-format off
  switch (var.class_type) {
    case MAT_C_DOUBLE: return widened<double>(var.data, count);
    case MAT_C_SINGLE: return widened<float>(var.data, count);
    case MAT_C_INT8: return widened<std::int8_t>(var.data, count);
    case MAT_C_UINT8: return widened<std::uint8_t>(var.data, count);
    case MAT_C_INT16: return widened<std::int16_t>(var.data, count);
    case MAT_C_UINT16: return widened<std::uint16_t>(var.data, count);
    case MAT_C_INT32: return widened<std::int32_t>(var.data, count);
    case MAT_C_UINT32: return widened<std::uint32_t>(var.data, count);
    case MAT_C_INT64: return widened<std::int64_t>(var.data, count);
    default: return widened<std::uint64_t>(var.data, count);
  }
  // clang-format on
}

std::vector<double> vectorNumbers(const matvar_t& var, const std::string& path,
                                  const std::string& label) {
  if (!isVector(var)) {
    fail(path, label, "is " + className(var) + "; expected a vector (N x 1 or 1 x N)");
  }
  return numbers(var, path, label);
}

std::vector<std::string> textValues(const matvar_t& var, const std::string& path,
                                    const std::string& label) {
  std::vector<std::string> out;
  if (var.class_type == MAT_C_CHAR) {
    for (std::size_t i = 0; var.rank == 2 && i < var.dims[0]; ++i) out.push_back(charRow(var, i));
  } else if (var.class_type == MAT_C_CELL) {
    if (!isVector(var)) fail(path, label, "is " + className(var) + "; expected a cell vector");
    for (std::size_t i = 0; i < elementCount(var); ++i) {
      const matvar_t* cell = Mat_VarGetCell(const_cast<matvar_t*>(&var), static_cast<int>(i));
      if (cell != nullptr && cell->class_type == MAT_C_CHAR && cell->rank == 2) {
        out.push_back(cell->dims[0] > 0 ? charRow(*cell, 0) : "");
      } else if (cell != nullptr && isNumeric(*cell) && elementCount(*cell) == 1) {
        out.push_back(numberText(numbers(*cell, path, label).front()));
      } else if (cell == nullptr || elementCount(*cell) == 0) {
        out.emplace_back();
      } else {
        fail(path, label,
             "cell " + std::to_string(i + 1) + " holds " + className(*cell) +
                 "; expected text or a number");
      }
    }
  } else {
    for (double value : vectorNumbers(var, path, label)) out.push_back(numberText(value));
  }
  return out;
}

}  // namespace sharksim::detail
