// pcl_terrain_ground on a georeferenced survey tile (issue 31): a UTM cloud at 5,400,000 m
// northing, written as LAS (0.001 m scale) and as a float64 PCD, comes back through --labels,
// --split and --grid to the millimetre.
#include "tool_runner.h"

#include <pcl_terrain/common/las_file.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#ifdef PCL_TERRAIN_HAVE_GDAL
// GDAL as the library loads it (on first use): test_tools itself does not link it.
#include <pcl_terrain/common/gdal_errors.h>
#endif

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

using namespace pcl_terrain::test;
using nlohmann::json;

namespace ground_survey_tool_test {
const std::string kTool = PCL_TERRAIN_GROUND_TOOL;
constexpr std::uint32_t kSeed = 31;
const Eigen::Vector3d kUtm(512000.0, 5400000.0, 0.0);  // the tile's LAS offset [m]
constexpr double kMm = 1e-3;                           // the asserted precision [m]

// Ground of the synthetic tile: a tilted plane, 300 m above the datum at the tile's corner [m].
double groundHeight(double x, double y) {
  return 300.0 + 0.04 * x - 0.02 * y;
}

// A 120 x 120 m airborne-like tile, a point every ~1 m (jittered from seed kSeed) on the tilted
// plane, with two 12 x 12 m buildings 8 m tall; x, y relative to kUtm + (100, 200) m, rounded to
// the 0.001 m of the LAS. Class 1 (unclassified) on the ground, 6 (building) on the roofs.
std::vector<pcl_terrain::io::LasPoint> surveyPoints() {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<pcl_terrain::io::LasPoint> points;
  for (int i = 0; i < 120; ++i)
    for (int j = 0; j < 120; ++j) {
      const double x = 100.0 + i + jitter(rng), y = 200.0 + j + jitter(rng);
      const bool roof =
          (i >= 30 && i < 42 && j >= 30 && j < 42) || (i >= 75 && i < 87 && j >= 60 && j < 72);
      pcl_terrain::io::LasPoint p;
      p.x = kUtm.x() + std::round(x * 1000.0) / 1000.0;
      p.y = kUtm.y() + std::round(y * 1000.0) / 1000.0;
      p.z = std::round((groundHeight(x, y) + (roof ? 8.0 : 0.0)) * 1000.0) / 1000.0;
      p.classification = roof ? 6 : 1;
      p.intensity = static_cast<std::uint16_t>(i * 120 + j);
      p.gps_time = 1000.0 + 0.001 * (i * 120 + j);
      points.push_back(p);
    }
  return points;
}

// The tile as LAS 1.2 format 1, scale 0.001 m, offset kUtm; optionally with an OGC WKT VLR or a
// GeoKeyDirectory naming EPSG:epsg.
std::string writeSurveyLas(const std::string& path, const std::string& wkt = "", int epsg = 0) {
  pcl_terrain::io::LasHeader h;
  h.version_minor = 2;
  h.point_format = 1;
  h.point_record_length = pcl_terrain::io::lasStandardRecordLength(1);
  h.scale = {0.001, 0.001, 0.001};
  h.offset = {kUtm.x(), kUtm.y(), kUtm.z()};
  std::vector<pcl_terrain::io::LasVlr> vlrs;
  if (!wkt.empty()) {
    pcl_terrain::io::LasVlr v;
    v.user_id = "LASF_Projection";
    v.record_id = 2112;
    v.description = "OGC WKT";
    v.data.assign(wkt.begin(), wkt.end());
    v.data.push_back(0);
    vlrs.push_back(v);
  }
  if (epsg > 0) {
    // GeoKeyDirectory 1.1.0 with one key: ProjectedCSTypeGeoKey (3072) = epsg.
    const std::uint16_t keys[8] = {1, 1, 0, 1, 3072, 0, 1, static_cast<std::uint16_t>(epsg)};
    pcl_terrain::io::LasVlr v;
    v.user_id = "LASF_Projection";
    v.record_id = 34735;
    v.description = "GeoKeyDirectoryTag";
    v.data.resize(sizeof(keys));
    std::memcpy(v.data.data(), keys, sizeof(keys));
    vlrs.push_back(v);
  }
  std::string error;
  EXPECT_TRUE(pcl_terrain::io::writeLas(path, h, vlrs, surveyPoints(), error)) << error;
  return path;
}

// The tile as an ascii PCD with float64 x y z, the 0.001 m values written out.
std::string writeSurveyPcd(const std::string& path, const Eigen::Vector3d& minus) {
  const auto points = surveyPoints();
  std::ofstream f(path);
  f << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
    << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size()
    << "\nDATA ascii\n";
  char line[128];
  for (const auto& p : points) {
    std::snprintf(line, sizeof(line), "%.3f %.3f %.3f\n", p.x - minus.x(), p.y - minus.y(),
                  p.z - minus.z());
    f << line;
  }
  return path;
}

// x, y, z (as double, whatever the field type) and label (if any) of a PCD.
struct Xyzl {
  std::vector<Eigen::Vector3d> xyz;
  std::vector<std::uint32_t> label;
  bool float64 = false;  // x y z stored as float64
};

Xyzl readPcd(const std::string& path) {
  Xyzl out;
  pcl::PCLPointCloud2 blob;
  EXPECT_EQ(pcl::io::loadPCDFile(path, blob), 0) << path;
  const int fx = pcl::getFieldIndex(blob, "x"), fl = pcl::getFieldIndex(blob, "label");
  if (fx < 0) return out;
  out.float64 = blob.fields[fx].datatype == pcl::PCLPointField::FLOAT64;
  const std::size_t n = std::size_t(blob.width) * blob.height;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* rec = blob.data.data() + i * blob.point_step;
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      const pcl::PCLPointField& f = blob.fields[pcl::getFieldIndex(blob, std::string(1, "xyz"[k]))];
      if (f.datatype == pcl::PCLPointField::FLOAT64) {
        double v;
        std::memcpy(&v, rec + f.offset, 8);
        p[k] = v;
      } else {
        float v;
        std::memcpy(&v, rec + f.offset, 4);
        p[k] = v;
      }
    }
    out.xyz.push_back(p);
    if (fl >= 0) {
      std::uint32_t l;
      std::memcpy(&l, rec + blob.fields[fl].offset, 4);
      out.label.push_back(l);
    }
  }
  return out;
}

