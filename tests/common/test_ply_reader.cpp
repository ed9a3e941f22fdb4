// Our own PLY reader (issue 30): any property order and scalar type, colours before and after the
// coordinates, other elements skipped by their declared sizes, obj_info ignored, and every lie in a
// header or body refused with the reason. Each test asserts the loaded coordinates.
#include "io_test_utils.h"

#include <algorithm>
#include <cstring>

namespace pcl_terrain_test {
namespace {

using ::testing::HasSubstr;

/// Binary PLY body bytes in either byte order.
class Body {
 public:
  explicit Body(bool big_endian = false) : big_(big_endian) {}
  template <typename T>
  Body& put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_) std::reverse(b, b + sizeof(T));
    bytes_.append(b, sizeof(T));
    return *this;
  }
  const std::string& str() const { return bytes_; }

 private:
  bool big_;
  std::string bytes_;
};

const std::string kLe = "ply\nformat binary_little_endian 1.0\n";
const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

class PlyReader : public CloudLoadTest {};

TEST_F(PlyReader, ColourPropertiesAfterXyzAreSkipped) {
  // PCL's PLYReader asserted on exactly this header (ply_io.cpp:401): an abort in every tool.
  Body b;
  for (int i = 0; i < 3; ++i)
    b.put<float>(1.5f * i)
        .put<float>(-2.0f * i)
        .put<float>(0.25f)
        .put<std::uint8_t>(200)
        .put<std::uint8_t>(100)
        .put<std::uint8_t>(50);
  const Cloud c = success(write("bgr.ply", kLe + "element vertex 3\n" + kXyz +
                                               "property uchar blue\nproperty uchar green\n"
                                               "property uchar red\nend_header\n" +
                                               b.str()));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_FLOAT_EQ(c[2].x, 3.0f);
  EXPECT_FLOAT_EQ(c[2].y, -4.0f);
  EXPECT_FLOAT_EQ(c[1].z, 0.25f);
}

TEST_F(PlyReader, BlueWithoutRedDoesNotOverwriteX) {
  // PCL wrote "blue" into x when there was no "red": every x became 255, exit 0.
  Body b;
  for (int i = 0; i < 4; ++i)
    b.put<std::uint8_t>(255).put<float>(0.5f * i).put<float>(1.0f).put<float>(-0.75f);
  const Cloud c = success(write("blue.ply", kLe + "element vertex 4\nproperty uchar blue\n" + kXyz +
                                                "end_header\n" + b.str()));
  ASSERT_EQ(c.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_FLOAT_EQ(c[i].x, 0.5f * i);
    EXPECT_FLOAT_EQ(c[i].y, 1.0f);
    EXPECT_FLOAT_EQ(c[i].z, -0.75f);
  }
}

TEST_F(PlyReader, CameraElementBeforeVerticesIsSkipped) {
  // PCL let a camera element before the vertices shrink the cloud to one point.
  Body b;
  b.put<float>(9.f).put<float>(9.f).put<float>(9.f);  // the camera's view_px..pz
  for (int i = 0; i < 5; ++i) b.put<float>(i).put<float>(2.f * i).put<float>(3.f * i);
  const Cloud c =
      success(write("camera.ply", kLe +
                                      "element camera 1\nproperty float view_px\nproperty float "
                                      "view_py\nproperty float view_pz\nelement vertex 5\n" +
                                      kXyz + "end_header\n" + b.str()));
  ASSERT_EQ(c.size(), 5u);
  EXPECT_FLOAT_EQ(c[0].x, 0.f);
  EXPECT_FLOAT_EQ(c[4].y, 8.f);
  EXPECT_FLOAT_EQ(c[4].z, 12.f);
}

TEST_F(PlyReader, ObjInfoDoesNotOrganiseTheCloud) {
  // PCL took obj_info num_cols/num_rows as the cloud's size: 10^8 points from 178 bytes.
  Body b;
  for (int i = 0; i < 2; ++i) b.put<float>(1.f + i).put<float>(2.f).put<float>(3.f);
  const Cloud c = success(write("objinfo.ply", kLe +
                                                   "obj_info num_cols 10000\nobj_info num_rows "
                                                   "10000\ncomment a comment\nelement vertex 2\n" +
                                                   kXyz + "end_header\n" + b.str()));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 1u);
  EXPECT_FLOAT_EQ(c[1].x, 2.f);
}

