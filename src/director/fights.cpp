// Fights told action to action (see fights.h).
#include "director/fights.h"

#include <algorithm>
#include <cstdlib>
#include <optional>

#include "director/key_beats.h"
#include "director/wording.h"

namespace gamecomic::director {
namespace {

// What becomes of each frame of a scene when a run of kills is retold.
enum class Fate { kOutside, kKeep, kDrop, kLine };

bool shows(const FrameDirective& frame, const std::string& id) {
  return frame.main == id ||
         std::find(frame.secondary.begin(), frame.secondary.end(), id) != frame.secondary.end();
}

bool withFront(const FrameDirective& frame, const std::string& main, const std::string& other) {
  return frame.main == main && !frame.secondary.empty() && frame.secondary.front() == other;
}

// The frame that shows the shot of a kill: the killer firing at the victim, in the second before.
bool isShotOf(const FrameDirective& frame, const ToldKill& kill, int reach) {
  return frame.idiom == "firing" && withFront(frame, kill.killer, kill.victim) &&
         frame.tick >= kill.tick - reach && frame.tick <= kill.tick;
}

// The frame that shows the victim going down, or the killer over it; or, before the kill, the
// victim hit by the killer (which can be retimed to show the fall).
bool isFallOf(const FrameDirective& frame, const ToldKill& kill, int reach, bool before) {
  if (before ? frame.tick < kill.tick - reach || frame.tick >= kill.tick
             : frame.tick < kill.tick || frame.tick > kill.tick + reach)
    return false;
  return (frame.idiom == "firing" && withFront(frame, kill.victim, kill.killer)) ||
         (!before && frame.idiom == "kill" && withFront(frame, kill.killer, kill.victim));
}

// Where the kill's fall frame is: one at or after the kill, else the victim hit before it.
std::optional<size_t> fallOf(const std::vector<FrameDirective>& frames,
                             const std::vector<Fate>& fate, const ToldKill& kill, int reach) {
  for (const bool before : {false, true}) {
    for (size_t i = 0; i < frames.size(); ++i) {
      if (fate[i] != Fate::kOutside && isFallOf(frames[i], kill, reach, before)) return i;
    }
  }
  return std::nullopt;
}

// Frames a fight keeps whatever else happens in it: the scene's opening, the point of view's
// death or its killer, a power-up, and a weapon or power-up picked up (key beats).
bool keptInFights(const FrameDirective& frame, const Session& session) {
  if (frame.idiom == "exposition" || frame.idiom == "death" || frame.idiom == "killed" ||
      frame.idiom == "shield")
    return true;
  if (frame.idiom == "pickup")
    return !frame.secondary.empty() &&
           isKeyItem(session, session.findEntity(frame.secondary.front()));
  return frame.idiom != "firing" && frame.idiom != "kill" && frame.idiom != "melee" &&
         frame.idiom != "moment" && frame.idiom != "shielded" && frame.idiom != "arrival";
}

// A line said in one frame of its own (not a piece of a longer text), which may be said over
// the fight instead.
bool isOneLine(const std::vector<FrameDirective>& frames, size_t i) {
  const FrameDirective& frame = frames[i];
  return frame.idiom == "conversation" && frame.balloons.size() == 1 && !frame.continued &&
         (i + 1 == frames.size() || !frames[i + 1].continued);
}

void tellRun(std::vector<FrameDirective>& frames, const std::vector<ToldKill>& run,
             const Session& session, const FightRules& rules) {
  const int from = run.front().tick - rules.reach, to = run.back().tick + rules.reach;
  std::vector<Fate> fate(frames.size(), Fate::kOutside);
  std::vector<size_t> falls;  // kept falls, in time order
  std::optional<size_t> shot;
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameDirective& frame = frames[i];
    if (frame.tick < from || frame.tick > to) continue;
    if (isOneLine(frames, i)) {
      fate[i] = Fate::kLine;
    } else if (keptInFights(frame, session) || !frame.balloons.empty()) {
      fate[i] = Fate::kKeep;
    } else {
      fate[i] = Fate::kDrop;
    }
  }
  // The first kill's shot, then each kill's fall.
  for (size_t i = 0; i < frames.size() && !shot; ++i) {
    if (fate[i] != Fate::kOutside && isShotOf(frames[i], run.front(), rules.reach)) shot = i;
  }
  if (shot) fate[*shot] = Fate::kKeep;
  for (const ToldKill& kill : run) {
    const std::optional<size_t> found = fallOf(frames, fate, kill, rules.reach);
    if (!found) continue;
    const size_t i = *found;
    if (frames[i].tick < kill.tick) {  // the victim hit: shown at its fall instead
      frames[i].tick = kill.tick;
      frames[i].description =
          capitalized(entityName(session, session.findEntity(kill.victim))) + " goes down";
    }
    // Falls close together are one frame: the later victim joins the frame before.
    if (!falls.empty()) {
      FrameDirective& before = frames[falls.back()];
      const size_t victims = before.secondary.size();  // the killer and the victims after it
      if (frames[i].tick - before.tick <= rules.mergeGap && victims < rules.victimsPerFrame &&
          before.idiom == "firing") {
        if (!shows(before, kill.victim)) before.secondary.push_back(kill.victim);
        std::vector<int> down = {session.findEntity(before.main)};
        for (size_t k = 1; k < before.secondary.size(); ++k)
          down.push_back(session.findEntity(before.secondary[k]));
        before.description = capitalized(entityNames(session, down)) + " go down";
        if (fate[i] != Fate::kKeep) fate[i] = Fate::kDrop;
        continue;
      }
    }
    fate[i] = Fate::kKeep;
    falls.push_back(i);
  }
  // Talk over action: each line said in the fight goes on its nearest frame without words.
  for (size_t i = 0; i < frames.size(); ++i) {
    if (fate[i] != Fate::kLine) continue;
    const BalloonDirective& line = frames[i].balloons.front();
    std::optional<size_t> best;
    for (size_t j = 0; j < frames.size(); ++j) {
      const FrameDirective& frame = frames[j];
      if (fate[j] != Fate::kKeep || !frame.balloons.empty() || frame.shot == Shot::kFirstPerson ||
          frame.idiom == "exposition" || frame.continued)
        continue;
      // The speaker is the frame's subject: the camera is on it, so is the balloon's tail.
      if (frame.main != line.speaker) continue;
      const auto distance = [&](size_t k) { return std::abs(frames[k].tick - frames[i].tick); };
      if (!best || distance(j) < distance(*best)) best = j;
    }
    if (!best) {
      fate[i] = Fate::kKeep;
      continue;
    }
    FrameDirective& over = frames[*best];
    over.balloons.push_back(line);
    over.hint = LayoutHint::kFixed;
    fate[i] = Fate::kDrop;
  }
  std::vector<FrameDirective> kept;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (fate[i] != Fate::kDrop) kept.push_back(std::move(frames[i]));
  }
  std::stable_sort(kept.begin(), kept.end(), [](const FrameDirective& a, const FrameDirective& b) {
    return a.tick < b.tick;
  });
  frames = std::move(kept);
}

}  // namespace

void tellFightsActionToAction(std::vector<FrameDirective>& frames, std::vector<ToldKill> kills,
                              const Session& session, const FightRules& rules) {
  std::stable_sort(kills.begin(), kills.end(),
                   [](const ToldKill& a, const ToldKill& b) { return a.tick < b.tick; });
  std::vector<ToldKill> run;
  for (size_t k = 0; k <= kills.size(); ++k) {
    if (k == kills.size() || (!run.empty() && kills[k].tick - run.back().tick > rules.runGap)) {
      if (!run.empty()) tellRun(frames, run, session, rules);
      run.clear();
    }
    if (k < kills.size()) run.push_back(kills[k]);
  }
}

}  // namespace gamecomic::director
