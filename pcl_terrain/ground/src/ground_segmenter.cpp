// GroundSegmenter: the order of the steps, levelling and binning, and the labels. The seed, the
// cell fits and the neighbour checks live in ground_seed.cpp, ground_cell_fit.cpp,
// ground_cell_classes.cpp.
#include "pcl_terrain/ground/ground_segmenter.h"

#include "ground_internal.h"

#include <pcl_terrain/common/degenerate_cloud.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {

// Rounded to whole centimetres and clamped to int8, without a libm call (baseline x86-64 has no
// rounding instruction): truncation of a positive value is its floor.
inline int toCentimetres(float metres) {
  const float v = std::clamp(metres * 100.f, -127.f, 127.f) + 128.5f;
  return static_cast<int>(v) - 128;
}

// Pass 1 of levelAndBin, branch-free and on restrict pointers so that it vectorises: level,
// horizontal range, azimuth. No-returns (non-finite, or exactly the sensor's origin as Ouster and
// others write them) get a NaN range.
void levelPoints(const float* x, const float* y, const float* z, std::size_t n,
                 const Eigen::Affine3f& T, const ColumnGrid& columns, float* __restrict lx,
                 float* __restrict ly, float* __restrict lz, float* __restrict range,
                 float* __restrict azimuth, std::uint32_t* __restrict column) {
  const Eigen::Matrix3f R = T.linear();
  const Eigen::Vector3f t = T.translation();
  const float r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1),
              r12 = R(1, 2), r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2), tx = t.x(), ty = t.y(),
              tz = t.z();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const float px = x[i], py = y[i], pz = z[i];
    const float qx = r00 * px + r01 * py + r02 * pz + tx;
    const float qy = r10 * px + r11 * py + r12 * pz + ty;
    const float qz = r20 * px + r21 * py + r22 * pz + tz;
    lx[i] = qx;
    ly[i] = qy;
    lz[i] = qz;
    const float finite = qx * 0.f + qy * 0.f + qz * 0.f;                    // 0 unless NaN or inf
    const float at_origin = std::fabs(px) + std::fabs(py) + std::fabs(pz);  // 0 only at (0, 0, 0)
    const float r = std::sqrt(qx * qx + qy * qy);
    range[i] = (finite == 0.f && at_origin != 0.f) ? r : nan;
    azimuth[i] = fastAtan2(qy, qx);
    column[i] = columns.of(qx, qy);
  }
}

}  // namespace

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

GroundSegmenter::GroundSegmenter(const GroundSegmentationSettings& settings)
    : cell_space_(detail::cellSpaceParameters(settings.vote)),
      seed_space_(detail::seedSpaceParameters(settings.seed)) {
  setSettings(settings);
}

void GroundSegmenter::setSettings(const GroundSegmentationSettings& settings) {
  settings.validate();
  settings_ = settings;
  cell_space_ = PlaneHoughSpace(detail::cellSpaceParameters(settings_.vote));
  seed_space_ = PlaneHoughSpace(detail::seedSpaceParameters(settings_.seed));
  counts_.assign(cell_space_.numBins(), 0);
  // Zones fitted to each cloud: the preset's layout (1,000 m of 5 m rings for survey, 150,000
  // cells and a 2048 x 2048 column grid) would be replaced by the first cloud's before any use,
  // and building it was most of a one-file run (issue 28). It is built when the first cloud
  // shows whether it is needed.
  layout_pending_ = settings_.zones.fit_to_cloud;
  if (!layout_pending_) buildLayout(settings_.zones);
}

void GroundSegmenter::buildLayout(const GroundZoneSettings& zones) {
  layout_pending_ = false;
  layout_ = PolarZoneLayout(zones);
  grid_.layout = layout_;
  grid_.cells.assign(layout_.numCells(), GroundCell());
  state_.assign(layout_.numCells(), CellState());
  cell_begin_.assign(layout_.numCells() + 1, 0);
  setupColumns();
  resetPriors();
}

