#include "core/track/MatReader.h"

#include <matio.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/track/ColumnNames.h"
#include "core/track/MatV5Check.h"
#include "core/track/MatVariables.h"
#include "core/track/QcFlags.h"

namespace sharksim {
namespace {

constexpr std::uint64_t kReadBudgetBase = 16u << 20;
constexpr std::uint64_t kReadBudgetPerFileByte = 8;

using namespace detail;  // MatVariables.h: this reader's own helpers

constexpr double kDatenumOfUnixEpoch = 719529.0;  // datenum(1970, 1, 1)
constexpr double kSecondsPerDay = 86400.0;

// The accepted names, for messages that have to say what was expected.
std::string expectedLayouts() {
  return "expected a numeric N x 3 (t, x, y) or N x 4 (t, x, y, z) matrix (preferably named "
         "track, data or positions), or a 1x1 struct or top-level variables holding vectors "
         "named for the time (" +
         acceptedNames(ColumnRole::Time) + "; or datenum) and either x/y (" +
         acceptedNames(ColumnRole::X) + " / " + acceptedNames(ColumnRole::Y) + ") or lon/lat (" +
         acceptedNames(ColumnRole::Lon) + " / " + acceptedNames(ColumnRole::Lat) + ")";
}

// One value per fix, taken from the named vectors or from the matrix.
struct Columns {
  std::vector<double> time_s;
  std::vector<double> a, b;  // x, y (m) or lon, lat (deg)
  std::vector<double> vertical;
  std::vector<std::string> ids;  // empty: one individual ""
  std::vector<std::uint32_t> flags;
  bool geographic = false;
  bool absolute_time = false;
  bool from_depth = false;
};

// Which entry of a list of names fills each slot.
struct Scan {
  std::array<int, kSlotCount> slot{};
  std::string conflict;  // two names for one quantity: an error once this set is used

  bool has(int s) const { return slot[s] >= 0; }
  bool hasTime() const { return has(kTime) || has(kDatenum); }
  bool hasPosition() const { return (has(kX) && has(kY)) || (has(kLon) && has(kLat)); }
  bool complete() const { return hasTime() && hasPosition(); }
  bool any() const {
    for (int s : slot) {
      if (s >= 0) return true;
    }
    return false;
  }
  std::string missing() const {
    auto names = [](ColumnRole role) { return " (" + acceptedNames(role) + ")"; };
    auto lacking = [&](const char* what, ColumnRole role, const char* partner) {
      return std::string("no ") + what + names(role) + " to go with " + partner;
    };
    std::vector<std::string> parts;
    if (!hasTime()) parts.push_back("no time (" + acceptedNames(ColumnRole::Time) + "; datenum)");
    if (hasPosition()) {
    } else if (has(kX) && !has(kY)) {
      parts.push_back(lacking("y", ColumnRole::Y, "x"));
    } else if (has(kY) && !has(kX)) {
      parts.push_back(lacking("x", ColumnRole::X, "y"));
    } else if (has(kLon) && !has(kLat)) {
      parts.push_back(lacking("lat", ColumnRole::Lat, "lon"));
    } else if (has(kLat) && !has(kLon)) {
      parts.push_back(lacking("lon", ColumnRole::Lon, "lat"));
    } else {
      parts.push_back("no x/y" + names(ColumnRole::X) + names(ColumnRole::Y) + " or lon/lat" +
                      names(ColumnRole::Lon) + names(ColumnRole::Lat) + " pair");
    }
    return joined(parts);
  }
};

Scan scanNames(const std::vector<std::string>& names) {
  Scan scan;
  scan.slot.fill(-1);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int s = slotFromName(names[i]);
    if (s < 0) continue;
    if (scan.has(s)) {
      if (scan.conflict.empty()) {
        scan.conflict = "both '" + names[scan.slot[s]] + "' and '" + names[i] +
                        "' name the same quantity; keep only one";
      }
      continue;
    }
    scan.slot[s] = static_cast<int>(i);
  }
  auto clash = [&](int first, int second, const char* what) {
    if (scan.conflict.empty() && scan.has(first) && scan.has(second)) {
      scan.conflict = "both '" + names[scan.slot[first]] + "' and '" + names[scan.slot[second]] +
                      "' give the " + what + "; keep only one";
    }
  };
  clash(kTime, kDatenum, "time");
  clash(kZ, kDepth, "vertical position");
  return scan;
}

class Reader {
 public:
  Reader(const std::string& path, const ReadOptions& options) : path_(path), options_(options) {}

