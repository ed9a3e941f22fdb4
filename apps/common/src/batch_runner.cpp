#include "pcl_terrain/apps/batch_runner.h"

#include "pcl_terrain/apps/tool_shell.h"
#include "pcl_terrain/apps/printable_text.h"

#include <iostream>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace pcl_terrain::apps {

void runOrdered(std::size_t count, unsigned threads,
                const std::function<std::string(std::size_t)>& work,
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

void printInputLine(ToolShell& shell, bool failed, const std::string& line) {
  if (failed) shell.markFailed();
  if (shell.json())
    std::cout << line << "\n";
  else if (failed)
    std::cerr << shell.name() << ": " << printableLine(line) << "\n";
  else
    std::cout << printableLine(line) << "\n";
}

void runBatch(ToolShell& shell, std::size_t count,
              const std::function<BatchLine(std::size_t)>& work) {
  runBatch(shell, count, shell.threads(), work);
}

void runBatch(ToolShell& shell, std::size_t count, unsigned threads,
              const std::function<BatchLine(std::size_t)>& work) {
  std::vector<char> failed(count, 0);
  const auto progress = shell.progress(count);
  runOrdered(
      count, threads,
      [&](std::size_t i) {
        BatchLine line = work(i);
        failed[i] = line.failed ? 1 : 0;
        return std::move(line.text);
      },
      [&](std::size_t i, const std::string& text) {
        progress->clear();
        printInputLine(shell, failed[i] != 0, text);
      },
      [&](std::size_t done) { progress->update(done); });
  progress->clear();
  std::cout.flush();
}

}  // namespace pcl_terrain::apps
