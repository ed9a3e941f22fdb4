#pragma once
/// \file text_file.h
/// \brief Reading a whole small file (JSON, JSON Lines, models, rules, manifests) the one safe way.

#include <cstddef>
#include <string>

namespace pcl_terrain::io {

/// \brief Largest file readTextFile() reads unless told otherwise [bytes] (64 MiB).
constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;

/// \brief Reads the whole of a regular file (never a FIFO, device or directory, which could block
/// or never end) of at most max_bytes into text. \return false with a reason in error ("file not
/// found", "not a regular file", "is a directory",
///         "larger than N bytes", "cannot read: ...")
bool readTextFile(const std::string& path, std::string& text, std::string& error,
                  std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace pcl_terrain::io
