// Output names of a batch run: every individual of every input gets its own files, whatever the
// inputs and ids are called (core/batch/BatchJob.h).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/batch/BatchJob.h"

namespace sharksim {
namespace {

TEST(BatchNames, InputsOfOneNameAreNumberedAndOddCharactersBecomeOneUnderscore) {
  const std::vector<std::string> bases = outputBases(
      {"a/track.csv", "b/track.CSV", "c/my tag (2019)!.csv", "d/__.csv", "e/track_2.csv"});
  const std::vector<std::string> expected{"track", "track_2", "my_tag_2019", "track_3",
                                          "track_2_2"};
  EXPECT_EQ(bases, expected);
  for (const auto& base : bases) EXPECT_EQ(base.find("__"), std::string::npos) << base;
}

TEST(BatchNames, IdsThatComeOutAlikeGetNumbersAndNoNameIsTwice) {
  TrackFile file;
  for (const char* id : {"a/b", "a_b", "a b_2", "EB2011_3000", "a_b_2"}) {
    Track track;
    track.individual = id;
    file.individuals.push_back(std::move(track));
  }
  const std::vector<std::string> names = individualOutputNames("seals", file);
  const std::vector<std::string> expected{"seals__a_b", "seals__a_b_2", "seals__a_b_2_2",
                                          "seals__EB2011_3000", "seals__a_b_2_3"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  TrackFile one;
  one.individuals.emplace_back();
  EXPECT_EQ(individualOutputNames("shark", one), std::vector<std::string>{"shark"});
}

}  // namespace
}  // namespace sharksim
