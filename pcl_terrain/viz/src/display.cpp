#include <pcl_terrain/viz/display.h>

#include <X11/Xlib.h>

#include <cstdlib>

namespace pcl_terrain::viz {

bool openGlAvailable(std::string* why) {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    if (why) *why = "DISPLAY is not set";
    return false;
  }
  // Cached: the answer does not change within a process and XOpenDisplay costs a round trip.
  static int cached = -1;
  if (cached < 0) {
    Display* d = XOpenDisplay(nullptr);
    cached = d != nullptr;
    if (d) XCloseDisplay(d);
  }
  if (!cached && why) *why = std::string("cannot connect to X display ") + name;
  return cached == 1;
}

}  // namespace pcl_terrain::viz