void GroundSegmenter::fitZonesToCloud(const float* x, const float* y, const float* z, std::size_t n,
                                      const Eigen::Affine3f& T) {
  // Survey clouds: the rings reach the farthest point, and cells are sized to the density (the
  // bounding box's area over the points), so that each holds about points_per_cell.
  float reach = 0.f, x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
  std::size_t finite = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f q = T * Eigen::Vector3f(x[i], y[i], z[i]);
    if (!q.allFinite()) continue;
    ++finite;
    reach = std::max(reach, std::hypot(q.x(), q.y()));
    x0 = std::min(x0, q.x());
    x1 = std::max(x1, q.x());
    y0 = std::min(y0, q.y());
    y1 = std::max(y1, q.y());
  }
  if (finite < 100) {
    if (layout_pending_) buildLayout(settings_.zones);
    return;
  }
  GroundZoneSettings zones = settings_.zones;
  const double area = std::max(1.0, static_cast<double>(x1 - x0) * static_cast<double>(y1 - y0));
  zones.cell_size =
      std::clamp(std::sqrt(zones.points_per_cell * area / static_cast<double>(finite)), 0.5, 50.0);
  zones.max_range =
      std::max(zones.min_range + zones.cell_size, std::ceil(static_cast<double>(reach)) + 1.0);
  // The layout in use, or the preset's when none is built yet: the same choice either way.
  const GroundZoneSettings now = layout_pending_ ? settings_.zones : layout_.settings();
  if (std::abs(zones.cell_size - now.cell_size) > 0.05 * now.cell_size ||
      std::abs(zones.max_range - now.max_range) > now.cell_size)
    buildLayout(zones);
  else if (layout_pending_)
    buildLayout(now);
}

void GroundSegmenter::reserve(std::size_t n) {
  // resize, not reserve: the pages are touched here, not in the first timed scan.
  for (auto* v : {&lx_, &ly_, &lz_, &range_, &azimuth_, &sx_, &sy_, &sz_, &res_})
    if (v->size() < n) v->resize(n);
  for (auto* v : {&cell_of_, &point_column_, &sidx_, &column_of_})
    if (v->size() < n) v->resize(n);
  if (labels_.size() < n) labels_.resize(n);
  // The seed's sample (at most 2 x kMaxSeedPoints before thinning): grown and emptied, so that its
  // pages are touched now. Left to push_back, the first scan faulted them in inside the timed
  // segmentation: 93 faults, +0.8 ms of a 3.4 ms scan on this VM (docs/GROUND.md).
  const std::size_t seed_capacity = std::min(n, 2 * detail::kMaxSeedPoints);
  for (auto* v : {&seed_x_, &seed_y_, &seed_z_}) {
    if (v->capacity() >= seed_capacity) continue;
    v->resize(seed_capacity);
    v->clear();
  }
}

void GroundSegmenter::resetPriors() {
  prior_planes_.assign(layout_.numCells(), HeightPlane());
  prior_valid_.assign(layout_.numCells(), 0);
  has_prior_seed_ = false;
}

void GroundSegmenter::levelAndBin(const float* x, const float* y, const float* z, std::size_t n,
                                  const Eigen::Affine3f& T) {
  lx_.resize(n);
  ly_.resize(n);
  lz_.resize(n);
  range_.resize(n);
  azimuth_.resize(n);
  cell_of_.resize(n);
  point_column_.resize(n);
  levelPoints(x, y, z, n, T, columns_, lx_.data(), ly_.data(), lz_.data(), range_.data(),
              azimuth_.data(), point_column_.data());
  const float* lx = lx_.data();
  const float* lz = lz_.data();
  const float* ly = ly_.data();
  const float* range = range_.data();
  const float* azimuth = azimuth_.data();
  // Pass 2: the cell of every point, and the cells' sizes.
  const float r_min = static_cast<float>(layout_.ringInner(0));
  const float r_max = static_cast<float>(layout_.ringOuter(layout_.numRings() - 1));
  std::fill(cell_begin_.begin(), cell_begin_.end(), 0u);
  std::uint32_t* __restrict cell_of = cell_of_.data();
  std::uint32_t* __restrict sizes = cell_begin_.data() + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const float r = range[i];
    std::uint32_t c = detail::kInvalidPoint;
    if (r < r_min)
      c = detail::kNearPoint;  // NaN fails every comparison: invalid
    else if (r > r_max)
      c = detail::kFarPoint;
    else if (r >= r_min)
      c = layout_.cellOfPolar(r, azimuth[i]);
    cell_of[i] = c;
    if (c < detail::kFarPoint) ++sizes[c];
  }
  // Counting sort: the points of each cell become contiguous.
  for (std::size_t c = 0; c < layout_.numCells(); ++c) cell_begin_[c + 1] += cell_begin_[c];
  const std::size_t voted = cell_begin_.back();
  sx_.resize(voted);
  sy_.resize(voted);
  sz_.resize(voted);
  sidx_.resize(voted);
  column_of_.resize(voted);
  cursor_.assign(cell_begin_.begin(), cell_begin_.end() - 1);
  // Local restrict pointers: the stores must not make the compiler reload the vectors' members.
  float* __restrict sx = sx_.data();
  float* __restrict sy = sy_.data();
  float* __restrict sz = sz_.data();
  std::uint32_t* __restrict sidx = sidx_.data();
  std::uint32_t* __restrict scol = column_of_.data();
  std::uint32_t* __restrict cursor = cursor_.data();
  const std::uint32_t* __restrict pcol = point_column_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = cell_of[i];
    if (c >= detail::kFarPoint) continue;
    const std::uint32_t k = cursor[c]++;
    sx[k] = lx[i];
    sy[k] = ly[i];
    sz[k] = lz[i];
    sidx[k] = static_cast<std::uint32_t>(i);
    scol[k] = pcol[i];
  }
}

