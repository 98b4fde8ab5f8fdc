// Rules over the frames of one scene, in time order, once its idioms have told it.
#pragma once

#include <vector>

#include "director/directing.h"

namespace gamecomic::director {

// Memory: the same shot of the same subject is not repeated back to back, unless the frames are
// meant alike (text going on, moment to moment, first person).
void varyShots(std::vector<FrameDirective>& frames);

// A victim shown going down by a firing frame is not shown again, within reach ticks, by the
// kill's own frame.
void dropRepeatedFalls(std::vector<FrameDirective>& frames, int reach);

}  // namespace gamecomic::director
