#include "core/track/CsvReader.h"

#include <fast_float/fast_float.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <thread>
#include <unordered_map>

#include "core/track/ColumnNames.h"
#include "core/track/CsvTokenizer.h"
#include "core/track/QcFlags.h"
#include "core/track/ReadError.h"
#include "core/track/TimeParse.h"
#include "core/util/ParallelHalves.h"

namespace sharksim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool isMissing(std::string_view s) {
  if (s.empty()) return true;
  const std::string l = lower(s);
  return l == "na" || l == "nan" || l == "null" || l == "none";
}

// A whole field as a double; nullopt when it is not a number.
std::optional<double> parseNumber(std::string_view s, bool decimal_comma) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  auto result = fast_float::from_chars(s.data(), s.data() + s.size(), value);
  if (result.ec == std::errc() && result.ptr == s.data() + s.size() && !s.empty()) return value;
  if (decimal_comma && s.find(',') != std::string_view::npos) {
    std::string dotted(s);
    std::replace(dotted.begin(), dotted.end(), ',', '.');
    result = fast_float::from_chars(dotted.data(), dotted.data() + dotted.size(), value);
    if (result.ec == std::errc() && result.ptr == dotted.data() + dotted.size()) return value;
  }
  return std::nullopt;
}

std::string quoteForMessage(std::string_view s) {
  std::string shown(s.substr(0, 40));
  if (s.size() > 40) shown += "...";
  return "'" + shown + "'";
}

struct Columns {
  int time = -1, x = -1, y = -1, z = -1, depth = -1, lon = -1, lat = -1, id = -1;
  int visible = -1, algorithm_outlier = -1, manual_outlier = -1;
  int individual_id = -1, tag_id = -1, generic_id = -1;
  int taxon = -1, sensor_type = -1, station = -1, transmitter_id = -1;
};

Columns mapColumns(const std::vector<std::string_view>& header) {
  Columns c;
  auto take = [](int& slot, int index) {
    if (slot < 0) slot = index;  // the first column of a role wins
  };
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    switch (columnRoleFromName(header[i])) {
      case ColumnRole::Time:
        take(c.time, i);
        break;
      case ColumnRole::X:
        take(c.x, i);
        break;
      case ColumnRole::Y:
        take(c.y, i);
        break;
      case ColumnRole::Z:
        take(c.z, i);
        break;
      case ColumnRole::Depth:
        take(c.depth, i);
        break;
      case ColumnRole::Lon:
        take(c.lon, i);
        break;
      case ColumnRole::Lat:
        take(c.lat, i);
        break;
      case ColumnRole::IndividualId:
        take(c.individual_id, i);
        break;
      case ColumnRole::TagId:
        take(c.tag_id, i);
        break;
      case ColumnRole::GenericId:
        take(c.generic_id, i);
        break;
      case ColumnRole::Visible:
        take(c.visible, i);
        break;
      case ColumnRole::AlgorithmOutlier:
        take(c.algorithm_outlier, i);
        break;
      case ColumnRole::ManualOutlier:
        take(c.manual_outlier, i);
        break;
      case ColumnRole::TransmitterId:
        take(c.transmitter_id, i);
        break;
      case ColumnRole::Taxon:
        take(c.taxon, i);
        break;
      case ColumnRole::SensorType:
        take(c.sensor_type, i);
        break;
      case ColumnRole::Station:
        take(c.station, i);
        break;
      case ColumnRole::None:
        break;
    }
  }
  // Movebank's individual beats its tag, which beats a transmitter, which beats a plain id.
  c.id = c.individual_id >= 0    ? c.individual_id
         : c.tag_id >= 0         ? c.tag_id
         : c.transmitter_id >= 0 ? c.transmitter_id
                                 : c.generic_id;
  return c;
}

bool isFalse(std::string_view s) {
  const std::string l = lower(trim(s));
  return l == "false" || l == "f" || l == "0" || l == "no";
}

bool isTrue(std::string_view s) {
  const std::string l = lower(trim(s));
  return l == "true" || l == "t" || l == "1" || l == "yes";
}

class alignas(64) RowParser {  // read by both halves' threads: a cache line of its own
 public:
  RowParser(const std::string& path, const std::vector<std::string>& header, const Columns& columns,
            bool geographic, bool swap_y_z, char separator)
      : path_(path),
        header_(header),
        c_(columns),
        geographic_(geographic),
        swap_y_z_(swap_y_z),
        separator_(separator),
        decimal_comma_(separator == ';') {}

