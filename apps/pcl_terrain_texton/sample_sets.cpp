#include "sample_sets.h"

#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/preprocess.h>

#include <algorithm>
#include <filesystem>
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

ColourImage shrink(const ColourImage& img, double factor) {
  ColourImage out;
  for (int c = 0; c < 3; ++c) out.rgb[c] = downsample(img.rgb[c], factor);
  return out;
}

ColourImage cropColour(const ColourImage& img, int x, int y, int w, int h) {
  ColourImage out;
  for (int c = 0; c < 3; ++c) out.rgb[c] = crop(img.rgb[c], x, y, w, h);
  return out;
}

}  // namespace

void reportError(ToolShell& shell, const std::string& file, const std::exception& e) {
  const std::string what = e.what(), prefix = file + ": ";
  shell.reportFailure(file, what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
}

std::vector<ImageSet> loadImageSets(ToolShell& shell, const std::vector<ImageEntry>& entries,
                                    const InputOptions& in) {
  std::vector<ImageSet> sets;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const auto& e : entries) {
    ColourImage img;
    try {
      img = loadColourImage(e.path);
    } catch (const ImageError& err) {
      reportError(shell, e.path, err);
      continue;
    }
    applyMaxSide(in, img);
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

std::vector<ImageSet> loadClassDirectory(ToolShell& shell, const std::string& dir,
                                         const InputOptions& in, std::size_t* files) {
  std::vector<std::string> empty;
  const auto entries = scanClassDirectory(dir, in.views, &empty);
  for (const auto& e : empty) shell.reportFailure(e, "class folder has no PNG/JPEG image");
  if (files) *files = entries.size();
  return loadImageSets(shell, entries, in);
}

std::vector<std::string> listInputs(ToolShell& shell, const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& input : inputs) {
    try {
      const auto list = listImages(input);
      if (list.empty()) shell.reportFailure(input, "no PNG/JPEG image in directory");
      files.insert(files.end(), list.begin(), list.end());
    } catch (const std::exception& e) {
      reportError(shell, input, e);
    }
  }
  return files;
}

std::vector<ImageSet> loadInputs(ToolShell& shell, const std::vector<std::string>& inputs,
                                 const InputOptions& in) {
  std::vector<ImageEntry> entries;
  for (const auto& f : listInputs(shell, inputs)) {
    const std::filesystem::path p(f);
    std::string stem = p.stem().string();
    const auto us = stem.find_last_of('_');
    if (in.views && us != std::string::npos && us > 0) stem = stem.substr(0, us);
    entries.push_back({f, p.parent_path().string(), (p.parent_path() / stem).string()});
  }
  return loadImageSets(shell, entries, in);
}

std::vector<MapSet> mapSets(const TextonClassifier& clf, const std::vector<ImageSet>& sets,
                            const InputOptions& in) {
  std::vector<MapSet> out;
  for (const auto& s : sets) {
    std::vector<FeatureMaps> ms;
    for (const auto& v : s.views) ms.push_back(clf.maps(v));
    int w = ms[0].width, h = ms[0].height;
    for (const auto& m : ms) {
      w = std::min(w, m.width);
      h = std::min(h, m.height);
    }
    std::vector<MapSet> tiles;
    for (const auto& [x, y] : tileOrigins(w, h, in.tile)) {
      MapSet t{s.label,
               s.name + (in.tile > 0 ? "@" + std::to_string(x) + "," + std::to_string(y) : ""),
               {}};
      for (const auto& m : ms)
        t.views.push_back(in.tile > 0 ? cropMaps(m, x, y, in.tile, in.tile) : m);
      tiles.push_back(std::move(t));
    }
    emit(out, std::move(tiles), in.pair_tiles);
  }
  return out;
}

std::vector<ImageSet> tileImageSets(const std::vector<ImageSet>& sets, const InputOptions& in,
                                    double factor) {
  std::vector<ImageSet> out;
  for (const auto& s : sets) {
    std::vector<ColourImage> vs;
    for (const auto& v : s.views) vs.push_back(factor > 1.0 ? shrink(v, factor) : v);
    int w = vs[0].width(), h = vs[0].height();
    for (const auto& v : vs) {
      w = std::min(w, v.width());
      h = std::min(h, v.height());
    }
    std::vector<ImageSet> tiles;
    for (const auto& [x, y] : tileOrigins(w, h, in.tile)) {
      ImageSet t{s.label, s.name, {}};
      for (const auto& v : vs)
        t.views.push_back(in.tile > 0 ? cropColour(v, x, y, in.tile, in.tile) : v);
      tiles.push_back(std::move(t));
    }
    emit(out, std::move(tiles), in.pair_tiles);
  }
  return out;
}

Protocol splitHalves(const std::vector<ImageSet>& sets) {
  Protocol pr;
  pr.photo_disjoint = false;
  Split sp;
  sp.name = "half";
  for (const auto& s : sets) {
    ImageSet r{s.label, s.name + "#right", {}}, l{s.label, s.name + "#left", {}};
    for (const auto& v : s.views) {
      const int half = v.width() / 2;
      r.views.push_back(cropColour(v, half, 0, v.width() - half, v.height()));
      l.views.push_back(cropColour(v, 0, 0, half, v.height()));
    }
    sp.train.push_back(pr.samples.size());
    pr.samples.push_back(std::move(r));
    sp.test.push_back(pr.samples.size());
    pr.samples.push_back(std::move(l));
  }
  pr.splits.push_back(std::move(sp));
  return pr;
}

Protocol splitAlternate(std::vector<ImageSet> sets) {
  Protocol pr;
  Split sp;
  sp.name = "alternate";
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < sets.size(); ++i)
    (seen[sets[i].label]++ % 2 == 0 ? sp.train : sp.test).push_back(i);
  pr.samples = std::move(sets);
  pr.splits.push_back(std::move(sp));
  return pr;
}

Protocol splitRandom(std::vector<ImageSet> sets, int train_per_class, std::uint32_t first_seed,
                     int repeats) {
  std::vector<std::string> labels;
  for (const auto& s : sets) labels.push_back(s.label);
  Protocol pr;
  for (int r = 0; r < repeats; ++r) {
    const std::uint32_t seed = first_seed + static_cast<std::uint32_t>(r);
    const std::vector<bool> is_train = randomSplit(labels, train_per_class, seed);
    Split sp;
    sp.name = "random seed " + std::to_string(seed);
    for (std::size_t i = 0; i < sets.size(); ++i) (is_train[i] ? sp.train : sp.test).push_back(i);
    pr.splits.push_back(std::move(sp));
  }
  pr.samples = std::move(sets);
  return pr;
}

}  // namespace pcl_terrain::texton::app