  TrackFile read() {
    open();
    const Columns columns = chooseLayout();
    return assemble(columns);
  }

 private:
  [[noreturn]] void fail(const std::string& column, const std::string& detail) const {
    throw ReadError(path_, 0, column, detail);
  }

  void open() {
    std::error_code ignored;
    if (std::filesystem::is_directory(path_, ignored)) {
      fail("", "cannot open: it is a directory; expected a .mat file");
    }
    // Probe first: matio reports a missing file and a foreign one alike (a null mat_t*).
    std::FILE* probe = std::fopen(path_.c_str(), "rb");
    if (probe == nullptr) {
      const int error = errno;  // before anything else can overwrite it
      fail("",
           std::string("cannot open: ") + std::strerror(error) + "; expected a readable .mat file");
    }
    std::fclose(probe);
    std::error_code size_error;
    file_bytes_ = std::filesystem::file_size(path_, size_error);
    if (size_error) file_bytes_ = 0;
    if (file_bytes_ == 0 && !size_error) {
      fail("",
           "not a MATLAB .mat file: the file is empty (0 bytes); expected a MAT v5, v7 or v7.3 "
           "file");
    }
    // Before matio, which allocates whatever sizes a damaged file declares: without a v5 header
    // it reads the file as MATLAB v4, whose 20-byte header it trusts (2 GB for 20 bytes of
    // text, the fuzz target found). v7.3 files carry the same 128-byte header.
    if (!hasMatHeader(path_)) {
      fail("",
           "not a MATLAB .mat file; expected a MAT v5, v7 or v7.3 file as written by MATLAB "
           "save, scipy.io.savemat or matio (MATLAB v4 files are not supported: re-save them "
           "with save(..., '-v7'))");
    }
    if (const auto damage = checkMatV5Structure(path_)) fail("", *damage);
    mat_.reset(Mat_Open(path_.c_str(), MAT_ACC_RDONLY));
    if (!mat_) {
      fail("",
           "not a MATLAB .mat file; expected a MAT v5, v7 or v7.3 file as written by MATLAB "
           "save, scipy.io.savemat or matio");
    }
    // matio falls back to v4 for anything without a v5 header, so v4 is also its "unknown".
    const mat_ft version = Mat_GetVersion(mat_.get());
    if (version != MAT_FT_MAT5 && version != MAT_FT_MAT73) {
      fail("",
           "not a MATLAB v5, v7 or v7.3 .mat file (matio reads it as MATLAB v4, which is not "
           "supported; re-save it with save(..., '-v7'))");
    }
    std::unordered_map<std::string, int> seen;
    while (matvar_t* info = Mat_VarReadNextInfo(mat_.get())) {
      VarPtr owned(info);
      if (owned->name == nullptr) continue;
      // matio reads a variable by name, the first of that name: the checks below would pass the
      // one chosen while matio read another (a cell of damaged sparse data asked 1 GB, found in
      // CI). MATLAB, scipy.io.savemat and matio's own writer never repeat a name.
      if (seen[owned->name]++ > 0) {
        fail(owned->name,
             "appears twice in the file; expected each variable once (as MATLAB, "
             "scipy.io.savemat and matio write them); the file is damaged");
      }
      infos_.push_back(std::move(owned));
    }
  }

