// Reading DEMs: .npy grids with their resolution, GeoTIFF through GDAL, bad files refused.
#include "common/io_test_utils.h"

#include <pcl_terrain/sim/dem_io.h>

#include <gtest/gtest.h>

#ifdef PCL_TERRAIN_HAVE_GDAL
#include <cpl_error.h>
#include <gdal.h>
#endif

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using namespace pcl_terrain::sim;
namespace fs = std::filesystem;

fs::path tempPath(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("pcl_terrain_dem_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// A NumPy v1 file as NumPy writes it (tests/common's writer).
void writeNpy(const fs::path& path, const std::string& descr, const std::string& shape,
              const void* data, std::size_t bytes) {
  std::ofstream(path, std::ios::binary) << pcl_terrain_test::npyFile(
      descr, shape, std::string(static_cast<const char*>(data), bytes));
}

void writeGrid(const fs::path& path, int rows, int cols, const std::vector<float>& v) {
  writeNpy(path, "<f4", "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")", v.data(),
           v.size() * 4);
}

std::string loadError(const fs::path& path, double resolution = 0.1) {
  HeightField f;
  std::string error;
  EXPECT_FALSE(loadDem(path.string(), resolution, f, error)) << path;
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;  // names the file
  return error;
}

TEST(DemIo, NpyGridWithItsResolution) {
  // 3 rows (y) x 4 columns (x): height = column + 10 * row.
  std::vector<float> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) v.push_back(static_cast<float>(c + 10 * r));
  v[1] = std::numeric_limits<float>::quiet_NaN();  // nodata at row 0, column 1
  const fs::path p = tempPath("grid.npy");
  writeGrid(p, 3, 4, v);
  for (const double res : {0.05, 0.5}) {
    HeightField f;
    std::string error;
    ASSERT_TRUE(loadDem(p.string(), res, f, error)) << error;
    EXPECT_EQ(f.nx, 4);
    EXPECT_EQ(f.ny, 3);
    EXPECT_DOUBLE_EQ(f.resolution, res);
    EXPECT_FLOAT_EQ(f.at(3, 2), 23.f);
    EXPECT_TRUE(std::isnan(f.at(1, 0)));
    // The resolution scales the grid: x = 3 * res is the last column, and the slope follows.
    EXPECT_NEAR(f.heightAt(2.5 * res, 1.5 * res), 2.5 + 15.0, 1e-4);
    Eigen::Vector3f n;
    ASSERT_TRUE(f.normalAt(2.5 * res, 1.5 * res, n));
    EXPECT_NEAR(n.x() / n.z(), -1.0 / res, 1e-3 / res);
    EXPECT_FLOAT_EQ(f.z_max, 23.f);
  }
}

TEST(DemIo, BadNpyDemsAreRefusedWithTheReason) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const fs::path all_nan = tempPath("nan.npy");
  writeGrid(all_nan, 2, 2, {nan, nan, nan, nan});
  EXPECT_NE(loadError(all_nan).find("nodata everywhere"), std::string::npos);
  const fs::path inf = tempPath("inf.npy");
  writeGrid(inf, 2, 2, {0.f, std::numeric_limits<float>::infinity(), 0.f, 0.f});
  EXPECT_NE(loadError(inf).find("infinite height at row 0, column 1"), std::string::npos);
  const fs::path ok = tempPath("ok.npy");
  writeGrid(ok, 2, 2, {0.f, 0.f, 0.f, 0.f});
  for (const double res : {0.0, -0.1, 101.0})
    EXPECT_NE(loadError(ok, res).find("resolution"), std::string::npos) << res;
  // A header promising 20001 x 2 cells is refused before anything that size is allocated.
  const fs::path huge = tempPath("huge.npy");
  writeNpy(huge, "<f4", "(20001, 2)", "", 0);
  EXPECT_NE(loadError(huge).find("exceeds the limit of 20000"), std::string::npos);
  const fs::path flat = tempPath("flat.npy");
  const float row[3] = {0.f, 1.f, 2.f};
  writeNpy(flat, "<f4", "(3,)", row, sizeof row);
  EXPECT_NE(loadError(flat).find("2-D"), std::string::npos);
  const fs::path ints = tempPath("ints.npy");
  writeNpy(ints, "<i4", "(1, 3)", row, sizeof row);
  EXPECT_NE(loadError(ints).find("dtype"), std::string::npos);
  const fs::path short_file = tempPath("short.npy");
  writeNpy(short_file, "<f8", "(4, 4)", row, sizeof row);
  EXPECT_NE(loadError(short_file).find("truncated"), std::string::npos);
  const fs::path other = tempPath("dem.xyz");
  std::ofstream(other) << "1 2 3\n";
  EXPECT_NE(loadError(other).find("unknown DEM format"), std::string::npos);
  EXPECT_NE(loadError(tempPath("missing.tif")).find("file not found"), std::string::npos);
}

