// Configuration numbers checked before conversion (issue 30): no float-cast overflow, 2.9 and
// 4294967298 are not 2, 1e999 says where it is, and OS reasons are not "no such file".
#include "io_test_utils.h"

#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/json_number.h>

#include <filesystem>

namespace pcl_terrain_test {
namespace {

using nlohmann::json;
using pcl_terrain::io::jsonNumber;
using pcl_terrain::io::JsonNumberError;
using ::testing::HasSubstr;

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const JsonNumberError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(JsonNumber, WholeNumbersInRangeOfTheirTypeOnly) {
  EXPECT_EQ(jsonNumber<int>(json(2), "version"), 2);
  EXPECT_EQ(jsonNumber<int>(json(2.0), "version"), 2);
  EXPECT_EQ(refusal([] { jsonNumber<int>(json(2.9), "version"); }),
            "'version' must be a whole number from -2147483648 to 2147483647 (is 2.9)");
  EXPECT_THAT(refusal([] { jsonNumber<int>(json(4294967298ull), "version"); }),
              HasSubstr("(is 4294967298)"));
  EXPECT_THAT(refusal([] { jsonNumber<int>(json(1e300), "max_side"); }),
              HasSubstr("'max_side' must be a whole number"));
  EXPECT_THAT(refusal([] { jsonNumber<unsigned>(json(-1), "seed"); }),
              HasSubstr("from 0 to 4294967295"));
  EXPECT_EQ(jsonNumber<std::uint64_t>(json(18446744073709551615ull), "n"), 18446744073709551615ull);
  EXPECT_THAT(refusal([] { jsonNumber<std::uint64_t>(json(1.8446744073709552e19), "n"); }),
              HasSubstr("whole number"));
  EXPECT_THAT(refusal([] { jsonNumber<int>(json("2"), "version"); }), HasSubstr("a number"));
}

TEST(JsonNumber, FloatsAreFiniteAndInRange) {
  EXPECT_DOUBLE_EQ(jsonNumber<double>(json(1e300), "height"), 1e300);
  // A finite 1e300 is out of range for a float field: said so, not "infinite".
  EXPECT_THAT(refusal([] { jsonNumber<float>(json(1e300), "sigma"); }),
              HasSubstr("'sigma' must be a finite number in range"));
  EXPECT_FLOAT_EQ(jsonNumber<float>(json(0.5), "sigma"), 0.5f);
}

TEST(JsonNumber, OverflowingLiteralNamesLineAndColumn) {
  try {
    pcl_terrain::io::parseJson("{\n  \"a\": 1,\n  \"b\": 1e999\n}\n");
    FAIL() << "accepted";
  } catch (const pcl_terrain::io::JsonInputError& e) {
    EXPECT_STREQ(e.what(), "line 3, column 8: number '1e999' is out of range (beyond +-1.8e308)");
  }
}

class OsReasons : public CloudLoadTest {};

TEST_F(OsReasons, NameTooLongAndSymlinkLoopSayWhatTheOsSays) {
  EXPECT_EQ(failure(path(std::string(300, 'a') + ".pcd")), "File name too long");
  std::filesystem::create_symlink(path("b.pcd"), path("a.pcd"));
  std::filesystem::create_symlink(path("a.pcd"), path("b.pcd"));
  EXPECT_EQ(failure(path("a.pcd")), "Too many levels of symbolic links");
  EXPECT_EQ(failure(path("missing.pcd")), "file not found");
}

}  // namespace
}  // namespace pcl_terrain_test