void GroundSegmenter::setupColumns() {
  // A square grid of columns over the rings (coarser for very large ranges, so that it stays below
  // 4 MB); it persists between scans and only the touched columns are reset.
  const double reach = layout_.ringOuter(layout_.numRings() - 1);
  const float size =
      static_cast<float>(std::max(settings_.decision.column_size, 2.0 * reach / 2048.0));
  columns_.side = static_cast<int>(std::ceil(2.0 * reach / size)) + 1;
  columns_.inv_size = 1.f / size;
  columns_.half = 0.5f * static_cast<float>(columns_.side - 1) * size;
  column_lo_.assign(static_cast<std::size_t>(columns_.side) * columns_.side, 127);
  column_hi_.assign(static_cast<std::size_t>(columns_.side) * columns_.side, -128);
}

void GroundSegmenter::measureCell(std::uint32_t c) {
  // Residuals above the cell's ground; per column the lowest residual of the band and the highest
  // up to column_height, in cm as int8: a column whose points span column_extent or more stands up
  // from the ground (the foot of a wall, a trunk, a bush), ground is a thin layer. Foliage higher
  // than column_height does not count, so the ground under an overhanging tree stays ground. The
  // points standing above the ground give the cell's wall, if they form one vertical plane.
  const GroundDecisionSettings& dec = settings_.decision;
  GroundCell& g = grid_.cells[c];
  WallPlane& wall = walls_[c];
  wall.found = false;
  g.blocking_points = 0;
  if (!g.has_plane) return;
  const float a = static_cast<float>(g.plane.a), b = static_cast<float>(g.plane.b),
              c0 = static_cast<float>(g.plane.c);
  const float below = static_cast<float>(-dec.band_below),
              above = static_cast<float>(dec.band_above);
  const float top = static_cast<float>(dec.column_height),
              block = static_cast<float>(dec.obstacle_height),
              clear = static_cast<float>(dec.clearance);
  const bool columns = dec.column_height > 0.0;
  const std::uint32_t begin = cell_begin_[c], end = cell_begin_[c + 1];
  std::uint32_t blocking = 0;
  for (std::uint32_t k = begin; k < end; ++k) {
    const float res = sz_[k] - (a * sx_[k] + b * sy_[k] + c0);
    res_[k] = res;
    blocking += res > block && res <= clear;
  }
  g.blocking_points = blocking;
  if (columns) {
    for (std::uint32_t k = begin; k < end; ++k) {
      const float res = res_[k];
      if (!(res >= below && res <= top)) continue;
      const std::uint32_t col = column_of_[k];
      const auto cm = static_cast<std::int8_t>(toCentimetres(res));
      if (res <= above) column_lo_[col] = std::min(column_lo_[col], cm);
      column_hi_[col] = std::max(column_hi_[col], cm);
    }
  }
  if (dec.wall_rms <= 0.0 || blocking < 20) return;
  const float* res = res_.data() + begin;
  const Eigen::Vector2d centre = layout_.centre(c);
  const Eigen::Vector3f origin(static_cast<float>(centre.x()), static_cast<float>(centre.y()),
                               static_cast<float>(g.plane.at(centre.x(), centre.y())));
  const detail::Moments standing = detail::flaggedMoments(
      sx_.data() + begin, sy_.data() + begin, sz_.data() + begin, end - begin, origin,
      [&](std::size_t i) { return res[i] > top && res[i] <= clear; });
  if (standing.n < 20) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(standing.covariance());
  const Eigen::Vector3d n0 = solver.eigenvectors().col(0);
  // Vertical (normal within ~11 deg of horizontal), thin, and wider than a post.
  wall.found = std::abs(n0.z()) < 0.2 &&
               std::sqrt(std::max(0.0, solver.eigenvalues()(0))) < dec.wall_rms &&
               std::sqrt(std::max(0.0, solver.eigenvalues()(1))) > 0.2;
  wall.normal = n0.cast<float>();
  wall.d = static_cast<float>(n0.dot(standing.mean() + origin.cast<double>()));
}

