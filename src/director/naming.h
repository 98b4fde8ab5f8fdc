// Names said where a reader first meets them (CRAFT.md, "Who is who"): the pictures show a
// zombieman or a super shotgun, but only words can say which.
#pragma once

#include "director/directing.h"
#include "log/session.h"

namespace gamecomic::director {

// In reading order, over a script whose frames are told: the opening caption names the point
// of view and the players with it ("Green and Blue, in the west room…"); the first shot at a
// kind of monster names it ("Green opens fire on a zombieman."); an item picked up is named in
// the panel that shows it taken ("Green grabs a super shotgun!"), once per kind. A frame with a
// caption or balloons of its own is left as it is.
void nameOnFirstAppearance(DirectingScript& script, const Session& session);

}  // namespace gamecomic::director
