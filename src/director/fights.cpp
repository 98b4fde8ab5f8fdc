// Fights told action to action (see fights.h).
#include "director/fights.h"

#include <algorithm>
#include <cstdlib>
#include <optional>

#include "director/idioms.h"
#include "director/key_beats.h"
#include "director/narration.h"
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

// Where the kill's shot frame is: the one nearest the kill.
std::optional<size_t> shotOf(const std::vector<FrameDirective>& frames,
                             const std::vector<Fate>& fate, const ToldKill& kill, int reach) {
  std::optional<size_t> found;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (fate[i] != Fate::kOutside && isShotOf(frames[i], kill, reach)) found = i;
  }
  return found;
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

// Whether the line says its addressee's name.
bool namesAddressee(const Session& session, const BalloonDirective& line) {
  const int addressee = session.findEntity(line.addressee);
  if (addressee < 0) return false;
  const std::string& name = session.entities[static_cast<size_t>(addressee)].name;
  return !name.empty() && line.text.find(name) != std::string::npos;
}

// "The imp goes down"
std::string goesDown(const Session& session, const std::string& victim) {
  return capitalized(entityName(session, session.findEntity(victim))) + " goes down";
}

// "Green fires the shotgun at two imps"
std::string firesAt(const Session& session, const std::string& killer, const std::string& weapon,
                    const std::vector<std::string>& victims) {
  std::vector<int> targets;
  for (const std::string& victim : victims) targets.push_back(session.findEntity(victim));
  return capitalized(entityName(session, session.findEntity(killer))) + " fires " +
         (weapon.empty() ? "" : "the " + weapon + " ") + "at " + entityNames(session, targets);
}

// Ticks from a kill to its victim's fall frame: a strong monster (kStrongMonsterHealth) dies
// slowly, and its first frames of dying still stand, so its fall is seen later.
int fallDelayOf(const Session& session, const std::string& victim, const FightRules& rules) {
  const int entity = session.findEntity(victim);
  const bool strong =
      entity >= 0 && session.entities[static_cast<size_t>(entity)].entityClass == "monster" &&
      session.entities[static_cast<size_t>(entity)].initial.health >= kStrongMonsterHealth;
  return strong ? 2 * rules.fallDelay : rules.fallDelay;
}

// A frame the scene's idioms did not make: the killer firing at the victim the tick before it
// falls, or the victim going down.
FrameDirective fightFrame(const Session& session, const ToldKill& kill, bool shot, int tick) {
  FrameDirective frame;
  frame.tick = tick;
  frame.idiom = "firing";
  frame.main = shot ? kill.killer : kill.victim;
  frame.secondary = {shot ? kill.victim : kill.killer};
  frame.shot = Shot::kMedium;
  frame.transition = shot ? Transition::kSubject : Transition::kAction;
  frame.hint = LayoutHint::kSmall;
  if (shot) {
    frame.soundEffect = soundEffectFor(kill.weapon);
    frame.description = firesAt(session, kill.killer, kill.weapon, {kill.victim});
  } else {
    frame.description = goesDown(session, kill.victim);
  }
  return frame;
}

}  // namespace

void sayOverOwnShots(std::vector<FrameDirective>& frames, const Session& session,
                     const std::vector<Occurrence>& occurrences, int pov, int sceneStart,
                     const FightRules& rules) {
  std::vector<FrameDirective> falls;
  const size_t count = frames.size();
  for (size_t i = 0; i < count; ++i) {
    FrameDirective& frame = frames[i];
    if (!isOneLine(frames, i) || isWarning(frame)) continue;
    const int speaker = session.findEntity(frame.balloons.front().speaker);
    if (speaker < 0 || speaker == pov) continue;
    // The speaker's last kill in the two seconds before the line.
    const Event* kill = nullptr;
    int killTick = 0;
    for (const Occurrence& occurrence : occurrences) {
      if (occurrence.tick > frame.tick) break;
      const Event& event = *occurrence.event;
      if (event.kind == "kill" && event.a == speaker && event.b >= 0 && event.b != speaker &&
          occurrence.tick >= frame.tick - 2 * session.tickrate) {
        kill = &event;
        killTick = occurrence.tick;
      }
    }
    if (!kill || killTick - 1 < sceneStart) continue;
    // Words after a player fell since the kill answer that ("No! Green is down!"): said over
    // the shot before it, they would be read before the death.
    const bool fellSince = std::any_of(occurrences.begin(), occurrences.end(), [&](const auto& o) {
      return o.tick >= killTick && o.tick <= frame.tick && o.event->kind == "die" &&
             o.event->a >= 0 &&
             session.entities[static_cast<size_t>(o.event->a)].entityClass == "player";
    });
    if (fellSince) continue;
    const std::string& victim = session.entities[static_cast<size_t>(kill->b)].id;
    const bool shownAlready = std::any_of(frames.begin(), frames.end(), [&](const auto& other) {
      return (other.idiom == "firing" || other.idiom == "kill") && shows(other, victim) &&
             std::abs(other.tick - killTick) <= session.tickrate;
    });
    if (shownAlready) continue;
    frame.tick = killTick - 1;
    frame.idiom = "firing";
    frame.main = session.entities[static_cast<size_t>(speaker)].id;
    frame.secondary = {victim};
    frame.shot = Shot::kMedium;
    frame.transition = Transition::kSubject;
    frame.frontView = false;
    frame.hint = LayoutHint::kSmall;
    frame.soundEffect = soundEffectFor(kill->weapon);
    frame.description = firesAt(session, frame.main, kill->weapon, {victim});
    const ToldKill told{killTick, frame.main, victim, kill->weapon};
    FrameDirective fall =
        fightFrame(session, told, false, killTick + fallDelayOf(session, victim, rules));
    fall.soundEffect = deathCryOf(session, kill->b);
    falls.push_back(std::move(fall));
  }
  if (!falls.empty()) {
    for (FrameDirective& fall : falls) frames.push_back(std::move(fall));
    std::stable_sort(
        frames.begin(), frames.end(),
        [](const FrameDirective& a, const FrameDirective& b) { return a.tick < b.tick; });
  }
}