  matvar_t& load(const matvar_t& info) {
    if (info.class_type == MAT_C_SPARSE) {
      fail(info.name, "is sparse; expected a full numeric array (save full(...) instead)");
    }
    const std::string sparse_member = sparseMemberOf(info);
    if (!sparse_member.empty()) {
      fail(sparse_member,
           "is sparse, and SharkSim reads a struct's fields or a cell's elements all at once; "
           "expected full numeric arrays (save full(...) instead, or leave the field out)");
    }
    // The memory rule (docs/formats.md): the variables read may hold at most 16 MiB plus 8
    // bytes per byte of the file as doubles. An uncompressed file always passes (8 is int8
    // widened to double); a compressed one passes at 8:1 and more for small files, while a
    // 1 MB file of zeros declaring 100 million fixes (zlib compresses 1032:1), or a v7.3
    // dataset whose chunks were never written (HDF5 reads them as fill values), does not.
    const std::uint64_t budget = kReadBudgetBase + kReadBudgetPerFileByte * file_bytes_;
    const std::uint64_t bytes = bytesOnceRead(info, budget);
    if (bytes > budget - read_bytes_) {
      fail(info.name,
           "holds more than SharkSim reads from a file of " + std::to_string(file_bytes_) +
               " bytes (" + dimsText(info) + ", " + std::to_string(bytes >> 20) +
               " MiB as doubles; at most 16 MiB plus 8 times the file's size in all: "
               "docs/formats.md); expected a track whose data compress less than 8:1, or "
               "save it uncompressed with save(..., '-v6')");
    }
    read_bytes_ += bytes;
    VarPtr var(Mat_VarRead(mat_.get(), info.name));
    if (!var) fail(info.name, "could not be read (damaged file or unsupported data)");
    loaded_.push_back(std::move(var));
    return *loaded_.back();
  }

  Columns chooseLayout() {
    // Named vectors say what they are, so they win over a matrix whose columns are only assumed.
    std::vector<matvar_t*> structs;
    for (int pass = 0; pass < 2; ++pass) {
      for (auto& info : infos_) {
        const bool one_by_one = info->class_type == MAT_C_STRUCT && elementCount(*info) == 1;
        if (one_by_one && isPreferredName(info->name) == (pass == 0)) structs.push_back(info.get());
      }
    }
    matvar_t* partial_struct = nullptr;
    Scan partial_scan;
    for (matvar_t* info : structs) {
      const std::vector<std::string> names = fieldNames(*info);
      const Scan scan = scanNames(names);
      if (scan.complete()) return fromStruct(load(*info), names, scan);
      if (partial_struct == nullptr && scan.any()) {
        partial_struct = info;
        partial_scan = scan;
      }
    }

    std::vector<std::string> top_names;
    std::vector<const matvar_t*> top_infos;
    for (const auto& info : infos_) {
      if (info->class_type == MAT_C_STRUCT) continue;
      top_names.emplace_back(info->name);
      top_infos.push_back(info.get());
    }
    const Scan top_scan = scanNames(top_names);
    if (top_scan.complete()) {
      std::vector<const matvar_t*> vars(top_names.size(), nullptr);
      for (int s : top_scan.slot) {
        if (s >= 0) vars[s] = &load(*top_infos[s]);
      }
      return fromNamed(top_names, vars, top_scan, "");
    }

    // A preferred name is taken strictly: silently falling back could read a 3x3 rotation.
    for (const auto& info : infos_) {
      if (isPreferredName(info->name) && isMatrixLike(*info)) return fromMatrix(load(*info));
    }
    for (const auto& info : infos_) {
      if (!isMatrixLike(*info) || info->rank != 2) continue;
      // A 1x3 vector named t belongs to an incomplete set of vectors, not a one-fix matrix.
      if (slotFromName(info->name) >= 0 && isVector(*info)) continue;
      const std::size_t rows = info->dims[0], cols = info->dims[1];
      if (cols == 3 || cols == 4 || ((rows == 3 || rows == 4) && cols > 4)) {
        return fromMatrix(load(*info));
      }
    }

    if (partial_struct != nullptr) {
      fail(partial_struct->name, "struct has fields " + joined(fieldNames(*partial_struct)) +
                                     " but " + partial_scan.missing());
    }
    if (top_scan.any()) {
      std::vector<std::string> found;
      for (int s : top_scan.slot) {
        if (s >= 0) found.push_back(top_names[s]);
      }
      fail("", "found variables " + joined(found) + " but " + top_scan.missing());
    }
    for (const auto& info : infos_) {
      if (isPreferredName(info->name) && info->class_type != MAT_C_STRUCT) {
        fail(info->name, "expected numbers, found " + className(*info) + "; " + expectedLayouts());
      }
    }
    for (const auto& info : infos_) {
      if (isMatrixLike(*info) && elementCount(*info) > 1) return fromMatrix(load(*info));
    }
    std::vector<std::string> found;
    for (const auto& info : infos_) found.push_back(describe(*info));
    fail("", "no numeric matrix or recognised variables: " + expectedLayouts() + "; found " +
                 (found.empty() ? std::string("no variables") : "variables " + joined(found)));
  }

