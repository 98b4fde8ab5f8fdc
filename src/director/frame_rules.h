// Rules over the frames of one scene, in time order, once its idioms have told it.
#pragma once

#include <vector>

#include "director/directing.h"
#include "log/session.h"

namespace gamecomic::director {

// Whether the frame is a firing frame's outcome that shows its main entity going down: it dies
// within a second of the frame (an outcome of a shot that only hurts shows no fall).
bool isFall(const FrameDirective& frame, const Session& session);

// Memory: the same shot of the same subject is not repeated back to back, unless the frames are
// meant alike (text going on, moment to moment, first person).
void varyShots(std::vector<FrameDirective>& frames);

// A victim shown going down by a firing frame is not shown again, within reach ticks, by the
// kill's own frame.
void dropRepeatedFalls(std::vector<FrameDirective>& frames, int reach);

// Panel size follows the story (§8, CRAFT.md): the frames where a scene peaks are big (B): the
// blow that kills the point of view, a power-up, and the fall of the strongest monster the scene
// kills (by the health it had, when the scene kills more than one kind).
void markPeaks(std::vector<FrameDirective>& frames, const Session& session);

// The point of view's third death and those after it are told by their blow alone: the killer
// striking the tick before (the killed idiom) is left out, the blow keeping a part of it in the
// picture, so that a session of many deaths is not page after page of them.
void tellLaterDeathsByTheirBlow(DirectingScript& script);

// The moments the book turns on take a tall row (CRAFT.md: the page's biggest panel is its
// climax), about one for each page's worth of frames, in this order: each death blow of the
// point of view with its first fall, the shot and the fall of the strongest monster the book
// shows going down (strong: health from strongHealth on), the ending, the book's opening.
void markBookPeaks(DirectingScript& script, const Session& session, int strongHealth);

}  // namespace gamecomic::director