namespace {

void tellRun(std::vector<FrameDirective>& frames, const std::vector<ToldKill>& run,
             const Session& session, const FightRules& rules) {
  const int from = run.front().tick - rules.reach, to = run.back().tick + rules.reach;
  std::vector<Fate> fate(frames.size(), Fate::kOutside);
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameDirective& frame = frames[i];
    if (frame.tick < from || frame.tick > to) continue;
    // A warning keeps its own picture, with what it warns of.
    if (isOneLine(frames, i) && !isWarning(frame)) {
      fate[i] = Fate::kLine;
    } else if (keptInFights(frame, session) || !frame.balloons.empty()) {
      fate[i] = Fate::kKeep;
    } else {
      fate[i] = Fate::kDrop;
    }
  }
  // Each kill is its shot and its fall: the killer firing at the victim still standing, then the
  // victim going down. Shots close together are one frame with every target in it, and so are
  // falls; a shot or a fall the idioms did not frame is framed here.
  std::vector<FrameDirective> added;
  std::optional<size_t> lastShot, lastFall;  // into frames, or into added past frames.size()
  auto at = [&](size_t index) -> FrameDirective& {
    return index < frames.size() ? frames[index] : added[index - frames.size()];
  };
  auto keep = [&](std::optional<size_t> found, FrameDirective made) {
    if (found) {
      fate[*found] = Fate::kKeep;
      return *found;
    }
    added.push_back(std::move(made));
    return frames.size() + added.size() - 1;
  };
  for (const ToldKill& kill : run) {
    // The shot, the tick before the victim falls at the latest.
    const std::optional<size_t> shot = shotOf(frames, fate, kill, rules.reach);
    const int shotTick =
        shot ? std::min(frames[*shot].tick, kill.tick - 1) : std::max(0, kill.tick - 1);
    if (lastShot && at(*lastShot).main == kill.killer &&
        shotTick - at(*lastShot).tick <= rules.mergeGap &&
        at(*lastShot).secondary.size() < rules.victimsPerFrame) {
      FrameDirective& before = at(*lastShot);
      if (!shows(before, kill.victim)) before.secondary.push_back(kill.victim);
      before.description = firesAt(session, kill.killer, kill.weapon, before.secondary);
      if (shot && fate[*shot] != Fate::kKeep) fate[*shot] = Fate::kDrop;
    } else {
      lastShot = keep(shot, fightFrame(session, kill, true, shotTick));
      at(*lastShot).tick = shotTick;
    }

    // The fall: a frame at or after the kill, or the victim hit before it, shown at its fall.
    // It shows the victim falling, with its killer: the killer over a body would be the kill's
    // aftermath, not the kill.
    const std::optional<size_t> fall = fallOf(frames, fate, kill, rules.reach);
    const int fallTick = kill.tick + fallDelayOf(session, kill.victim, rules);
    if (fall) {
      FrameDirective& frame = frames[*fall];
      frame.tick = fallTick;
      frame.transition = Transition::kAction;  // the outcome, not a shot
      if (frame.main != kill.victim) {
        frame.idiom = "firing";
        frame.main = kill.victim;
        frame.secondary = {kill.killer};
      }
      frame.description = goesDown(session, kill.victim);
    }
    // Falls close together are one frame: the later victim joins the frame before.
    if (lastFall && fallTick - at(*lastFall).tick <= rules.mergeGap &&
        at(*lastFall).secondary.size() < rules.victimsPerFrame && at(*lastFall).idiom == "firing") {
      FrameDirective& before = at(*lastFall);
      if (!shows(before, kill.victim)) before.secondary.push_back(kill.victim);
      std::vector<int> down = {session.findEntity(before.main)};
      for (size_t k = 1; k < before.secondary.size(); ++k)
        down.push_back(session.findEntity(before.secondary[k]));
      before.description = capitalized(entityNames(session, down)) + " go down";
      if (fall && fate[*fall] != Fate::kKeep) fate[*fall] = Fate::kDrop;
      continue;
    }
    lastFall = keep(fall, fightFrame(session, kill, false, fallTick));
    at(*lastFall).soundEffect = deathCryOf(session, session.findEntity(kill.victim));
  }
  for (FrameDirective& frame : added) {
    frames.push_back(std::move(frame));
    fate.push_back(Fate::kKeep);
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
      // Words that call to someone by name ("There you are, Blue!") over a shot at another
      // read as the shot aimed at the one called.
      if (isShot(frame) && namesAddressee(session, line)) continue;
      const auto distance = [&](size_t k) { return talkDistance(frames[k].tick, frames[i].tick); };
      if (!best || distance(j) < distance(*best)) best = j;
    }
    if (!best) {
      fate[i] = Fate::kKeep;
      continue;
    }
    FrameDirective& over = frames[*best];
    over.balloons.push_back(line);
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
