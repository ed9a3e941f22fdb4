#include <pcl_terrain/sim/label.h>

namespace pcl_terrain::sim {}  // namespace pcl_terrain::sim
