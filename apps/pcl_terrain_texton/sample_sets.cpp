#include "sample_sets.h"

#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/preprocess.h>

#include <algorithm>
#include <iostream>
#include <map>

namespace pcl_terrain::texton::app {
namespace {

// Tile origins of a w x h image, row by row, remainder dropped; one origin (0, 0) when tile == 0.
std::vector<std::pair<int, int>> tileOrigins(int w, int h, int tile) {
  std::vector<std::pair<int, int>> o;
  if (tile <= 0) return {{0, 0}};
  for (int y = 0; y + tile <= h; y += tile)
    for (int x = 0; x + tile <= w; x += tile) o.push_back({x, y});
  return o;
}

// Groups per-tile samples into pairs of consecutive tiles when asked (pseudo-views).
template <typename Set>
void emit(std::vector<Set>& out, std::vector<Set>&& tiles, bool pair) {
  if (!pair) {
    for (auto& t : tiles) out.push_back(std::move(t));
    return;
  }
  for (std::size_t i = 0; i + 1 < tiles.size(); i += 2) {
    Set s = std::move(tiles[i]);
    for (auto& v : tiles[i + 1].views) s.views.push_back(std::move(v));
    s.name += "+";
    out.push_back(std::move(s));
  }
}

}  // namespace

std::vector<ImageSet> loadImageSets(const std::vector<ImageEntry>& entries, const InputOptions& in, int& failures) {
  std::vector<ImageSet> sets;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const auto& e : entries) {
    GrayImage img;
    try {
      img = loadGrayImage(e.path);
    } catch (const ImageError& err) {
      std::cerr << "error: " << err.what() << '\n';
      ++failures;
      continue;
    }
    const int longest = std::max(img.width, img.height);
    if (in.max_side > 0 && longest > in.max_side) img = downsample(img, static_cast<double>(longest) / in.max_side);
    const auto key = std::make_pair(e.label, in.views ? e.group : e.path);
    auto it = index.find(key);
    if (it == index.end()) {
      index[key] = sets.size();
      sets.push_back({e.label, in.views ? e.group : e.path, {std::move(img)}});
    } else {
      sets[it->second].views.push_back(std::move(img));
    }
  }
  return sets;
}

std::vector<ResponseSet> filterSets(const TextonClassifier& clf, const std::vector<ImageSet>& sets, const InputOptions& in) {
  std::vector<ResponseSet> out;
  for (const auto& s : sets) {
    std::vector<ResponseImage> rs;
    for (const auto& v : s.views) rs.push_back(clf.responses(v));
    int w = rs[0].width, h = rs[0].height;
    for (const auto& r : rs) {
      w = std::min(w, r.width);
      h = std::min(h, r.height);
    }
    std::vector<ResponseSet> tiles;
    for (const auto& [x, y] : tileOrigins(w, h, in.tile)) {
      ResponseSet t{s.label, s.name + (in.tile > 0 ? "@" + std::to_string(x) + "," + std::to_string(y) : ""), {}};
      for (const auto& r : rs) t.views.push_back(in.tile > 0 ? cropResponses(r, x, y, in.tile, in.tile) : r);
      tiles.push_back(std::move(t));
    }
    emit(out, std::move(tiles), in.pair_tiles);
  }
  return out;
}

std::vector<ImageSet> tileImageSets(const std::vector<ImageSet>& sets, const InputOptions& in, double factor) {
  std::vector<ImageSet> out;
  for (const auto& s : sets) {
    std::vector<GrayImage> vs;
    for (const auto& v : s.views) vs.push_back(downsample(v, factor));
    int w = vs[0].width, h = vs[0].height;
    for (const auto& v : vs) {
      w = std::min(w, v.width);
      h = std::min(h, v.height);
    }
    std::vector<ImageSet> tiles;
    for (const auto& [x, y] : tileOrigins(w, h, in.tile)) {
      ImageSet t{s.label, s.name, {}};
      for (const auto& v : vs) t.views.push_back(in.tile > 0 ? crop(v, x, y, in.tile, in.tile) : v);
      tiles.push_back(std::move(t));
    }
    emit(out, std::move(tiles), in.pair_tiles);
  }
  return out;
}

void splitHalves(const std::vector<ImageSet>& sets, std::vector<ImageSet>& train, std::vector<ImageSet>& test) {
  for (const auto& s : sets) {
    ImageSet r{s.label, s.name + "#right", {}}, l{s.label, s.name + "#left", {}};
    for (const auto& v : s.views) {
      const int half = v.width / 2;
      r.views.push_back(crop(v, half, 0, v.width - half, v.height));
      l.views.push_back(crop(v, 0, 0, half, v.height));
    }
    train.push_back(std::move(r));
    test.push_back(std::move(l));
  }
}

void splitAlternate(const std::vector<ImageSet>& sets, std::vector<ImageSet>& train, std::vector<ImageSet>& test) {
  std::map<std::string, int> seen;
  for (const auto& s : sets) (seen[s.label]++ % 2 == 0 ? train : test).push_back(s);
}

}  // namespace pcl_terrain::texton::app
