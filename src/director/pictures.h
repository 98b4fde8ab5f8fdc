// The director's pictures: the paper's Figure 6 (a top view of the map with the point of view's
// path and the chosen cameras) and Figure 7 (the candidate cameras of one frame side by side,
// the chosen one marked).
#pragma once

#include <filesystem>

#include "director/camera_solver.h"
#include "director/directing.h"
#include "log/session.h"
#include "world/world.h"

namespace gamecomic::director {

// The map's lines, the point of view's path over the session (thicker inside the directed
// scenes) and every frame's camera as a small wedge of its field of view. SVG or PNG by the
// path's extension; throws UsageError for another. Written atomically.
void drawDirectingMap(const std::filesystem::path& path, const world::World& world,
                      const Session& session, const DirectingScript& script);

// A contact sheet of the candidates of one frame, rendered in colour at the solver's scoring
// size: each labelled with its score, those that could not see the centre or were on the far
// side of the 180° line dimmed, the chosen one framed in red. PNG; written atomically.
void drawCandidateSheet(const std::filesystem::path& path, CameraSolver& solver,
                        const FrameDirective& frame, const CameraSolution& solution);

}  // namespace gamecomic::director
