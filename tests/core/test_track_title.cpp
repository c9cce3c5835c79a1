// What a shown individual is called on screen and in exported pictures, videos and plots.
#include <gtest/gtest.h>

#include "core/sim/TrackLoader.h"

namespace sharksim {
namespace {

TEST(TrackTitle, TheFileNameAndTheAnimalWheneverTheFileNamesIt) {
  EXPECT_EQ(trackTitle("data/bearded_seal_argos_alaska.csv", "EB2011_3000"),
            "bearded_seal_argos_alaska.csv - EB2011_3000");
  EXPECT_EQ(trackTitle("/tmp/one_animal.csv", "shark-7"), "one_animal.csv - shark-7");
  EXPECT_EQ(trackTitle("sample_leopard_shark_auv.csv", ""), "sample_leopard_shark_auv.csv");
  EXPECT_EQ(trackTitle("a/b/c.mat", ""), "c.mat");
}

}  // namespace
}  // namespace sharksim