  char separator() const { return separator_; }
  // Some date-time had no zone (read as UTC).
  bool timesWithoutZone() const { return without_zone_.load(std::memory_order_relaxed); }
  // Most digits after the decimal point in any time field.
  int timeDecimals() const { return time_decimals_.load(std::memory_order_relaxed); }

  // Fills `fix` from a record; throws ReadError naming line and column.
  void parse(const detail::CsvRecord& record, Fix& fix, TimeKind& time_kind,
             bool& time_known) const {
    const auto& f = record.fields;
    if (f.size() < header_.size()) {
      fail(record.line, "",
           "expected " + std::to_string(header_.size()) + " fields as in the header, found " +
               std::to_string(f.size()));
    }
    for (std::size_t i = header_.size(); i < f.size(); ++i) {
      if (!trim(f[i]).empty()) {
        fail(record.line, "",
             "expected " + std::to_string(header_.size()) + " fields as in the header, found " +
                 std::to_string(f.size()));
      }
    }
    fix.row = record.line;
    fix.flags = 0;
    fix.time_s = parseTime(record.line, f[c_.time], time_kind, time_known);
    if (geographic_) {
      fix.lon_deg = number(record.line, c_.lon, f[c_.lon]);
      fix.lat_deg = number(record.line, c_.lat, f[c_.lat]);
      fix.x_m = fix.y_m = 0.0;
    } else {
      fix.x_m = number(record.line, c_.x, f[c_.x]);
      fix.y_m = number(record.line, c_.y, f[c_.y]);
    }
    fix.z_m = 0.0;
    if (c_.z >= 0) fix.z_m = number(record.line, c_.z, f[c_.z]);
    if (c_.depth >= 0) fix.z_m = -number(record.line, c_.depth, f[c_.depth]);
    if (swap_y_z_) std::swap(fix.y_m, fix.z_m);
    if (c_.visible >= 0 && isFalse(f[c_.visible])) fix.flags |= kNotVisible;
    if ((c_.algorithm_outlier >= 0 && isTrue(f[c_.algorithm_outlier])) ||
        (c_.manual_outlier >= 0 && isTrue(f[c_.manual_outlier]))) {
      fix.flags |= kMarkedOutlier;
    }
  }

 private:
  [[noreturn]] void fail(std::int64_t line, const std::string& column,
                         const std::string& what) const {
    throw ReadError(path_, line, column, what);
  }

  double number(std::int64_t line, int column, std::string_view text) const {
    if (auto v = parseNumber(text, decimal_comma_)) return *v;
    if (isMissing(trim(text))) return kNaN;  // QC flags it invalid; a missing value is not an error
    fail(line, header_[column], "expected a number, found " + quoteForMessage(text));
  }

  double parseTime(std::int64_t line, std::string_view text, TimeKind& kind, bool& known) const {
    const std::string_view t = trim(text);
    if (t.empty()) fail(line, header_[c_.time], "expected a time, found an empty field");
    noteDecimals(t);
    const auto as_number = parseNumber(t, decimal_comma_);
    if (!known) {
      kind = as_number ? TimeKind::Seconds : TimeKind::UtcDateTime;
      known = true;
    }
    if (kind == TimeKind::Seconds) {
      if (as_number && std::isfinite(*as_number)) return *as_number;
      fail(line, header_[c_.time],
           "expected seconds (a number, as in the first data row), found " + quoteForMessage(t));
    }
    bool had_zone = true;
    if (auto v = parseUtcDateTime(t, &had_zone)) {
      if (!had_zone) without_zone_.store(true, std::memory_order_relaxed);
      return *v;
    }
    fail(line, header_[c_.time],
         "expected a date-time like 2011-06-16T22:55:10Z or 2011-06-16 22:55:10.000 (as in the "
         "first data row), found " +
             quoteForMessage(t));
  }

  void noteDecimals(std::string_view t) const {
    // A loop over the few characters of the field, not find_first_of: that is a memchr call per
    // row, which was 2-4 % of a million-row parse.
    std::size_t point = 0;
    while (point < t.size() && t[point] != '.' && !(decimal_comma_ && t[point] == ',')) ++point;
    if (point == t.size()) return;
    int digits = 0;
    for (std::size_t i = point + 1; i < t.size() && t[i] >= '0' && t[i] <= '9'; ++i) ++digits;
    int seen = time_decimals_.load(std::memory_order_relaxed);
    while (digits > seen && !time_decimals_.compare_exchange_weak(seen, digits)) {
    }
  }

  // Set by any row, on either thread of a parallel read: atomics that only ever grow.
  mutable std::atomic<bool> without_zone_{false};
  mutable std::atomic<int> time_decimals_{0};
  const std::string& path_;
  const std::vector<std::string>& header_;
  const Columns& c_;
  bool geographic_;
  bool swap_y_z_;
  char separator_;
  bool decimal_comma_;
};

