#include <pcl_terrain/stepfield/block_terrain_map.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain {
void BlockTerrainMapSettings::validate() const {
  auto check = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument(std::string("block map: ") + name +
                                  " must be finite and >= 0 [m]");
  };
  check(agreement_tolerance, "agreement_tolerance");
  check(max_score, "max_score");
  check(min_margin, "min_margin");
  check(match_radius, "match_radius");
}

BlockTerrainMap::BlockTerrainMap(const BlockTerrainMapSettings& settings) : settings_(settings) {
  settings_.validate();
}

void BlockTerrainMap::clear() {
  cells_.clear();
  grid_ = GridPose{};
  pose_ = PlanarPose{};
  frames_ = 0;
}

std::vector<Block> BlockTerrainMap::mapBlocks(double radius) const {
  std::vector<Block> out;
  out.reserve(cells_.size());
  const Eigen::Vector2d robot(pose_.x, pose_.y);
  for (const auto& kv : cells_) {
    if (radius > 0.0 && (grid_.cellCentre(kv.first.first, kv.first.second) - robot).norm() > radius)
      continue;
    Block b;
    b.a = kv.first.first;
    b.b = kv.first.second;
    b.height = kv.second.height;
    out.push_back(b);
  }
  return out;
}

void BlockTerrainMap::merge(const std::vector<Block>& blocks, int grid_index, int rotation,
                            const Eigen::Vector2i& shift, double height_offset, MapUpdate& result) {
  for (const Block& blk : blocks) {
    if (blk.grid != grid_index) continue;
    const Eigen::Vector2i ab = rotateCell(blk.a, blk.b, rotation) + shift;
    const double h = blk.height + height_offset;
    // Weight by support: a block seen over more heightfield cells has a better mean.
    const double w = std::max<double>(1.0, static_cast<double>(blk.support));
    auto it = cells_.find({ab.x(), ab.y()});
    if (it == cells_.end()) {
      Cell c;
      c.weight = w;
      c.height = h;
      c.spread = blk.spread;
      c.support = blk.support;
      c.observations = c.agreeing = 1;
      c.last_seen = frames_;
      cells_.emplace(std::make_pair(ab.x(), ab.y()), c);
      ++result.added;
      continue;
    }
    Cell& c = it->second;
    ++c.observations;
    c.last_seen = frames_;
    ++result.merged;
    if (std::abs(h - c.height) <= settings_.agreement_tolerance) {
      // Agreeing: refine the estimate.
      ++c.agreeing;
      c.height = (c.weight * c.height + w * h) / (c.weight + w);
      c.weight += w;
      c.spread = blk.spread;
      c.support = blk.support;
    } else if (w <= c.weight) {
      // Disagreeing but outweighed: averaging a different level in would give a height that no
      // observation saw, so the estimate stays and the evidence for it shrinks (weighted majority
      // vote).
      c.weight -= w;
    } else {
      // Outweighs all the evidence left for the estimate: the observation becomes the estimate.
      c.height = h;
      c.weight = w - c.weight;
      c.agreeing = 1;
      c.spread = blk.spread;
      c.support = blk.support;
    }
  }
}

MapUpdate BlockTerrainMap::update(const std::vector<Block>& blocks, const GridPose& grid,
                                  int grid_index) {
  MapUpdate r;
  r.frame = frames_;
  r.pose = pose_;
  std::vector<Block> own;
  for (const Block& b : blocks)
    if (b.grid == grid_index) own.push_back(b);
  if (own.empty()) {
    r.status = MapUpdateStatus::NoBlocks;
    ++frames_;
    return r;
  }
  if (cells_.empty()) {
    // The first frame with blocks defines the map frame: its robot frame and its grid.
    grid_ = grid;
    pose_ = PlanarPose{};
    r.status = MapUpdateStatus::Initialised;
    r.motion_known = true;
    r.pose = pose_;
    merge(own, grid_index, 0, Eigen::Vector2i::Zero(), 0.0, r);
    ++frames_;
    return r;
  }
  r.match = matcher_.match(mapBlocks(settings_.match_radius), grid_, own, grid, pose_);
  if (!r.match.valid) {
    r.status = MapUpdateStatus::NoOverlap;
  } else if (r.match.score > settings_.max_score) {
    r.status = MapUpdateStatus::Poor;
  } else if (r.match.margin < settings_.min_margin) {
    r.status = MapUpdateStatus::Ambiguous;
  } else {
    r.status = MapUpdateStatus::Merged;
    r.motion_known = true;
    r.motion = r.match.motion;
    pose_ = r.match.pose;
    r.pose = pose_;
    merge(own, grid_index, r.match.rotation, r.match.shift, r.match.height_offset, r);
  }
  ++frames_;
  return r;
}