#ifndef PCL_TERRAIN_HAVE_GDAL
TEST(DemIo, GeoTiffWithoutGdalSaysSo) {
  EXPECT_FALSE(demGeoTiffSupported());
  const fs::path p = tempPath("dem.tif");
  std::ofstream(p) << "II*";
  EXPECT_NE(loadError(p).find("built without GDAL"), std::string::npos);
}
#else
// A float32 GeoTIFF of rows x cols with the geotransform and (if set) the nodata value.
void writeTiff(const fs::path& path, int cols, int rows, const double gt[6],
               const std::vector<float>& v, const double* nodata) {
  GDALAllRegister();
  GDALDriverH drv = GDALGetDriverByName("GTiff");
  ASSERT_NE(drv, nullptr);
  GDALDatasetH ds = GDALCreate(drv, path.c_str(), cols, rows, 1, GDT_Float32, nullptr);
  ASSERT_NE(ds, nullptr);
  GDALSetGeoTransform(ds, const_cast<double*>(gt));
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  if (nodata) GDALSetRasterNoDataValue(band, *nodata);
  ASSERT_EQ(GDALRasterIO(band, GF_Write, 0, 0, cols, rows, const_cast<float*>(v.data()), cols, rows,
                         GDT_Float32, 0, 0),
            CE_None);
  GDALClose(ds);
}

TEST(DemIo, GeoTiffGeotransformAndNodataAreHonoured) {
  EXPECT_TRUE(demGeoTiffSupported());
  // 4 columns x 3 rows, north up: pixel (col, row) centred at (100.25 + 0.5 col, 200.75 - 0.5 row)
  // ... with the tie point (100, 201) and 0.5 m pixels.
  const double gt[6] = {100.0, 0.5, 0.0, 201.0, 0.0, -0.5};
  std::vector<float> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) v.push_back(static_cast<float>(c + 10 * r));
  v[2 * 4 + 3] = -9999.f;  // bottom-right pixel: nodata
  const double nodata = -9999.0;
  const fs::path p = tempPath("dem.tif");
  writeTiff(p, 4, 3, gt, v, &nodata);
  HeightField f;
  std::string error;
  ASSERT_TRUE(loadDem(p.string(), 0.0, f, error)) << error;
  EXPECT_EQ(f.nx, 4);
  EXPECT_EQ(f.ny, 3);
  EXPECT_DOUBLE_EQ(f.resolution, 0.5);
  // Node (0, 0) is the south-west pixel centre: column 0 of the last row.
  EXPECT_DOUBLE_EQ(f.origin.x(), 100.25);
  EXPECT_DOUBLE_EQ(f.origin.y(), 201.0 - 2.5 * 0.5);
  EXPECT_FLOAT_EQ(f.at(0, 0), 20.f);  // row 2 (south), column 0
  EXPECT_FLOAT_EQ(f.at(0, 2), 0.f);   // row 0 (north)
  EXPECT_FLOAT_EQ(f.at(2, 1), 12.f);
  EXPECT_TRUE(std::isnan(f.at(3, 0)));                              // the nodata pixel, south-east
  EXPECT_FLOAT_EQ(f.z_min, 0.f);                                    // -9999 is not a height
  EXPECT_NEAR(f.heightAt(100.25 + 0.5, 200.75 - 0.5), 11.f, 1e-5);  // pixel (1, 1) centre
}

