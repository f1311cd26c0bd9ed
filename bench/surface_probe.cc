// What the zoomed confirmation sees along a gaze line, against the ground truth: for a scenario at
// time T, along the person's true gaze line from 25 to 90 cm, the head fixates each P(d) (7.5 mm
// steps) at zoom Z and prints the plain NCC of the 30 px fovea at zero disparity, its disparity
// profile (every 4th px of +-16) and peak (FoveaDisparityPeak), and what the left camera's ray
// through P(d) meets in the world (object, table, wall or floor; the ray caster leaves the person
// out) and how far beyond P(d) (negative: in front of it). For finding out why a search chose a
// point (docs/evaluation.md).
//   ./build/bench/surface_probe SCENARIO.json T_S [ZOOM=3]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/geometry/head_ik.h"
#include "core/sim/stereo_rig.h"
#include "core/vision/zdf.h"

using namespace ag;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: surface_probe SCENARIO.json T_S [ZOOM]\n");
    return 2;
  }
  const sim::Scenario s = sim::LoadScenario(argv[1]);
  const double t = std::atof(argv[2]);
  const double zoom = argc > 3 ? std::atof(argv[3]) : 3.0;
  const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const HeadKinematics kin = sim::ScenarioKinematics(s);
  sim::StereoRig rig(world, kin, sim::ScenarioCameras(s));
  const sim::WorldState st = world.StateAt(t);
  const GazeLine line{st.person.HeadOrigin(), st.person.GazeDirection()};
  const auto chord = world.IntersectObject(st, st.person.gaze_target_id, line.origin_in_world,
                                           line.direction_in_world);
  std::printf("t=%.2f s: looks at %s; the line passes through it at d=%.3f..%.3f m\n", t,
              st.person.gaze_target_id.c_str(), chord ? chord->first : -1.0,
              chord ? chord->second : -1.0);
  ZdfOptions o;
  o.fovea_radius_px = 30.0;
  JointState q = SolveFixationIk(kin, line.PointAt(0.5)).joints;
  for (double d = 0.25; d <= 0.9001; d += 0.0075) {
    const Eigen::Vector3d p = line.PointAt(d);
    q = SolveFixationIk(kin, p, q).joints;
    const sim::StereoImages im = rig.Render(t, q, zoom, 7);
    const cv::Mat l = PrepareZdfImage(im.left, o), r = PrepareZdfImage(im.right, o);
    const Eigen::Vector2d c((l.cols - 1) / 2.0, (l.rows - 1) / 2.0);
    const int range = static_cast<int>(16 * l.cols / 320);
    std::string profile;
    for (int sh = -range; sh <= range; sh += range / 4) {
      char b[16];
      std::snprintf(
          b, sizeof b, " %+.2f",
          FoveaNcc(l, r, c, c + Eigen::Vector2d(sh, 0), o.RadiusFor(l.cols), o).value_or(-2.0));
      profile += b;
    }
    const auto peak = FoveaDisparityPeak(l, r, c, c, o, range);
    const Eigen::Vector3d cam = kin.WorldFromCamera(q, Eye::kLeft).translation();
    const auto hit = world.CastRay(st, cam, (p - cam).normalized());
    std::printf("d=%.4f |%s | peak %+.2f at %+5.1f px%s, second %+.2f | sees %s %+.3f m\n", d,
                profile.c_str(), peak ? peak->ncc : -2.0, peak ? peak->shift_px : 0.0,
                peak && peak->interior ? "" : " (edge)", peak ? peak->second_ncc : -2.0,
                hit ? hit->id.c_str() : "-", hit ? hit->distance_m - (p - cam).norm() : 0.0);
  }
  return 0;
}
