// The drop-in promises against PCL itself as the oracle: PCL's plane-segmentation tutorial with
// only the type changed, RandomSampleConsensus swapped for HoughSampleConsensus, the perpendicular
// and parallel plane models, FilterIndices' index-list semantics, and the precompiled point types.
#include <pcl_terrain/hough/drivable_ground_filter.h>
#include <pcl_terrain/hough/hough_plane_segmentation.h>
#include <pcl_terrain/hough/hough_sample_consensus.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_parallel_plane.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>
#include <pcl/sample_consensus/sac_model_plane.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

using namespace pcl_terrain;

namespace {

// PCL's doc/tutorials/content/sources/planar_segmentation/planar_segmentation.cpp, the cloud: 15
// points with x, y in [0, 1024), z = 1, three of them moved off the plane.
pcl::PointCloud<pcl::PointXYZ>::Ptr tutorialCloud() {
  std::srand(1);  // fixed: the tutorial's rand() draws, the same on every run
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>(15, 1));
  // The tutorial writes 1024 * rand() / (RAND_MAX + 1.0f): 1024 * rand() overflows int (undefined
  // behaviour, and UBSan stops on it), so the product is taken in float here.
  for (auto& p : *cloud) {
    p.x = 1024.0f * static_cast<float>(rand()) / (RAND_MAX + 1.0f);
    p.y = 1024.0f * static_cast<float>(rand()) / (RAND_MAX + 1.0f);
    p.z = 1.0;
  }
  (*cloud)[0].z = 2.0;
  (*cloud)[3].z = -2.0;
  (*cloud)[6].z = 4.0;
  return cloud;
}

// The tutorial's calls, verbatim apart from the segmentation type.
template <typename Segmentation>
void tutorialSegment(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, pcl::PointIndices& inliers,
                     pcl::ModelCoefficients& coefficients) {
  Segmentation seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.01);
  seg.setInputCloud(cloud);
  seg.segment(inliers, coefficients);
}

double angleDeg(const std::vector<float>& a, const std::vector<float>& b) {
  const Eigen::Vector3d na(a[0], a[1], a[2]), nb(b[0], b[1], b[2]);
  return rad2deg(std::acos(std::min(1.0, std::abs(na.normalized().dot(nb.normalized())))));
}

// Plane offsets after aligning the normals' signs [m].
double offsetGap(const std::vector<float>& a, const std::vector<float>& b) {
  const double sign = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) >= 0 ? 1.0 : -1.0;
  return std::abs(a[3] - sign * b[3]);
}

double overlap(std::vector<pcl::index_t> a, std::vector<pcl::index_t> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::vector<pcl::index_t> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  return static_cast<double>(common.size()) / static_cast<double>(std::max(a.size(), b.size()));
}

// A room corner: a floor (z = 0, 6 m x 4 m, 2,400 points), a wall (x = 3, 1,200 points), clutter
// (600 points in the air), 1 cm noise. Seed fixed.
pcl::PointCloud<pcl::PointXYZ>::Ptr roomCorner(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::normal_distribution<float> noise(0.f, 0.01f);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < 2400; ++i)
    cloud->push_back({-3.f + 6.f * u(rng), -2.f + 4.f * u(rng), noise(rng)});
  for (int i = 0; i < 1200; ++i)
    cloud->push_back({3.f + noise(rng), -2.f + 4.f * u(rng), 2.5f * u(rng)});
  for (int i = 0; i < 600; ++i)
    cloud->push_back({-3.f + 6.f * u(rng), -2.f + 4.f * u(rng), 0.3f + 2.f * u(rng)});
  return cloud;
}

TEST(PclTutorial, HoughPlaneSegmentationGivesWhatSACSegmentationGives) {
  const auto cloud = tutorialCloud();
  pcl::PointIndices ransac_inliers, hough_inliers;
  pcl::ModelCoefficients ransac_plane, hough_plane;
  tutorialSegment<pcl::SACSegmentation<pcl::PointXYZ>>(cloud, ransac_inliers, ransac_plane);
  tutorialSegment<HoughPlaneSegmentation<pcl::PointXYZ>>(cloud, hough_inliers, hough_plane);
  ASSERT_EQ(ransac_plane.values.size(), 4u);
  ASSERT_EQ(hough_plane.values.size(), 4u);
  EXPECT_LT(angleDeg(hough_plane.values, ransac_plane.values),
            0.1);  // both are z = 1 to within rounding
  EXPECT_LT(offsetGap(hough_plane.values, ransac_plane.values), 0.01);
  EXPECT_EQ(hough_inliers.indices.size(), 12u);  // the 15 points but the three moved ones
  EXPECT_EQ(hough_inliers.indices, ransac_inliers.indices);
  EXPECT_EQ(hough_inliers.header.frame_id, cloud->header.frame_id);
}

