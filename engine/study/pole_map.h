// The pole map of the pole_placement study (thesis B figure 6.4): open-loop poles (crosses),
// closed-loop poles (diamonds) and the desired poles (rings drawn last, so an assigned pole shows
// both), the LMI region shaded (its named parts; custom (R, S) parts are not drawn). Used by the
// study's result and by the pole-placement panel, which draws the current settings with it.
#pragma once

#include "poles/lmi_region.h"
#include "poles/pole_placement.h"
#include "study/figure.h"

namespace ew {

/// Figure "pole_map"; any of the pole vectors may be empty.
Figure PoleMapFigure(const poles::CVec& open_loop, const poles::CVec& desired, const poles::CVec& closed_loop,
                     const poles::RegionSpec& region);

}  // namespace ew
