#pragma once
/// \file progress_bar.h
/// \brief A one-line progress bar on stderr, shown only when stderr is a terminal.

#include <chrono>
#include <cstddef>

namespace pcl_terrain::apps {

/// \brief Redraws "[=====>    ] 12/40 files" on stderr at most 10 times a second; silent when
/// stderr is not a TTY (logs and pipes stay clean) or when disabled.
class ProgressBar {
 public:
  /// \brief A bar for total items; enabled only if stderr is a terminal and enabled is true.
  ProgressBar(std::size_t total, bool enabled = true);
  /// \brief Clears the line.
  ~ProgressBar();
  /// \brief Shows done of total items.
  void update(std::size_t done);
  /// \brief Erases the bar so that a normal line can be printed.
  void clear();

 private:
  std::size_t total_ = 0;
  bool active_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace pcl_terrain::apps
