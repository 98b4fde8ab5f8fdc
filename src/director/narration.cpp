// Narration where the pictures cannot tell (see narration.h).
#include "director/narration.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>

#include "director/frame_rules.h"
#include "director/wording.h"

namespace gamecomic::director {
namespace {

// Whether a frame within reach ticks of tick shows the victim killed: a shot at it, its fall, or
// its kill (a frame that merely has it in the picture, alive, tells no kill).
bool shownNear(const std::vector<FrameDirective*>& frames, const std::string& victim, int tick,
               int reach) {
  return std::any_of(frames.begin(), frames.end(), [&](const FrameDirective* frame) {
    const bool killing = frame->idiom == "firing" || frame->idiom == "kill";
    return killing && std::abs(frame->tick - tick) <= reach &&
           (frame->main == victim || std::find(frame->secondary.begin(), frame->secondary.end(),
                                               victim) != frame->secondary.end());
  });
}

// A frame without words or sounds of its own: a shot's or a fall's sound effect would be crowded
// out by a caption (or the caption would name the wrong body).
bool isQuiet(const FrameDirective& frame) {
  return frame.balloons.empty() && frame.soundEffect.empty();
}

// The fewest frames between two narrations inside a scene.
constexpr size_t kNarrationGap = 6;

}  // namespace

void narrateKillsOffThePage(DirectingScript& script, const Session& session,
                            const std::vector<Occurrence>& occurrences, int pov) {
  std::vector<FrameDirective*> frames;  // in reading order
  for (SceneDirective& scene : script.scenes)
    for (FrameDirective& frame : scene.frames) frames.push_back(&frame);
  if (frames.empty() || pov < 0) return;
  std::map<size_t, std::vector<int>> killedBefore;  // frame -> the untold kills just before it
  for (const Occurrence& occurrence : occurrences) {
    const Event& event = *occurrence.event;
    if (event.kind != "kill" || event.a != pov || event.b < 0 || event.b == pov) continue;
    const std::string& victim = session.entities[static_cast<size_t>(event.b)].id;
    if (shownNear(frames, victim, occurrence.tick, session.tickrate)) continue;
    const auto after = std::find_if(frames.begin(), frames.end(), [&](const FrameDirective* frame) {
      return frame->tick > occurrence.tick;
    });
    killedBefore[after == frames.end() ? frames.size() - 1
                                       : static_cast<size_t>(after - frames.begin())]
        .push_back(event.b);
  }
  // The kills wait for a frame that can say them: one without words or sounds of its own (not
  // a shot or a fall: the caption would crowd out its sound, or name the wrong body), and not
  // within kNarrationGap frames of the last narration inside a scene; a scene's opening and the
  // ending always can.
  const std::string who = entityName(session, pov);
  std::vector<int> pending;
  size_t lastSaid = 0;
  bool said = false;
  for (size_t i = 0; i < frames.size(); ++i) {
    FrameDirective& frame = *frames[i];
    const auto found = killedBefore.find(i);
    if (found != killedBefore.end())
      pending.insert(pending.end(), found->second.begin(), found->second.end());
    const bool opens = frame.idiom == "exposition" || frame.idiom == "ending";
    // The point of view's death blow says them first, in its own caption: they come before
    // it, and nothing of the fall after it may say them.
    const bool blow = isDeathBlow(frame);
    const bool dying = frame.idiom == "death" && !blow;
    const bool can =
        opens || blow || (!dying && isQuiet(frame) && (!said || i - lastSaid >= kNarrationGap));
    if (pending.empty() || (!can && i + 1 < frames.size())) continue;
    const std::string names = entityNames(session, pending, true);
    const std::string sentence =
        i == 0                        ? who + " has already downed " + names + "."
        : frame.idiom == "exposition" ? "On the way, " + who + " downs " + names + "."
        : frame.idiom == "ending"     ? "Before the end, " + who + " downs " + names + "."
                                      : who + " also downs " + names + ".";
    if (blow && !frame.caption.empty()) {
      // Short, the blow's words being the news: "Green downs an imp. Another imp kills Green!"
      // (another: one of those downed was of its killer's kind); "After five more kills, the
      // demon kills Green!".
      const int killer = frame.secondary.empty() ? -1 : session.findEntity(frame.secondary.front());
      const bool another =
          killer >= 0 && std::any_of(pending.begin(), pending.end(), [&](int victim) {
            return session.entities[static_cast<size_t>(victim)].kind ==
                   session.entities[static_cast<size_t>(killer)].kind;
          });
      std::string blowWords = frame.caption;
      if (blowWords.rfind("The ", 0) == 0) blowWords.replace(0, 4, another ? "another " : "the ");
      frame.caption = pending.size() <= 2
                          ? who + " downs " + names + ". " + capitalized(blowWords)
                          : "After " + countWord(pending.size()) + " more kills, " + blowWords;
    } else
      frame.narration = frame.narration.empty() ? sentence : frame.narration + " " + sentence;
    pending.clear();
    lastSaid = i;
    said = true;
  }
}

void narrateComebacks(DirectingScript& script, const Session& session,
                      const std::vector<Occurrence>& occurrences, int pov) {
  if (pov < 0) return;
  for (size_t o = 0; o < occurrences.size(); ++o) {
    const Occurrence& occurrence = occurrences[o];
    const int fallen = occurrence.event->a;
    if (occurrence.event->kind != "die" || fallen < 0 ||
        session.entities[static_cast<size_t>(fallen)].entityClass != "player")
      continue;
    const std::string who = entityName(session, fallen);
    const std::string& id = session.entities[static_cast<size_t>(fallen)].id;
    // A death the book does not show has no comeback to tell: the point of view's is shown by
    // its death frames, another player's by words that say who killed it.
    const std::string killed = " kills " + who + "!";
    const bool shown = std::any_of(script.scenes.begin(), script.scenes.end(), [&](const auto& s) {
      return std::any_of(s.frames.begin(), s.frames.end(), [&](const FrameDirective& frame) {
        const bool near = std::abs(frame.tick - occurrence.tick) <= 2 * session.tickrate;
        return near && (fallen == pov
                            ? frame.idiom == "death"
                            : (frame.narration + frame.caption).find(killed) != std::string::npos);
      });
    });
    if (!shown) continue;
    // Where it comes back: the log spawns it again before it dies again.
    int spawned = -1, diesAgain = std::numeric_limits<int>::max();
    for (size_t later = o + 1; later < occurrences.size(); ++later) {
      const Event& event = *occurrences[later].event;
      if (event.a != fallen) continue;
      if (event.kind == "die") {
        diesAgain = occurrences[later].tick;
        break;
      }
      if (event.kind == "spawn" && spawned < 0) spawned = occurrences[later].tick;
    }
    // The first frame after it spawns and before it dies again that shows it says so, where
    // it is seen back on its feet (a shot too: a reader must not see it fight on unexplained),
    // not another death's; the words join a caption that opens it.
    FrameDirective* seen = nullptr;
    for (SceneDirective& scene : script.scenes)
      for (FrameDirective& frame : scene.frames)
        if (!seen && spawned >= 0 && frame.tick > spawned && frame.tick < diesAgain &&
            frame.main == id && frame.idiom != "death" && frame.idiom != "ending" &&
            frame.narration.empty())
          seen = &frame;
    if (seen) {
      // Joined to a caption that says when ("Moments later, in …"), it says only what.
      if (!seen->caption.empty())
        seen->caption = who + " respawns. " + capitalized(seen->caption);
      else
        seen->narration = (seen->tick - spawned <= 5 * session.tickrate ? "Moments later, " : "") +
                          who + " respawns.";
      continue;
    }
    if (fallen != pov) continue;
    // Else the first quiet frame after the fall is over (two seconds), before another death or
    // the end (a shot's sound would be crowded out).
    FrameDirective* next = nullptr;
    bool over = false;
    for (SceneDirective& scene : script.scenes) {
      for (FrameDirective& frame : scene.frames) {
        if (next || over || frame.tick <= occurrence.tick + 2 * session.tickrate) continue;
        over = frame.idiom == "ending" || frame.idiom == "death";
        if (!over && isQuiet(frame) && frame.narration.empty()) next = &frame;
      }
    }
    if (next) next->narration = who + " respawns.";
  }
}

void sayWhoStrikesAgain(DirectingScript& script, const Session& session, int pov) {
  // No ordinals: "a third time" read as the point of view's third death, not its killer's.
  static const char* const kAgain[] = {"!", " again!", " yet again!"};
  std::map<std::string, int> struck;
  for (SceneDirective& scene : script.scenes) {
    for (FrameDirective& frame : scene.frames) {
      if (!isDeathBlow(frame) || frame.secondary.empty()) continue;
      const int killer = session.findEntity(frame.secondary.front());
      if (killer < 0 || frame.caption != killsWords(session, killer, pov)) continue;
      const int before = std::min(2, struck[entityName(session, killer)]++);
      frame.caption.pop_back();
      frame.caption += kAgain[before];
    }
  }
}

namespace {

// "11 foes", "1 foe", "no one"; without a noun, "11".
std::string downed(int count, const std::string& what) {
  if (count == 0) return "no one";
  return std::to_string(count) + (what.empty() ? "" : " " + what + (count == 1 ? "" : "s"));
}

}  // namespace

void closeTheStory(SceneDirective& last, const Session& session,
                   const std::vector<Occurrence>& occurrences, const Replay& replay, int pov,
                   int lastTick) {
  std::map<int, int> kills;
  int deaths = 0, lastDeath = -1;
  for (const Occurrence& occurrence : occurrences) {
    const Event& event = *occurrence.event;
    if (event.kind == "kill" && event.a >= 0 && event.b >= 0 && event.a != event.b &&
        session.entities[static_cast<size_t>(event.a)].entityClass == "player")
      ++kills[event.a];
    if (event.a != pov) continue;
    if (event.kind == "die") {
      ++deaths;
      lastDeath = occurrence.tick;
    }
  }
  const std::string who = entityName(session, pov);
  const std::string& povId = session.entities[static_cast<size_t>(pov)].id;
  FrameDirective frame;
  const int lastFrame = last.frames.back().tick;
  const int end = std::max(lastTick, lastFrame);
  const bool fell = lastDeath >= 0 && replay.stateAt(end)[static_cast<size_t>(pov)].health <= 0;
  frame.tick = fell ? std::clamp(lastDeath + session.tickrate, lastFrame, end) : end;
  frame.idiom = "ending";
  frame.main = povId;
  // The last look at it, big (the tally is over it), unless the frame before looks so.
  const FrameDirective& before = last.frames.back();
  frame.shot = before.main == povId && before.shot == Shot::kMedium ? Shot::kLong : Shot::kMedium;
  frame.transition = Transition::kScene;
  frame.hint = LayoutHint::kBig;
  static const char* const kFell[] = {" and never fell.", " and fell once.", " and fell twice."};
  std::string tally =
      "In all, " + who + " downed " + downed(kills[pov], "foe") +
      (deaths < 3 ? std::string(kFell[deaths]) : " and fell " + std::to_string(deaths) + " times.");
  int best = pov;  // who made the most kills
  for (const auto& [player, count] : kills) {
    if (player == pov) continue;
    tally += " " + entityName(session, player) + " downed " + downed(count, "") + ".";
    if (count > kills[best]) best = player;
  }
  // With two players the numbers say who did best; with more, the tally says it.
  if (best != pov && kills.size() > 2)
    tally += " " + entityName(session, best) + " downed the most.";
  frame.caption = tally + " " + std::string(kTheEnd);
  frame.description = who + (fell ? " lies where it fell" : " at the end of the session");
  last.end = std::max(last.end, frame.tick);
  last.frames.push_back(std::move(frame));
}

void narrateTheStrongestFall(DirectingScript& script, const Session& session) {
  FrameDirective* strongest = nullptr;
  int most = kStrongMonsterHealth - 1;
  for (SceneDirective& scene : script.scenes) {
    for (FrameDirective& frame : scene.frames) {
      if (!isFall(frame, session)) continue;
      const int victim = session.findEntity(frame.main);
      if (victim < 0) continue;
      const Entity& entity = session.entities[static_cast<size_t>(victim)];
      if (entity.entityClass != "monster" || entity.kind.empty() || entity.initial.health <= most)
        continue;
      most = entity.initial.health;
      strongest = &frame;
    }
  }
  if (!strongest || !strongest->caption.empty() || !strongest->balloons.empty()) return;
  const Entity& foe = session.entities[static_cast<size_t>(session.findEntity(strongest->main))];
  // Who brought it down, which a fall alone leaves open ("who killed it, and where?").
  const int killer =
      strongest->secondary.empty() ? -1 : session.findEntity(strongest->secondary.front());
  strongest->caption =
      killer >= 0 && session.entities[static_cast<size_t>(killer)].entityClass == "player"
          ? entityName(session, killer) + " brings down the " + foe.kind + "!"
          : "The " + foe.kind + " falls!";
}

}  // namespace gamecomic::director