std::string joinHeader(const std::vector<std::string>& header) {
  std::string out;
  for (const auto& h : header) out += (out.empty() ? "" : ", ") + h;
  return out;
}

// What a run of records produced: the individuals in order of first appearance.
struct RecordsOut {
  std::vector<Track> individuals;
  std::vector<SkippedRow> skipped_rows;
  std::int64_t rows_read = 0;
  TimeKind time_kind = TimeKind::Seconds;
  bool time_known = false;
};

// The taxon, sensor and station of a row, kept on its individual's track.
class TrackHintsOf {
 public:
  explicit TrackHintsOf(const Columns& c) : c_(c) {}

  void add(const detail::CsvRecord& record, std::size_t individual, Track& track) {
    const auto& f = record.fields;
    if (c_.taxon >= 0 && track.taxon.empty()) track.taxon = std::string(trim(f[c_.taxon]));
    if (c_.sensor_type >= 0 && track.sensor_type.empty()) {
      track.sensor_type = std::string(trim(f[c_.sensor_type]));
    }
    if (c_.station < 0) return;
    if (individual >= stations_.size()) stations_.resize(individual + 1);
    auto [it, inserted] = stations_[individual].try_emplace(std::string(trim(f[c_.station])),
                                                            track.station_names.size());
    if (inserted) track.station_names.push_back(it->first);
    track.station_of_fix.push_back(static_cast<std::uint32_t>(it->second));
  }

 private:
  const Columns& c_;
  std::vector<std::unordered_map<std::string, std::size_t>> stations_;  // per individual
};

void parseRecords(detail::CsvTokenizer& tokenizer, const RowParser& parser,
                  const Columns& shared_columns, const ReadOptions& options,
                  const std::string& path, std::size_t reserve_fixes, RecordsOut& result) {
  // Everything the loop writes per row, and the columns it reads per row, are this thread's own:
  // the two halves' outputs sat side by side in the caller's frame, and each row's writes
  // (rows_read, the vectors' ends) evicted the cache line the other thread was reading its
  // columns from. That false sharing was a third of the parse (perf annotate: the hottest
  // instructions were loads of column indices).
  const Columns columns = shared_columns;
  RecordsOut out;
  TrackHintsOf hints(columns);
  std::unordered_map<std::string, std::size_t> individual_index;
  std::string last_id;
  std::size_t last_index = 0;
  bool have_last = false;
  detail::CsvRecord record;
  Fix fix;
  for (;;) {
    const auto status = tokenizer.next(record);
    if (status == detail::CsvTokenizer::Status::End) break;
    try {
      if (status == detail::CsvTokenizer::Status::UnterminatedQuote) {
        // The rest of the file is inside the quote: nothing after it can be read.
        throw ReadError(path, record.line, "",
                        "unterminated quoted field (a '\"' without its closing '\"')");
      }
      if (record.bytes > kMaxCsvRecordBytes) {
        throw ReadError(path, record.line, "",
                        "line is " + std::to_string(record.bytes) +
                            " bytes long; expected a track row of at most " +
                            std::to_string(kMaxCsvRecordBytes) + " bytes");
      }
      parser.parse(record, fix, out.time_kind, out.time_known);
    } catch (const ReadError& error) {
      if (!options.skip_bad_rows) throw;
      out.skipped_rows.push_back({error.line(), error.what()});
      if (status == detail::CsvTokenizer::Status::UnterminatedQuote) break;
      continue;
    }
    const std::string_view id =
        columns.id >= 0 ? trim(record.fields[columns.id]) : std::string_view();
    if (!have_last || id != last_id) {
      auto [it, inserted] = individual_index.try_emplace(std::string(id), out.individuals.size());
      if (inserted) {
        out.individuals.emplace_back();
        out.individuals.back().individual = std::string(id);
        // Most files hold one animal: reserving a fix per line avoids regrowing a million-fix
        // vector (untouched reserved pages cost no memory).
        if (out.individuals.size() == 1) out.individuals.back().fixes.reserve(reserve_fixes);
      }
      last_id.assign(id);
      last_index = it->second;
      have_last = true;
    }
    out.individuals[last_index].fixes.push_back(fix);
    hints.add(record, last_index, out.individuals[last_index]);
    ++out.rows_read;
  }
  result = std::move(out);
}

// Files this large are parsed by two threads, one per half (split at a line end).
constexpr std::size_t kParallelMinBytes = 4u << 20;

