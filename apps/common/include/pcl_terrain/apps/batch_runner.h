#pragma once
/// \file batch_runner.h
/// \brief Runs one job per input on N threads and hands the results over in input order.

#include <cstddef>
#include <functional>
#include <string>

namespace pcl_terrain::apps {

/// \brief Calls work(i) for i in [0, count) on up to threads workers and emit(i, output) strictly
/// in increasing i, as soon as every earlier job is done. Output is the string work returned.
/// Results are therefore identical and identically ordered for any thread count.
/// \param threads number of workers; 0 or 1 runs everything on the calling thread
/// \param done optional callback after each finished job with the number finished so far
void runOrdered(std::size_t count, unsigned threads,
                const std::function<std::string(std::size_t)>& work,
                const std::function<void(std::size_t, const std::string&)>& emit,
                const std::function<void(std::size_t)>& done = {});

class ToolShell;

/// \brief What one input of a batch prints: its line (a JSON record with --json) and whether it
/// failed.
struct BatchLine {
  std::string text;  ///< \brief the readable line or the JSON record, without the newline
  /// \brief the input failed: the run exits 1; without --json the line goes to stderr
  bool failed = false;
};

/// \brief Prints one input's line as every tool does: a JSON record on stdout; in text mode a
/// failure as "tool: line" on stderr, anything else on stdout, control characters escaped
/// (printableLine) so that a file name cannot forge a line. A failure also marks the shell failed.
void printInputLine(ToolShell& shell, bool failed, const std::string& line);

/// \brief The batch loop of the tools that take independent inputs: work(i) for i in [0, count) on
/// shell.threads() workers, lines printed in input order (failures as "tool: line" on stderr unless
/// --json), the progress bar, the failure mark.
void runBatch(ToolShell& shell, std::size_t count,
              const std::function<BatchLine(std::size_t)>& work);
/// \brief runBatch() on \a threads workers instead of shell.threads() (1 for inputs that must be
/// processed in order, e.g. pcl_terrain_ground --sequence).
void runBatch(ToolShell& shell, std::size_t count, unsigned threads,
              const std::function<BatchLine(std::size_t)>& work);

}  // namespace pcl_terrain::apps