MapBlock BlockTerrainMap::toMapBlock(const Cell& c, const Eigen::Vector2d& centre,
                                     const GridPose& grid, const Eigen::Vector2i& ab) const {
  MapBlock m;
  m.block.centre = centre;
  m.block.height = c.height;
  m.block.theta = grid.theta;
  m.block.cell = grid.cell;
  m.block.support = c.support;
  m.block.spread = c.spread;
  m.block.grid = 0;
  m.block.a = ab.x();
  m.block.b = ab.y();
  m.observations = c.observations;
  m.agreeing = c.agreeing;
  m.last_seen = c.last_seen;
  m.confidence = double(c.agreeing) / c.observations * std::min(1.0, c.observations / 3.0);
  return m;
}

std::vector<MapBlock> BlockTerrainMap::blocksInMapFrame() const {
  std::vector<MapBlock> out;
  out.reserve(cells_.size());
  for (const auto& kv : cells_)
    out.push_back(toMapBlock(kv.second, grid_.cellCentre(kv.first.first, kv.first.second), grid_,
                             {kv.first.first, kv.first.second}));
  return out;
}

std::vector<MapBlock> BlockTerrainMap::blocksInRobotFrame() const {
  // The map grid seen from the robot: angle theta_map - yaw, lines moved by the robot's position
  // in the map grid's (u, v); normalised so theta is in [0, 90 deg) as the segmenter reports it.
  const Eigen::Vector2d t = grid_.toGrid({pose_.x, pose_.y});
  GridPose g = grid_;
  g.theta = grid_.theta - pose_.yaw;
  g.offset_x = grid_.offset_x - t.x();
  g.offset_y = grid_.offset_y - t.y();
  g = g.normalised();
  const PlanarPose to_robot = pose_.inverse();
  std::vector<MapBlock> out;
  out.reserve(cells_.size());
  for (const auto& kv : cells_) {
    const Eigen::Vector2d centre =
        to_robot.apply(grid_.cellCentre(kv.first.first, kv.first.second));
    out.push_back(toMapBlock(kv.second, centre, g, g.cellOf(centre)));
  }
  std::sort(out.begin(), out.end(), [](const MapBlock& x, const MapBlock& y) {
    return x.block.a != y.block.a ? x.block.a < y.block.a : x.block.b < y.block.b;
  });
  return out;
}

pcl::PointCloud<MapBlockPoint> BlockTerrainMap::toCloud(const HeightLevels& levels) const {
  pcl::PointCloud<MapBlockPoint> cloud;
  for (const MapBlock& m : blocksInMapFrame()) {
    MapBlockPoint p;
    p.x = static_cast<float>(m.block.centre.x());
    p.y = static_cast<float>(m.block.centre.y());
    p.z = p.height = static_cast<float>(m.block.height);
    p.level = static_cast<float>(levels.level(m.block.height));
    p.confidence = static_cast<float>(m.confidence);
    p.observations = static_cast<std::uint32_t>(m.observations);
    p.last_seen = static_cast<std::uint32_t>(m.last_seen);
    cloud.push_back(p);
  }
  return cloud;
}

}  // namespace pcl_terrain
