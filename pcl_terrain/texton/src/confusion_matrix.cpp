#include <pcl_terrain/texton/confusion_matrix.h>

#include <cstdio>
#include <set>
#include <sstream>

namespace pcl_terrain::texton {

void ConfusionMatrix::add(const std::string& truth, const std::string& predicted, int count) {
  counts_[truth][predicted] += count;
}

void ConfusionMatrix::add(const ConfusionMatrix& other) {
  for (const auto& [t, row] : other.counts_)
    for (const auto& [p, n] : row) add(t, p, n);
}

ConfusionMatrix ConfusionMatrix::grouped(const std::map<std::string, std::string>& group_of) const {
  const auto group = [&](const std::string& c) {
    const auto it = group_of.find(c);
    return it == group_of.end() ? c : it->second;
  };
  ConfusionMatrix g;
  for (const auto& [t, row] : counts_)
    for (const auto& [p, n] : row) g.add(group(t), group(p), n);
  return g;
}

std::vector<std::string> ConfusionMatrix::classes() const {
  std::set<std::string> s;
  for (const auto& [t, row] : counts_) {
    s.insert(t);
    for (const auto& [p, n] : row) s.insert(p);
  }
  return {s.begin(), s.end()};
}

int ConfusionMatrix::total() const {
  int n = 0;
  for (const auto& [t, row] : counts_)
    for (const auto& [p, c] : row) n += c;
  return n;
}

int ConfusionMatrix::count(const std::string& t, const std::string& p) const {
  const auto it = counts_.find(t);
  if (it == counts_.end()) return 0;
  const auto jt = it->second.find(p);
  return jt == it->second.end() ? 0 : jt->second;
}

double ConfusionMatrix::rate() const {
  int ok = 0;
  for (const auto& [t, row] : counts_) ok += count(t, t);
  const int n = total();
  return n > 0 ? static_cast<double>(ok) / n : 0.0;
}

double ConfusionMatrix::classRate(const std::string& c) const {
  const auto it = counts_.find(c);
  if (it == counts_.end()) return 0.0;
  int n = 0;
  for (const auto& [p, k] : it->second) n += k;
  return n > 0 ? static_cast<double>(count(c, c)) / n : 0.0;
}

std::string ConfusionMatrix::markdown() const {
  const auto cs = classes();
  std::ostringstream o;
  o << "| true \\ predicted |";
  for (const auto& c : cs) o << ' ' << c << " |";
  o << " rate |\n|---|";
  for (std::size_t i = 0; i <= cs.size(); ++i) o << "---|";
  o << '\n';
  for (const auto& t : cs) {
    if (!counts_.count(t)) continue;
    o << "| " << t << " |";
    for (const auto& p : cs) o << ' ' << count(t, p) << " |";
    char buf[32];
    std::snprintf(buf, sizeof buf, " %.1f %% |", 100.0 * classRate(t));
    o << buf << '\n';
  }
  return o.str();
}

std::string ConfusionMatrix::csv() const {
  const auto cs = classes();
  std::ostringstream o;
  o << "truth";
  for (const auto& c : cs) o << ',' << c;
  o << '\n';
  for (const auto& t : cs) {
    if (!counts_.count(t)) continue;
    o << t;
    for (const auto& p : cs) o << ',' << count(t, p);
    o << '\n';
  }
  return o.str();
}

}  // namespace pcl_terrain::texton
