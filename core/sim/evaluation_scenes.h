// Randomised evaluation scenes (docs/evaluation.md): tables that neither the shipped scenarios nor
// RandomVariant produce, for measuring the search, the attention and the face acquisition out of
// sample. A scene is drawn from its seed alone: a seated person 1.0-1.35 m from the head and up to
// 25 cm to the side, who looks at the head for 2 s and then in turn at two or three of the 2-4
// objects on the table (7 s each), all within 45 cm of their midline; cups, boxes and balls of 3-18
// cm, textured (stripes, checker, noise) when looked at, solid or textured when not, at least 15 cm
// apart and none hiding a looked-at one from the person's eyes or either camera; head_follow
// 0.2-0.7, gaze-sensor noise 0.5-2 deg, image noise 1-3 grey levels; brick, plain or wooden walls
// (a third of them skin-coloured), stone or wooden floors, the lamp's direction and brightness
// varied.
//
// Seeds are split into two disjoint sets: parameters are chosen on the tuning set only, and the
// test set is measured and reported, never used to choose.
#pragma once

#include <string>
#include <vector>

#include "core/sim/scenario.h"

namespace ag::sim {

enum class EvaluationSet { kTuning, kTest };

// The set's first seed: tuning scenes are seeds 1, 2, ...; test scenes 100001, 100002, ...
unsigned EvaluationFirstSeed(EvaluationSet set);
const char* EvaluationSetName(EvaluationSet set);  // "tuning", "test"
// "tuning" or "test"; throws CheckError naming the text otherwise.
EvaluationSet ParseEvaluationSet(const std::string& text);

// The scene as scenario JSON (a file `activegaze-cli run --scenario` takes), named
// "eval_<seed>". Deterministic in `seed` (std::mt19937 and libstdc++'s distributions, each draw
// its own statement so no compiler's argument order changes a scene).
std::string EvaluationSceneJson(unsigned seed);
// The same scene, parsed.
Scenario EvaluationScene(unsigned seed);

// One look at an object: the person fixates object_id from t_start_s until t_end_s (the next
// gaze keyframe, or the end of the scenario).
struct Look {
  std::string object_id;
  double t_start_s = 0.0, t_end_s = 0.0;
};
// The scenario's looks at objects, in order (looks at the head or at nothing left out).
std::vector<Look> LooksOf(const Scenario& scenario);

}  // namespace ag::sim