TEST(HoughPlaneSegmentationModels, PlanePerpendicularAndParallelPickTheRightSurface) {
  const auto cloud = roomCorner(7);
  struct Case {
    int model;
    Eigen::Vector3f axis;
    Eigen::Vector3f expected_normal;
  };
  // PCL's meanings: PERPENDICULAR_PLANE = the plane is perpendicular to the axis (normal along it),
  // PARALLEL_PLANE = the plane is parallel to the axis (normal across it).
  for (const Case& c :
       {Case{pcl::SACMODEL_PLANE, Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ()},
        Case{pcl::SACMODEL_PERPENDICULAR_PLANE, Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ()},
        Case{pcl::SACMODEL_PERPENDICULAR_PLANE, Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitX()},
        Case{pcl::SACMODEL_PARALLEL_PLANE, Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitX()}}) {
    for (const bool hough : {true, false}) {
      pcl::PointIndices inliers;
      pcl::ModelCoefficients plane;
      if (hough) {
        HoughPlaneSegmentation<pcl::PointXYZ> seg;
        seg.setModelType(c.model);
        seg.setAxis(c.axis);
        seg.setEpsAngle(deg2rad(10.0));
        seg.setDistanceThreshold(0.03);
        seg.setInputCloud(cloud);
        seg.segment(inliers, plane);
      } else {  // PCL itself on the same question: the oracle
        pcl::SACSegmentation<pcl::PointXYZ> seg;
        seg.setModelType(c.model);
        seg.setMethodType(pcl::SAC_RANSAC);
        seg.setAxis(c.axis);
        seg.setEpsAngle(deg2rad(10.0));
        seg.setDistanceThreshold(0.03);
        seg.setMaxIterations(2000);
        seg.setInputCloud(cloud);
        seg.segment(inliers, plane);
      }
      const std::string what =
          std::string(hough ? "hough" : "ransac") + " model " + std::to_string(c.model);
      ASSERT_EQ(plane.values.size(), 4u) << what;
      const Eigen::Vector3f n(plane.values[0], plane.values[1], plane.values[2]);
      EXPECT_GT(std::abs(n.normalized().dot(c.expected_normal)), std::cos(deg2rad(1.0))) << what;
      const std::size_t expected = c.expected_normal.z() > 0.5f ? 2400u : 1200u;
      EXPECT_NEAR(static_cast<double>(inliers.indices.size()), expected, 0.08 * expected) << what;
    }
  }
}