// The fast path for large files without quotes. Returns false (and leaves `file` alone) when
// anything is irregular, so the sequential parse can report it exactly as it always does.
bool parseInTwoHalves(char* data, std::size_t size, std::size_t body, std::int64_t body_line,
                      const RowParser& parser, const Columns& columns, const std::string& path,
                      TrackFile& file) {
  const char* mid = static_cast<const char*>(
      std::memchr(data + body + (size - body) / 2, '\n', size - body - (size - body) / 2));
  if (!mid) return false;
  const std::size_t split = static_cast<std::size_t>(mid - data) + 1;
  const ReadOptions strict;
  RecordsOut first, second;
  // Each half's lines, counted once and on both threads at once (each thread counted the whole
  // file before: 11-23 ms ahead of its parse): the first half's vector is reserved for the whole
  // file, since it takes the second half too, and the second half numbers its rows from the
  // first half's count.
  std::size_t first_lines = 0, second_lines = 0;
  runConcurrently([&] { first_lines = detail::countNewlines(data + body, data + split); },
                  [&] { second_lines = detail::countNewlines(data + split, data + size); });
  // A ReadError in either half means "irregular": the sequential parse reports it exactly.
  // Anything else (out of memory) propagates, after both halves have stopped.
  bool ok = true, second_ok = true;
  runConcurrently(
      [&] {
        try {
          detail::CsvTokenizer tokenizer(data, split, parser.separator(), body, body_line);
          parseRecords(tokenizer, parser, columns, strict, path, first_lines + second_lines + 1,
                       first);
        } catch (const ReadError&) {
          ok = false;
        }
      },
      [&] {
        try {
          const std::int64_t line = body_line + static_cast<std::int64_t>(first_lines);
          detail::CsvTokenizer tokenizer(data, size, parser.separator(), split, line);
          parseRecords(tokenizer, parser, columns, strict, path, second_lines + 1, second);
        } catch (const ReadError&) {
          second_ok = false;
        }
      });
  if (!ok || !second_ok || first.rows_read == 0) return false;
  if (second.time_known && second.time_kind != first.time_kind) return false;
  file.individuals = std::move(first.individuals);
  file.rows_read = first.rows_read + second.rows_read;
  file.time_kind = first.time_kind;
  for (Track& track : second.individuals) {
    const int index = file.findIndividual(track.individual);
    if (index < 0) {
      file.individuals.push_back(std::move(track));
      continue;
    }
    Track& into = file.individuals[static_cast<std::size_t>(index)];
    into.fixes.insert(into.fixes.end(), track.fixes.begin(), track.fixes.end());
    if (into.taxon.empty()) into.taxon = std::move(track.taxon);
    if (into.sensor_type.empty()) into.sensor_type = std::move(track.sensor_type);
  }
  return true;
}

}  // namespace

TrackFile readCsvText(const std::string& path, std::string text, const ReadOptions& options) {
  return readCsvBuffer(path, text.data(), text.size(), options);
}

namespace {

// The first NUL and the last '"' of the text. This is the first pass over a mapped file's pages,
// and it ran at 1.8 GB/s on one thread (17 ms for a 31 MB file): large texts are scanned in two
// halves on two threads.
struct ByteScan {
  const char* first_nul = nullptr;
  const char* last_quote = nullptr;
};

ByteScan scanForNulAndQuotes(const char* data, std::size_t size) {
  ByteScan halves[2];  // [0] starts at the text's beginning; [1] only when split
  forRangeInTwoHalves(size, kParallelMinBytes, [&](std::size_t begin, std::size_t end) {
    halves[begin == 0 ? 0 : 1] =
        ByteScan{static_cast<const char*>(std::memchr(data + begin, '\0', end - begin)),
                 static_cast<const char*>(::memrchr(data + begin, '"', end - begin))};
  });
  return {halves[0].first_nul ? halves[0].first_nul : halves[1].first_nul,
          halves[1].last_quote ? halves[1].last_quote : halves[0].last_quote};
}

}  // namespace

