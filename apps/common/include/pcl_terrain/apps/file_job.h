#pragma once
/// \file file_job.h
/// \brief What the tools' per-file jobs share: marking a file's outcome failed, and the one
/// library object per worker thread that every file of a batch reuses.

#include <pcl_terrain/common/status.h>

#include <memory>
#include <string>

namespace pcl_terrain::apps {

/// \brief outcome with its result marked Status::Error for reason (any outcome whose `result` has
/// `status` and `error`).
template <typename Outcome>
Outcome failed(Outcome outcome, const std::string& reason) {
  outcome.result.status = Status::Error;
  outcome.result.error = reason;
  return outcome;
}

/// \brief This thread's object, made by make() for job on first use and kept while the job is the
/// same. Made per file, a classifier or segmentation grows fresh buffers for every frame, and
/// time_ms then counts the page faults of growing them (2-3x, up to 5x the benchmark on a
/// 124k-point scan); kept, only a thread's first file grows them, and in a sequence its priors
/// serve the next file. Each call site has its own object (make's type is its own lambda).
template <typename Job, typename Make>
auto& perThread(const Job& job, Make make) {
  using Object = typename decltype(make())::element_type;
  thread_local const Job* owner = nullptr;
  thread_local std::unique_ptr<Object> object;
  if (!object || owner != &job) {
    object = make();
    owner = &job;
  }
  return *object;
}

}  // namespace pcl_terrain::apps
