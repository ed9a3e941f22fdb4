#include "pcl_terrain/apps/tool_plugin.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

namespace pcl_terrain::apps {

namespace {

/// \brief Where a plugin may be: beside the binary, then the installed folder relative to it.
std::vector<std::filesystem::path> pluginFolders() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const std::filesystem::path bin = exe.parent_path();
  return {bin, (bin / PCL_TERRAIN_PLUGIN_DIR_FROM_BIN).lexically_normal()};
}

}  // namespace

void* toolPluginSymbol(const std::string& library, const std::string& symbol, std::string& error) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;  // loaded once, kept for the process
  std::lock_guard<std::mutex> lock(mutex);
  void*& handle = handles[library];
  std::string tried;
  if (!handle) {
    for (const std::filesystem::path& folder : pluginFolders()) {
      const std::filesystem::path file = folder / ("lib" + library + ".so");
      std::error_code ec;
      if (!std::filesystem::exists(file, ec)) {
        tried += (tried.empty() ? "" : ", ") + file.string();
        continue;
      }
      handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* why = dlerror();
        error = "cannot load the plugin '" + file.string() + "': " + (why ? why : "?");
        return nullptr;
      }
      break;
    }
  }
  if (!handle) {
    error = "the plugin lib" + library + ".so is not installed (looked for " + tried + ")";
    return nullptr;
  }
  void* address = dlsym(handle, symbol.c_str());
  if (!address) error = "the plugin lib" + library + ".so has no " + symbol;
  return address;
}

}  // namespace pcl_terrain::apps
