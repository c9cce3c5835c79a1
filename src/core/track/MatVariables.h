// Internal to the .mat reader (MatReader.cpp): reading matio variables. Ownership of matio
// handles, what a variable is (class, shape, fields), its values as numbers or text, and which
// track quantity its name stands for. Not part of the public API.
#pragma once

#include <matio.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/track/ColumnNames.h"

namespace sharksim::detail {

struct MatCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatPtr = std::unique_ptr<mat_t, MatCloser>;
using VarPtr = std::unique_ptr<matvar_t, VarFreer>;

// A named vector fills the slot of its ColumnRole, or the extra one for MATLAB datenums (days),
// which ColumnNames does not know: CSV files have no datenums.
constexpr int slotOf(ColumnRole role) {
  return static_cast<int>(role);
}
constexpr int kTime = slotOf(ColumnRole::Time), kX = slotOf(ColumnRole::X),
              kY = slotOf(ColumnRole::Y), kZ = slotOf(ColumnRole::Z),
              kDepth = slotOf(ColumnRole::Depth), kLon = slotOf(ColumnRole::Lon),
              kLat = slotOf(ColumnRole::Lat), kVisible = slotOf(ColumnRole::Visible);
constexpr int kDatenum = slotOf(ColumnRole::ManualOutlier) + 1;
constexpr int kSlotCount = kDatenum + 1;

// The slot a variable or field name fills, or -1 if it names nothing this reader uses.
int slotFromName(std::string_view name);
// track, tracks, data, positions or position (case-insensitive): the names of a track matrix.
bool isPreferredName(std::string_view name);

bool isNumeric(const matvar_t& var);
// What could be meant as a matrix of numbers, so that it earns a specific error, not a skip.
bool isMatrixLike(const matvar_t& var);
std::size_t elementCount(const matvar_t& var);
// What reading `info` will hold once its values are doubles (the reader widens every class),
// fields and cells included; saturates instead of overflowing (a damaged file may declare
// dimensions whose product does not fit in 64 bits), and stops counting once past `stop_above`
// (a cell may declare billions of elements). Members are walked as Mat_VarRead5 walks them, in
// matio's own arrays, so that what is checked is what matio will read.
std::uint64_t bytesOnceRead(const matvar_t& info, std::uint64_t stop_above);
// The first sparse array among a struct's fields or a cell's elements, at any depth, as
// "track.lon" or "c{2}" (after `info`'s own name), or "" when there is none. matio misreads
// damaged sparse data: an index tag of unknown type leaves it where the next tag's length is
// read, 3.2 GB for a 647-byte file the fuzz target made, so the reader refuses a struct or cell
// with a sparse member before reading it, as it refuses a sparse variable.
std::string sparseMemberOf(const matvar_t& info);
bool isVector(const matvar_t& var);          // 2-D with one row or one column (or none)
std::string dimsText(const matvar_t& var);   // "3x4"
std::string className(const matvar_t& var);  // "complex double 3x4"
std::vector<std::string> fieldNames(matvar_t& var);
std::string joined(const std::vector<std::string>& items);  // "a, b, c"
// "name (class dims ...)" with a struct's fields and why it cannot be read, for error messages.
std::string describe(matvar_t& var);

// The values of a numeric (or empty) array, widened to double. Throws ReadError(path, 0, label,
// ...) for sparse, complex, non-numeric or unreadable data.
std::vector<double> numbers(const matvar_t& var, const std::string& path, const std::string& label);
// numbers() of an N x 1 or 1 x N array; anything else is a ReadError.
std::vector<double> vectorNumbers(const matvar_t& var, const std::string& path,
                                  const std::string& label);
// One string per element: the rows of a char array (as UTF-8, without MATLAB's blank padding),
// the cells of a cell vector of text or single numbers, or the numbers of a numeric vector.
// Throws ReadError(path, 0, label, ...) for anything else.
std::vector<std::string> textValues(const matvar_t& var, const std::string& path,
                                    const std::string& label);

}  // namespace sharksim::detail
