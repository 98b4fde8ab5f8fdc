// Rules over the frames of one scene (see frame_rules.h).
#include "director/frame_rules.h"

#include <algorithm>
#include <cstdlib>

namespace gamecomic::director {

void varyShots(std::vector<FrameDirective>& frames) {
  for (size_t i = 1; i < frames.size(); ++i) {
    FrameDirective& frame = frames[i];
    const FrameDirective& before = frames[i - 1];
    // The point of view's death is the scene's peak: its blow stays as close as it was asked.
    if (frame.continued || frame.transition == Transition::kMoment ||
        frame.shot == Shot::kFirstPerson || frame.idiom == "death")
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

bool isFall(const FrameDirective& frame, const Session& session) {
  if (frame.idiom != "firing" || isShot(frame)) return false;
  const int victim = session.findEntity(frame.main);
  if (victim < 0) return false;
  const int reach = session.tickrate;
  const auto first =
      std::lower_bound(session.ticks.begin(), session.ticks.end(), frame.tick - reach,
                       [](const Tick& tick, int t) { return tick.t < t; });
  for (auto tick = first; tick != session.ticks.end() && tick->t <= frame.tick + reach; ++tick) {
    for (const Event& event : tick->events) {
      if ((event.kind == "kill" && event.b == victim) || (event.kind == "die" && event.a == victim))
        return true;
    }
  }
  return false;
}

namespace {

// The health a monster the frame shows going down had; 0 for any other frame.
int fallenHealth(const FrameDirective& frame, const Session& session) {
  if (!isFall(frame, session)) return 0;
  const int victim = session.findEntity(frame.main);
  if (victim < 0) return 0;
  const Entity& entity = session.entities[static_cast<size_t>(victim)];
  return entity.entityClass == "monster" ? entity.initial.health : 0;
}

// A book has a tall row for about each this many frames (a page of rows of three).
constexpr size_t kFramesPerPeak = 12;

// §8 makes a row without a B panel a row of equal panels; a run of more than kMostWithoutBig
// frames without one would make a page of them. Its strongest action is big: the fall of the
// strongest monster in it (the first of equals), else its first shot; talk stays as it is.
constexpr size_t kMostWithoutBig = 6;

void breakLongRuns(std::vector<FrameDirective>& frames, const Session& session) {
  auto score = [&](const FrameDirective& frame) {
    const int health = fallenHealth(frame, session);
    return health > 0 ? 1000 + health : isShot(frame) ? 1 : 0;
  };
  size_t runStart = 0;  // the first frame after the last B
  for (size_t i = 0; i <= frames.size(); ++i) {
    if (i < frames.size() && frames[i].hint != LayoutHint::kBig) continue;
    // frames [runStart, i) hold no B: the best of each stretch of kMostWithoutBig + 1 is one.
    while (i - runStart > kMostWithoutBig) {
      const size_t end = runStart + kMostWithoutBig + 1;
      size_t best = runStart;
      for (size_t j = runStart; j < end; ++j) {
        if (score(frames[j]) > score(frames[best])) best = j;
      }
      if (score(frames[best]) > 0) frames[best].hint = LayoutHint::kBig;
      runStart = score(frames[best]) > 0 ? best + 1 : end;
    }
    runStart = i + 1;
  }
}

}  // namespace

void markBookPeaks(DirectingScript& script, const Session& session, int strongHealth) {
  std::vector<FrameDirective*> frames;  // in reading order, each scene's own
  std::vector<size_t> sceneOf;
  for (size_t s = 0; s < script.scenes.size(); ++s) {
    for (FrameDirective& frame : script.scenes[s].frames) {
      frames.push_back(&frame);
      sceneOf.push_back(s);
    }
  }
  if (frames.empty()) return;
  // The frames before and after i in its scene (after: not continued text, which shares i's
  // picture).
  auto before = [&](size_t i) -> FrameDirective* {
    return i > 0 && sceneOf[i - 1] == sceneOf[i] ? frames[i - 1] : nullptr;
  };
  auto after = [&](size_t i) -> FrameDirective* {
    return i + 1 < frames.size() && sceneOf[i + 1] == sceneOf[i] && !frames[i + 1]->continued
               ? frames[i + 1]
               : nullptr;
  };
  // The candidates, most telling first: the first death of the point of view, the strongest
  // fall, the ending, the opening, then its other deaths (a book of many deaths is not a run of
  // splash panels of them).
  std::vector<std::vector<FrameDirective*>> peaks, laterDeaths;
  size_t strongest = frames.size();
  int most = strongHealth - 1;
  for (size_t i = 0; i < frames.size(); ++i) {
    FrameDirective& frame = *frames[i];
    if (isDeathBlow(frame)) {
      std::vector<std::vector<FrameDirective*>>& into = peaks.empty() ? peaks : laterDeaths;
      into.push_back({&frame});
      if (FrameDirective* fall = after(i); fall && fall->idiom == "death")
        into.back().push_back(fall);
    }
    if (const int health = fallenHealth(frame, session); health > most) {
      most = health;
      strongest = i;
    }
  }
  if (strongest < frames.size()) {
    FrameDirective& fall = *frames[strongest];
    peaks.push_back({&fall});
    FrameDirective* shot = before(strongest);
    if (shot && isShot(*shot) &&
        std::find(shot->secondary.begin(), shot->secondary.end(), fall.main) !=
            shot->secondary.end())
      peaks.back().insert(peaks.back().begin(), shot);
  }
  if (frames.back()->idiom == "ending") peaks.push_back({frames.back()});
  peaks.push_back({frames.front()});
  peaks.insert(peaks.end(), laterDeaths.begin(), laterDeaths.end());
  // About one a page of frames: a short book keeps its pages few.
  const size_t budget = std::max<size_t>(1, frames.size() / kFramesPerPeak);
  for (size_t p = 0; p < peaks.size() && p < budget; ++p)
    for (FrameDirective* frame : peaks[p]) frame->peak = true;
}

void tellLaterDeathsByTheirBlow(DirectingScript& script) {
  int deaths = 0;
  for (SceneDirective& scene : script.scenes) {
    std::vector<FrameDirective>& frames = scene.frames;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (!isDeathBlow(frames[i]) || ++deaths <= 2 || i == 0) continue;
      const FrameDirective& striking = frames[i - 1];
      if (striking.idiom == "killed" && !frames[i].secondary.empty() &&
          striking.main == frames[i].secondary.front() && striking.balloons.empty() &&
          striking.caption.empty()) {
        frames.erase(frames.begin() + static_cast<long>(i - 1));
        --i;
      }
    }
  }
}

void markPeaks(std::vector<FrameDirective>& frames, const Session& session) {
  FrameDirective* strongest = nullptr;
  int strongestHealth = 0, weakestHealth = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    FrameDirective& frame = frames[i];
    // A death told at length (its fall follows the blow) is big; one told by its blow alone,
    // one of many, is not.
    const bool fallFollows = i + 1 < frames.size() && frames[i + 1].idiom == "death" &&
                             frames[i + 1].transition == Transition::kMoment;
    if ((isDeathBlow(frame) && fallFollows) || frame.idiom == "shield") {
      frame.hint = LayoutHint::kBig;
      continue;
    }
    if (isDeathBlow(frame)) continue;
    if (!isFall(frame, session)) continue;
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
  breakLongRuns(frames, session);
}

}  // namespace gamecomic::director
