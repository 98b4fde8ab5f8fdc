// Rules over the frames of one scene (see frame_rules.h).
#include "director/frame_rules.h"

#include <algorithm>
#include <cstdlib>

namespace gamecomic::director {

void varyShots(std::vector<FrameDirective>& frames) {
  for (size_t i = 1; i < frames.size(); ++i) {
    FrameDirective& frame = frames[i];
    const FrameDirective& before = frames[i - 1];
    if (frame.continued || frame.transition == Transition::kMoment ||
        frame.shot == Shot::kFirstPerson)
      continue;
    if (frame.shot != before.shot || frame.main != before.main) continue;
    switch (frame.shot) {
      case Shot::kCloseUp:
        frame.shot = Shot::kMedium;
        break;
      case Shot::kMedium:
        frame.shot = Shot::kLong;
        break;
      case Shot::kLong:
        frame.shot = Shot::kMedium;
        break;
      case Shot::kWide:
        frame.shot = Shot::kLong;
        break;
      case Shot::kFirstPerson:
        break;
    }
  }
}

void dropRepeatedFalls(std::vector<FrameDirective>& frames, int reach) {
  std::vector<FrameDirective> kept;
  for (const FrameDirective& frame : frames) {
    const bool repeated =
        frame.idiom == "kill" && !frame.secondary.empty() &&
        std::any_of(frames.begin(), frames.end(), [&](const FrameDirective& other) {
          return other.idiom == "firing" && other.main == frame.secondary.front() &&
                 std::abs(other.tick - frame.tick) <= reach;
        });
    if (!repeated) kept.push_back(frame);
  }
  frames = std::move(kept);
}

void markPeaks(std::vector<FrameDirective>& frames, const Session& session) {
  FrameDirective* strongest = nullptr;
  int strongestHealth = 0, weakestHealth = 0;
  for (FrameDirective& frame : frames) {
    if ((frame.idiom == "death" && frame.transition == Transition::kSubject) ||
        frame.idiom == "shield") {
      frame.hint = LayoutHint::kBig;
      continue;
    }
    if (frame.idiom != "firing" || isShot(frame)) continue;
    const int victim = session.findEntity(frame.main);
    if (victim < 0) continue;
    const Entity& entity = session.entities[static_cast<size_t>(victim)];
    if (entity.entityClass != "monster") continue;
    const int health = entity.initial.health;
    if (!strongest) weakestHealth = health;
    weakestHealth = std::min(weakestHealth, health);
    if (!strongest || health > strongestHealth) {
      strongest = &frame;
      strongestHealth = health;
    }
  }
  if (strongest && strongestHealth > weakestHealth) strongest->hint = LayoutHint::kBig;
}

}  // namespace gamecomic::director