std::vector<std::string> args(const std::vector<std::string>& more) {
  return concat({"--json", "--preset", "survey"}, more);
}

using GroundSurveyTool = TempDirTest;

// Labels in the input order, split in input order, grid to the millimetre: for LAS and float64 PCD.
TEST_F(GroundSurveyTool, GeoreferencedOutputsKeepTheInputsCoordinates) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  const auto truth = surveyPoints();
  for (const std::string& input : {writeSurveyLas(path("tile.las")),
                                   writeSurveyPcd(path("tile64.pcd"), Eigen::Vector3d::Zero())}) {
    SCOPED_TRACE(input);
    const std::string out = path("out");
    const ToolRun run = runTool(
        kTool, args({input, "--labels", out, "--split", out, "--grid", out, "--no-grid-png"}));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json j = run.jsonLines().at(0);
    ASSERT_EQ(j["status"], "ok") << j.dump();
    ASSERT_TRUE(j.contains("origin_offset")) << "the re-centring stays in the record";
    const Eigen::Vector3d offset(j["origin_offset"][0], j["origin_offset"][1],
                                 j["origin_offset"][2]);
    const std::string stem = out + "/" + std::filesystem::path(input).stem().string();

    const Xyzl labels = readPcd(stem + ".labels.pcd");
    ASSERT_TRUE(labels.float64);
    ASSERT_EQ(labels.xyz.size(), truth.size());
    std::size_t ground = 0, roofs_as_ground = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Vector3d t(truth[i].x, truth[i].y, truth[i].z);
      worst = std::max(worst, (labels.xyz[i] - t).cwiseAbs().maxCoeff());
      ground += labels.label[i];
      roofs_as_ground += labels.label[i] && truth[i].classification == 6;
    }
    EXPECT_LT(worst, kMm) << "labels: worst coordinate error [m]";
    EXPECT_EQ(ground, j["ground_points"].get<std::size_t>());
    EXPECT_EQ(roofs_as_ground, 0u);
    EXPECT_GT(ground, 0.9 * (truth.size() - 288));

    // Split: the labelled ground then the rest, each in input order, at the input's coordinates.
    const Xyzl g = readPcd(stem + ".ground.pcd"), rest = readPcd(stem + ".nonground.pcd");
    ASSERT_TRUE(g.float64);
    ASSERT_EQ(g.xyz.size(), ground);
    ASSERT_EQ(g.xyz.size() + rest.xyz.size(), truth.size());
    std::size_t gi = 0, ri = 0;
    worst = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Vector3d t(truth[i].x, truth[i].y, truth[i].z);
      const Eigen::Vector3d& p = labels.label[i] ? g.xyz[gi++] : rest.xyz[ri++];
      worst = std::max(worst, (p - t).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, kMm) << "split: worst coordinate error [m]";

    // Grid: the same tile moved to small coordinates by the offset gives the same cells, in the
    // robot frame (levelled, the ground under the sensor at z = 0: the input's z + the sensor
    // height); the georeferenced run writes them in the file's coordinates to the millimetre.
    const std::string local = writeSurveyPcd(path("local.pcd"), offset);
    const ToolRun lrun = runTool(kTool, args({local, "--grid", path("lout"), "--no-grid-png"}));
    ASSERT_EQ(lrun.exit_code, 0) << lrun.err;
    const Xyzl cells = readPcd(stem + ".grid.pcd"), lcells = readPcd(path("lout/local.grid.pcd"));
    ASSERT_TRUE(cells.float64);
    EXPECT_FALSE(lcells.float64) << "not georeferenced: float32 as before";
    ASSERT_EQ(cells.xyz.size(), lcells.xyz.size());
    ASSERT_GT(cells.xyz.size(), 50u);
    const Eigen::Vector3d robot_to_world =
        offset - Eigen::Vector3d(0, 0, lrun.jsonLines().at(0)["sensor_height_m"].get<double>());
    worst = 0.0;
    for (std::size_t c = 0; c < cells.xyz.size(); ++c)
      worst =
          std::max(worst, (cells.xyz[c] - (lcells.xyz[c] + robot_to_world)).cwiseAbs().maxCoeff());
    EXPECT_LT(worst, kMm) << "grid: worst cell-centre error [m]";
    // Cell centres lie on the tile's ground, in world coordinates.
    const Eigen::Vector3d c0 = cells.xyz[0] - kUtm;
    EXPECT_NEAR(c0.z(), groundHeight(c0.x(), c0.y()), 0.5);
    std::ifstream csv(stem + ".grid.csv");
    std::string line;
    std::getline(csv, line);
    std::getline(csv, line);
    int ring, sector;
    double x, y, z;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%lf", &ring, &sector, &x, &y, &z), 5)
        << line;
    EXPECT_NEAR(x, cells.xyz[0].x(), 0.0006);
    EXPECT_NEAR(y, cells.xyz[0].y(), 0.0006);
    EXPECT_NEAR(z, cells.xyz[0].z(), 0.0006);
  }
}

