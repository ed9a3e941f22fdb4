/// \file input_files.cpp
/// \brief expandInputs(), shard() and parseShard().

#include "pcl_terrain/common/input_files.h"

#include "io_detail.h"

#include <sys/stat.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace pcl_terrain {
namespace io {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool matches(const std::string& filename, const std::vector<std::string>& suffixes) {
  const std::string name = lower(filename);
  for (const auto& s : suffixes)
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return true;
  return false;
}

void expandDirectory(const std::string& arg, const std::vector<std::string>& suffixes,
                     InputList& out) {
  std::vector<std::string> found;
  std::error_code ec;
  // Symlinked directories are followed, except into a directory that is already one of the current
  // path's ancestors (same device and inode: a loop). Files reached through several links are then
  // listed once, under their shortest path (then the first in name order), the same on every run.
  using Id = std::pair<dev_t, ino_t>;
  const auto identity = [](const fs::path& p, Id& id) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) return false;
    id = {st.st_dev, st.st_ino};
    return true;
  };
  std::vector<Id> ancestors(1);
  if (!identity(arg, ancestors[0])) ancestors.clear();
  std::vector<std::pair<std::string, Id>> candidates;
  fs::recursive_directory_iterator it(arg,
                                      fs::directory_options::skip_permission_denied |
                                          fs::directory_options::follow_directory_symlink,
                                      ec),
      end;
  for (; !ec && it != end; it.increment(ec)) {
    std::error_code fec;
    Id id;
    ancestors.resize(static_cast<std::size_t>(it.depth()) +
                     1);  // the walk's current path, this entry aside
    if (it->is_directory(fec)) {
      if (!identity(it->path(), id) ||
          std::find(ancestors.begin(), ancestors.end(), id) != ancestors.end())
        it.disable_recursion_pending();  // a loop: do not enter
      else
        ancestors.push_back(id);
      continue;
    }
    if (it->is_regular_file(fec) && matches(it->path().filename().string(), suffixes) &&
        identity(it->path(), id))
      candidates.emplace_back(it->path().string(), id);
  }
  // Of a file's paths the shortest (fewest components), then the first in name order.
  const auto depth = [](const std::string& p) { return std::count(p.begin(), p.end(), '/'); };
  std::sort(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
    const auto da = depth(a.first), db = depth(b.first);
    return da != db ? da < db : a.first < b.first;
  });
  std::map<Id, std::string> listed;  // file -> the path it is listed under
  std::size_t again = 0;
  std::string first_again, first_kept;
  for (const auto& [path, id] : candidates) {
    const auto [at, fresh] = listed.emplace(id, path);
    if (fresh) {
      found.push_back(path);
    } else if (again++ == 0) {
      first_again = path;
      first_kept = at->second;
    }
  }
  if (again > 0)
    out.notes.emplace_back(
        arg, std::to_string(again) +
                 (again == 1 ? " path is another link" : " paths are other links") +
                 " to a file already listed, taken once (e.g. '" + first_again + "' is '" +
                 first_kept + "')");
  if (ec) {
    out.errors.emplace_back(arg, "cannot read directory: " + ec.message());
    return;
  }
  if (found.empty()) {
    std::string list;
    for (const auto& s : suffixes) list += (list.empty() ? "" : ", ") + s;
    out.errors.emplace_back(arg, "no files with extension " + list + " in directory");
    return;
  }
  std::sort(found.begin(), found.end());
  out.files.insert(out.files.end(), found.begin(), found.end());
}

}  // namespace

InputList expandInputs(const std::vector<std::string>& args,
                       const std::vector<std::string>& extensions) {
  std::vector<std::string> suffixes;
  for (const auto& e : extensions)
    if (!e.empty()) suffixes.push_back(lower(e[0] == '.' ? e : "." + e));
  InputList out;
  for (const auto& arg : args) {
    std::error_code ec;
    const fs::file_status st = fs::status(arg, ec);
    if (ec && !detail::isNotFound(ec)) {
      out.errors.emplace_back(arg, ec.message());  // the OS's reason: a name too long, a loop
    } else if (ec || !fs::exists(st)) {
      out.errors.emplace_back(arg, "no such file or directory");
    } else if (fs::is_directory(st)) {
      expandDirectory(arg, suffixes, out);
    } else {
      out.files.push_back(arg);
    }
  }
  return out;
}

std::vector<std::string> shard(const std::vector<std::string>& files, int k, int n) {
  if (n < 1 || k < 0 || k >= n)
    throw std::invalid_argument("shard " + std::to_string(k) + "/" + std::to_string(n) +
                                ": need 0 <= k < N");
  std::vector<std::string> out;
  for (std::size_t i = static_cast<std::size_t>(k); i < files.size();
       i += static_cast<std::size_t>(n))
    out.push_back(files[i]);
  return out;
}

ShardSpec parseShard(const std::string& text) {
  const auto fail = [&]() {
    return std::invalid_argument("shard '" + text +
                                 "': need k/N with integers 0 <= k < N, e.g. 0/4");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw fail();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 9 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (!digits(a) || !digits(b)) throw fail();
  ShardSpec spec;
  spec.index = std::stoi(a);
  spec.count = std::stoi(b);
  if (spec.count < 1 || spec.index >= spec.count) throw fail();
  return spec;
}

}  // namespace io
}  // namespace pcl_terrain
