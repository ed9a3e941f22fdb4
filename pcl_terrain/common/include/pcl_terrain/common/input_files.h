#pragma once
/// \file input_files.h
/// \brief Turning command-line inputs (files and directories) into a stable list of files, and
///        splitting that list across the jobs of an array (`--shard k/N`).

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain {
namespace io {

/// \brief The files to process and the inputs that could not be expanded.
struct InputList {
  std::vector<std::string> files;  ///< in argument order, directories expanded sorted
  std::vector<std::pair<std::string, std::string>>
      errors;  ///< (argument, reason) for unusable arguments
  /// \brief (argument, remark) for inputs left out on purpose: files a directory reaches again
  /// through other links, taken once (issue 26: 300 links to one file gave one result, silently)
  std::vector<std::pair<std::string, std::string>> notes;
};

/// \brief Expands files and directories into a list of files.
///
/// A file argument is taken as given, whatever its extension (the loader then reports an
/// unsupported one). A directory is searched recursively for regular files whose name ends in one
/// of \a extensions (case-insensitive, e.g. ".pcd", ".pcd.bin"); its files are sorted by path, so
/// every run and every shard sees the same order. Directory symlinks are followed, but never into
/// one of the current path's own ancestors (same device and inode), so a link loop ends; a file
/// reached through several links is listed once, under its shortest path (then the first in name
/// order). Errors: a missing path gives "no such file or directory"; a directory without matching
/// files gives "no files with extension ..." so an empty batch is never silent. \param[in] args
/// paths as typed by the user \param[in] extensions accepted name endings for directory entries,
/// with or without the leading dot
InputList expandInputs(const std::vector<std::string>& args,
                       const std::vector<std::string>& extensions);

/// \brief The \a k-th of \a n shards: files k, k+n, k+2n, ... (0-based), order kept.
///
/// Round-robin rather than contiguous blocks so shards stay balanced when the sorted list mixes
/// small and large files; the union of shards 0..n-1 is the whole list, each file exactly once.
/// \throws std::invalid_argument unless 0 <= k < n
std::vector<std::string> shard(const std::vector<std::string>& files, int k, int n);

/// \brief A parsed `k/N` shard specification.
struct ShardSpec {
  int index = 0;  ///< k, 0-based
  int count = 1;  ///< N, number of shards (>= 1)
};

/// \brief Parses "k/N" (e.g. "0/4") with 0 <= k < N.
/// \throws std::invalid_argument with a message naming the text, e.g.
///         "shard '4/4': need k/N with integers 0 <= k < N"
ShardSpec parseShard(const std::string& text);

}  // namespace io
}  // namespace pcl_terrain