TEST(HoughPlaneSegmentationModels, RefusesWhatItCannotServe) {
  HoughPlaneSegmentation<pcl::PointXYZ> seg;
  EXPECT_THROW(seg.setDistanceThreshold(-1.0), std::invalid_argument);
  EXPECT_THROW(seg.setDistanceThreshold(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(seg.setEpsAngle(-0.1), std::invalid_argument);
  EXPECT_THROW(seg.setEpsAngle(deg2rad(90.0)), std::invalid_argument);
  EXPECT_THROW(seg.setNumberOfThreads(-1), std::invalid_argument);
  seg.setModelType(pcl::SACMODEL_SPHERE);
  seg.setInputCloud(roomCorner(1));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  seg.segment(inliers, plane);
  EXPECT_TRUE(inliers.indices.empty());
  EXPECT_TRUE(plane.values.empty());
  // The method is recorded, not used: the result is the same whatever PCL method is named.
  HoughPlaneSegmentation<pcl::PointXYZ> a, b;
  a.setMethodType(pcl::SAC_RANSAC);
  b.setMethodType(pcl::SAC_LMEDS);
  EXPECT_EQ(b.getMethodType(), pcl::SAC_LMEDS);
  pcl::PointIndices ia, ib;
  pcl::ModelCoefficients ca, cb;
  a.setInputCloud(roomCorner(2));
  b.setInputCloud(roomCorner(2));
  a.segment(ia, ca);
  b.segment(ib, cb);
  EXPECT_EQ(ia.indices, ib.indices);
  EXPECT_EQ(ca.values, cb.values);
}

// The rest of SACSegmentation's calls, each asked of PCL and of ours with the same assertions.
template <typename Segmentation>
void expectSacSegmentationExtras(const std::string& name) {
  SCOPED_TRACE(name);
  const auto cloud = roomCorner(11);
  Segmentation seg;
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(2000);
  seg.setDistanceThreshold(0.03);
  seg.setNumberOfThreads(2);
  seg.setSamplesMaxDist(0.0, nullptr);
  seg.setAxis(Eigen::Vector3f::UnitX());     // asks for the wall's normal ...
  EXPECT_DOUBLE_EQ(seg.getEpsAngle(), 0.0);  // ... but an angle of 0 is no constraint
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  seg.segment(inliers, plane);
  ASSERT_EQ(plane.values.size(), 4u);
  // Unconstrained, the largest plane wins: the floor (2,400 points), not the wall.
  EXPECT_GT(std::abs(plane.values[2]), std::cos(deg2rad(1.0)));
  EXPECT_NEAR(static_cast<double>(inliers.indices.size()), 2400.0, 0.08 * 2400.0);
  // getModel(): PCL's model of the asked type on the input, which judges the coefficients the same.
  const auto model = seg.getModel();
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getModelType(), pcl::SACMODEL_PERPENDICULAR_PLANE);
  Eigen::VectorXf coefficients(4);
  for (int i = 0; i < 4; ++i) coefficients[i] = plane.values[i];
  pcl::Indices within;
  model->selectWithinDistance(coefficients, 0.03, within);
  EXPECT_NEAR(static_cast<double>(within.size()), static_cast<double>(inliers.indices.size()),
              0.02 * inliers.indices.size());
  EXPECT_TRUE(seg.getMethod());
  double radius = -1.0;
  seg.getSamplesMaxDist(radius);
  EXPECT_DOUBLE_EQ(radius, 0.0);
}

TEST(SACSegmentationContract, EpsAngleZeroThreadsSamplesModelAndMethod) {
  expectSacSegmentationExtras<pcl::SACSegmentation<pcl::PointXYZ>>("pcl::SACSegmentation");
  expectSacSegmentationExtras<HoughPlaneSegmentation<pcl::PointXYZ>>("HoughPlaneSegmentation");
  // Ours only: the method object is a HoughSampleConsensus that finds the same plane again.
  HoughPlaneSegmentation<pcl::PointXYZ> seg;
  seg.setDistanceThreshold(0.03);
  seg.setInputCloud(roomCorner(11));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  seg.segment(inliers, plane);
  auto method = std::dynamic_pointer_cast<HoughSampleConsensus<pcl::PointXYZ>>(seg.getMethod());
  ASSERT_TRUE(method);
  ASSERT_TRUE(method->computeModel());
  Eigen::VectorXf again;
  method->getModelCoefficients(again);
  ASSERT_EQ(again.size(), 4);
  EXPECT_LT(angleDeg(plane.values, {again[0], again[1], again[2], again[3]}), 0.5);
}

TEST(HoughSampleConsensus, SwapsForRandomSampleConsensusOnPclsOwnModels) {
  const auto cloud = roomCorner(11);
  const auto run = [&](auto& sac, std::vector<pcl::index_t>& inliers,
                       Eigen::VectorXf& coefficients) {
    EXPECT_TRUE(sac.computeModel());
    sac.getInliers(inliers);
    sac.getModelCoefficients(coefficients);
  };
  // pcl::SampleConsensusModelPlane: the floor, as RANSAC finds it.
  {
    pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model(
        new pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud));
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, 0.03);
    HoughSampleConsensus<pcl::PointXYZ> hough(model, 0.03);
    std::vector<pcl::index_t> ri, hi;
    Eigen::VectorXf rc, hc;
    run(ransac, ri, rc);
    run(hough, hi, hc);
    // RANSAC's plane is its best 3-point sample; what a PCL user then does, and what the Hough
    // plane already is, is the least-squares plane of the inliers: compare with that, through PCL's
    // model.
    Eigen::VectorXf optimized;
    model->optimizeModelCoefficients(ri, rc, optimized);
    rc = optimized;
    model->selectWithinDistance(rc, 0.03, ri);
    ASSERT_EQ(hc.size(), 4);
    EXPECT_LT(angleDeg({hc[0], hc[1], hc[2], hc[3]}, {rc[0], rc[1], rc[2], rc[3]}), 1.0);
    EXPECT_LT(offsetGap({hc[0], hc[1], hc[2], hc[3]}, {rc[0], rc[1], rc[2], rc[3]}), 0.02);
    EXPECT_GT(overlap(hi, ri), 0.95);
    std::vector<pcl::index_t> sample;
    hough.getModel(sample);
    EXPECT_EQ(sample.size(), 3u);  // three spread inliers stand in for RANSAC's sample
  }
  // ...PerpendicularPlane about x: the wall.
  {
    auto model =
        std::make_shared<pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>>(cloud);
    model->setAxis(Eigen::Vector3f::UnitX());
    model->setEpsAngle(deg2rad(10.0));
    HoughSampleConsensus<pcl::PointXYZ> hough(model, 0.03);
    std::vector<pcl::index_t> hi;
    Eigen::VectorXf hc;
    run(hough, hi, hc);
    ASSERT_EQ(hc.size(), 4);
    EXPECT_GT(std::abs(hc[0]), std::cos(deg2rad(1.0)));
    EXPECT_NEAR(static_cast<double>(hi.size()), 1200.0, 100.0);
  }
  // No input: false, as RANSAC.
  {
    pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model(
        new pcl::SampleConsensusModelPlane<pcl::PointXYZ>(
            std::make_shared<pcl::PointCloud<pcl::PointXYZ>>()));
    HoughSampleConsensus<pcl::PointXYZ> hough(model, 0.03);
    EXPECT_FALSE(hough.computeModel());
  }
}

