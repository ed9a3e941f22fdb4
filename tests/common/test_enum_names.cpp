// enum_names.h: the one table per enum behind toString / fromString and the names in messages.
#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/common/status.h>
#include <pcl_terrain/common/terrain_class.h>

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl_terrain {
namespace {

enum class Colour { Red, Green, Blue, Unnamed };
constexpr EnumName<Colour> kColours[] = {
    {Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}};

TEST(EnumNames, NameValueAndListComeFromTheTable) {
  EXPECT_STREQ(enumName(kColours, Colour::Green, "?"), "green");
  EXPECT_STREQ(enumName(kColours, Colour::Unnamed, "?"), "?");
  EXPECT_EQ(enumFromName(kColours, "blue"), Colour::Blue);
  EXPECT_EQ(enumFromName(kColours, "Blue"), std::nullopt);  // names are exact
  EXPECT_EQ(enumFromName(kColours, ""), std::nullopt);
  EXPECT_EQ(enumNameList(kColours), "red, green, blue");
  EXPECT_EQ(enumNameList(kColours, " | "), "red | green | blue");
  EXPECT_EQ(enumNames(kColours), (std::vector<std::string>{"red", "green", "blue"}));
  static_assert(enumName(kColours, Colour::Red, "?")[0] == 'r', "usable in constant expressions");
}

TEST(EnumNames, UnknownNameThrowsNamingWhatAndTheChoices) {
  EXPECT_EQ(enumFromNameOrThrow(kColours, "red", "colour"), Colour::Red);
  try {
    enumFromNameOrThrow(kColours, "mauve", "colour");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'mauve' (red, green, blue)");
  }
}

TEST(EnumNames, CommonEnumsRoundTrip) {
  std::set<std::string> seen;
  for (Status s : {Status::Ok, Status::InsufficientData, Status::Error}) {
    EXPECT_EQ(statusFromString(toString(s)), s);
    seen.insert(toString(s));
  }
  EXPECT_EQ(seen.size(), 3u);
  seen.clear();
  for (TerrainClass c : {TerrainClass::Floor, TerrainClass::Ramp, TerrainClass::Plateau,
                         TerrainClass::Canyon, TerrainClass::Obstacle}) {
    EXPECT_EQ(terrainClassFromString(toString(c)), c);
    seen.insert(toString(c));
  }
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_STREQ(toString(Status::InsufficientData), "insufficient_data");  // the JSON spelling
  EXPECT_EQ(terrainClassFromString("rubble"), std::nullopt);
}

}  // namespace
}  // namespace pcl_terrain
