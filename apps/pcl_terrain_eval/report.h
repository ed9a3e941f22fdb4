#pragma once
// The seeds' tables from evaluated records: seed 000 Table 4 and Tables 7/8, seed 001 Table 1,
// a five-class confusion matrix, as JSON (the single source) rendered to Markdown and CSV.
#include "manifest.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// Which methods to report and their roles.
struct ReportSpec {
  std::vector<std::string> methods;  // in column order, e.g. hough@45, hough@15, hough@9, ransac
  std::string drive_method;          // Table 4 (the seed uses 45 deg)
  std::string fine_method;           // confusion matrix, Table 1
  std::string baseline;              // "ransac" or empty
};

/// Median of the values (0 for none).
double median(std::vector<double> values);

/// Every table as JSON.
nlohmann::json buildReport(const std::vector<Record>& records, const ReportSpec& spec);
/// Markdown rendering of buildReport().
std::string toMarkdown(const nlohmann::json& report);
/// One CSV row per snapshot and method.
std::string toCsv(const std::vector<Record>& records, const ReportSpec& spec);

}  // namespace pcl_terrain::apps