TEST(FilterIndicesContract, DuplicateAndPartialIndexListsAreTakenAsGiven) {
  // A level floor 0.5 m under the sensor: every point is drivable.
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) cloud->push_back({0.8f + 0.05f * i, -1.f + 0.05f * j, -0.5f});
  DrivableGroundFilter<pcl::PointXYZ> filter;
  filter.setSensorHeight(0.5);
  filter.setInputCloud(cloud);
  auto half_twice = std::make_shared<pcl::Indices>();
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < 800; ++i) half_twice->push_back(i);
  ASSERT_EQ(half_twice->size(), cloud->size());  // as long as the cloud, yet not "no indices"
  filter.setIndices(half_twice);
  pcl::Indices kept;
  filter.filter(kept);
  EXPECT_EQ(kept, *half_twice);  // the first half twice, not the whole cloud
  auto partial = std::make_shared<pcl::Indices>();
  for (int i = 7; i < 1600; i += 3) partial->push_back(i);
  filter.setIndices(partial);
  filter.filter(kept);
  EXPECT_EQ(kept, *partial);
}

TEST(PrecompiledPointTypes, RgbaAndNormalTypesLinkWithoutNoPrecompile) {
  // Linking this test is the check: these instantiations ship in the library.
  auto rgba = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      pcl::PointXYZRGBA p;
      p.x = 0.8f + 0.05f * i;
      p.y = -1.f + 0.05f * j;
      p.z = -0.5f;
      rgba->push_back(p);
    }
  HoughPlaneClassifier<pcl::PointXYZRGBA> classifier;
  classifier.setSensorHeight(0.5);
  classifier.setInputCloud(rgba);
  TerrainClassification result;
  ASSERT_TRUE(classifier.classify(result));
  EXPECT_EQ(result.terrain_class, TerrainClass::Floor);
  DrivableGroundFilter<pcl::PointXYZINormal> inormal;
  HoughPlaneSegmentation<pcl::PointXYZLNormal> lnormal;
  EXPECT_EQ(lnormal.getModelType(), pcl::SACMODEL_PLANE);
  // PCL's NormalRefinement pipelines carry PointXYZRGBNormal: it ships compiled too.
  auto rgb_normal = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBNormal>>();
  for (const auto& p : *rgba) {
    pcl::PointXYZRGBNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    rgb_normal->push_back(q);
  }
  HoughPlaneSegmentation<pcl::PointXYZRGBNormal> rgbn;
  rgbn.setInputCloud(rgb_normal);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  rgbn.segment(inliers, plane);
  EXPECT_EQ(inliers.indices.size(), rgb_normal->size());
  ASSERT_EQ(plane.values.size(), 4u);
  EXPECT_NEAR(std::abs(plane.values[2]), 1.0f, 1e-4f);
  EXPECT_DOUBLE_EQ(inormal.getDistanceThreshold(), 0.1);
}

}  // namespace

