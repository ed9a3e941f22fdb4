#include <pcl_terrain/viz/volume_view.h>

#include <pcl_terrain/viz/canvas.h>
#include <pcl_terrain/viz/decision_overlay.h>
#include <pcl_terrain/viz/display.h>
#include <pcl_terrain/viz/palette.h>

#include <vtkActor.h>
#include <vtkBandedPolyDataContourFilter.h>
#include <vtkCamera.h>
#include <vtkCubeAxesActor.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageDataGeometryFilter.h>
#include <vtkImageInterpolator.h>
#include <vtkImageResize.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOutlineFilter.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include "x_display.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pcl_terrain::viz {
namespace {

// World coordinates: x = rho_x [deg], y = rho_y [deg], z = d [m] * z_scale, so the box is
// a near-cubic box whatever the units; the axes actor labels the true ranges.
struct World {
  double x0, x1, y0, y1, d0, d1, z_scale;
  double z(double d) const { return (d - d0) * z_scale; }
};

World worldOf(const PlaneHoughSpace& s) {
  World w;
  w.x0 = rad2deg(s.rhoX(0));
  w.x1 = rad2deg(s.rhoX(s.numRhoX() - 1));
  w.y0 = rad2deg(s.rhoY(0));
  w.y1 = rad2deg(s.rhoY(s.numRhoY() - 1));
  w.d0 = s.distanceBinLower(0);
  w.d1 = s.distanceBinLower(s.numDistanceBins());
  w.z_scale = 0.9 * std::max({w.x1 - w.x0, w.y1 - w.y0, 1.0}) /
              (w.d1 - w.d0);  // slightly flat: the planes stay apart
  return w;
}

vtkSmartPointer<vtkLookupTable> greys(double max_hits) {
  // Seed 000 Fig. 10: darker means more hits.
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetTableRange(0.0, std::max(1.0, max_hits));
  lut->SetHueRange(0, 0);
  lut->SetSaturationRange(0, 0);
  lut->SetValueRange(0.85, 0.0);
  lut->SetNumberOfTableValues(256);
  lut->Build();
  return lut;
}

void addSlice(vtkRenderer* ren, const PlaneHoughSpace& s, const World& w, int id, double max_hits,
              vtkLookupTable* lut, double t_m) {
  const int nx = s.numRhoX(), ny = s.numRhoY();
  const double res = rad2deg(s.parameters().angular_resolution);
  vtkNew<vtkImageData> slice;
  slice->SetDimensions(nx, ny, 1);
  slice->SetOrigin(w.x0, w.y0, w.z(s.distanceBinCenter(id)));
  slice->SetSpacing(res, res, 1.0);
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfValues(static_cast<vtkIdType>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      v->SetValue(static_cast<vtkIdType>(iy) * nx + ix, s.count({ix, iy, id}));
  slice->GetPointData()->SetScalars(v);
  // Bilinear up-sampling only smooths the contour polygons; it cannot invent peaks.
  vtkNew<vtkImageInterpolator> linear;
  linear->SetInterpolationModeToLinear();
  vtkNew<vtkImageResize> up;
  up->SetInputData(slice);
  up->SetInterpolator(linear);
  up->SetResizeMethodToOutputDimensions();
  // At most ~150 samples a side: fine angle grids (1 deg: 64 x 91) are smooth already and would
  // make the banded contour filter the slowest part of the picture.
  const auto factor = [](int n) { return std::clamp(150 / std::max(1, n - 1), 1, 6); };
  up->SetOutputDimensions((nx - 1) * factor(nx) + 1, (ny - 1) * factor(ny) + 1, 1);
  vtkNew<vtkImageDataGeometryFilter> geom;
  geom->SetInputConnection(up->GetOutputPort());
  vtkNew<vtkBandedPolyDataContourFilter> bands;
  bands->SetInputConnection(geom->GetOutputPort());
  const double levels[] = {0.05, 0.2, 0.35, 0.5, t_m, 0.85, 1.0001};
  int k = 0;
  for (double f : levels) bands->SetValue(k++, f * max_hits);
  bands->ClippingOn();  // nothing below 5 % of max: the empty parts of a plane stay see-through
  bands->SetScalarModeToValue();
  bands->GenerateContourEdgesOn();
  vtkNew<vtkPolyDataMapper> fill_mapper;
  fill_mapper->SetInputConnection(bands->GetOutputPort());
  fill_mapper->SetLookupTable(lut);
  fill_mapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> fill;
  fill->SetMapper(fill_mapper);
  fill->GetProperty()->SetOpacity(0.6);
  // Blended in the opaque pass, in draw order: planes are added from low d up and the camera looks
  // down, so far planes are drawn first. This skips VTK's order-independent translucency pass,
  // which costs extra framebuffers and shader compiles on Mesa's llvmpipe.
  fill->SetForceOpaque(true);
  fill->GetProperty()->LightingOff();
  ren->AddActor(fill);
  vtkNew<vtkPolyDataMapper> edge_mapper;
  edge_mapper->SetInputConnection(bands->GetOutputPort(1));
  edge_mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> edges;
  edges->SetMapper(edge_mapper);
  edges->GetProperty()->SetColor(0.1, 0.1, 0.1);
  edges->GetProperty()->LightingOff();
  ren->AddActor(edges);
  // The plane's outline, so empty planes still show where they are.
  vtkNew<vtkOutlineFilter> outline;
  outline->SetInputData(slice);
  vtkNew<vtkPolyDataMapper> om;
  om->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> oa;
  oa->SetMapper(om);
  oa->GetProperty()->SetColor(0.55, 0.6, 0.75);
  oa->GetProperty()->LightingOff();
  ren->AddActor(oa);
}

void addBinMarker(vtkRenderer* ren, const PlaneHoughSpace& s, const World& w, const HoughBin& b,
                  Rgb colour, bool sphere) {
  const double x = rad2deg(s.rhoX(b.rho_x_index)), y = rad2deg(s.rhoY(b.rho_y_index));
  const double z = w.z(s.distanceBinCenter(b.distance_index));
  const double res = rad2deg(s.parameters().angular_resolution);
  vtkNew<vtkPolyDataMapper> m;
  vtkNew<vtkActor> a;
  if (sphere) {
    vtkNew<vtkSphereSource> src;
    src->SetCenter(x, y, z);
    src->SetRadius(0.35 * res);
    m->SetInputConnection(src->GetOutputPort());
  } else {
    vtkNew<vtkCubeSource> src;
    src->SetCenter(x, y, z);
    src->SetXLength(res);
    src->SetYLength(res);
    src->SetZLength(s.parameters().d_resolution * w.z_scale);
    m->SetInputConnection(src->GetOutputPort());
    a->GetProperty()->SetRepresentationToWireframe();
    a->GetProperty()->SetLineWidth(2.0);
  }
  a->SetMapper(m);
  a->GetProperty()->SetColor(colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
  a->GetProperty()->LightingOff();
  ren->AddActor(a);
}

// Our own X connection, handed to VTK: VTK 9.1 aborts the process when its own XOpenDisplay fails,
// and a server can vanish between a check and VTK's connect (two `xvfb-run -a` racing for :99).
// Declared before the window so that it closes after the window is gone.
struct XConnection {
  Display* display = detail::openXDisplay();
  ~XConnection() {
    if (display) XCloseDisplay(display);
  }
};

}  // namespace

std::vector<int> volumeSlices(const PlaneHoughSpace& s, int max_planes) {
  const HoughBin m = s.maxBin();
  if (!m.valid()) return {s.numDistanceBins() / 2};
  const double max_hits = s.count(m);
  std::vector<int> candidates;
  for (int id = 0; id < s.numDistanceBins(); ++id) {
    std::uint32_t best = 0;
    for (int iy = 0; iy < s.numRhoY(); ++iy)
      for (int ix = 0; ix < s.numRhoX(); ++ix) best = std::max(best, s.count({ix, iy, id}));
    if (best >= 0.05 * max_hits) candidates.push_back(id);
  }
  std::vector<int> out;
  const int n = static_cast<int>(candidates.size());
  const int keep = std::min(n, std::max(1, max_planes));
  for (int k = 0; k < keep; ++k)
    out.push_back(candidates[keep == 1 ? 0 : (k * (n - 1)) / (keep - 1)]);
  if (std::find(out.begin(), out.end(), m.distance_index) == out.end()) {
    // Replace the nearest chosen plane by bin_max's, so the strongest plane is always shown.
    auto it = std::min_element(out.begin(), out.end(), [&](int a, int b) {
      return std::abs(a - m.distance_index) < std::abs(b - m.distance_index);
    });
    *it = m.distance_index;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

vtkSmartPointer<vtkImageData> renderVolume(const PlaneHoughSpace& s, const ViewSettings& o,
                                           std::string* error) {
  std::string why;
  if (!openGlAvailable(&why)) {
    if (error) *error = std::string(kNoDisplayMessage) + " (" + why + ")";
    return nullptr;
  }
  XConnection x;
  if (!x.display) {
    if (error) *error = std::string(kNoDisplayMessage) + " (the X server stopped answering)";
    return nullptr;
  }
  const World w = worldOf(s);
  const HoughBin m = s.maxBin();
  const double max_hits = m.valid() ? s.count(m) : 0.0;
  vtkSmartPointer<vtkLookupTable> lut = greys(max_hits);

  // Three renderers: the 3-D scene on the left 86 % below the title band, a marker layer on top
  // of it (bin_max and the floor bin must never vanish behind a translucent plane), and a full
  // window 2-D layer for the title, overlay and legend.
  // The header band has the 2-D views' height, so the overlay never lands on the scene.
  const double top = 1.0 - (headerHeight(o) + 8.0) / o.height;
  const double vp[4] = {0.0, 0.1, 0.86, top};  // the lower margin holds the front axis labels
  vtkNew<vtkRenderer> page;
  page->SetBackground(1, 1, 1);
  vtkNew<vtkRenderer> ren;
  ren->SetViewport(vp);
  ren->SetBackground(1, 1, 1);
  vtkNew<vtkRenderer> markers;
  markers->SetViewport(vp);
  markers->SetLayer(1);
  markers->SetActiveCamera(ren->GetActiveCamera());
  if (max_hits > 0)
    for (int id : volumeSlices(s)) addSlice(ren, s, w, id, max_hits, lut, o.thresholds.t_m);
  if (o.floor_bin.valid()) addBinMarker(markers, s, w, o.floor_bin, palette::kFloorFrame, false);
  if (m.valid()) addBinMarker(markers, s, w, m, palette::kMaxMarker, true);

  vtkNew<vtkCubeAxesActor> axes;
  axes->SetBounds(w.x0, w.x1, w.y0, w.y1, 0.0, w.z(w.d1));
  axes->SetXAxisRange(w.x0, w.x1);
  axes->SetYAxisRange(w.y0, w.y1);
  axes->SetZAxisRange(w.d0, w.d1);
  axes->SetXTitle("rho_x [deg]");
  axes->SetYTitle("rho_y [deg]");
  axes->SetZTitle("d [m]");
  axes->SetXLabelFormat("%.0f");
  axes->SetYLabelFormat("%.0f");
  axes->SetZLabelFormat("%.1f");
  axes->SetCamera(ren->GetActiveCamera());
  axes->SetFlyModeToOuterEdges();
  axes->XAxisMinorTickVisibilityOff();
  axes->YAxisMinorTickVisibilityOff();
  axes->ZAxisMinorTickVisibilityOff();
  for (int i = 0; i < 3; ++i) {
    axes->GetTitleTextProperty(i)->SetColor(0.1, 0.1, 0.1);
    axes->GetLabelTextProperty(i)->SetColor(0.1, 0.1, 0.1);
  }
  axes->GetXAxesLinesProperty()->SetColor(0.1, 0.1, 0.1);
  axes->GetYAxesLinesProperty()->SetColor(0.1, 0.1, 0.1);
  axes->GetZAxesLinesProperty()->SetColor(0.1, 0.1, 0.1);
  ren->AddActor(axes);

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("hits");
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.0f");
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(0.1, 0.1, 0.1);
    p->ShadowOff();
    p->ItalicOff();
    p->SetFontSize(12);
  }
  bar->GetTitleTextProperty()->BoldOn();
  bar->SetPosition(0.87, 0.12);
  bar->SetWidth(0.1);
  bar->SetHeight(0.6);
  page->AddActor2D(bar);

  // Oblique camera: from the high-rho_x, low-rho_y corner, above, d vertical.
  vtkCamera* cam = ren->GetActiveCamera();
  const double cx = 0.5 * (w.x0 + w.x1), cy = 0.5 * (w.y0 + w.y1), cz = 0.5 * w.z(w.d1);
  cam->SetFocalPoint(cx, cy, cz);
  cam->SetPosition(cx + 1.0, cy - 1.3, cz + 0.55);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera(w.x0, w.x1, w.y0, w.y1, 0.0, w.z(w.d1));
  cam->Zoom(1.05);  // ResetCamera fits the bounding sphere only; the axis labels need a margin

  vtkNew<vtkRenderWindow> win;
  win->SetDisplayId(x.display);
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);  // llvmpipe under Xvfb pays dearly for MSAA; lines stay 1 px anyway
  win->SetNumberOfLayers(2);
  win->SetSize(o.width, o.height);
  win->AddRenderer(page);
  win->AddRenderer(ren);
  win->AddRenderer(markers);
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  // Title, subtitle and overlay drawn exactly as on the 2-D views, over the rendering.
  Canvas c = Canvas::fromImage(grab->GetOutput());
  char sub[200];
  std::snprintf(sub, sizeof sub,
                "iso-contours on planes normal to d, darker = more hits; red box: floor bin, "
                "orange ball: bin_max (%.0f hits)",
                max_hits);
  drawHeader(c, o, "Hough volume", sub);
  return c.image();
}

}  // namespace pcl_terrain::viz