void GroundSegmenter::labelCell(std::uint32_t c) {
  const GroundDecisionSettings& dec = settings_.decision;
  GroundCell& g = grid_.cells[c];
  g.ground_points = 0;
  if (!g.has_plane) return;
  const float below = static_cast<float>(-dec.band_below),
              above = static_cast<float>(dec.band_above);
  const bool columns = dec.column_height > 0.0;
  const int extent = static_cast<int>(std::lround(dec.column_extent * 100.0));
  const int layer = static_cast<int>(std::lround(dec.column_layer * 100.0));
  const WallPlane& wall = walls_[c];
  const float wall_band = static_cast<float>(dec.wall_band);
  std::uint32_t ground = 0;
  for (std::uint32_t k = cell_begin_[c]; k < cell_begin_[c + 1]; ++k) {
    const float res = res_[k];
    bool is_ground = res >= below && res <= above;
    // Not ground if its column stands up and it lies above the column's lowest layer (the ground
    // under a bush keeps its bottom), or if it lies on the cell's wall.
    if (is_ground && columns) {
      const std::uint32_t col = column_of_[k];
      const int lo = column_lo_[col];
      is_ground = !(column_hi_[col] - lo >= extent && toCentimetres(res) - lo > layer);
    }
    if (is_ground && wall.found)
      is_ground = !(std::abs(wall.normal.x() * sx_[k] + wall.normal.y() * sy_[k] +
                             wall.normal.z() * sz_[k] - wall.d) < wall_band);
    labels_[sidx_[k]] = is_ground ? kGroundLabel : 0;
    ground += is_ground;
  }
  g.ground_points = ground;
}

void GroundSegmenter::labelPoints() {
  res_.resize(sx_.size());
  walls_.resize(layout_.numCells());
  for (std::uint32_t c = 0; c < layout_.numCells(); ++c) measureCell(c);
  for (std::uint32_t c = 0; c < layout_.numCells(); ++c) labelCell(c);
  for (const std::uint32_t col : column_of_) {
    column_lo_[col] = 127;
    column_hi_[col] = -128;
  }
  // Points nearer than min_range never voted; the seed plane (the ground around the sensor) labels
  // them.
  if (!has_seed_plane_) return;
  const GroundDecisionSettings& dec = settings_.decision;
  const float below = static_cast<float>(-dec.band_below),
              above = static_cast<float>(dec.band_above);
  const float a = static_cast<float>(seed_plane_.a), b = static_cast<float>(seed_plane_.b),
              c0 = static_cast<float>(seed_plane_.c);
  for (std::size_t i = 0; i < cell_of_.size(); ++i) {
    if (cell_of_[i] != detail::kNearPoint) continue;
    const float res = lz_[i] - (a * lx_[i] + b * ly_[i] + c0);
    if (res >= below && res <= above) labels_[i] = kGroundLabel;
  }
}

