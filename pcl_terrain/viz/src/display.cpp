#include <pcl_terrain/viz/display.h>

#include "x_display.h"

#include <chrono>
#include <cstdlib>
#include <thread>

namespace pcl_terrain::viz {

namespace detail {

Display* openXDisplay() {
  for (int attempt = 0;; ++attempt) {
    if (Display* d = XOpenDisplay(nullptr)) return d;
    if (attempt == 9) return nullptr;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace detail

bool openGlAvailable(std::string* why) {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    if (why) *why = "DISPLAY is not set";
    return false;
  }
  // Cached: the answer does not change within a process and XOpenDisplay costs a round trip.
  static int cached = -1;
  if (cached < 0) {
    Display* d = detail::openXDisplay();
    cached = d != nullptr;
    if (d) XCloseDisplay(d);
  }
  if (!cached && why) *why = std::string("cannot connect to X display ") + name;
  return cached == 1;
}

}  // namespace pcl_terrain::viz
