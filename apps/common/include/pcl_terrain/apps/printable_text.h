#pragma once
/// \file printable_text.h
/// \brief One line of text-mode output that a file name cannot break (issue 30).
///
/// A file may be called "a.pcd\nb.pcd: floor passable": printed as it is, its name forges a result
/// line of a file that does not exist. Every line a tool prints in text mode goes through
/// printableLine(), which shows control characters the way C writes them; JSON mode needs nothing
/// (JSON escapes them itself).

#include <cstdio>
#include <string>
#include <string_view>

namespace pcl_terrain::apps {

/// \brief \a text with each control character (0x00-0x1F, 0x7F) written as \n, \r, \t or \xNN, so
/// that it stays one line; every other byte, UTF-8 included, is kept.
inline std::string printableLine(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7F) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char hex[5];
      std::snprintf(hex, sizeof(hex), "\\x%02X", u);
      out += hex;
    }
  }
  return out;
}

}  // namespace pcl_terrain::apps
