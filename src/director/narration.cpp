// Narration where the pictures cannot tell (see narration.h).
#include "director/narration.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>

#include "director/wording.h"

namespace gamecomic::director {
namespace {

// Whether a frame within reach ticks of tick has the victim in it.
bool shownNear(const std::vector<FrameDirective*>& frames, const std::string& victim, int tick,
               int reach) {
  return std::any_of(frames.begin(), frames.end(), [&](const FrameDirective* frame) {
    return std::abs(frame->tick - tick) <= reach &&
           (frame->main == victim || std::find(frame->secondary.begin(), frame->secondary.end(),
                                               victim) != frame->secondary.end());
  });
}

}  // namespace

void narrateKillsOffThePage(DirectingScript& script, const Session& session,
                            const std::vector<Occurrence>& occurrences, int pov) {
  std::vector<FrameDirective*> frames;  // in reading order
  for (SceneDirective& scene : script.scenes)
    for (FrameDirective& frame : scene.frames) frames.push_back(&frame);
  if (frames.empty() || pov < 0) return;
  std::map<size_t, std::vector<int>> untold;  // frame -> the victims it tells of
  for (const Occurrence& occurrence : occurrences) {
    const Event& event = *occurrence.event;
    if (event.kind != "kill" || event.a != pov || event.b < 0 || event.b == pov) continue;
    const std::string& victim = session.entities[static_cast<size_t>(event.b)].id;
    if (shownNear(frames, victim, occurrence.tick, session.tickrate)) continue;
    // The first frame after the kill, or the first after it without words of its own.
    const auto after = std::find_if(frames.begin(), frames.end(), [&](const FrameDirective* frame) {
      return frame->tick > occurrence.tick;
    });
    size_t at =
        after == frames.end() ? frames.size() - 1 : static_cast<size_t>(after - frames.begin());
    size_t quiet = at;
    while (quiet < frames.size() && !frames[quiet]->balloons.empty()) ++quiet;
    if (quiet < frames.size()) at = quiet;
    untold[at].push_back(event.b);
  }
  const std::string who = entityName(session, pov);
  for (const auto& [at, victims] : untold) {
    FrameDirective& frame = *frames[at];
    const std::string names = entityNames(session, victims, true);
    if (frame.idiom == "ending") {
      frame.caption = "Before the end, " + who + " downs " + names + ". " + frame.caption;
    } else {
      const std::string sentence = at == 0 ? who + " has already downed " + names + "."
                                   : frame.idiom == "exposition"
                                       ? "On the way, " + who + " downs " + names + "."
                                       : who + " also downs " + names + ".";
      frame.caption = frame.caption.empty() ? sentence : frame.caption + " " + sentence;
    }
  }
}

}  // namespace gamecomic::director
