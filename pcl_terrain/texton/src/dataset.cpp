#include <pcl_terrain/texton/dataset.h>

#include <pcl_terrain/texton/image_io.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <stdexcept>

namespace fs = std::filesystem;

namespace pcl_terrain::texton {

std::vector<ImageEntry> scanClassDirectory(const std::string& dir, bool group_views,
                                           std::vector<std::string>* empty_classes) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a directory");
  std::vector<fs::path> classes;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory()) classes.push_back(e.path());
  if (ec) throw std::runtime_error(dir + ": " + ec.message());
  std::sort(classes.begin(), classes.end());
  std::vector<ImageEntry> out;
  for (const auto& c : classes) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(c, ec))
      if (e.is_regular_file() && hasImageExtension(e.path().string())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty() && empty_classes) empty_classes->push_back(c.string());
    for (const auto& f : files) {
      std::string stem = f.stem().string();
      if (group_views) {
        const auto us = stem.find_last_of('_');
        if (us != std::string::npos && us > 0) stem = stem.substr(0, us);
      }
      out.push_back({f.string(), c.filename().string(), stem});
    }
  }
  return out;
}

std::vector<bool> randomSplit(const std::vector<std::string>& labels, int train_per_class,
                              std::uint32_t seed) {
  std::map<std::string, std::vector<std::size_t>>
      members;  // sorted classes: the draws do not depend on input order of classes
  for (std::size_t i = 0; i < labels.size(); ++i) members[labels[i]].push_back(i);
  std::mt19937 rng(seed);
  std::vector<bool> train(labels.size(), false);
  for (auto& [label, idx] : members) {
    for (std::size_t i = idx.size(); i > 1; --i) std::swap(idx[i - 1], idx[rng() % i]);
    const std::size_t n = idx.size();
    std::size_t k = train_per_class > 0 ? static_cast<std::size_t>(train_per_class) : n / 2;
    if (n >= 2) k = std::min(k, n - 1);
    k = std::min(std::max<std::size_t>(k, 1), n);
    for (std::size_t j = 0; j < k; ++j) train[idx[j]] = true;
  }
  return train;
}

std::vector<std::string> listImages(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec)) && !fs::exists(path, ec))
    throw std::runtime_error(path + ": no such file or directory");
  // A file that is not a directory goes to the loader, which names why it cannot be read (a FIFO,
  // a device: "not a regular file") without opening it.
  if (!fs::is_directory(path, ec)) return {path};
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(path, ec))
    if (e.is_regular_file() && hasImageExtension(e.path().string()))
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace pcl_terrain::texton
