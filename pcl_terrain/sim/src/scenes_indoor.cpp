// Indoor scene kinds of seed 000 (rescue arena, lab): floors, boxes, cloth, ramps, curbs, walls,
// stepfield.
#include "scene_builders.h"

#include <pcl_terrain/sim/random.h>

#include <cmath>

namespace pcl_terrain::sim::detail {
namespace {

using V3 = Eigen::Vector3f;

// Lab floors are texture-less for stereo (seed 000, Fig. 8) but reflect well for ToF.
Primitive labGround(const Params& p) {
  Primitive g = makeGround(0.f);
  g.texture = p.f("texture");
  g.reflectivity = p.f("reflectivity");
  return g;
}

const SceneParam kTexture{"texture", 0.15, 0.0, 1.0,
                          "stereo texture of the floor: return probability [0-1]"};
const SceneParam kReflect{"reflectivity", 0.6, 0.01, 1.0,
                          "ToF reflectivity of the floor [0-1] (black plastic ~0.08)"};
const SceneParam kDistance{"distance", 1.2, 0.0, 20.0,
                           "distance from the robot to the feature [m]"};

// A row of barrels/boxes far away so the view is not empty above the floor.
void addBackground(Scene& s, float distance) {
  if (distance <= 0.f) return;
  for (int i = -3; i <= 3; ++i) {
    Primitive b = makeCylinder(distance, 0.9f * i, 0.f, 0.3f, 0.9f, SurfaceKind::Box);
    s.add(b);
  }
}

Scene labFloor(const Params& p, std::uint64_t) {
  Scene s;
  s.add(labGround(p));
  addBackground(s, p.f("background"));
  poseBox(s, -0.5f, 0.5f, -0.5f, 0.5f, 25.f);
  return s;
}

Scene floorObstacles(const Params& p, std::uint64_t seed) {
  Scene s;
  s.add(labGround(p));
  Rng rng(seed, 0xF10u);
  const int n = static_cast<int>(p("count"));
  for (int i = 0; i < n; ++i) {
    const float sz = p.f("size") * static_cast<float>(rng.uniform(0.5, 1.5));
    const V3 c(static_cast<float>(rng.uniform(1.0, 4.5)),
               static_cast<float>(rng.uniform(-1.5, 1.5)), 0.5f * sz);
    s.add(makeBox(c, V3(sz, sz, sz), static_cast<float>(rng.uniform(0, M_PI)), SurfaceKind::Box));
  }
  addBackground(s, p.f("background"));
  poseBox(s, -0.5f, 0.5f, -0.5f, 0.5f, 25.f);
  return s;
}

Scene boxes(const Params& p, std::uint64_t seed) {
  Scene s;
  s.add(labGround(p));
  Rng rng(seed, 0xB0Bu);
  const int n = static_cast<int>(p("count"));
  const float d = p.f("distance"), sz = p.f("size");
  for (int i = 0; i < n; ++i) {
    const float y = (i - 0.5f * (n - 1)) * sz * 1.1f;
    const float h = sz * static_cast<float>(rng.uniform(0.8, 1.6));
    s.add(makeBox(V3(d + 0.5f * sz + static_cast<float>(rng.uniform(0, 0.3)), y, 0.5f * h),
                  V3(sz, sz, h), static_cast<float>(rng.uniform(-0.3, 0.3)), SurfaceKind::Box));
  }
  poseBox(s, -0.5f, 0.3f, -0.3f, 0.3f, 15.f);
  return s;
}

Scene cloth(const Params& p, std::uint64_t) {
  Scene s;
  s.add(labGround(p));
  const float d = p.f("distance"), w = p.f("width"), top = p.f("top"), gap = p.f("gap");
  Primitive c =
      makeBox(V3(d, 0.f, 0.5f * (top + gap)), V3(0.02f, w, top - gap), 0.f, SurfaceKind::Cloth);
  c.walkable = false;
  c.roughness = 0.03f;  // folds
  s.add(c);
  poseBox(s, -0.4f, 0.3f, -0.3f, 0.3f, 15.f);
  return s;
}

Scene wall(const Params& p, std::uint64_t) {
  Scene s;
  s.add(labGround(p));
  Primitive w = makeBox(V3(p.f("distance") + 0.1f, 0.f, 0.5f * p.f("height")),
                        V3(0.2f, 12.f, p.f("height")), 0.f, SurfaceKind::Wall);
  w.walkable = false;
  w.texture = p.f("wall_texture");
  s.add(w);
  poseBox(s, -0.4f, 0.3f, -0.5f, 0.5f, 20.f);
  return s;
}

}  // namespace

// Ramp: a slab whose top face rises from the ground line at `distance`, then a plateau at its top.
// Negative angles go downhill from a platform the robot stands on.
Scene buildRamp(float angle_deg, float distance, float width, float length, float roughness,
                float texture, float reflectivity, float plateau_length) {
  Scene s;
  const float a = angle_deg * kDeg;
  const float thick = 1.0f;
  const V3 n_top(-std::sin(a), 0.f, std::cos(a));
  const V3 top_centre(distance + 0.5f * length * std::cos(a), 0.f, 0.5f * length * std::sin(a));
  Primitive g = makeGround(angle_deg >= 0.f ? 0.f : -50.f);
  g.texture = texture;
  g.reflectivity = reflectivity;
  g.roughness = roughness;
  s.add(g);
  if (angle_deg < 0.f) {  // the robot's own platform, ending where the slope begins
    Primitive plat =
        makeBox(V3(distance - 25.f, 0.f, -25.f), V3(50.f, 50.f, 50.f), 0.f, SurfaceKind::Platform);
    plat.texture = texture;
    plat.reflectivity = reflectivity;
    plat.roughness = roughness;
    plat.step = 0.f;
    s.add(plat);
  }
  Primitive r = makeBox(top_centre - 0.5f * thick * n_top, V3(length, width, thick), 0.f,
                        SurfaceKind::Ramp, -a);
  r.texture = texture;
  r.reflectivity = reflectivity;
  r.roughness = roughness;
  r.step = 0.f;
  s.add(r);
  if (plateau_length > 0.f) {
    const float ztop = length * std::sin(a), xend = distance + length * std::cos(a);
    const float hb = angle_deg >= 0.f ? ztop : 50.f;
    Primitive top = makeBox(V3(xend + 0.5f * plateau_length, 0.f, ztop - 0.5f * hb),
                            V3(plateau_length, width, hb), 0.f, SurfaceKind::Platform);
    top.texture = texture;
    top.reflectivity = reflectivity;
    top.roughness = roughness;
    top.step = 0.f;  // reached by the ramp
    s.add(top);
  }
  return s;
}

namespace {

Scene ramp(const Params& p, std::uint64_t) {
  Scene s = buildRamp(p.f("angle"), p.f("distance"), p.f("width"), p.f("length"), p.f("roughness"),
                      p.f("texture"), p.f("reflectivity"), p.f("plateau_length"));
  poseBox(s, -1.0f, 0.6f, -0.3f, 0.3f, 15.f);
  return s;
}

// Curb or plateau: a raised slab from `distance` on. Canyon: the robot stands on the slab's edge.
Scene step(const Params& p, float sign) {
  Scene s;
  const float h = p.f("height"), d = p.f("distance");
  Primitive g = makeGround(sign > 0 ? 0.f : -h);
  g.texture = p.f("texture");
  g.reflectivity = p.f("reflectivity");
  s.add(g);
  const V3 centre = sign > 0 ? V3(d + 10.f, 0.f, 0.5f * h) : V3(d - 10.f, 0.f, -0.5f * h);
  Primitive slab = makeBox(centre, V3(20.f, 20.f, h), 0.f, SurfaceKind::Platform);
  slab.texture = p.f("texture");
  slab.reflectivity = p.f("reflectivity");
  slab.step = h;  // its edge is a step of h from the ground beside it
  s.add(slab);
  poseBox(s, -0.6f, 0.4f, -0.5f, 0.5f, 20.f);
  return s;
}

Scene stepfield(const Params& p, std::uint64_t seed) {
  Scene s;
  Primitive g = makeGround(0.f);
  g.texture = p.f("texture");
  s.add(g);
  StepfieldSpec spec;
  spec.nx = static_cast<int>(p("nx"));
  spec.ny = static_cast<int>(p("ny"));
  spec.cell = p.f("cell");
  spec.yaw = p.f("grid_angle") * kDeg;
  spec.levels.clear();
  for (double l : p.lists.at("levels")) spec.levels.push_back(static_cast<float>(l));
  // Centre the grid across the robot's path, its near edge at `distance`, offset along y.
  spec.origin = Eigen::Vector2f(p.f("distance"), -0.5f * spec.ny * spec.cell + p.f("offset"));
  Stepfield f = makeRandomStepfield(spec, seed);
  f.origin = spec.origin;
  s.addStepfield(f);
  poseBox(s, -0.5f, 0.3f, -0.3f, 0.3f, 20.f);
  return s;
}

}  // namespace

std::vector<BuilderEntry> indoorBuilders() {
  return {
      {{"lab_floor",
        "plain lab floor, barrels in the background (Tables 5/6 scenes 1, 13, 14, 16)",
        {kTexture,
         kReflect,
         {"background", 5.0, 0.0, 30.0, "distance of background barrels [m], 0 = none"}}},
       labFloor},
      {{"floor_obstacles",
        "slightly obstructed floor: a few small boxes lying around (Fig. 6a)",
        {kTexture,
         kReflect,
         {"count", 5, 0, 200, "number of objects"},
         {"size", 0.12, 0.01, 1.0, "edge length [m]"},
         {"background", 5.0, 0.0, 30.0, "distance of background barrels [m], 0 = none"}}},
       floorObstacles},
      {{"boxes",
        "boxes very near (Table 6 scene 15)",
        {kTexture,
         kReflect,
         {"distance", 0.9, 0.1, 10.0, "distance to the boxes' front [m]"},
         {"count", 3, 1, 20, "boxes side by side"},
         {"size", 0.55, 0.05, 3.0, "box edge [m]"}}},
       boxes},
      {{"cloth",
        "red cloth hanging down in front (Table 6 scene 18)",
        {kTexture,
         kReflect,
         {"distance", 0.9, 0.1, 10.0, "distance to the cloth [m]"},
         {"width", 2.5, 0.1, 20.0, "cloth width [m]"},
         {"top", 2.0, 0.2, 5.0, "top edge height [m]"},
         {"gap", 0.05, 0.0, 1.0, "gap below the cloth [m]"}}},
       cloth},
      {{"wall",
        "wall very near (Tables 5/6 scenes 12, 42)",
        {kTexture,
         kReflect,
         {"distance", 1.0, 0.1, 20.0, "distance to the wall [m]"},
         {"height", 2.5, 0.1, 20.0, "wall height [m]"},
         {"wall_texture", 0.6, 0.0, 1.0, "stereo texture of the wall"}}},
       wall},
      {{"ramp",
        "wooden/stone/concrete ramp, then a plateau at its top (Table 6 scenes 17, 34); angle < 0 "
        "goes down",
        {{"angle", 20.0, -40.0, 60.0, "incline [deg], > 0 rises ahead"},
         {"distance", 1.0, 0.0, 20.0, "ramp foot [m]"},
         {"width", 2.0, 0.1, 50.0, "ramp width [m]"},
         {"length", 3.0, 0.1, 50.0, "slope length [m]"},
         {"plateau_length", 2.0, 0.0, 50.0, "flat top after the ramp [m]"},
         {"roughness", 0.005, 0.0, 0.5, "surface relief [m]"},
         {"texture", 0.5, 0.0, 1.0, "stereo texture"},
         kReflect}},
       ramp},
      {{"plateau",
        "curb or raised plateau ahead (step up)",
        {kTexture,
         kReflect,
         {"height", 0.1, 0.0, 3.0, "step height [m]"},
         {"distance", 0.7, 0.0, 20.0, "edge distance [m]"}}},
       [](const Params& p, std::uint64_t) { return step(p, 1.f); }},
      {{"canyon",
        "curb down or canyon ahead (step down)",
        {kTexture,
         kReflect,
         {"height", 0.1, 0.0, 3.0, "step depth [m]"},
         {"distance", 0.7, 0.0, 20.0, "edge distance [m]"}}},
       [](const Params& p, std::uint64_t) { return step(p, -1.f); }},
      {{"stepfield",
        "NIST-style random stepfield of square posts (seed 003; Fig. 6e)",
        {{"cell", 0.09, 0.01, 1.0, "post width = grid pitch [m]"},
         {"nx", 32, 1, 400, "cells along the grid's x"},
         {"ny", 32, 1, 400, "cells along the grid's y"},
         {"grid_angle", 0.0, -90.0, 90.0, "grid yaw [deg]"},
         {"distance", 0.6, 0.0, 20.0, "near edge of the grid [m]"},
         {"offset", 0.0, -20.0, 20.0, "lateral grid offset [m]"},
         {"texture", 0.6, 0.0, 1.0, "stereo texture"},
         {"levels", 0, 0.0, 5.0, "post heights [m], comma-separated", "0.05,0.1,0.2,0.3,0.4"}}},
       stepfield},
  };
}

}  // namespace pcl_terrain::sim::detail
