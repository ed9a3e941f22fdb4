#include "eval_report.h"
#include <pcl_terrain/apps/printable_text.h>

#include <pcl_terrain/common/cloud_io.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pcl_terrain::texton::app {
namespace {

std::string pct(double r) {
  char b[16];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * r);
  return b;
}

bool writeText(ToolShell& shell, const std::string& path, const std::string& text) {
  std::string error;
  // The shared writer checks close() too: the check before the flush let a full disk replace
  // the old file with 0 bytes, exit 0 (issue 30).
  const bool ok = io::writeTextAtomically(path, text, error);
  if (!ok) shell.reportFailure(path, "cannot write (" + error + ")");
  return ok;
}

bool parentExists(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  return parent.empty() || std::filesystem::is_directory(parent, ec);
}

}  // namespace

std::map<std::string, std::string> parseGroups(const std::vector<std::string>& groups) {
  std::map<std::string, std::string> out;
  for (const auto& g : groups) {
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == g.size())
      throw std::invalid_argument("--group '" + g + "' is not NAME=CLASS,CLASS,...");
    std::stringstream ss(g.substr(eq + 1));
    for (std::string c; std::getline(ss, c, ',');) {
      if (c.empty()) continue;
      if (out.count(c)) throw std::invalid_argument("--group: class '" + c + "' is in two groups");
      out[c] = g.substr(0, eq);
    }
  }
  return out;
}

bool outputsWritable(ToolShell& shell, const EvalArgs& a) {
  for (const std::string& f : {a.csv, a.markdown})
    if (!f.empty() && !parentExists(f)) {
      shell.reportFailure(f, "cannot write (directory " +
                                 std::filesystem::path(f).parent_path().string() +
                                 " does not exist)");
      return false;
    }
  return true;
}

void report(ToolShell& shell, const EvalArgs& a, const std::string& title,
            const std::vector<std::string>& names, const std::vector<SplitOutcome>& outcomes,
            const std::string& warning) {
  ConfusionMatrix pooled;
  std::vector<double> rates;
  double train_ms = 0.0, test_ms = 0.0;
  bool failed = false;
  for (const auto& o : outcomes) {
    if (o.status != Status::Ok) {
      failed = true;
      continue;
    }
    pooled.add(o.cm);
    rates.push_back(o.cm.rate());
    train_ms += o.train_ms;
    test_ms += o.test_ms;
  }
  double mean = 0.0, sd = 0.0;
  for (double r : rates) mean += r / rates.size();
  for (double r : rates)
    sd += rates.size() > 1 ? (r - mean) * (r - mean) / (rates.size() - 1) : 0.0;
  sd = std::sqrt(sd);
  const auto group_of = parseGroups(a.groups);
  const ConfusionMatrix grouped = pooled.grouped(group_of);
  if (failed) shell.markFailed();
  if (shell.json()) {
    nlohmann::json j = shell.record();
    j.update({{"what", title},
              {"method", a.method},
              {"rate", mean},
              {"rate_sd", sd},
              {"splits", rates.size()},
              {"classifications", pooled.total()},
              {"train_ms_mean", rates.empty() ? 0.0 : train_ms / rates.size()},
              {"test_ms_mean", rates.empty() ? 0.0 : test_ms / rates.size()}});
    for (std::size_t i = 0; i < outcomes.size(); ++i)
      j["split_rates"][names[i]] = outcomes[i].status == Status::Ok
                                       ? nlohmann::json(outcomes[i].cm.rate())
                                       : nlohmann::json(nullptr);
    for (const auto& c : pooled.classes()) j["class_rates"][c] = pooled.classRate(c);
    if (!group_of.empty()) {
      j["group_rate"] = grouped.rate();
      for (const auto& g : grouped.classes()) j["group_class_rates"][g] = grouped.classRate(g);
    }
    if (!warning.empty()) j["warning"] = warning;
    shell.emit(j);
  } else {
    if (!warning.empty()) std::printf("warning: %s\n", warning.c_str());
    std::printf("%s\n", title.c_str());
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      const auto& o = outcomes[i];
      if (o.status != Status::Ok)
        std::printf("  %s: training failed\n", apps::printableLine(names[i]).c_str());
      else
        std::printf("  %s: %s (%zu training / %zu test samples) [train %.1f s, test %.1f s]\n",
                    apps::printableLine(names[i]).c_str(), pct(o.cm.rate()).c_str(),
                    o.train_samples, o.test_samples, o.train_ms / 1000.0, o.test_ms / 1000.0);
    }
    if (rates.size() > 1)
      std::printf(
          "recognition rate: %s mean, sd %.1f points over %zu splits (%d classifications pooled)\n",
          pct(mean).c_str(), 100.0 * sd, rates.size(), pooled.total());
    else
      std::printf("recognition rate: %s (%d samples)\n", pct(mean).c_str(), pooled.total());
    for (const auto& c : pooled.classes())
      std::printf("  %-16s %s\n", c.c_str(), pct(pooled.classRate(c)).c_str());
    if (!group_of.empty()) {
      std::printf("group rate: %s (a prediction in the true class's group counts as right)\n",
                  pct(grouped.rate()).c_str());
      for (const auto& g : grouped.classes())
        std::printf("  %-16s %s\n", g.c_str(), pct(grouped.classRate(g)).c_str());
    }
    std::printf("\n%s\n", pooled.markdown().c_str());
  }
  std::fflush(stdout);
  if (!a.csv.empty()) writeText(shell, a.csv, pooled.csv());
  if (!a.markdown.empty()) {
    std::string md = "# " + title + "\n\n";
    if (!warning.empty()) md += "warning: " + warning + "\n\n";
    md += "recognition rate: " + pct(mean) +
          (rates.size() > 1 ? " (mean of " + std::to_string(rates.size()) + " splits)" : "") +
          "\n\n" + pooled.markdown();
    writeText(shell, a.markdown, md);
  }
}

}  // namespace pcl_terrain::texton::app