  Columns fromStruct(matvar_t& var, const std::vector<std::string>& names, const Scan& scan) {
    std::vector<const matvar_t*> fields(names.size(), nullptr);
    for (int s : scan.slot) {
      if (s < 0) continue;
      fields[s] = Mat_VarGetStructFieldByName(&var, names[s].c_str(), 0);
      if (fields[s] == nullptr) fail(std::string(var.name) + "." + names[s], "could not be read");
    }
    return fromNamed(names, fields, scan, std::string(var.name) + ".");
  }

  Columns fromNamed(const std::vector<std::string>& names, const std::vector<const matvar_t*>& vars,
                    const Scan& scan, const std::string& prefix) const {
    if (!scan.conflict.empty()) fail("", scan.conflict);
    std::vector<std::pair<std::string, std::size_t>> lengths;
    auto label = [&](int s) { return prefix + names[scan.slot[s]]; };
    auto column = [&](int s) {
      std::vector<double> values = vectorNumbers(*vars[scan.slot[s]], path_, label(s));
      lengths.emplace_back(label(s), values.size());
      return values;
    };
    Columns c;
    c.absolute_time = scan.has(kDatenum);
    c.time_s = column(c.absolute_time ? kDatenum : kTime);
    if (c.absolute_time) {
      for (double& t : c.time_s) t = (t - kDatenumOfUnixEpoch) * kSecondsPerDay;
    }
    c.geographic = scan.has(kLon) && scan.has(kLat);
    c.a = column(c.geographic ? kLon : kX);
    c.b = column(c.geographic ? kLat : kY);
    c.from_depth = scan.has(kDepth);
    if (scan.has(kZ) || c.from_depth) c.vertical = column(c.from_depth ? kDepth : kZ);
    if (c.from_depth) {
      for (double& z : c.vertical) z = -z;
    }
    for (ColumnRole role : {ColumnRole::IndividualId, ColumnRole::GenericId, ColumnRole::TagId}) {
      const int s = slotOf(role);
      if (!scan.has(s)) continue;
      const matvar_t& var = *vars[scan.slot[s]];
      // A numeric matrix named "track" is a matrix layout the named vectors took precedence over.
      if (isMatrixLike(var) && !isVector(var)) continue;
      // Numbers, text or a cell of either; a single char row is one id for every fix.
      c.ids = textValues(var, path_, label(s));
      const bool single = var.class_type == MAT_C_CHAR && var.rank == 2 && var.dims[0] == 1;
      if (single) c.ids.assign(c.time_s.size(), c.ids.front());
      lengths.emplace_back(label(s), c.ids.size());
      break;
    }
    for (ColumnRole role :
         {ColumnRole::Visible, ColumnRole::AlgorithmOutlier, ColumnRole::ManualOutlier}) {
      const int s = slotOf(role);
      if (!scan.has(s)) continue;
      const std::vector<double> values = column(s);
      c.flags.resize(values.size(), 0);
      for (std::size_t i = 0; i < values.size() && i < c.flags.size(); ++i) {
        // NaN means "not recorded", which is neither hidden nor an outlier.
        if (s == kVisible && values[i] == 0.0) c.flags[i] |= kNotVisible;
        if (s != kVisible && values[i] != 0.0 && !std::isnan(values[i])) {
          c.flags[i] |= kMarkedOutlier;
        }
      }
    }
    std::string listed;
    bool same = true;
    for (const auto& [name, length] : lengths) {
      same = same && length == lengths.front().second;
      listed += (listed.empty() ? "" : ", ") + name + " has " + std::to_string(length);
    }
    if (!same) fail("", "vectors of different lengths (" + listed + "); expected one per fix");
    if (c.time_s.empty()) fail("", "the vectors are empty (" + listed + "); expected one per fix");
    return c;
  }

