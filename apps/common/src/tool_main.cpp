#include <pcl_terrain/apps/tool_main.h>

#include <nlohmann/json.hpp>

#include <iostream>

namespace pcl_terrain::apps {

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // CLI11 would return its own codes; our tools promise 2 for every usage error
  }
  return std::nullopt;
}

int usageError(const std::string& tool, const std::string& message) {
  std::cerr << tool << ": " << message << "\nRun with --help for the options.\n";
  return 2;
}

bool reportInputErrors(const io::InputList& list, bool json, const std::string& tool) {
  for (const auto& [arg, reason] : list.errors) {
    if (json) std::cout << nlohmann::json{{"file", arg}, {"status", "error"}, {"error", reason}}.dump() << "\n";
    else std::cerr << tool << ": " << arg << ": " << reason << "\n";
  }
  return !list.errors.empty();
}

}  // namespace pcl_terrain::apps