// --classified: the input LAS back, only the classification bytes changed; class 2 on exactly the
// record's ground points, the rest kept or set to 1.
TEST_F(GroundSurveyTool, ClassifiedLasChangesOnlyTheClasses) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  const std::string input = writeSurveyLas(path("tile.las"));
  pcl_terrain::io::LasFile in;
  std::string error;
  ASSERT_TRUE(pcl_terrain::io::readLas(input, in, error)) << error;
  for (const std::string mode : {"keep", "1"}) {
    SCOPED_TRACE("--nonground-class " + mode);
    const std::string out = path("classified_" + mode);
    const ToolRun run =
        runTool(kTool, args({input, "--classified", out, "--nonground-class", mode}));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json j = run.jsonLines().at(0);
    ASSERT_EQ(j["status"], "ok") << j.dump();
    const std::string file = out + "/tile.las";
    EXPECT_EQ(j["outputs"], json::array({file})) << "the record names the file written";
    pcl_terrain::io::LasFile got;
    ASSERT_TRUE(pcl_terrain::io::readLas(file, got, error)) << error;
    ASSERT_EQ(got.bytes().size(), in.bytes().size());
    ASSERT_EQ(got.size(), in.size());
    // Every byte equal except each record's classification byte.
    const std::size_t start = in.header().offset_to_point_data,
                      step = in.header().point_record_length;
    const std::size_t class_byte = in.classificationByte();
    std::size_t other_bytes_changed = 0, ground = 0, wrong_rest = 0;
    for (std::size_t b = 0; b < in.bytes().size(); ++b) {
      const bool is_class =
          b >= start && b < start + in.size() * step && (b - start) % step == class_byte;
      if (!is_class) other_bytes_changed += got.bytes()[b] != in.bytes()[b];
    }
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (got.classification(i) == 2) {
        ++ground;
        continue;
      }
      const int expected = mode == "keep" ? in.classification(i) : 1;
      wrong_rest += got.classification(i) != expected;
    }
    EXPECT_EQ(other_bytes_changed, 0u);
    EXPECT_EQ(ground, j["ground_points"].get<std::size_t>());
    EXPECT_GT(ground, 10000u);
    EXPECT_EQ(wrong_rest, 0u);
  }
}

