#include "pcl_terrain/apps/batch_runner.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace pcl_terrain::apps {

void runOrdered(std::size_t count, unsigned threads, const std::function<std::string(std::size_t)>& work,
                const std::function<void(std::size_t, const std::string&)>& emit,
                const std::function<void(std::size_t)>& done) {
  if (threads <= 1 || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      emit(i, work(i));
      if (done) done(i + 1);
    }
    return;
  }
  std::vector<std::optional<std::string>> outputs(count);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable ready;
  std::size_t finished = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      std::string out = work(i);
      std::lock_guard<std::mutex> lock(mutex);
      outputs[i] = std::move(out);
      ++finished;
      ready.notify_one();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads && t < count; ++t) pool.emplace_back(worker);
  // The calling thread prints: results leave in input order whatever order they finish in.
  for (std::size_t i = 0; i < count; ++i) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return outputs[i].has_value(); });
    std::string out = std::move(*outputs[i]);
    outputs[i].reset();
    const std::size_t finished_now = finished;
    lock.unlock();
    emit(i, out);
    if (done) done(finished_now);
  }
  for (auto& t : pool) t.join();
}

}  // namespace pcl_terrain::apps
