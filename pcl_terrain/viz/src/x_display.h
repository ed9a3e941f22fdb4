#pragma once
// The views' one way to open an X connection (display.cpp).
#include <X11/Xlib.h>

namespace pcl_terrain::viz::detail {

// XOpenDisplay(nullptr), tried up to 10 times 50 ms apart. Xvfb resets itself when its last client
// leaves, and a connection attempted during the reset is refused: under one `xvfb-run`, a view
// opening its display while another process closes the last connection saw "the X server stopped
// answering" (a CI run, 2026-12-25). Null if the server never answers.
Display* openXDisplay();

}  // namespace pcl_terrain::viz::detail
