// Outdoor scene kinds of seed 000 (university campus): meadow, hills, slopes, vegetation, car,
// railing, rubble.
#include "scene_builders.h"

#include <pcl_terrain/sim/random.h>

#include <cmath>

namespace pcl_terrain::sim::detail {

Scene buildRamp(float angle_deg, float distance, float width, float length, float roughness,
                float texture, float reflectivity, float plateau_length);

namespace {

using V3 = Eigen::Vector3f;

// Grass: textured for stereo, blades stick up a few centimetres.
Primitive grassGround(const Params& p) {
  Primitive g = makeGround(0.f);
  g.texture = 0.9f;
  g.reflectivity = 0.45f;
  g.roughness = p.f("roughness");
  return g;
}

// Paved or packed ground (concrete, a car park, a street): stereo finds a disparity on 70 % of it.
Scene onPavedGround(float roughness) {
  Scene s;
  Primitive g = makeGround(0.f);
  g.texture = 0.7f;
  g.roughness = roughness;
  s.add(g);
  return s;
}

const SceneParam kRough{"roughness", 0.04, 0.0, 0.5, "grass/gravel relief [m]"};

// A background at some distance: far wall or building (0 = open sky).
void addBackdrop(Scene& s, float distance, float height) {
  if (distance <= 0.f) return;
  Primitive w = makeBox(V3(distance + 0.5f, 0.f, 0.5f * height), V3(1.f, 60.f, height), 0.f,
                        SurfaceKind::Wall);
  w.walkable = false;
  s.add(w);
}

Scene grass(const Params& p, std::uint64_t) {
  Scene s;
  s.add(grassGround(p));
  addBackdrop(s, p.f("background"), p.f("background_height"));
  poseBox(s, -1.f, 1.f, -1.f, 1.f, 30.f);
  return s;
}

Scene concrete(const Params& p, std::uint64_t) {
  Scene s = onPavedGround(p.f("roughness"));
  addBackdrop(s, p.f("background"), 6.f);
  poseBox(s, -1.f, 1.f, -1.f, 1.f, 30.f);
  return s;
}

Scene slope(const Params& p, std::uint64_t, float texture, float reflectivity) {
  Scene s = buildRamp(p.f("angle"), p.f("distance"), 40.f, 30.f, p.f("roughness"), texture,
                      reflectivity, 0.f);
  poseBox(s, -0.5f, 0.4f, -2.f, 2.f, 20.f);
  return s;
}

Scene bush(const Params& p, std::uint64_t seed) {
  Scene s;
  s.add(grassGround(p));
  const float d = p.f("distance"), r = p.f("radius");
  Rng rng(seed, 0xB05u);
  // Several overlapping scatter volumes: bushes are lumpy, not one ellipsoid.
  for (int i = 0; i < 4; ++i) {
    const V3 c(d + r * static_cast<float>(rng.uniform(0.8, 1.2)),
               r * static_cast<float>(rng.uniform(-0.6, 0.6)),
               r * static_cast<float>(rng.uniform(0.6, 0.9)));
    s.add(makeScatter(c, V3(r, r * 1.1f, r * 0.9f) * static_cast<float>(rng.uniform(0.7, 1.0)),
                      p.f("free_path")));
  }
  poseBox(s, -0.3f, 0.3f, -0.3f, 0.3f, 15.f);
  return s;
}

Scene tree(const Params& p, std::uint64_t) {
  Scene s;
  s.add(grassGround(p));
  const float d = p.f("distance"), rt = p.f("trunk_radius");
  s.add(makeCylinder(d + rt, 0.f, 0.f, rt, 3.f, SurfaceKind::Trunk));
  s.add(makeScatter(V3(d + rt, 0.f, 3.2f), V3(2.0f, 2.0f, 1.4f), 0.3f));
  // Low branches and shoots around the trunk: trees "very near" fill the view.
  s.add(makeScatter(V3(d + rt, 0.f, 1.2f), V3(0.8f, 1.0f, 0.9f), p.f("free_path")));
  poseBox(s, -0.3f, 0.3f, -0.3f, 0.3f, 15.f);
  return s;
}

Scene car(const Params& p, std::uint64_t) {
  Scene s = onPavedGround(0.f);
  const float d = p.f("distance"), yaw = p.f("yaw") * kDeg;
  const V3 c(d + 0.9f, 0.f, 0.f);
  const Eigen::Matrix3f R = rotZ(yaw);
  auto part = [&](V3 off, V3 dims) {
    Primitive b = makeBox(c + R * off, dims, yaw, SurfaceKind::Vehicle);
    b.walkable = false;
    s.add(b);
  };
  part(V3(0, 0, 0.65f), V3(1.8f, 4.2f, 0.9f));    // body across the view
  part(V3(0, 0.2f, 1.4f), V3(1.5f, 2.2f, 0.5f));  // cabin
  for (float y : {-1.4f, 1.4f}) part(V3(0, y, 0.32f), V3(1.7f, 0.6f, 0.64f));  // wheels and sills
  poseBox(s, -0.3f, 0.3f, -0.5f, 0.5f, 15.f);
  return s;
}

Scene railing(const Params& p, std::uint64_t) {
  Scene s = onPavedGround(0.f);
  const float d = p.f("distance"), sp = p.f("spacing"), h = p.f("height");
  for (float y = -4.f; y <= 4.f; y += sp) {
    Primitive b = makeCylinder(d, y, 0.f, 0.015f, h, SurfaceKind::Railing);
    s.add(b);
  }
  for (float z : {0.1f, h}) {
    Primitive rail = makeBox(V3(d, 0.f, z), V3(0.05f, 8.f, 0.05f), 0.f, SurfaceKind::Railing);
    rail.walkable = false;
    s.add(rail);
  }
  poseBox(s, -0.3f, 0.3f, -0.5f, 0.5f, 15.f);
  return s;
}

Scene rubble(const Params& p, std::uint64_t seed) {
  Scene s = onPavedGround(0.01f);
  Rng rng(seed, 0x2B1u);
  const int n = static_cast<int>(p("count"));
  const float mx = p.f("max_size");
  for (int i = 0; i < n; ++i) {
    const float sx = static_cast<float>(rng.uniform(0.3, 1.0)) * mx,
                sy = static_cast<float>(rng.uniform(0.3, 1.0)) * mx,
                sz = static_cast<float>(rng.uniform(0.2, 0.8)) * mx;
    const V3 c(static_cast<float>(rng.uniform(0.7, 3.5)),
               static_cast<float>(rng.uniform(-1.6, 1.6)), 0.4f * sz);
    Primitive b = makeBox(c, V3(sx, sy, sz), static_cast<float>(rng.uniform(0, M_PI)),
                          SurfaceKind::Rubble, static_cast<float>(rng.uniform(-0.4, 0.4)));
    b.step = 0.9f * sz;
    s.add(b);
  }
  poseBox(s, -0.4f, 0.4f, -0.4f, 0.4f, 25.f);
  return s;
}

}  // namespace

std::vector<BuilderEntry> outdoorBuilders() {
  const SceneParam bg{"background", 0.0, 0.0, 60.0, "distance of a far wall/building [m], 0 = sky"};
  return {
      {{"grass",
        "grass meadow, optional background wall or building (scenes 4, 7, 23, 28-33, 39)",
        {kRough, bg, {"background_height", 8.0, 0.1, 50.0, "backdrop height [m]"}}},
       grass},
      {{"concrete",
        "concrete ground (scenes 22, 27)",
        {{"roughness", 0.005, 0.0, 0.5, "relief [m]"}, bg}},
       concrete},
      {{"hill",
        "grass hill: the whole view inclined (scenes 5, 24, 35, 41)",
        {{"angle", 15.0, -40.0, 60.0, "incline [deg]"},
         {"distance", 0.3, 0.0, 20.0, "foot of the hill [m]"},
         kRough}},
       [](const Params& p, std::uint64_t s) { return slope(p, s, 0.9f, 0.45f); }},
      {{"slope",
        "concrete slope (scenes 11, 40)",
        {{"angle", 12.0, -40.0, 60.0, "incline [deg]"},
         {"distance", 0.3, 0.0, 20.0, "foot of the slope [m]"},
         {"roughness", 0.005, 0.0, 0.5, "relief [m]"}}},
       [](const Params& p, std::uint64_t s) { return slope(p, s, 0.6f, 0.6f); }},
      {{"bush",
        "bush very near: volumetric scatter (scenes 2, 3, 19, 20)",
        {kRough,
         {"distance", 0.5, 0.0, 10.0, "distance to the bush [m]"},
         {"radius", 0.9, 0.1, 5.0, "bush radius [m]"},
         {"free_path", 0.12, 0.01, 2.0, "mean free path of a ray in foliage [m]"}}},
       bush},
      {{"tree",
        "tree very near: trunk, low branches, canopy (scenes 6, 8, 9, 26, 36, 37)",
        {kRough,
         {"distance", 0.6, 0.0, 10.0, "distance to the trunk [m]"},
         {"trunk_radius", 0.25, 0.02, 2.0, "trunk radius [m]"},
         {"free_path", 0.25, 0.01, 2.0, "foliage free path [m]"}}},
       tree},
      {{"car",
        "car very near (scene 21)",
        {{"distance", 0.9, 0.1, 20.0, "distance to the car side [m]"},
         {"yaw", 0.0, -90.0, 90.0, "car heading [deg]"}}},
       car},
      {{"railing",
        "railing very near: balusters and rails (scenes 10, 38)",
        {{"distance", 0.8, 0.1, 20.0, "distance [m]"},
         {"spacing", 0.12, 0.03, 2.0, "baluster spacing [m]"},
         {"height", 1.0, 0.1, 3.0, "rail height [m]"}}},
       railing},
      {{"rubble",
        "concrete with rubble (scene 25)",
        {{"count", 40, 0, 500, "pieces"}, {"max_size", 0.35, 0.01, 2.0, "largest piece [m]"}}},
       rubble},
  };
}

}  // namespace pcl_terrain::sim::detail
