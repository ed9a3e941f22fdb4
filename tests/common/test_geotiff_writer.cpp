// io::writeGeoTiff: bands read back through GDAL itself (the oracle) with their names, pixels,
// geotransform, CRS and nodata; bad arguments refused.
#include <pcl_terrain/common/geotiff_writer.h>

#include <gtest/gtest.h>

#ifdef PCL_TERRAIN_HAVE_GDAL
#include <gdal.h>
#endif

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

namespace {

using pcl_terrain::io::GeoTiffBand;

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "pcl_terrain_test_geotiff";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(GeoTiffWriter, RefusesBadArguments) {
  const double gt[6] = {0, 1, 0, 0, 0, -1};
  std::string error;
  EXPECT_FALSE(pcl_terrain::io::writeGeoTiff(tempPath("none.tif"), {}, 2, 2, gt, "", 0.0, error));
  EXPECT_FALSE(error.empty());
  const float v[4] = {1, 2, 3, 4};
  error.clear();
  EXPECT_FALSE(
      pcl_terrain::io::writeGeoTiff(tempPath("empty.tif"), {{"a", v}}, 0, 2, gt, "", 0.0, error));
  EXPECT_FALSE(error.empty());
  if (!pcl_terrain::io::geoTiffWriterAvailable()) {
    error.clear();
    EXPECT_FALSE(
        pcl_terrain::io::writeGeoTiff(tempPath("x.tif"), {{"a", v}}, 2, 2, gt, "", 0.0, error));
    EXPECT_NE(error.find("built without GDAL"), std::string::npos) << error;
  }
}

#ifdef PCL_TERRAIN_HAVE_GDAL
TEST(GeoTiffWriter, BandsReadBackWithNamesGeotransformAndNodata) {
  const int w = 5, h = 3;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> a(w * h), b(w * h);
  for (int i = 0; i < w * h; ++i) {
    a[i] = 0.5f * i;
    b[i] = -1.f * i;
  }
  a[7] = nan;
  const double gt[6] = {500000.0, 0.2, 0.0, 4100000.0, 0.0, -0.2};
  const std::string path = tempPath("two.tif");
  std::string error;
  ASSERT_TRUE(pcl_terrain::io::writeGeoTiff(path, {{"elevation", a.data()}, {"cost", b.data()}}, w,
                                            h, gt, "EPSG:32632", -9999.0, error))
      << error;
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  EXPECT_EQ(GDALGetRasterXSize(ds), w);
  EXPECT_EQ(GDALGetRasterYSize(ds), h);
  ASSERT_EQ(GDALGetRasterCount(ds), 2);
  double back[6];
  ASSERT_EQ(GDALGetGeoTransform(ds, back), CE_None);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(back[k], gt[k]) << k;
  EXPECT_NE(std::string(GDALGetProjectionRef(ds)).find("32632"), std::string::npos);
  const char* names[2] = {"elevation", "cost"};
  for (int k = 0; k < 2; ++k) {
    GDALRasterBandH band = GDALGetRasterBand(ds, k + 1);
    EXPECT_STREQ(GDALGetDescription(band), names[k]);
    int has = 0;
    EXPECT_DOUBLE_EQ(GDALGetRasterNoDataValue(band, &has), -9999.0);
    EXPECT_TRUE(has);
    std::vector<float> px(w * h);
    ASSERT_EQ(GDALRasterIO(band, GF_Read, 0, 0, w, h, px.data(), w, h, GDT_Float32, 0, 0), CE_None);
    const std::vector<float>& ref = k == 0 ? a : b;
    for (int i = 0; i < w * h; ++i)
      EXPECT_FLOAT_EQ(px[i], std::isnan(ref[i]) ? -9999.f : ref[i]) << "band " << k << " px " << i;
  }
  GDALClose(ds);
}
#endif

}  // namespace