// ---- TerrainFeatureEstimation: a pcl::Feature --------------------------------------------------

#include <pcl_terrain/hough/terrain_feature_estimation.h>

#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

namespace {

// Robot frame with the sensor at the origin of a level mount 0.5 m up: a floor (z = -0.5), a 20 deg
// ramp from x = 2 to 3 m, and a 0.6 m box (its vertical faces) at x = 1.2 m, y > 0.5 m. 1 mm noise.
pcl::PointCloud<pcl::PointXYZ>::Ptr terrainScene() {
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.f, 0.001f);
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const float slope = std::tan(static_cast<float>(deg2rad(20.0)));
  for (float x = 0.5f; x < 3.0f; x += 0.02f)
    for (float y = -1.f; y < 0.4f; y += 0.02f) {
      const float z = x < 2.0f ? -0.5f : -0.5f + (x - 2.0f) * slope;
      c->push_back({x, y, z + noise(rng)});
    }
  for (float y = 0.6f; y < 1.2f; y += 0.02f)
    for (float z = -0.5f; z < 0.1f; z += 0.02f) c->push_back({1.2f + noise(rng), y, z});
  return c;
}

}  // namespace

TEST(TerrainFeatureEstimation, ClassesAndPlanesPerPointAsAPclFeature) {
  const auto cloud = terrainScene();
  TerrainFeatureEstimation<pcl::PointXYZ> terrain;
  terrain.setSensorHeight(0.5);
  terrain.setInputCloud(cloud);
  terrain.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  terrain.setRadiusSearch(0.1);
  pcl::PointCloud<TerrainPoint> out;
  terrain.compute(out);
  ASSERT_EQ(out.size(), cloud->size());
  // PCL's own normals as the oracle for the local planes.
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> pcl_normals;
  pcl_normals.setInputCloud(cloud);
  pcl_normals.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  pcl_normals.setRadiusSearch(0.1);
  pcl::PointCloud<pcl::Normal> normals;
  pcl_normals.compute(normals);
  std::size_t floor_ok = 0, floor_n = 0, ramp_ok = 0, ramp_n = 0, box_ok = 0, box_n = 0,
              normal_ok = 0, normal_n = 0;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const auto& p = (*cloud)[i];
    const auto& t = out[i];
    const bool box = p.x > 1.19f && p.x < 1.21f && p.y > 0.59f;
    const bool near_edge = box ? (p.z < -0.38f || p.z > -0.02f || p.y < 0.72f || p.y > 1.08f)
                               : (std::abs(p.x - 2.0f) < 0.15f || p.x < 0.62f || p.x > 2.88f ||
                                  p.y < -0.88f || (p.y > 0.25f && p.x > 1.0f && p.x < 1.4f));
    if (near_edge) continue;  // neighbourhoods that straddle two surfaces or the border
    if (box) {
      ++box_n;
      box_ok += t.terrain_class == static_cast<std::uint32_t>(TerrainClass::Obstacle);
    } else if (p.x > 2.0f) {
      ++ramp_n;
      ramp_ok += t.terrain_class == static_cast<std::uint32_t>(TerrainClass::Ramp);
      EXPECT_NEAR(rad2deg(t.inclination), 20.0, 2.0) << i;
    } else {
      ++floor_n;
      floor_ok += t.terrain_class == static_cast<std::uint32_t>(TerrainClass::Floor);
      EXPECT_NEAR(t.height, 0.0, 0.01) << i;
    }
    if (std::isfinite(t.normal_x) && std::isfinite(normals[i].normal_x)) {
      ++normal_n;
      const Eigen::Vector3f a(t.normal_x, t.normal_y, t.normal_z),
          b(normals[i].normal_x, normals[i].normal_y, normals[i].normal_z);
      normal_ok += std::abs(a.dot(b)) > std::cos(deg2rad(3.0));
    }
  }
  ASSERT_GT(floor_n, 500u);
  ASSERT_GT(ramp_n, 300u);
  EXPECT_GT(floor_ok, 0.98 * floor_n);
  EXPECT_GT(ramp_ok, 0.95 * ramp_n);
  ASSERT_GT(box_n, 100u);
  EXPECT_GT(box_ok, 0.9 * box_n) << box_n;
  EXPECT_GT(normal_ok, 0.97 * normal_n);
}

