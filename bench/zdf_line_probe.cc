// ZDF along the true gaze line, for choosing the search's fovea: for a scenario at a time when the
// person fixates an object, scores P(d), d = 0.15..0.65 m in 7.5 mm steps, two ways -- from one
// stereo pair taken fixating P(0.4) (the fast search's multi-candidate form) and by fixating every
// P(d) (the paper's stepping search) -- and prints where each peaks, for several fovea radii, next
// to where the gaze line enters the looked-at object and passes its centre.
//   ./build/bench/zdf_line_probe [SCENARIO T_S] ...   (default: the three search scenarios)
#include <cstdio>
#include <string>
#include <vector>

#include "core/geometry/head_ik.h"
#include "core/sim/stereo_rig.h"
#include "core/vision/zdf.h"

using namespace ag;

namespace {

void Probe(const std::string& name, double t) {
  const sim::Scenario s =
      sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json");
  const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const HeadKinematics kin = sim::ScenarioKinematics(s);
  sim::StereoRig rig(world, kin, sim::ScenarioCamera(s));
  const sim::WorldState st = world.StateAt(t);
  const GazeLine line{st.person.HeadOrigin(), st.person.GazeDirection()};
  const auto hit = world.CastRay(st, line.origin_in_world, line.direction_in_world);
  double centre_d = 0;
  for (const auto& o : st.objects)
    if (o.id == st.person.gaze_target_id) centre_d = line.ParameterOfClosestPoint(o.centre_m);
  std::printf("%s t=%.1f s: looks at %s; line enters %s at d=%.3f, passes its centre at d=%.3f\n",
              name.c_str(), t, st.person.gaze_target_id.c_str(), hit ? hit->id.c_str() : "-",
              hit ? hit->distance_m : 0.0, centre_d);
  std::vector<double> ds;
  for (double d = 0.15; d <= 0.6501; d += 0.0075) ds.push_back(d);
  const CameraIntrinsics k = rig.Intrinsics(1.0);
  for (const double radius : {100.0, 30.0, 12.0}) {
    for (const double contrast : {0.0, 4.0}) {
      ZdfOptions o;
      o.fovea_radius_px = radius;
      o.contrast_shift_px = contrast;
      const IkResult view = SolveFixationIk(kin, line.PointAt(0.4));
      const sim::StereoImages im = rig.Render(t, view.joints, 1.0, 1);
      const auto scores = ScoreGazeLine(PrepareZdfImage(im.left, o), PrepareZdfImage(im.right, o),
                                        kin, view.joints, k, k, line, ds, o);
      double fast = -2, fast_d = 0;
      for (const auto& c : scores)
        if (c.ncc && *c.ncc > fast) fast = *c.ncc, fast_d = c.d_m;
      double step = -2, step_d = 0;
      JointState q = view.joints;
      for (double d : ds) {
        q = SolveFixationIk(kin, line.PointAt(d), q).joints;
        const sim::StereoImages pair = rig.Render(t, q, 1.0, 2);
        const auto z = CentreZdf(PrepareZdfImage(pair.left, o), PrepareZdfImage(pair.right, o), o);
        if (z && *z > step) step = *z, step_d = d;
      }
      std::printf(
          "  fovea %5.1f px, contrast %.0f px: one-pair peak d=%.4f (%.3f), stepping peak d=%.4f "
          "(%.3f)\n",
          radius, contrast, fast_d, fast, step_d, step);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3) {
    for (int i = 1; i + 1 < argc; i += 2) Probe(argv[i], std::atof(argv[i + 1]));
  } else {
    Probe("look_at_cup", 8.0);
    Probe("three_objects", 12.0);
    Probe("cluttered_table", 6.0);
  }
  return 0;
}
