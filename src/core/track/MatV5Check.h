// A walk over a MAT v5 file's element tags before matio reads it: matio trusts every declared
// size and allocates what a 300-byte file claims (4 GB for a damaged name tag, 6.7 GB for a
// 1 x 838,860,801 array, uninitialised memory for a truncated file; issue 14). Internal.
#pragma once

#include <optional>
#include <string>

namespace sharksim::detail {

// Checks, for a MAT v5 or v7 file, that every top-level element fits in the file, that the
// subelements of each matrix fit in it, that a matrix's dimensions ask for no more elements
// than its data could hold, and for compressed elements the same of their first 64 KiB once
// inflated, each bounded by zlib's largest ratio (1032:1). Returns what is wrong, naming the
// byte offset, or nothing when the file passes (or is not v5: v7.3 is HDF5). A header version
// other than v5's 0x0100 or v7.3's 0x0200 is refused too: matio would read the file as v4.
std::optional<std::string> checkMatV5Structure(const std::string& path);

// Whether the file begins with the 128-byte MAT-file header of v5, v7 and v7.3 (its endian mark
// "IM" or "MI" at bytes 126-127).
bool hasMatHeader(const std::string& path);

}  // namespace sharksim::detail