TEST(TerrainFeatureEstimation, IndicesAndSearchSurfaceAsEveryPclFeature) {
  const auto cloud = terrainScene();
  auto some = std::make_shared<pcl::Indices>();
  for (int i = 100; i < 2000; i += 50) some->push_back(i);
  // The input is a subset, the neighbours come from the whole cloud.
  auto subset = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto i : *some) subset->push_back((*cloud)[i]);
  TerrainFeatureEstimation<pcl::PointXYZ> a, b;
  for (auto* t : {&a, &b}) {
    t->setSensorHeight(0.5);
    t->setRadiusSearch(0.1);
    t->setSearchSurface(cloud);
  }
  a.setInputCloud(cloud);
  a.setIndices(some);
  b.setInputCloud(subset);
  pcl::PointCloud<TerrainPoint> oa, ob;
  a.compute(oa);
  b.compute(ob);
  ASSERT_EQ(oa.size(), some->size());
  ASSERT_EQ(ob.size(), some->size());
  for (std::size_t i = 0; i < oa.size(); ++i) {
    EXPECT_EQ(oa[i].terrain_class, ob[i].terrain_class) << i;
    EXPECT_FLOAT_EQ(oa[i].height, ob[i].height) << i;
  }
  // Too few neighbours: unknown, NaN plane, the cloud not dense.
  TerrainFeatureEstimation<pcl::PointXYZ> sparse;
  sparse.setSensorHeight(0.5);
  sparse.setRadiusSearch(0.001);
  sparse.setInputCloud(subset);
  pcl::PointCloud<TerrainPoint> os;
  sparse.compute(os);
  ASSERT_EQ(os.size(), subset->size());
  EXPECT_FALSE(os.is_dense);
  EXPECT_EQ(os[0].terrain_class, kUnknownTerrain);
  EXPECT_TRUE(std::isnan(os[0].normal_x));
}

// ---- A mount a user cannot miss
// ------------------------------------------------------------------

#include <pcl/io/pcd_io.h>

TEST(DrivableGroundFilterMount, WarnsOnceWhenATiltedSensorWasNotDescribed) {
  // samples/classify/floor.pcd: an SR-3000 0.5 m up, pitched 20 deg down, over a flat floor.
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const char* source = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  ASSERT_EQ(pcl::io::loadPCDFile(std::string(source ? source : ".") + "/samples/classify/floor.pcd",
                                 *cloud),
            0);
  const auto finite = std::count_if(cloud->begin(), cloud->end(),
                                    [](const pcl::PointXYZ& p) { return std::isfinite(p.z); });
  const auto run = [&](DrivableGroundFilter<pcl::PointXYZ>& f, pcl::Indices& kept) {
    testing::internal::CaptureStderr();
    f.setInputCloud(cloud);
    f.filter(kept);
    return testing::internal::GetCapturedStderr();
  };
  pcl::Indices kept;
  DrivableGroundFilter<pcl::PointXYZ> bare;
  const std::string first = run(bare, kept);
  EXPECT_NE(first.find("No sensor mount was set"), std::string::npos) << first;
  EXPECT_NE(first.find("setSensorMount"), std::string::npos) << first;
  EXPECT_EQ(run(bare, kept).find("No sensor mount"), std::string::npos) << "said once";

  DrivableGroundFilter<pcl::PointXYZ> mounted;
  SensorMount mount;
  mount.height = 0.5;
  mount.pitch = deg2rad(20.0);
  mounted.setSensorMount(mount);
  const std::string quiet = run(mounted, kept);
  EXPECT_EQ(quiet.find("No sensor mount"), std::string::npos) << quiet;
  EXPECT_EQ(mounted.getClassification().terrain_class, TerrainClass::Floor);
  EXPECT_GT(kept.size(), 0.95 * finite);
}
