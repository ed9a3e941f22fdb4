#pragma once
/// \file canvas.h
/// \brief An RGB raster with top-left pixel coordinates, filled shapes and FreeType text.
///
/// Everything here draws in memory and needs no X display or OpenGL: text goes through
/// vtkFreeTypeTools (VTK's embedded fonts), so the 2-D views render the same headless.

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::viz {

/// \brief 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// \brief Axis-aligned pixel rectangle [x0, x1) x [y0, y1), y downward.
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }   ///< \brief [px]
  int height() const { return y1 - y0; }  ///< \brief [px]
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int cx() const { return (x0 + x1) / 2; }  ///< \brief centre column [px]
  int cy() const { return (y0 + y1) / 2; }  ///< \brief centre row [px]
};

/// \brief Horizontal anchor of a text string.
enum class HAlign { Left, Center, Right };
/// \brief Vertical anchor of a text string.
enum class VAlign { Top, Center, Bottom };

/// \brief Text style: size [pt at 72 dpi, i.e. px], colour, bold, monospace, rotation [deg, ccw].
struct TextStyle {
  int size = 13;
  Rgb color{20, 20, 20};
  bool bold = false;
  bool mono = false;
  double angle_deg = 0.0;
};

/// \brief RGB raster; (0, 0) is the top-left pixel. Writes outside the image are clipped.
class Canvas {
 public:
  /// \brief Creates a width x height [px] canvas filled with background; throws
  /// std::invalid_argument if not positive.
  Canvas(int width, int height, Rgb background = {255, 255, 255});

  /// \brief A canvas holding the pixels of a 3- or 4-component unsigned-char image (VTK rows,
  /// bottom-up), e.g. an OpenGL rendering to draw 2-D annotations over.
  static Canvas fromImage(vtkImageData* image);

  int width() const { return width_; }    ///< \brief [px]
  int height() const { return height_; }  ///< \brief [px]

  /// \brief Colour of pixel (x, y); black outside the image.
  Rgb pixel(int x, int y) const;
  /// \brief Sets pixel (x, y), ignored outside the image.
  void set(int x, int y, Rgb c);
  /// \brief Blends c over pixel (x, y) with opacity alpha in [0, 1].
  void blend(int x, int y, Rgb c, double alpha);
  /// \brief Fills r with c (opacity alpha).
  void fill(const Rect& r, Rgb c, double alpha = 1.0);
  /// \brief Draws a frame of the given thickness [px] just outside r.
  void frame(const Rect& r, Rgb c, int thickness = 1);
  /// \brief Draws a straight line [px] of the given thickness; dash > 0 draws dash px on, dash px
  /// off.
  void line(double x0, double y0, double x1, double y1, Rgb c, int thickness = 1, int dash = 0);
  /// \brief Filled triangle, for arrow heads.
  void triangle(double ax, double ay, double bx, double by, double cx, double cy, Rgb c);
  /// \brief Draws text anchored at (x, y); returns the pixel rectangle it covers (empty if nothing
  /// drawn).
  Rect text(const std::string& s, int x, int y, const TextStyle& style = {},
            HAlign h = HAlign::Left, VAlign v = VAlign::Top);
  /// \brief Width and height [px] text would cover, without drawing it.
  Rect measure(const std::string& s, const TextStyle& style = {}) const;

  /// \brief The pixels as a 3-component unsigned-char vtkImageData, VTK's bottom-up row order,
  /// ready for vtkPNGWriter.
  vtkSmartPointer<vtkImageData> image() const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> rgb_;  // row-major, top row first
};

}  // namespace pcl_terrain::viz
