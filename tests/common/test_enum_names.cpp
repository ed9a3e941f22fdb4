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

}  // namespace

namespace shapes {
enum class Shape { Circle, Square, Triangle, Unnamed };
constexpr auto enumNameTable(Shape) {
  return makeEnumNames<Shape>("shape", "?", {"circle", "square", "triangle"});
}
}  // namespace shapes

namespace {

TEST(EnumNames, TableMadeInValueOrderServesTheGenericFunctions) {
  using shapes::Shape;
  static_assert(HasEnumNames<Shape>::value && !HasEnumNames<Colour>::value);
  EXPECT_STREQ(toString(Shape::Square), "square");
  EXPECT_STREQ(toString(Shape::Unnamed), "?");  // the table's fallback
  EXPECT_EQ(fromString<Shape>("triangle"), Shape::Triangle);
  EXPECT_EQ(fromString<Shape>("Triangle"), std::nullopt);
  EXPECT_EQ(fromStringOrThrow<Shape>("circle"), Shape::Circle);
  EXPECT_EQ(enumNames<Shape>(), (std::vector<std::string>{"circle", "square", "triangle"}));
  EXPECT_EQ(enumNameList<Shape>(" | "), "circle | square | triangle");
  try {
    fromStringOrThrow<Shape>("hexagon");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown shape 'hexagon' (circle, square, triangle)");
  }
}

TEST(EnumNames, CommonEnumsRoundTrip) {
  std::set<std::string> seen;
  for (Status s : {Status::Ok, Status::InsufficientData, Status::Error}) {
    EXPECT_EQ(fromString<Status>(toString(s)), s);
    seen.insert(toString(s));
  }
  EXPECT_EQ(seen.size(), 3u);
  seen.clear();
  for (TerrainClass c : {TerrainClass::Floor, TerrainClass::Ramp, TerrainClass::Plateau,
                         TerrainClass::Canyon, TerrainClass::Obstacle}) {
    EXPECT_EQ(fromString<TerrainClass>(toString(c)), c);
    seen.insert(toString(c));
  }
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_STREQ(toString(Status::InsufficientData), "insufficient_data");  // the JSON spelling
  EXPECT_EQ(fromString<TerrainClass>("rubble"), std::nullopt);
}

}  // namespace
}  // namespace pcl_terrain
