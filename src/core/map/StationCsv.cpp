// readStationCsv: receiver or station positions from a small CSV file, through the project's
// own CSV tokenizer (RFC 4180 quoting, physical line numbers) rather than GDAL's CSV driver, so
// that its messages name the line and column as the track reader's do, and a name with a comma
// in quotes is one field.
#include <fast_float/fast_float.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/map/MapLayerReader.h"
#include "core/map/OgrFeatures.h"
#include "core/track/CsvTokenizer.h"

namespace sharksim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNameNames[] = {"name", "station", "receiver", "station_name", "id"};
constexpr const char* kLonNames[] = {"lon", "longitude", "long", "x"};
constexpr const char* kLatNames[] = {"lat", "latitude", "y"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// "Station Name" == "station_name" == "station-name": lower case, '-', '.', ' ' as '_'.
std::string normalName(std::string_view s) {
  s = trim(s);
  std::string out;
  for (char c : s) {
    if (c == '-' || c == '.' || c == ' ') c = '_';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

template <std::size_t N>
std::string joined(const char* const (&names)[N]) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::string shown(std::string_view s) {
  std::string out(s.substr(0, 40));
  if (s.size() > 40) out += "...";
  return "'" + out + "'";
}

class StationParser {
 public:
  explicit StationParser(const std::string& path) : path_(path) {}

  MapLayer read() {
    std::string text = load();
    std::size_t pos = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 byte-order mark
    // The header: the first line that is neither blank nor a '#' comment.
    std::int64_t line = 1;
    for (;;) {
      if (pos >= text.size()) fail(0, "empty file: expected a header naming name, lon and lat");
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      const std::string_view content = trim(std::string_view(text).substr(pos, end - pos));
      if (!content.empty() && content.front() != '#') break;
      pos = end + 1;
      ++line;
    }
    const std::size_t header_end = std::min(text.find('\n', pos), text.size());
    const char separator =
        detail::detectSeparator(std::string_view(text).substr(pos, header_end - pos));
    detail::CsvTokenizer tokenizer(text.data(), text.size(), separator, pos, line);
    detail::CsvRecord record;
    next(tokenizer, record);
    mapColumns(record);

    MapLayer layer;
    layer.name = fs::path(path_).filename().string();
    layer.source = path_;
    const std::int64_t header_line = record.line;
    while (next(tokenizer, record)) layer.features.push_back(station(record));
    if (layer.features.empty()) fail(header_line, "no data rows after the header");
    return layer;
  }

 private:
  [[noreturn]] void fail(std::int64_t line, const std::string& what, int column = -1) const {
    std::string message = path_ + ": ";
    if (line > 0) message += "line " + std::to_string(line);
    if (column >= 0) {
      message += ", column " + std::to_string(column + 1) + " (" + header_[column] + ")";
    }
    if (line > 0) message += ": ";
    throw MapLayerError(message + what);
  }

  std::string load() const {
    std::error_code ec;
    if (!fs::exists(path_, ec)) fail(0, "no such file");
    if (fs::is_directory(path_, ec)) fail(0, "a directory, not a station CSV file");
    std::ifstream in(path_, std::ios::binary);
    if (!in) fail(0, "cannot be opened for reading");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find('\0') != std::string::npos) fail(0, "a binary file, not a station CSV file");
    return text;
  }

  bool next(detail::CsvTokenizer& tokenizer, detail::CsvRecord& record) const {
    switch (tokenizer.next(record)) {
      case detail::CsvTokenizer::Status::Ok:
        return true;
      case detail::CsvTokenizer::Status::End:
        return false;
      case detail::CsvTokenizer::Status::UnterminatedQuote:
        fail(record.line, "a quote opened on this line is never closed");
    }
    return false;
  }

  template <std::size_t N>
  int findColumn(const char* const (&names)[N]) const {
    for (const char* wanted : names) {
      for (std::size_t i = 0; i < header_.size(); ++i) {
        if (normalName(header_[i]) == wanted) return static_cast<int>(i);
      }
    }
    return -1;
  }

  void mapColumns(const detail::CsvRecord& record) {
    for (std::string_view field : record.fields) header_.emplace_back(trim(field));
    name_ = findColumn(kNameNames);  // optional: stations without names are unlabelled points
    lon_ = findColumn(kLonNames);
    lat_ = findColumn(kLatNames);
    std::string found;
    for (const std::string& h : header_) found += (found.empty() ? "" : ", ") + h;
    if (lon_ < 0) {
      fail(record.line, "no longitude column: expected one of " + joined(kLonNames) +
                            "; the header has " + found);
    }
    if (lat_ < 0) {
      fail(record.line, "no latitude column: expected one of " + joined(kLatNames) +
                            "; the header has " + found);
    }
  }

  double number(const detail::CsvRecord& record, int column) const {
    std::string_view text = trim(record.fields[column]);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto result = fast_float::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        !std::isfinite(value)) {
      fail(record.line, "expected a number, found " + shown(record.fields[column]), column);
    }
    return value;
  }

  MapFeature station(const detail::CsvRecord& record) const {
    std::size_t fields = record.fields.size();
    while (fields > header_.size() && trim(record.fields[fields - 1]).empty()) --fields;
    if (fields != header_.size()) {
      fail(record.line, "expected " + std::to_string(header_.size()) +
                            " fields as in the header, found " + std::to_string(fields));
    }
    const double lon = number(record, lon_);
    const double lat = number(record, lat_);
    if (lat < -90.0 || lat > 90.0) {
      fail(record.line,
           "latitude " + std::string(trim(record.fields[lat_])) + " is outside -90..90", lat_);
    }
    if (lon < -180.0 || lon > 360.0) {
      fail(record.line,
           "longitude " + std::string(trim(record.fields[lon_])) + " is outside -180..360", lon_);
    }
    MapFeature feature;
    feature.kind = MapFeatureKind::Point;
    feature.parts = {{LonLat{detail::wrapLongitude(lon), lat}}};
    if (name_ >= 0) feature.label = std::string(trim(record.fields[name_]));
    return feature;
  }

  const std::string& path_;
  std::vector<std::string> header_;
  int name_ = -1, lon_ = -1, lat_ = -1;
};

}  // namespace

MapLayer readStationCsv(const std::string& path) {
  return StationParser(path).read();
}

}  // namespace sharksim