  Columns fromMatrix(const matvar_t& var) const {
    const std::string label = var.name;
    const std::vector<double> values = numbers(var, path_, label);
    const std::string expected = "expected an N x 3 (t, x, y) or N x 4 (t, x, y, z) matrix";
    if (var.rank != 2) fail(label, "is " + className(var) + "; " + expected);
    if (values.empty()) fail(label, "is empty (" + dimsText(var) + "); " + expected);
    const std::size_t rows = var.dims[0], cols = var.dims[1];
    const bool transposed = cols != 3 && cols != 4 && (rows == 3 || rows == 4) && cols > 4;
    if (!transposed && cols != 3 && cols != 4) {
      fail(label, "is " + dimsText(var) + ": found " + std::to_string(cols) + " columns; " +
                      expected + " (or 3 or 4 rows and more than 4 columns)");
    }
    const std::size_t count = transposed ? cols : rows;
    const std::size_t width = transposed ? rows : cols;
    auto at = [&](std::size_t fix, std::size_t j) {
      return transposed ? values[j + fix * rows] : values[fix + j * rows];
    };
    Columns c;
    for (std::size_t i = 0; i < count; ++i) {
      c.time_s.push_back(at(i, 0));
      c.a.push_back(at(i, 1));
      c.b.push_back(at(i, 2));
      if (width == 4) c.vertical.push_back(at(i, 3));
    }
    return c;
  }

  TrackFile assemble(const Columns& c) const {
    TrackFile file;
    file.path = path_;
    file.format = Mat_GetVersion(mat_.get()) == MAT_FT_MAT73 ? "mat-v7.3" : "mat-v5";
    file.coordinates = c.geographic ? CoordinateKind::Geographic : CoordinateKind::LocalMetres;
    file.time_kind = c.absolute_time ? TimeKind::UtcDateTime : TimeKind::Seconds;
    // Depth is vertical by definition, so only x/y/z data can be in a y-up frame.
    const bool y_up = options_.up_axis == UpAxis::Y && !c.geographic && !c.from_depth;
    file.has_depth = !c.vertical.empty() || y_up;
    if (c.time_s.size() > std::numeric_limits<std::uint32_t>::max()) {
      fail("", "holds " + std::to_string(c.time_s.size()) + " fixes; expected at most " +
                   std::to_string(std::numeric_limits<std::uint32_t>::max()) + " (Fix::row)");
    }
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < c.time_s.size(); ++i) {
      Fix fix;
      fix.row = static_cast<std::uint32_t>(i + 1);
      fix.time_s = c.time_s[i];
      if (c.geographic) {
        fix.lon_deg = c.a[i];
        fix.lat_deg = c.b[i];
      } else {
        fix.x_m = c.a[i];
        fix.y_m = c.b[i];
      }
      if (!c.vertical.empty()) fix.z_m = c.vertical[i];
      if (y_up) std::swap(fix.y_m, fix.z_m);
      if (!c.flags.empty()) fix.flags = c.flags[i];
      const std::string id = c.ids.empty() ? std::string() : c.ids[i];
      auto [it, inserted] = index.emplace(id, file.individuals.size());
      if (inserted) {
        file.individuals.emplace_back();
        file.individuals.back().individual = id;
      }
      file.individuals[it->second].fixes.push_back(fix);
    }
    file.rows_read = static_cast<std::int64_t>(c.time_s.size());
    return file;
  }

  const std::string& path_;
  const ReadOptions& options_;
  MatPtr mat_;
  std::vector<VarPtr> infos_;   // every top-level variable's header, in file order
  std::vector<VarPtr> loaded_;  // variables read in full; Columns are built while these live
  std::uint64_t file_bytes_ = 0;
  std::uint64_t read_bytes_ = 0;  // what loaded_ holds, as bytesOnceRead counts it
};

}  // namespace

TrackFile readMatFile(const std::string& path, const ReadOptions& options) {
  return Reader(path, options).read();
}

}  // namespace sharksim
