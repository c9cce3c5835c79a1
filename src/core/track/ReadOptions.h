// What a user can tell a reader about a file.
#pragma once

namespace sharksim {

enum class UpAxis { Auto, Z, Y };

struct ReadOptions {
  // Skip rows that do not parse (each one reported in TrackFile::skipped_rows) instead of failing.
  bool skip_bad_rows = false;
  // Which local column is vertical. Auto: z, unless the file's comment lines say "y is up"
  // (the thesis's Table A.1 uses a y-up frame, as Unity does).
  UpAxis up_axis = UpAxis::Auto;
};

}  // namespace sharksim
