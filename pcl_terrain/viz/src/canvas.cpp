#include <pcl_terrain/viz/canvas.h>

#include <vtkFreeTypeTools.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace pcl_terrain::viz {
namespace {

void configure(vtkTextProperty* p, const TextStyle& s) {
  p->SetFontSize(s.size);
  p->SetColor(s.color.r / 255.0, s.color.g / 255.0, s.color.b / 255.0);
  p->SetBold(s.bold);
  p->SetFontFamily(s.mono ? VTK_COURIER : VTK_ARIAL);
  p->SetOrientation(s.angle_deg);
  // Anchor at the bottom-left of the bounding box; we place the box ourselves.
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToBottom();
}

vtkFreeTypeTools* freeType() {
  vtkFreeTypeTools* ft = vtkFreeTypeTools::GetInstance();
  // Power-of-two padding is for GL textures; we blit pixels, so keep the true size.
  ft->ScaleToPowerTwoOff();
  return ft;
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument("Canvas: size must be 1..16384 px in each direction");
  rgb_.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = background.r;
    rgb_[i + 1] = background.g;
    rgb_[i + 2] = background.b;
  }
}

Canvas Canvas::fromImage(vtkImageData* image) {
  int dims[3] = {0, 0, 0};
  image->GetDimensions(dims);
  Canvas c(dims[0], dims[1]);
  const int comps = image->GetNumberOfScalarComponents();
  if (image->GetScalarType() != VTK_UNSIGNED_CHAR || comps < 3)
    throw std::invalid_argument("Canvas::fromImage: need an unsigned-char RGB(A) image");
  int ext[6];
  image->GetExtent(ext);
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const auto* p = static_cast<const std::uint8_t*>(
          image->GetScalarPointer(ext[0] + x, ext[2] + dims[1] - 1 - y, ext[4]));
      c.set(x, y, {p[0], p[1], p[2]});
    }
  return c;
}

Rgb Canvas::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return {};
  const std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * width_ + x) * 3];
  return {p[0], p[1], p[2]};
}

void Canvas::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * width_ + x) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void Canvas::blend(int x, int y, Rgb c, double alpha) {
  if (alpha >= 1.0) return set(x, y, c);
  if (alpha <= 0.0 || x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * width_ + x) * 3];
  const auto mix = [alpha](std::uint8_t under, std::uint8_t over) {
    return static_cast<std::uint8_t>(std::lround(under + alpha * (over - under)));
  };
  p[0] = mix(p[0], c.r);
  p[1] = mix(p[1], c.g);
  p[2] = mix(p[2], c.b);
}

void Canvas::fill(const Rect& r, Rgb c, double alpha) {
  const int x0 = std::max(0, r.x0), x1 = std::min(width_, r.x1);
  const int y0 = std::max(0, r.y0), y1 = std::min(height_, r.y1);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(x, y, c, alpha);
}

void Canvas::frame(const Rect& r, Rgb c, int t) {
  fill({r.x0 - t, r.y0 - t, r.x1 + t, r.y0}, c);  // top
  fill({r.x0 - t, r.y1, r.x1 + t, r.y1 + t}, c);  // bottom
  fill({r.x0 - t, r.y0, r.x0, r.y1}, c);          // left
  fill({r.x1, r.y0, r.x1 + t, r.y1}, c);          // right
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, int thickness, int dash) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2.0)));  // half-pixel steps
  const int lo = -(thickness - 1) / 2, hi = thickness / 2;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    if (dash > 0 && static_cast<int>(t * len / dash) % 2 == 1) continue;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    // Thicken across the dominant direction so horizontal and vertical lines stay crisp.
    const bool horizontal = std::abs(x1 - x0) >= std::abs(y1 - y0);
    for (int k = lo; k <= hi; ++k) horizontal ? set(x, y + k, c) : set(x + k, y, c);
  }
}

void Canvas::triangle(double ax, double ay, double bx, double by, double cx, double cy, Rgb c) {
  const int x0 = static_cast<int>(std::floor(std::min({ax, bx, cx})));
  const int x1 = static_cast<int>(std::ceil(std::max({ax, bx, cx})));
  const int y0 = static_cast<int>(std::floor(std::min({ay, by, cy})));
  const int y1 = static_cast<int>(std::ceil(std::max({ay, by, cy})));
  const auto edge = [](double px, double py, double qx, double qy, double x, double y) {
    return (qx - px) * (y - py) - (qy - py) * (x - px);
  };
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double e0 = edge(ax, ay, bx, by, x, y), e1 = edge(bx, by, cx, cy, x, y),
                   e2 = edge(cx, cy, ax, ay, x, y);
      if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0)) set(x, y, c);
    }
}

Rect Canvas::measure(const std::string& s, const TextStyle& style) const {
  if (s.empty()) return {};
  vtkNew<vtkTextProperty> prop;
  configure(prop, style);
  int bbox[4] = {0, 0, 0, 0};  // xmin, xmax, ymin, ymax relative to the anchor, y up
  if (!freeType()->GetBoundingBox(prop, vtkStdString(s), 72, bbox)) return {};
  return {0, 0, bbox[1] - bbox[0] + 1, bbox[3] - bbox[2] + 1};
}

Rect Canvas::text(const std::string& s, int x, int y, const TextStyle& style, HAlign h, VAlign v) {
  if (s.empty()) return {};
  vtkNew<vtkTextProperty> prop;
  configure(prop, style);
  vtkNew<vtkImageData> glyphs;
  int dims[2] = {0, 0};
  if (!freeType()->RenderString(prop, vtkStdString(s), 72, glyphs, dims) || dims[0] <= 0 ||
      dims[1] <= 0)
    return {};
  int ext[6];
  glyphs->GetExtent(ext);
  const int w = dims[0], hgt = dims[1];
  int left = x, top = y;
  if (h == HAlign::Center) left -= w / 2;
  if (h == HAlign::Right) left -= w;
  if (v == VAlign::Center) top -= hgt / 2;
  if (v == VAlign::Bottom) top -= hgt;
  // The glyph image is RGBA with VTK's bottom-up rows; alpha carries the anti-aliasing.
  const int comps = glyphs->GetNumberOfScalarComponents();
  for (int j = 0; j < hgt; ++j)
    for (int i = 0; i < w; ++i) {
      const auto* p =
          static_cast<const std::uint8_t*>(glyphs->GetScalarPointer(ext[0] + i, ext[2] + j, 0));
      const double a = comps == 4 ? p[3] / 255.0 : 1.0;
      blend(left + i, top + (hgt - 1 - j), {p[0], p[1], p[2]}, a);
    }
  return {left, top, left + w, top + hgt};
}

vtkSmartPointer<vtkImageData> Canvas::image() const {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(width_, height_, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<std::uint8_t*>(img->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)  // VTK row 0 is the bottom of the picture
    std::memcpy(dst + static_cast<std::size_t>(height_ - 1 - y) * row, &rgb_[y * row], row);
  return img;
}

}  // namespace pcl_terrain::viz
