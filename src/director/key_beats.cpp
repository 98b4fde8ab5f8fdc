// Key beats and the levels that tell them (see key_beats.h).
#include "director/key_beats.h"

#include <algorithm>
#include <cstdint>

#include "scener/scened.h"
#include "world/things.h"

namespace gamecomic::director {
namespace {

// How much a beat is worth as a highlight: its kind first, then how busy the moment is. The
// first death is the story's turn; a death after it weighs less than a kill.
double strength(const Session& session, const scener::ScenedStory& story, const Occurrence& beat,
                size_t firstDeath) {
  const Event& event = *beat.event;
  double kind = event.kind == "die"    ? (beat.order == firstDeath ? 5 : 3.5)
                : event.kind == "kill" ? 4
                : event.kind == "say"  ? 1
                                       : 2;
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

std::vector<const Occurrence*> occurrencesIn(const std::vector<Occurrence>& occurrences, int start,
                                             int end) {
  std::vector<const Occurrence*> found;
  auto first = std::lower_bound(occurrences.begin(), occurrences.end(), start,
                                [](const Occurrence& o, int t) { return o.tick < t; });
  for (auto it = first; it != occurrences.end() && it->tick <= end; ++it) found.push_back(&*it);
  return found;
}

size_t firstDeathOf(const std::vector<Occurrence>& occurrences, int entity) {
  for (const Occurrence& occurrence : occurrences) {
    if (occurrence.event->kind == "die" && occurrence.event->a == entity) return occurrence.order;
  }
  return SIZE_MAX;
}

bool isKeyItem(const Session& session, int item) {
  if (item < 0) return false;
  const world::ThingKind* kind =
      world::thingKindNamed(session.entities[static_cast<size_t>(item)].kind);
  return kind && (kind->thingClass == world::ThingClass::kWeapon ||
                  kind->thingClass == world::ThingClass::kPowerup);
}

bool isKeyBeat(const Session& session, int pov, const Event& event) {
  if (event.kind == "kill" || event.kind == "die") return event.a == pov;
  if (event.kind == "say") return event.a == pov || event.b == pov;
  return event.kind == "pickup" && event.a == pov && isKeyItem(session, event.b);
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
  const size_t firstDeath = firstDeathOf(occurrences, pov);
  const int windows = highlightWindows << (level - 1);
  const int first = beats.front()->tick;
  const double width = static_cast<double>(beats.back()->tick - first + 1) / windows;
  std::vector<const Occurrence*> best(static_cast<size_t>(windows), nullptr);
  for (const Occurrence* beat : beats) {
    const auto window =
        static_cast<size_t>(std::min(windows - 1, static_cast<int>((beat->tick - first) / width)));
    if (!best[window] || strength(session, story, *beat, firstDeath) >
                             strength(session, story, *best[window], firstDeath))
      best[window] = beat;
  }
  for (const Occurrence* beat : best) {
    if (beat) chosen.insert(beat->order);
  }
  return chosen;
}

bool killsWith(const std::vector<Occurrence>& occurrences, const Occurrence& shot, int window) {
  for (const Occurrence* next : occurrencesIn(occurrences, shot.tick, shot.tick + window)) {
    if (next->order > shot.order && next->event->kind == "kill" &&
        next->event->a == shot.event->a && next->event->b == shot.event->b)
      return true;
  }
  return false;
}

void dropShotsBeforeKills(const Session& session, const std::vector<Occurrence>& occurrences,
                          const std::set<size_t>& told, int lead,
                          std::vector<FrameDirective>& frames) {
  for (const size_t order : told) {
    const Occurrence& kill = occurrences[order];
    if (kill.event->kind != "kill" || kill.event->a < 0 || kill.event->b < 0) continue;
    int killingShot = -1;
    for (const Occurrence* shot : occurrencesIn(occurrences, kill.tick - lead, kill.tick)) {
      if (shot->event->kind == "shoot" && shot->event->a == kill.event->a &&
          shot->event->b == kill.event->b)
        killingShot = shot->tick;
    }
    if (killingShot < 0) continue;
    const std::string shooter = session.entities[static_cast<size_t>(kill.event->a)].id,
                      target = session.entities[static_cast<size_t>(kill.event->b)].id;
    std::erase_if(frames, [&](const FrameDirective& frame) {
      if (frame.idiom != "firing" || frame.secondary.empty()) return false;
      const bool pair = (frame.main == shooter && frame.secondary.front() == target) ||
                        (frame.main == target && frame.secondary.front() == shooter);
      // The killing shot's own frame is the tick before it lands.
      return pair && frame.tick >= kill.tick - session.tickrate && frame.tick < killingShot - 1;
    });
  }
}

}  // namespace gamecomic::director