TEST_F(GroundSurveyTool, ClassifiedNeedsALasInputFileByFile) {
  const std::string pcd = writeSurveyPcd(path("tile64.pcd"), Eigen::Vector3d::Zero());
  const std::string las = writeSurveyLas(path("tile.las"));
  const ToolRun run = runTool(kTool, args({pcd, las, "--classified", path("out")}));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), 2u) << run.out;
  EXPECT_EQ(lines[0]["file"], pcd);
  EXPECT_EQ(lines[0]["status"], "error");
  EXPECT_NE(lines[0]["error"].get<std::string>().find("needs a LAS input"), std::string::npos)
      << lines[0].dump();
  EXPECT_EQ(lines[1]["status"], "ok") << "the batch goes on";
  EXPECT_TRUE(std::filesystem::exists(path("out/tile.las")));
  EXPECT_FALSE(std::filesystem::exists(path("out/tile64.las")));
  // A bad --nonground-class is a usage error.
  EXPECT_EQ(
      runTool(kTool, args({las, "--classified", path("out"), "--nonground-class", "40"})).exit_code,
      2);
}

#ifdef PCL_TERRAIN_HAVE_GDAL
// GDAL as the library loads it; a failure to load fails the test (the build found GDAL).
const pcl_terrain::io::detail::GdalApi* gdalForTests() {
  std::string why;
  const pcl_terrain::io::detail::GdalApi* gdal = pcl_terrain::io::detail::gdalApi(why);
  EXPECT_NE(gdal, nullptr) << why;
  return gdal;
}