// The heights are assembled row by row in file order and flipped afterwards (session 14): the
// other two orientations, south up and pixels that run east to west.
TEST(DemIo, GeoTiffSouthUpAndWestwardPixels) {
  // 4 columns x 3 rows: pixel (col, row) centred at (101.75 - 0.5 col, 199.75 + 0.5 row).
  const double gt[6] = {102.0, -0.5, 0.0, 199.5, 0.0, 0.5};
  std::vector<float> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) v.push_back(static_cast<float>(c + 10 * r));
  const fs::path p = tempPath("south_up.tif");
  writeTiff(p, 4, 3, gt, v, nullptr);
  HeightField f;
  std::string error;
  ASSERT_TRUE(loadDem(p.string(), 0.0, f, error)) << error;
  ASSERT_EQ(f.nx, 4);
  ASSERT_EQ(f.ny, 3);
  EXPECT_DOUBLE_EQ(f.origin.x(), 100.25);  // node (0, 0): the westmost column (3), row 0 (south)
  EXPECT_DOUBLE_EQ(f.origin.y(), 199.75);
  EXPECT_FLOAT_EQ(f.at(0, 0), 3.f);
  EXPECT_FLOAT_EQ(f.at(3, 0), 0.f);
  EXPECT_FLOAT_EQ(f.at(0, 2), 23.f);
  EXPECT_FLOAT_EQ(f.at(1, 1), 12.f);
  EXPECT_NEAR(f.heightAt(101.75 - 0.5, 199.75 + 0.5), 11.f, 1e-5);  // pixel (1, 1) centre
}

TEST(DemIo, BadGeoTiffsAreRefusedWithTheReason) {
  const double rotated[6] = {0.0, 0.5, 0.1, 10.0, 0.1, -0.5};
  const std::vector<float> v(16, 1.f);
  const fs::path rot = tempPath("rotated.tif");
  writeTiff(rot, 4, 4, rotated, v, nullptr);
  EXPECT_NE(loadError(rot).find("rotated"), std::string::npos);
  const double north_up[6] = {0.0, 0.5, 0.0, 10.0, 0.0, -0.5};
  const double skew[6] = {0.0, 0.5, 0.0, 10.0, 0.0, -0.25};
  const fs::path rect = tempPath("rect.tif");
  writeTiff(rect, 4, 4, skew, v, nullptr);
  EXPECT_NE(loadError(rect).find("not square"), std::string::npos);
  std::vector<float> with_nan = v;
  with_nan[5] = std::numeric_limits<float>::quiet_NaN();
  const double nodata = -9999.0;
  const fs::path nanfile = tempPath("nan.tif");
  writeTiff(nanfile, 4, 4, north_up, with_nan, &nodata);
  EXPECT_NE(loadError(nanfile).find("NaN height at row 1, column 1"), std::string::npos);
  const fs::path empty = tempPath("empty.tif");
  writeTiff(empty, 4, 4, north_up, std::vector<float>(16, -9999.f), &nodata);
  EXPECT_NE(loadError(empty).find("nodata everywhere"), std::string::npos);
  // Absurd sizes are refused from the header, before the heights are read.
  const fs::path wide = tempPath("wide.tif");
  writeTiff(wide, 20001, 2, north_up, std::vector<float>(20001 * 2, 0.f), nullptr);
  EXPECT_NE(loadError(wide).find("outside 2 .. 20000"), std::string::npos);
  // A header that lies: the strips it promises are cut off.
  const fs::path big = tempPath("big.tif");
  writeTiff(big, 64, 64, north_up, std::vector<float>(64 * 64, 2.f), nullptr);
  const fs::path cut = tempPath("cut.tif");
  fs::copy_file(big, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(big) / 2);
  const std::string e = loadError(cut);
  EXPECT_NE(e.find("GDAL"), std::string::npos) << e;
  const fs::path junk = tempPath("junk.tif");
  std::ofstream(junk) << "II*\x00 this is not a tiff";
  EXPECT_NE(loadError(junk).find("not a readable GeoTIFF"), std::string::npos);
}
#endif

}  // namespace
