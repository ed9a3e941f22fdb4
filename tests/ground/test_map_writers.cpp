// The map's files read back the way their consumers read them: map_server's PGM + YAML (trinary,
// p = (255 - pixel) / 255 against the thresholds), a PCD of cells through PCL, the GeoTIFF
// through GDAL (names, geotransform, nodata, pixels).
#include "ground_scenes.h"
#include "map_drive.h"

#include <pcl_terrain/ground/map_writers.h>

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#ifdef PCL_TERRAIN_HAVE_GDAL
#include <gdal.h>
#endif

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace pcl_terrain::test {
namespace {

std::string outDir() {
  const auto dir = std::filesystem::temp_directory_path() / "pcl_terrain_test_map_writers";
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A parked-cars scene from the origin: free road, occupied cars, unknown shadows.
const TraversabilityMap& carsMap() {
  static const TraversabilityMap map = [] {
    TraversabilityMapSettings s;
    s.min_x = -20.0;
    s.max_x = 30.0;  // not square, not centred: the origin and orientation must be right
    s.min_y = -15.0;
    s.max_y = 15.0;
    TraversabilityMap m(s);
    const DriveScan scan =
        renderAt(makeGroundScene(GroundScene::Cars, 27), lidar64(), sim::RobotPose{}, 1.73, 27);
    m.integrate(scan.cloud, scan.labels, scan.map_from_sensor, 0.0);
    return m;
  }();
  return map;
}

// map_server's YAML keys as text (a flat key: value file, which is all map.yaml is).
std::map<std::string, std::string> readYaml(const std::string& path) {
  std::map<std::string, std::string> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    out[line.substr(0, colon)] = value;
  }
  return out;
}

TEST(MapWriters, MapServerPairParsesAndMatchesTheCost) {
  const TraversabilityMap& map = carsMap();
  const std::string pgm = outDir() + "/map.pgm", yaml = outDir() + "/map.yaml";
  std::string error;
  ASSERT_TRUE(writeMapServer(map, pgm, yaml, OccupancyExport(), error)) << error;
  const auto y = readYaml(yaml);
  EXPECT_EQ(y.at("image"), "map.pgm");
  EXPECT_EQ(y.at("mode"), "trinary");
  EXPECT_DOUBLE_EQ(std::stod(y.at("resolution")), 0.2);
  EXPECT_EQ(y.at("origin"), "[-20, -15, 0.0]");
  EXPECT_EQ(y.at("negate"), "0");
  const double occ = std::stod(y.at("occupied_thresh")), fre = std::stod(y.at("free_thresh"));
  EXPECT_DOUBLE_EQ(occ, 0.65);
  EXPECT_DOUBLE_EQ(fre, 0.196);
  std::ifstream in(pgm, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  in >> magic;
  in >> std::ws;
  while (in.peek() == '#') in.ignore(1 << 20, '\n');
  in >> w >> h >> maxval;
  in.get();
  ASSERT_EQ(magic, "P5");
  ASSERT_EQ(w, map.cols());
  ASSERT_EQ(h, map.rows());
  ASSERT_EQ(maxval, 255);
  std::string px(static_cast<std::size_t>(w) * h, '\0');
  in.read(px.data(), static_cast<std::streamsize>(px.size()));
  ASSERT_EQ(in.gcount(), static_cast<std::streamsize>(px.size()));
  std::size_t counts[3] = {0, 0, 0};  // free, occupied, unknown
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      // map_server: image row 0 is the top; the origin is the lower-left pixel.
      const double p = (255.0 - static_cast<unsigned char>(px[r * w + c])) / 255.0;
      const int state = p > occ ? 1 : p < fre ? 0 : 2;
      const float cost = map.layer(MapLayer::Cost)[map.storageIndex(c, h - 1 - r)];
      const int expected = std::isnan(cost) ? 2 : cost >= 0.65f ? 1 : 0;
      ASSERT_EQ(state, expected) << "pixel " << c << ", " << r << " cost " << cost;
      ++counts[state];
    }
  EXPECT_GT(counts[0], 5000u);
  EXPECT_GT(counts[1], 200u);  // the cars
  EXPECT_GT(counts[2], 1000u);
}

TEST(MapWriters, CellsPcdHoldsEveryLayer) {
  const TraversabilityMap& map = carsMap();
  const std::string path = outDir() + "/map_cells.pcd";
  std::string error;
  ASSERT_TRUE(writeMapCellsPcd(map, path, error)) << error;
  pcl::PCLPointCloud2 cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  ASSERT_EQ(cloud.fields.size(), 3 + kMapLayerCount);
  EXPECT_EQ(cloud.fields[3].name, "elevation");
  EXPECT_EQ(cloud.fields.back().name, "driven");
  EXPECT_GE(cloud.width, map.knownCells());
}

#ifdef PCL_TERRAIN_HAVE_GDAL
TEST(MapWriters, GeoTiffBandsReadBackThroughGdal) {
  const TraversabilityMap& map = carsMap();
  const std::string path = outDir() + "/map.tif";
  std::string error;
  ASSERT_TRUE(writeMapGeoTiff(map, path, "", error)) << error;
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  ASSERT_EQ(GDALGetRasterCount(ds), static_cast<int>(kMapLayerCount));
  double gt[6];
  ASSERT_EQ(GDALGetGeoTransform(ds, gt), CE_None);
  EXPECT_DOUBLE_EQ(gt[0], -20.0);
  EXPECT_DOUBLE_EQ(gt[1], 0.2);
  EXPECT_NEAR(gt[3], 15.0, 1e-9);
  EXPECT_DOUBLE_EQ(gt[5], -0.2);
  for (std::size_t l = 0; l < kMapLayerCount; ++l) {
    GDALRasterBandH band = GDALGetRasterBand(ds, static_cast<int>(l) + 1);
    EXPECT_STREQ(GDALGetDescription(band), kMapLayerNames[l]);
    int has = 0;
    EXPECT_TRUE(std::isnan(GDALGetRasterNoDataValue(band, &has)));
    EXPECT_TRUE(has);
  }
  // The elevation at a known cell, through the geotransform.
  GDALRasterBandH elevation = GDALGetRasterBand(ds, 1);
  int checked = 0;
  for (int k = 0; k < 40; ++k) {
    const double x = 3.1 + 0.2 * k, yq = -0.3;  // cell centres: no rounding at a cell edge
    const float want = map.at(MapLayer::Elevation, x, yq);
    if (std::isnan(want)) continue;
    const int col = static_cast<int>((x - gt[0]) / gt[1]),
              row = static_cast<int>((yq - gt[3]) / gt[5]);
    float got = 0.f;
    ASSERT_EQ(GDALRasterIO(elevation, GF_Read, col, row, 1, 1, &got, 1, 1, GDT_Float32, 0, 0),
              CE_None);
    EXPECT_FLOAT_EQ(got, want) << x;
    ++checked;
  }
  EXPECT_GT(checked, 3);
  GDALClose(ds);
}
#endif

}  // namespace
}  // namespace pcl_terrain::test