// --dtm: the GeoTIFF read back through GDAL has the north-up geotransform of the ground points'
// bounds, the LAS's CRS (GeoKeyDirectory or WKT), the tilted plane's heights and NaN under the
// middle of a building (no ground within 3 cells).
TEST_F(GroundSurveyTool, DtmReadsBackThroughGdal) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  const pcl_terrain::io::detail::GdalApi* loaded = gdalForTests();
  ASSERT_NE(loaded, nullptr);
  const pcl_terrain::io::detail::GdalApi& gdal = *loaded;
  OGRSpatialReferenceH srs = gdal.OSRNewSpatialReference(nullptr);
  ASSERT_EQ(gdal.OSRImportFromEPSG(srs, 32632), OGRERR_NONE);
  char* wkt = nullptr;
  gdal.OSRExportToWkt(srs, &wkt);
  const std::string utm32_wkt = wkt;
  gdal.CPLFree(wkt);
  gdal.OSRDestroySpatialReference(srs);
  const double resolution = 1.0;
  for (const std::string& input :
       {writeSurveyLas(path("keys.las"), "", 32632), writeSurveyLas(path("wkt.las"), utm32_wkt)}) {
    SCOPED_TRACE(input);
    const std::string out = path("out");
    const ToolRun run = runTool(kTool, args({input, "--dtm", out, "--split", out}));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json j = run.jsonLines().at(0);
    const std::string stem = out + "/" + std::filesystem::path(input).stem().string();
    const std::string tif = stem + ".dtm.tif";
    EXPECT_EQ(j["outputs"].back(), tif);
    // The expected extent: the ground points' bounds widened to whole cells.
    const Xyzl ground = readPcd(stem + ".ground.pcd");
    ASSERT_FALSE(ground.xyz.empty());
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const auto& p : ground.xyz) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    const double west = std::floor(lo.x() / resolution) * resolution,
                 north = std::ceil(hi.y() / resolution) * resolution;
    GDALDatasetH ds = gdal.GDALOpen(tif.c_str(), GA_ReadOnly);
    ASSERT_NE(ds, nullptr);
    double gt[6];
    ASSERT_EQ(gdal.GDALGetGeoTransform(ds, gt), CE_None);
    EXPECT_DOUBLE_EQ(gt[0], west);
    EXPECT_DOUBLE_EQ(gt[1], resolution);
    EXPECT_DOUBLE_EQ(gt[2], 0.0);
    EXPECT_DOUBLE_EQ(gt[3], north);
    EXPECT_DOUBLE_EQ(gt[4], 0.0);
    EXPECT_DOUBLE_EQ(gt[5], -resolution);
    const int w = gdal.GDALGetRasterXSize(ds), h = gdal.GDALGetRasterYSize(ds);
    EXPECT_EQ(w, static_cast<int>(std::round((std::ceil(hi.x()) - west) / resolution)));
    EXPECT_EQ(h, static_cast<int>(std::round((north - std::floor(lo.y())) / resolution)));
    EXPECT_NE(std::string(gdal.GDALGetProjectionRef(ds)).find("32632"), std::string::npos)
        << gdal.GDALGetProjectionRef(ds);
    ASSERT_EQ(gdal.GDALGetRasterCount(ds), 1);
    GDALRasterBandH band = gdal.GDALGetRasterBand(ds, 1);
    EXPECT_EQ(gdal.GDALGetRasterDataType(band), GDT_Float32);
    int has_nodata = 0;
    EXPECT_TRUE(std::isnan(gdal.GDALGetRasterNoDataValue(band, &has_nodata)));
    EXPECT_TRUE(has_nodata);
    std::vector<float> px(std::size_t(w) * h);
    ASSERT_EQ(gdal.GDALRasterIO(band, GF_Read, 0, 0, w, h, px.data(), w, h, GDT_Float32, 0, 0),
              CE_None);
    gdal.GDALClose(ds);
    // Heights: the plane's at each cell centre. Inverse-distance weights over 3 m on a plane of
    // slope 0.045 err most at the tile's edge, where the points are all on one side.
    double worst = 0.0, sum = 0.0;
    std::size_t valid = 0;
    for (int row = 0; row < h; ++row)
      for (int col = 0; col < w; ++col) {
        const float v = px[std::size_t(row) * w + col];
        if (std::isnan(v)) continue;
        const double x = gt[0] + (col + 0.5) * gt[1] - kUtm.x(),
                     y = gt[3] + (row + 0.5) * gt[5] - kUtm.y();
        const double e = std::abs(v - groundHeight(x, y));
        worst = std::max(worst, e);
        sum += e;
        ++valid;
      }
    EXPECT_GT(valid, std::size_t(0.9 * w * h));
    EXPECT_LT(worst, 0.15) << "worst height error [m]";
    EXPECT_LT(sum / valid, 0.03) << "mean height error [m]";
    // Under the middle of the first building (x 130-142, y 230-242 m): no ground within reach.
    const int col = static_cast<int>((kUtm.x() + 136.0 - gt[0]) / gt[1]),
              row = static_cast<int>((kUtm.y() + 236.0 - gt[3]) / gt[5]);
    EXPECT_TRUE(std::isnan(px[std::size_t(row) * w + col])) << px[std::size_t(row) * w + col];
  }
}