bool GroundSegmenter::segment(const float* x, const float* y, const float* z, std::size_t n,
                              GroundSegmentationResult& result) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = threadCpuMs();
  const Eigen::Vector3d offset =
      result.origin_offset;  // set by the caller that re-centred the input
  result = GroundSegmentationResult();
  result.origin_offset = offset;
  result.points = n;
  labels_.assign(n, 0);
  for (GroundCell& g : grid_.cells) g = GroundCell();
  grid_.origin_offset = offset;
  const SensorMount& mount = settings_.mount;
  // Input frame -> levelled frame with the origin at the sensor (the Hough frame of the
  // classifier).
  Eigen::Isometry3d T = mount.robotFromInput(settings_.input_frame);
  T.translation() -= mount.sensorPosition();
  Eigen::Affine3f voting(T.matrix().cast<float>());

  if (settings_.zones.fit_to_cloud) fitZonesToCloud(x, y, z, n, voting);
  const Seed seed = estimateSeed(x, y, z, n, voting);
  result.seed_found = seed.found;
  Eigen::Matrix3f correction = Eigen::Matrix3f::Identity();
  const double tilt = std::acos(std::clamp(seed.normal.z(), -1.0, 1.0));
  if (seed.found && settings_.seed.estimate_attitude && tilt > settings_.seed.min_tilt) {
    // Level the scan by the ground around the sensor: the seed's normal becomes the z axis.
    const Eigen::Quaterniond q =
        Eigen::Quaterniond::FromTwoVectors(seed.normal, Eigen::Vector3d::UnitZ());
    correction = q.toRotationMatrix().cast<float>();
  }
  voting = Eigen::Affine3f(correction) * voting;
  // The seed plane in the final levelled frame: n' = C n, n' . q = d.
  has_seed_plane_ = seed.found;
  if (seed.found) {
    const Eigen::Vector3d n2 = correction.cast<double>() * seed.normal;
    seed_plane_ = HeightPlane{-n2.x() / n2.z(), -n2.y() / n2.z(), seed.d / n2.z()};
  } else {
    seed_plane_ = HeightPlane{0.0, 0.0, -mount.sensorHeight()};
  }
  sensor_height_ = -seed_plane_.c;
  result.sensor_height = sensor_height_;
  const Eigen::Matrix3f R = voting.linear();
  result.attitude_pitch = std::asin(std::clamp(-static_cast<double>(R(2, 0)), -1.0, 1.0));
  result.attitude_roll = std::atan2(static_cast<double>(R(2, 1)), static_cast<double>(R(2, 2)));

  levelAndBin(x, y, z, n, voting);
  result.voted_points = cell_begin_.back();
  // The rule every tool shares (degenerate_cloud.h): one repeated return, all at the origin, all
  // no-returns.
  DegenerateCloudCheck degenerate;
  for (std::size_t i = 0; i < n && !degenerate.distinct(); ++i) degenerate.add(x[i], y[i], z[i]);
  if (!degenerate.distinct()) {
    result.status = Status::InsufficientData;
    result.error = "insufficient data: " + degenerate.reason();
  } else if (result.voted_points == 0) {
    result.status = Status::InsufficientData;
    result.error = "no point between " + std::to_string(settings_.zones.min_range) + " and " +
                   std::to_string(settings_.zones.max_range) + " m of the sensor";
  } else {
    fitCells();
    checkNeighbours();
    labelPoints();
    if (settings_.surface.passes > 0) relabelBySurface();
    if (settings_.morphology.max_window > 0.0) relabelByMorphology();
    classifyCells();
    result.status = Status::Ok;
  }
  for (std::uint8_t l : labels_) result.ground_points += l;
  if (settings_.use_priors) {
    for (std::uint32_t c = 0; c < layout_.numCells(); ++c) {
      const GroundCell& g = grid_.cells[c];
      prior_valid_[c] = g.observed ? 1 : 0;
      prior_planes_[c] = g.plane;
    }
    if (seed.found) {
      prior_seed_ = seed;
      has_prior_seed_ = true;
    }
  }
  planesToRobotFrame();
  grid_.sensor_position = Eigen::Vector3d(mount.forward, 0.0, sensor_height_);
  // robot = sensor_position + correction * T * input (the voting frame moved up to the sensor).
  grid_.input_from_robot = (Eigen::Translation3d(grid_.sensor_position) *
                            Eigen::Isometry3d(correction.cast<double>()) * T)
                               .inverse();
  result.cells = grid_.observedCells();
  result.passable_cells = grid_.passableCells();
  result.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.time_ms = threadCpuMs() - cpu_start;
  return result.status == Status::Ok;
}

}  // namespace pcl_terrain
