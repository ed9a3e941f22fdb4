#pragma once
// pcl_terrain_ground --classified: the input LAS given back with the ground's class.
#include <pcl_terrain/common/las_file.h>

#include <pcl/types.h>

#include <string>

namespace pcl_terrain::apps {

/// \brief --nonground-class keep: the other points keep the class they had.
constexpr int kKeepClass = -1;

/// \brief Parses --nonground-class: "keep" (kKeepClass) or an ASPRS class 0-31 (every point
/// format holds it); throws std::invalid_argument naming the option otherwise.
int parseNongroundClass(const std::string& text);

/// \brief Writes \a output (atomically): the LAS input \a las (as io::loadCheckedCloud read it)
/// byte for byte except each point's class, 2 (ASPRS ground) at \a ground, \a nonground_class (or
/// the point's own with kKeepClass) elsewhere. \param[in] ground indices into the input's points
/// (io::loadCloud reads one per record, in order) \return false with the reason: not a LAS input
/// (\a las empty), a write error
bool writeClassifiedCopy(const io::LasFile& las, const std::string& output,
                         const pcl::Indices& ground, int nonground_class, std::string& error);

}  // namespace pcl_terrain::apps
