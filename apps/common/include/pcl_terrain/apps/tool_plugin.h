#pragma once
// What only some runs of a tool need lives in a plugin of its own, loaded the first time it is
// asked for (issue 28): the pictures (lib<tool>_pictures.so: VTK's rendering, OpenGL and X11, some
// 50 shared libraries) and eval's PCL baselines (libpcl_terrain_eval_baselines.so: PCL's
// segmentation and every algorithm library under it, 128,000 relocations). A tool that linked them
// paid for loading them on every run, --version included.
#include <string>

namespace pcl_terrain::apps {

/// \brief The address of \a symbol in the tool plugin \a library ("pcl_terrain_ground_pictures"
///        for libpcl_terrain_ground_pictures.so), loaded on first use from beside the tool's
///        binary (a build tree) or from the installed plugin folder (<libdir>/pcl_terrain).
/// \return nullptr with the reason (where it looked, the loader's message) in \a error
void* toolPluginSymbol(const std::string& library, const std::string& symbol, std::string& error);

/// \brief toolPluginSymbol() as a function pointer of type \a Fn.
template <typename Fn>
Fn toolPluginFunction(const std::string& library, const std::string& symbol, std::string& error) {
  return reinterpret_cast<Fn>(toolPluginSymbol(library, symbol, error));
}

}  // namespace pcl_terrain::apps