TrackFile readCsvBuffer(const std::string& path, char* data, std::size_t size,
                        const ReadOptions& options) {
  const std::string_view text(data, size);
  const ByteScan bytes = scanForNulAndQuotes(data, size);
  // A NUL anywhere is binary data, never a value: named by line and column here, since a message
  // that quoted the field would end at the NUL (and ids would carry it into every output).
  if (const char* nul = bytes.first_nul) {
    const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nul) - data);
    const std::size_t previous_newline =
        at == 0 ? std::string_view::npos : text.rfind('\n', at - 1);
    const std::size_t character =
        previous_newline == std::string_view::npos ? at + 1 : at - previous_newline;
    throw ReadError(
        path, 1 + std::count(data, data + at, '\n'), "",
        "NUL byte at character " + std::to_string(character) + " (binary data); expected CSV text");
  }
  TrackFile file;
  file.path = path;
  std::size_t pos = 0;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    pos = 3;  // UTF-8 byte order mark, as Excel writes it
  }
  // Leading comment lines ('#') and blank lines; remember whether they declare a y-up frame.
  std::int64_t line = 1;
  bool comment_says_y_up = false;
  for (;;) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view l = trim(text.substr(pos, end - pos));
    if (!l.empty() && l.front() != '#') break;
    const std::string low = lower(l);
    if (low.find("y is up") != std::string::npos || low.find("y up") != std::string::npos) {
      comment_says_y_up = true;
    }
    if (end >= text.size())
      throw ReadError(path, 0, "", "no header line: the file has only comments or blank lines");
    pos = end + 1;
    ++line;
  }
  std::size_t header_end = text.find('\n', pos);
  if (header_end == std::string::npos) header_end = text.size();
  if (header_end - pos > kMaxCsvRecordBytes) {
    throw ReadError(path, line, "",
                    "line is longer than " + std::to_string(kMaxCsvRecordBytes) +
                        " bytes; expected a CSV header line");
  }
  const char separator = detail::detectSeparator(text.substr(pos, header_end - pos));
  detail::CsvTokenizer tokenizer(data, size, separator, pos, line);
  detail::CsvRecord record;
  if (tokenizer.next(record) != detail::CsvTokenizer::Status::Ok) {
    throw ReadError(path, line, "", "unterminated quoted field in the header");
  }
  std::vector<std::string> header;
  for (auto f : record.fields) header.emplace_back(trim(f));
  const Columns columns = mapColumns(record.fields);
  const bool geographic = columns.lon >= 0 && columns.lat >= 0;
  const std::int64_t header_line = record.line;
  if (columns.time < 0) {
    throw ReadError(path, header_line, "",
                    "no time column; expected one of " + acceptedNames(ColumnRole::Time) +
                        " (header has: " + joinHeader(header) + ")");
  }
  if (!geographic && (columns.x < 0 || columns.y < 0)) {
    throw ReadError(path, header_line, "",
                    "no position columns; expected lon/lat (" + acceptedNames(ColumnRole::Lon) +
                        " and " + acceptedNames(ColumnRole::Lat) + ") or local metres (" +
                        acceptedNames(ColumnRole::X) + " and " + acceptedNames(ColumnRole::Y) +
                        ") (header has: " + joinHeader(header) + ")");
  }
  file.coordinates = geographic ? CoordinateKind::Geographic : CoordinateKind::LocalMetres;
  file.has_depth = columns.z >= 0 || columns.depth >= 0;
  file.format = (columns.individual_id >= 0 || columns.tag_id >= 0 || columns.visible >= 0)
                    ? "movebank-csv"
                    : "csv";
  bool swap_y_z = false;
  if (!geographic && columns.z >= 0) {
    swap_y_z =
        options.up_axis == UpAxis::Y || (options.up_axis == UpAxis::Auto && comment_says_y_up);
  }

  const RowParser parser(path, header, columns, geographic, swap_y_z, separator);
  const std::size_t body = std::min(size, header_end + 1);
  bool parsed = false;
  // Station names are numbered per individual in file order: the halves would number them apart.
  if (!options.skip_bad_rows && columns.station < 0 && size - body >= kParallelMinBytes &&
      std::thread::hardware_concurrency() > 1 &&
      !(bytes.last_quote && bytes.last_quote >= data + pos)) {
    parsed = parseInTwoHalves(data, size, body, tokenizer.line(), parser, columns, path, file);
  }
  if (!parsed) {
    RecordsOut out;
    const auto reserve = detail::countNewlines(data + body, data + size) + 1;
    parseRecords(tokenizer, parser, columns, options, path, reserve, out);
    file.individuals = std::move(out.individuals);
    file.skipped_rows = std::move(out.skipped_rows);
    file.rows_read = out.rows_read;
    file.time_kind = out.time_kind;
  }
  file.times_without_zone = file.format != "movebank-csv" && parser.timesWithoutZone();
  file.time_decimals = parser.timeDecimals();
  if (file.rows_read == 0) {
    throw ReadError(
        path, header_line, "",
        file.skipped_rows.empty()
            ? "no data rows after the header; expected at least one fix"
            : "no readable data rows (" + std::to_string(file.skipped_rows.size()) + " skipped)");
  }
  return file;
}

}  // namespace sharksim
