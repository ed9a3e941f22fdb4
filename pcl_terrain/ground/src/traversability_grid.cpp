#include "pcl_terrain/ground/traversability_grid.h"

#include <pcl_terrain/common/angles.h>

#include <pcl/PCLPointField.h>

#include <cstdio>
#include <cstring>

namespace pcl_terrain {

std::size_t TraversabilityGrid::observedCells() const {
  std::size_t n = 0;
  for (const GroundCell& c : cells) n += c.points > 0;
  return n;
}

std::size_t TraversabilityGrid::passableCells() const {
  std::size_t n = 0;
  for (const GroundCell& c : cells) n += c.passable;
  return n;
}

Eigen::Vector3d TraversabilityGrid::cellCentre(std::uint32_t cell) const {
  const Eigen::Vector2d xy = layout.centre(cell) + sensor_position.head<2>();
  const GroundCell& g = cells[cell];
  return {xy.x(), xy.y(), g.has_plane ? g.plane.at(xy.x(), xy.y()) : 0.0};
}

std::uint32_t TraversabilityGrid::cellAt(double x, double y) const {
  return layout.cellOf(static_cast<float>(x - sensor_position.x()),
                       static_cast<float>(y - sensor_position.y()));
}

namespace {
// The PCD record of one cell after its x, y, z (float32 or float64, written ahead of it); offsets
// below follow this layout.
struct CellRecord {
  float step, incline, roughness;
  std::uint32_t points, ground_points;
  std::uint16_t ring, sector;
  std::uint8_t cell_class, passable, pad[2];
};
static_assert(sizeof(CellRecord) == 28, "packed cell record");

pcl::PCLPointField field(const char* name, std::size_t offset, std::uint8_t type) {
  pcl::PCLPointField f;
  f.name = name;
  f.offset = static_cast<std::uint32_t>(offset);
  f.datatype = type;
  f.count = 1;
  return f;
}

template <typename T>
void append(std::vector<std::uint8_t>& data, const T& value) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(&value);
  data.insert(data.end(), bytes, bytes + sizeof(T));
}
}  // namespace

pcl::PCLPointCloud2 gridToCloud(const TraversabilityGrid& grid,
                                const Eigen::Vector3d& input_offset) {
  using F = pcl::PCLPointField;
  const Eigen::Vector3d offset = grid.origin_offset + input_offset;
  const bool wide = !offset.isZero();
  const std::size_t xyz = wide ? 24 : 12;
  const std::uint8_t type = wide ? F::FLOAT64 : F::FLOAT32;
  pcl::PCLPointCloud2 cloud;
  cloud.fields = {field("x", 0, type),
                  field("y", xyz / 3, type),
                  field("z", 2 * xyz / 3, type),
                  field("step", xyz + offsetof(CellRecord, step), F::FLOAT32),
                  field("incline", xyz + offsetof(CellRecord, incline), F::FLOAT32),
                  field("roughness", xyz + offsetof(CellRecord, roughness), F::FLOAT32),
                  field("points", xyz + offsetof(CellRecord, points), F::UINT32),
                  field("ground_points", xyz + offsetof(CellRecord, ground_points), F::UINT32),
                  field("ring", xyz + offsetof(CellRecord, ring), F::UINT16),
                  field("sector", xyz + offsetof(CellRecord, sector), F::UINT16),
                  field("class", xyz + offsetof(CellRecord, cell_class), F::UINT8),
                  field("passable", xyz + offsetof(CellRecord, passable), F::UINT8)};
  cloud.point_step = static_cast<std::uint32_t>(xyz + sizeof(CellRecord));
  cloud.height = 1;
  cloud.is_dense = true;
  for (std::uint32_t c = 0; c < grid.cells.size(); ++c) {
    const GroundCell& g = grid.cells[c];
    if (g.points == 0) continue;
    const Eigen::Vector3d p =
        wide ? grid.worldOf(grid.cellCentre(c), input_offset) : grid.cellCentre(c);
    for (int k = 0; k < 3; ++k) {
      if (wide)
        append(cloud.data, p[k]);
      else
        append(cloud.data, static_cast<float>(p[k]));
    }
    CellRecord r{};
    r.step = static_cast<float>(g.step);
    r.incline = static_cast<float>(rad2deg(g.incline));
    r.roughness = static_cast<float>(g.roughness);
    r.points = g.points;
    r.ground_points = g.ground_points;
    r.ring = static_cast<std::uint16_t>(grid.layout.ringOf(c));
    r.sector = static_cast<std::uint16_t>(grid.layout.sectorOf(c));
    r.cell_class = static_cast<std::uint8_t>(g.cell_class);
    r.passable = g.passable ? 1 : 0;
    append(cloud.data, r);
  }
  cloud.width = static_cast<std::uint32_t>(cloud.data.size() / cloud.point_step);
  cloud.row_step = cloud.point_step * cloud.width;
  return cloud;
}

std::string gridToCsv(const TraversabilityGrid& grid, const Eigen::Vector3d& input_offset) {
  const Eigen::Vector3d offset = grid.origin_offset + input_offset;
  std::string out =
      "ring,sector,x_m,y_m,z_m,class,passable,step_m,incline_deg,roughness_m,points,ground_points,"
      "blocking_points,"
      "plane_a,plane_b,plane_c\n";
  char line[512];
  for (std::uint32_t c = 0; c < grid.cells.size(); ++c) {
    const GroundCell& g = grid.cells[c];
    if (g.points == 0) continue;
    const Eigen::Vector3d p =
        offset.isZero() ? grid.cellCentre(c) : grid.worldOf(grid.cellCentre(c), input_offset);
    std::snprintf(
        line, sizeof(line), "%d,%d,%.3f,%.3f,%.3f,%s,%d,%.3f,%.2f,%.4f,%u,%u,%u,%.6f,%.6f,%.4f\n",
        grid.layout.ringOf(c), grid.layout.sectorOf(c), p.x(), p.y(), p.z(), toString(g.cell_class),
        g.passable ? 1 : 0, g.step, rad2deg(g.incline), g.roughness, g.points, g.ground_points,
        g.blocking_points, g.plane.a, g.plane.b, g.plane.c);
    out += line;
  }
  return out;
}

}  // namespace pcl_terrain
