// Randomised variants of a scenario for robustness sweeps: the person's and the objects' positions
// jittered within a reachable, visible range, the gaze-sensor noise and the seed drawn anew.
#pragma once

#include "core/sim/scenario.h"

namespace ag::sim {

struct VariantRanges {
  double person_dx_m = 0.15;  // person moved by up to +-15 cm sideways
  double person_dz_m = 0.10;  // and +-10 cm in depth
  double object_dx_m = 0.10;  // each object by up to +-10 cm sideways
  double object_dz_m = 0.08;  // and +-8 cm in depth
  double max_object_offset_m =
      0.22;  // objects stay this close to the person's midline (hands at 0.30)
  double gaze_sigma_min_deg = 0.5, gaze_sigma_max_deg = 2.0;
};

// Deterministic in `seed`; the variant's own seed is derived from it.
Scenario RandomVariant(const Scenario& base, unsigned seed, const VariantRanges& ranges = {});

}  // namespace ag::sim
