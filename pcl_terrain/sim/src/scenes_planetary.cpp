// Planetary terrain of seed 001 (USARSim Mars): flat regolith (A), a boulder field (B), a crater
// rim (C). The seed shows the terrains only as pictures (not in its text), so their sizes are set
// from what it does give: with the usarsim_tof sensor and the planetary mount, the median points
// per snapshot match its Table 1 (A 814, B 1,724, C 1,567): a near-level sensor sees more returns
// only where near surfaces rise into its upper rows, so B's boulders reach 1.5 m and C's rim 0.9 m.
// C's flank is 40 deg, steeper than the robot's 35 deg limit, because the seed's truth calls C not
// drivable. These were chosen from point counts, labels and the seed's truth; the one classifier
// run of an intermediate candidate, and what it showed, is in docs/SIMULATION_EVAL.md.
#include "scene_builders.h"

#include <pcl_terrain/sim/random.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::sim::detail {
namespace {

using V3 = Eigen::Vector3f;

Primitive regolithGround(float roughness) {
  Primitive g = makeGround(0.f, SurfaceKind::Regolith);
  g.roughness = roughness;
  g.texture = 0.8f;
  g.reflectivity = 0.35f;
  return g;
}

// Half-buried rocks: ellipsoids centred below the surface, each wholly beyond x0 (so that no rock
// swallows the robot standing behind x0).
void addRocks(Scene& s, Rng& rng, int n, float max_radius, float x0, float x1, float y_half) {
  for (int i = 0; i < n; ++i) {
    const float r = max_radius * static_cast<float>(rng.uniform(0.25, 1.0));
    const V3 c(static_cast<float>(rng.uniform(std::min(x0 + r, x1), x1)),
               static_cast<float>(rng.uniform(-y_half, y_half)), -0.3f * r);
    Primitive rock = makeEllipsoid(
        c, V3(r, r * static_cast<float>(rng.uniform(0.7, 1.3)), r * 0.8f), SurfaceKind::Rock);
    rock.step = c.z() + 0.8f * r;  // its top above the ground: the label decides by it
    s.add(rock);
  }
}

Scene regolith(const Params& p, std::uint64_t seed) {
  Scene s;
  s.add(regolithGround(p.f("roughness")));
  Rng rng(seed, 0x4E6u);
  addRocks(s, rng, static_cast<int>(p("pebbles")), 0.05f, 1.0f, 7.0f,
           3.0f);  // pebbles, drivable over
  poseBox(s, -1.f, 1.f, -1.f, 1.f, 45.f);
  return s;
}

Scene rocks(const Params& p, std::uint64_t seed) {
  Scene s;
  s.add(regolithGround(p.f("roughness")));
  Rng rng(seed, 0x20Cu);
  addRocks(s, rng, static_cast<int>(p("count")), p.f("max_radius"), 0.8f, 5.0f, 2.0f);
  poseBox(s, -0.5f, 0.5f, -0.5f, 0.5f, 30.f);
  return s;
}

// A crater rim approximated by planar segments on a circle: the outer flank rises towards the
// robot, the inner wall falls away; a curved rim is many planes, not one.
Scene craterRim(const Params& p, std::uint64_t seed) {
  Scene s;
  s.add(regolithGround(p.f("roughness")));
  const float R = p.f("radius"), h = p.f("rim_height"), a = p.f("slope") * kDeg;
  const V3 centre(p.f("distance") + R + h / std::tan(a), 0.f, 0.f);
  const int nseg = static_cast<int>(p("segments"));
  const float flank = h / std::sin(a);  // slope length of the outer flank
  const float seg_w =
      2.f * (R + h / std::tan(a)) * std::tan(static_cast<float>(M_PI) / nseg) * 1.05f;
  for (int k = 0; k < nseg; ++k) {
    const float phi = 2.f * static_cast<float>(M_PI) * k / nseg;
    const V3 out(std::cos(phi), std::sin(phi), 0.f);
    // Outer flank: rises inwards from the foot at radius R + h/tan(a) to the crest at radius R.
    const float r_mid = R + 0.5f * h / std::tan(a);
    const V3 top_mid = centre + r_mid * out + V3(0, 0, 0.5f * h);
    const V3 n_top = (out * std::sin(a) + V3(0, 0, std::cos(a))).normalized();
    Primitive seg = makeBox(top_mid - 0.25f * n_top, V3(flank, seg_w, 0.5f),
                            phi + static_cast<float>(M_PI), SurfaceKind::CraterRim, -a);
    seg.texture = 0.8f;
    seg.reflectivity = 0.35f;
    seg.roughness = p.f("roughness");
    seg.step = 0.f;
    s.add(seg);
  }
  // Crater floor, lower than the surroundings.
  Primitive floor =
      makeEllipsoid(centre + V3(0, 0, -50.f - p.f("depth")), V3(R, R, 50.f), SurfaceKind::Regolith);
  s.add(floor);
  Rng rng(seed, 0xC7Au);
  addRocks(s, rng, static_cast<int>(p("rocks")), 0.25f, p.f("distance"),
           p.f("distance") + 2.f * h / std::tan(a) + 1.f, 2.f);
  poseBox(s, -0.8f, 0.5f, -1.f, 1.f, 20.f);
  return s;
}

}  // namespace

std::vector<BuilderEntry> planetaryBuilders() {
  const SceneParam rough{"roughness", 0.015, 0.0, 0.5, "regolith relief [m]"};
  return {
      {{"regolith",
        "planetary terrain A: flat regolith with pebbles (seed 001)",
        {rough, {"pebbles", 30, 0, 1000, "pebbles (< 5 cm)"}}},
       regolith},
      {{"rocks",
        "planetary terrain B: a field of boulders up to 1.5 m high (seed 001)",
        {rough,
         {"count", 30, 0, 1000, "rocks"},
         {"max_radius", 3.0, 0.02, 5.0,
          "largest rock radius [m]; a rock's top stands at half its radius"}}},
       rocks},
      {{"crater_rim",
        "planetary terrain C: a crater rim ahead, too steep to drive (seed 001)",
        {rough,
         {"distance", 0.8, 0.0, 20.0, "distance to the rim's outer foot [m]"},
         {"radius", 2.0, 0.5, 100.0, "crater radius at the crest [m]"},
         {"rim_height", 0.9, 0.05, 10.0, "rim height [m]"},
         {"slope", 40.0, 3.0, 70.0, "outer flank slope [deg]"},
         {"depth", 1.0, 0.0, 20.0, "crater floor depth [m]"},
         {"segments", 48, 6, 360, "planar segments around the rim"},
         {"rocks", 15, 0, 200, "rocks on the flank"}}},
       craterRim},
  };
}

}  // namespace pcl_terrain::sim::detail