// --map on a survey tile (issue 27): without poses, a georeferenced input is mapped in its own
// coordinates over its own extent, and map.tif carries the LAS's CRS; the elevation band is the
// tilted plane's height at each cell centre (a cell of 2 m holds about four points).
TEST_F(GroundSurveyTool, MapOfASurveyTileIsAGeoreferencedRaster) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  const pcl_terrain::io::detail::GdalApi* loaded = gdalForTests();
  ASSERT_NE(loaded, nullptr);
  const pcl_terrain::io::detail::GdalApi& gdal = *loaded;
  const double resolution = 2.0;
  const std::string out = path("map");
  const ToolRun run = runTool(kTool, args({writeSurveyLas(path("tile.las"), "", 32632), "--map",
                                           out, "--map-resolution", "2"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The tile's bounds in world coordinates, snapped outwards to whole cells.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& p : surveyPoints()) {
    lo = lo.cwiseMin(Eigen::Vector2d(p.x, p.y));
    hi = hi.cwiseMax(Eigen::Vector2d(p.x, p.y));
  }
  const double west = std::floor(lo.x() / resolution) * resolution,
               south = std::floor(lo.y() / resolution) * resolution,
               east = std::ceil(hi.x() / resolution) * resolution,
               north = std::ceil(hi.y() / resolution) * resolution;
  const json record = run.jsonLines().back();
  EXPECT_EQ(record["map"]["cols"], static_cast<int>(std::round((east - west) / resolution)));
  EXPECT_EQ(record["map"]["rows"], static_cast<int>(std::round((north - south) / resolution)));
  GDALDatasetH ds = gdal.GDALOpen((out + "/map.tif").c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  double gt[6];
  ASSERT_EQ(gdal.GDALGetGeoTransform(ds, gt), CE_None);
  EXPECT_DOUBLE_EQ(gt[0], west);
  EXPECT_DOUBLE_EQ(gt[1], resolution);
  EXPECT_DOUBLE_EQ(gt[3], north);
  EXPECT_DOUBLE_EQ(gt[5], -resolution);
  EXPECT_NE(std::string(gdal.GDALGetProjectionRef(ds)).find("32632"), std::string::npos)
      << gdal.GDALGetProjectionRef(ds);
  const int w = gdal.GDALGetRasterXSize(ds), h = gdal.GDALGetRasterYSize(ds);
  std::vector<float> elevation(std::size_t(w) * h);
  ASSERT_EQ(gdal.GDALRasterIO(gdal.GDALGetRasterBand(ds, 1), GF_Read, 0, 0, w, h, elevation.data(),
                              w, h, GDT_Float32, 0, 0),
            CE_None);
  gdal.GDALClose(ds);
  // Cells well inside the tile and off the buildings (x 128-144 / 173-189, y 228-244 / 258-274 m
  // from kUtm, with a cell's margin) must know the plane's height.
  std::size_t inside = 0, known = 0;
  double worst = 0.0;
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const double x = gt[0] + (col + 0.5) * gt[1] - kUtm.x(),
                   y = gt[3] + (row + 0.5) * gt[5] - kUtm.y();
      const bool building =
          (x > 128 && x < 144 && y > 228 && y < 244) || (x > 173 && x < 189 && y > 258 && y < 274);
      if (building || x < 103 || x > 217 || y < 203 || y > 317) continue;
      ++inside;
      const float v = elevation[std::size_t(row) * w + col];
      if (std::isnan(v)) continue;
      ++known;
      worst = std::max(worst, std::abs(v - groundHeight(x, y)));
    }
  EXPECT_GT(known, 0.95 * inside) << known << " of " << inside;
  EXPECT_LT(worst, 0.1) << "worst elevation error [m]";
  // map_server's YAML puts the raster's south-west corner at the same world position.
  std::ifstream yaml(out + "/map.yaml");
  const std::string text((std::istreambuf_iterator<char>(yaml)), {});
  char origin[96];
  std::snprintf(origin, sizeof(origin), "origin: [%.0f, %.0f, 0.0]", west, south);
  EXPECT_NE(text.find(origin), std::string::npos) << text;
}
#endif

}  // namespace ground_survey_tool_test
