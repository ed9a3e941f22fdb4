#pragma once
// A tool's pictures live in a plugin of their own (lib<tool>_pictures.so), loaded the first time a
// picture is asked for: drawing needs VTK's rendering, OpenGL and X11 (some 50 shared libraries),
// and a tool that linked them paid for loading them on every run, pictures or not (issue 28).
#include <string>

namespace pcl_terrain::apps {

/// \brief The address of \a symbol in the picture plugin \a library ("pcl_terrain_ground_pictures"
///        for libpcl_terrain_ground_pictures.so), loaded on first use from beside the tool's
///        binary (a build tree) or from the installed plugin folder (<libdir>/pcl_terrain).
/// \return nullptr with the reason (where it looked, the loader's message) in \a error
void* picturePluginSymbol(const std::string& library, const std::string& symbol,
                          std::string& error);

/// \brief picturePluginSymbol() as a function pointer of type \a Fn.
template <typename Fn>
Fn picturePluginFunction(const std::string& library, const std::string& symbol,
                         std::string& error) {
  return reinterpret_cast<Fn>(picturePluginSymbol(library, symbol, error));
}

}  // namespace pcl_terrain::apps
