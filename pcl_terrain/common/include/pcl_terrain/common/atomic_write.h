#pragma once
/// \file atomic_write.h
/// \brief Every file the toolkit writes goes through a temporary in the same directory and a
/// rename, so readers (and a later run after a kill -9 or a full disk) never see half a file: the
/// destination holds either the old content or the new.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <functional>
#include <string>

namespace pcl_terrain {
namespace io {

/// \brief Writes a file through a temporary in the same directory and renames it into place, so
///        readers never see a half-written \a path.
/// \param[in] writer writes the whole content to the temporary path it is given; returns false on
/// failure
///            (exceptions are caught and count as failure)
/// \return false with \a error set if the writer or the rename failed; the temporary is removed
/// then \note Temporaries of \a path left by a writer that was killed (its process gone) are
/// removed first.
bool writeFileAtomically(const std::string& path,
                         const std::function<bool(const std::string& tmp_path)>& writer,
                         std::string& error);

/// \brief Whether writeFileAtomically(path) can succeed, asked before any work starts (issue 30:
/// map --save-rules into a missing directory failed after every frame and the training): the
/// directory exists, is a directory and is writable, and path is not a directory.
/// \return false with the reason ("output directory 'd' does not exist", "output path is a
/// directory", "output directory 'd' is not writable: Permission denied") in \a error
bool checkOutputFile(const std::string& path, std::string& error);

/// \brief Writes text (e.g. JSON, CSV, Markdown) through writeFileAtomically().
/// \return false with the reason in \a error on failure; \a path is then left as it was
bool writeTextAtomically(const std::string& path, const std::string& text, std::string& error);

/// \brief Saves a labelled cloud as a binary PCD through writeFileAtomically().
/// \return false with the reason in \a error on failure; \a path is then left as it was
bool savePcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZL>& cloud,
                       std::string& error);
/// \brief Saves an xyz cloud as a binary PCD through writeFileAtomically().
bool savePcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                       std::string& error);

}  // namespace io
}  // namespace pcl_terrain
