// parseFiniteNumber: the one reading of a number behind options, scene parameters and rule text.
#include <pcl_terrain/common/number_text.h>

#include <gtest/gtest.h>

using pcl_terrain::parseFiniteNumber;

TEST(NumberText, WholeTextThatIsOneFiniteNumber) {
  EXPECT_EQ(parseFiniteNumber("0.09"), 0.09);
  EXPECT_EQ(parseFiniteNumber("-2e-3"), -2e-3);
  EXPECT_EQ(parseFiniteNumber("40"), 40.0);
  EXPECT_EQ(parseFiniteNumber(" 4"), 4.0);  // std::stod skips leading white space, and so do we
}

TEST(NumberText, AnythingElseIsRefused) {
  for (const char* text : {"", " ", "abc", "1.5x", "1.5 ", "1,5", "nan", "inf", "-inf", "1e999"})
    EXPECT_FALSE(parseFiniteNumber(text).has_value()) << "'" << text << "'";
}
