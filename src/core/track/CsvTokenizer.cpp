#include "core/track/CsvTokenizer.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sharksim::detail {

CsvTokenizer::CsvTokenizer(char* data, std::size_t size, char separator, std::size_t start_offset,
                           std::int64_t start_line)
    : data_(data), size_(size), pos_(start_offset), separator_(separator), line_(start_line) {}

CsvTokenizer::Status CsvTokenizer::next(CsvRecord& record) {
  record.fields.clear();
  // Skip blank lines (only spaces, tabs or CR).
  for (;;) {
    if (pos_ >= size_) return Status::End;
    std::size_t p = pos_;
    while (p < size_ && (data_[p] == ' ' || data_[p] == '\t' || data_[p] == '\r')) ++p;
    if (p < size_ && data_[p] == '\n') {
      pos_ = p + 1;
      ++line_;
      continue;
    }
    if (p >= size_) {
      pos_ = size_;
      return Status::End;
    }
    break;
  }
  record.line = line_;
  const std::size_t record_start = pos_;
  for (;;) {
    // One field.
    if (pos_ < size_ && data_[pos_] == '"') {
      const std::int64_t quote_line = line_;
      std::size_t read = pos_ + 1;
      std::size_t write = read;
      const std::size_t field_start = read;
      bool closed = false;
      while (read < size_) {
        const char c = data_[read];
        if (c == '"') {
          if (read + 1 < size_ && data_[read + 1] == '"') {
            data_[write++] = '"';
            read += 2;
            continue;
          }
          closed = true;
          ++read;
          break;
        }
        if (c == '\n') ++line_;
        data_[write++] = c;
        ++read;
      }
      if (!closed) {
        record.line = quote_line;
        return Status::UnterminatedQuote;
      }
      record.fields.emplace_back(data_ + field_start, write - field_start);
      // Tolerate spaces (and a CR) between the closing quote and the separator.
      while (read < size_ && (data_[read] == ' ' || data_[read] == '\r')) ++read;
      pos_ = read;
    } else {
      const std::size_t field_start = pos_;
      // Fields are a few bytes long: a plain loop beats two memchr calls per field.
      std::size_t end = pos_;
      while (end < size_ && data_[end] != separator_ && data_[end] != '\n') ++end;
      std::size_t field_end = end;
      if (field_end > field_start && data_[field_end - 1] == '\r') --field_end;
      record.fields.emplace_back(data_ + field_start, field_end - field_start);
      pos_ = end;
    }
    if (pos_ >= size_) break;
    if (data_[pos_] == separator_) {
      ++pos_;
      if (pos_ >= size_) {
        record.fields.emplace_back();  // trailing separator at end of text
        break;
      }
      continue;
    }
    if (data_[pos_] == '\n') {
      ++pos_;
      ++line_;
      break;
    }
    // Text after a closing quote that is neither separator nor end of line: keep it in the field
    // so the value check reports it, and go on to the next separator.
    const std::size_t junk_start = pos_;
    while (pos_ < size_ && data_[pos_] != separator_ && data_[pos_] != '\n') ++pos_;
    record.fields.back() = std::string_view(data_ + junk_start - 1, pos_ - junk_start + 1);
  }
  record.bytes = pos_ - record_start;
  return Status::Ok;
}

std::size_t countNewlines(const char* begin, const char* end) {
  std::size_t count = 0;
#if defined(__SSE2__)
  const __m128i newline = _mm_set1_epi8('\n');
  while (end - begin >= 16) {
    // Each byte lane counts its matches (cmpeq gives -1) for up to 255 blocks before it could
    // wrap; then the lanes are summed in two 64-bit halves.
    __m128i lanes = _mm_setzero_si128();
    const std::size_t blocks =
        std::min<std::size_t>(static_cast<std::size_t>(end - begin) / 16, 255);
    for (std::size_t b = 0; b < blocks; ++b, begin += 16) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(begin));
      lanes = _mm_sub_epi8(lanes, _mm_cmpeq_epi8(bytes, newline));
    }
    const __m128i sums = _mm_sad_epu8(lanes, _mm_setzero_si128());
    count += static_cast<std::size_t>(_mm_cvtsi128_si32(sums)) +
             static_cast<std::size_t>(_mm_extract_epi16(sums, 4));
  }
#endif
  return count + static_cast<std::size_t>(std::count(begin, end, '\n'));
}

char detectSeparator(std::string_view header_line) {
  std::size_t commas = 0, semicolons = 0, tabs = 0;
  bool in_quotes = false;
  for (char c : header_line) {
    if (c == '"') in_quotes = !in_quotes;
    if (in_quotes) continue;
    if (c == ',') ++commas;
    if (c == ';') ++semicolons;
    if (c == '\t') ++tabs;
  }
  if (tabs > commas && tabs >= semicolons) return '\t';
  if (semicolons > commas) return ';';
  return ',';
}

}  // namespace sharksim::detail