TEST_F(PlyReader, BigEndianMixedTypesAnyOrderAndListsInAndAroundVertices) {
  Body b(true);
  // element face 1 before the vertices: a list of 3 ints
  b.put<std::uint8_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
  for (int i = 0; i < 3; ++i) {
    b.put<double>(0.125 * i);           // z
    b.put<std::uint16_t>(2);            // list length
    b.put<float>(7.f).put<float>(8.f);  // list items
    b.put<std::int16_t>(-1000 * i);     // y
    b.put<std::int8_t>(-3);             // x
  }
  b.put<std::uint8_t>(0);  // a face after the vertices: not read, not needed
  const Cloud c = success(
      write("be.ply",
            "ply\nformat binary_big_endian 1.0\nelement face 1\nproperty list uchar int "
            "vertex_indices\nelement vertex 3\nproperty float64 z\nproperty list ushort float "
            "extra\nproperty int16 y\nproperty char x\nelement face 1\nproperty list uchar "
            "int vertex_indices\nend_header\n" +
                b.str()));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_FLOAT_EQ(c[2].x, -3.f);
  EXPECT_FLOAT_EQ(c[2].y, -2000.f);
  EXPECT_FLOAT_EQ(c[2].z, 0.25f);
}

TEST_F(PlyReader, AsciiSkipsOtherElementsAndNamesTheLine) {
  const std::string header =
      "ply\nformat ascii 1.0\ncomment x\nelement camera 1\nproperty float k\nelement vertex "
      "2\nproperty uchar blue\nproperty double y\nproperty double x\nproperty int z\nproperty "
      "list uchar int f\nend_header\n";
  const Cloud c = success(write("a.ply", header + "0.5\n255 1.25 -2 7 2 1 2\n\n0 3 4 -5 0\n"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(c[0].x, -2.f);
  EXPECT_FLOAT_EQ(c[0].y, 1.25f);
  EXPECT_FLOAT_EQ(c[0].z, 7.f);
  EXPECT_FLOAT_EQ(c[1].x, 4.f);
  EXPECT_FLOAT_EQ(c[1].z, -5.f);
  // 12 header lines, the camera on line 13, the vertices on 14 and 15.
  EXPECT_THAT(failure(write("w.ply", header + "0.5\n255 1.25 -2 7 0\n0 3 four -5 0\n")),
              HasSubstr("line 15: 'four' (property 'x') is not a number"));
  EXPECT_THAT(failure(write("e.ply", header + "0.5\n255 1.25 -2 7 0 9\n0 3 4 -5 0\n")),
              HasSubstr("line 14: more values than element vertex declares"));
  EXPECT_THAT(failure(write("s.ply", header + "0.5\n255 1.25 -2\n0 3 4 -5 0\n")),
              HasSubstr("line 14: ends after 3 values (property 'z' missing)"));
  EXPECT_THAT(failure(write("r.ply", header + "0.5\n256 1.25 -2 7 0\n0 3 4 -5 0\n")),
              HasSubstr("'256' (property 'blue') is not a whole number in range"));
}

TEST_F(PlyReader, LiesInHeaderAndBodyAreRefused) {
  EXPECT_THAT(
      failure(write("twice.ply", kLe + "element vertex 1\n" + kXyz +
                                     "property float x\nend_header\n" + std::string(16, '\0'))),
      HasSubstr("property 'x' appears twice in element vertex"));
  EXPECT_THAT(failure(write("list_x.ply", kLe +
                                              "element vertex 1\nproperty list uchar float "
                                              "x\nproperty float y\nproperty float z\n"
                                              "end_header\n" +
                                              std::string(16, '\0'))),
              HasSubstr("vertex property x is a list"));
  EXPECT_THAT(failure(write("float_len.ply", kLe +
                                                 "element face 1\nproperty list float int "
                                                 "f\nelement vertex 0\n" +
                                                 kXyz + "end_header\n")),
              HasSubstr("list lengths of an integer type"));
  // A face list before the vertices that claims more items than the file holds.
  Body b;
  b.put<std::uint8_t>(200).put<std::int32_t>(1);
  EXPECT_THAT(
      failure(write("face.ply", kLe +
                                    "element face 1\nproperty list uchar int f\nelement "
                                    "vertex 1\n" +
                                    kXyz + "end_header\n" + b.str() + std::string(12, '\0'))),
      HasSubstr("truncated"));
  // A camera element whose declared size exceeds the file.
  EXPECT_THAT(failure(write("cam.ply", kLe +
                                           "element camera 1000\nproperty double k\nelement "
                                           "vertex 1\n" +
                                           kXyz + "end_header\n" + std::string(12, '\0'))),
              HasSubstr("truncated"));
  EXPECT_THAT(failure(write("two_vertex.ply",
                            kLe + "element vertex 0\n" + kXyz + "element vertex 0\nend_header\n")),
              HasSubstr("a second vertex element"));
  EXPECT_THAT(
      failure(write("type.ply", kLe + "element vertex 1\nproperty float128 x\nend_header\n")),
      HasSubstr("property type 'float128'"));
}

}  // namespace
}  // namespace pcl_terrain_test
