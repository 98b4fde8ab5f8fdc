// Key beats and the levels that tell them (see key_beats.h).
#include "director/key_beats.h"

#include <algorithm>

#include "scener/scened.h"
#include "world/things.h"

namespace gamecomic::director {
namespace {

// How much a beat is worth as a highlight: its kind first, then how busy the moment is.
double strength(const Session& session, const scener::ScenedStory& story, const Occurrence& beat) {
  const Event& event = *beat.event;
  double kind = event.kind == "die" ? 5 : event.kind == "kill" ? 4 : event.kind == "say" ? 1 : 2;
  if (event.kind == "pickup" &&
      world::thingKindNamed(session.entities[static_cast<size_t>(event.b)].kind)->thingClass ==
          world::ThingClass::kPowerup)
    kind = 4.5;  // rarer than a kill, and it changes the story
  const auto& level = story.smoothedLevel;
  const double busy =
      beat.tick < static_cast<int>(level.size()) ? level[static_cast<size_t>(beat.tick)] : 0.0;
  return kind * 1e6 + busy;
}

}  // namespace

bool isKeyBeat(const Session& session, int pov, const Event& event) {
  if (event.kind == "kill" || event.kind == "die") return event.a == pov;
  if (event.kind == "say") return event.a == pov || event.b == pov;
  if (event.kind != "pickup" || event.a != pov || event.b < 0) return false;
  const world::ThingKind* kind =
      world::thingKindNamed(session.entities[static_cast<size_t>(event.b)].kind);
  return kind && (kind->thingClass == world::ThingClass::kWeapon ||
                  kind->thingClass == world::ThingClass::kPowerup);
}

std::set<size_t> beatsForLevel(const Session& session, const scener::ScenedStory& story, int pov,
                               const std::vector<Occurrence>& occurrences, int level,
                               int highlightWindows) {
  std::vector<const Occurrence*> beats;
  for (const Occurrence& occurrence : occurrences) {
    if (isKeyBeat(session, pov, *occurrence.event)) beats.push_back(&occurrence);
  }
  std::set<size_t> chosen;
  if (beats.empty()) return chosen;
  if (level >= scener::kLevelsOfDetail) {
    for (const Occurrence* beat : beats) chosen.insert(beat->order);
    return chosen;
  }
  const int windows = highlightWindows << (level - 1);
  const int first = beats.front()->tick;
  const double width = static_cast<double>(beats.back()->tick - first + 1) / windows;
  std::vector<const Occurrence*> best(static_cast<size_t>(windows), nullptr);
  for (const Occurrence* beat : beats) {
    const auto window =
        static_cast<size_t>(std::min(windows - 1, static_cast<int>((beat->tick - first) / width)));
    if (!best[window] || strength(session, story, *beat) > strength(session, story, *best[window]))
      best[window] = beat;
  }
  for (const Occurrence* beat : best) {
    if (beat) chosen.insert(beat->order);
  }
  return chosen;
}

}  // namespace gamecomic::director
