#pragma once
/// \file display.h
/// \brief Whether OpenGL rendering can work here: Debian's VTK 9.1 renders only through GLX.

#include <string>

namespace pcl_terrain::viz {

/// \brief The message every tool prints when an OpenGL view is asked for without a display.
constexpr const char* kNoDisplayMessage = "no X display: run under xvfb-run -a";

/// \brief True if DISPLAY is set and an X server answers on it. VTK aborts the process on a
/// failed X connection, so we open (and close) one ourselves first; *why says what failed.
bool openGlAvailable(std::string* why = nullptr);

}  // namespace pcl_terrain::viz
