#include "director/director.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include "core/error.h"
#include "director/fights.h"
#include "director/frame_rules.h"
#include "director/idioms.h"
#include "director/key_beats.h"
#include "director/naming.h"
#include "director/narration.h"
#include "director/wording.h"
#include "log/replay.h"

namespace gamecomic::director {
namespace {

// The roles of a trigger, as entity indexes (-1 when none).
struct Cast {
  int actor = -1;
  int target = -1;
  int tick = 0;
  std::string weapon;
};

// A scene as it will be told: the story's scene (or one made around key beats outside every
// scene of the story), its frames and the occurrences they tell.
struct ScenePlan {
  scener::Scene scene;
  std::vector<FrameDirective> frames;
  std::set<size_t> used;  // occurrences told
  std::set<int> peaks;    // interesting events told, by their peak
  bool fromStory = true;
};

class StoryDirector {
 public:
  StoryDirector(const scener::ScenedStory& story, const Session& session,
                const DirectorConfig& config)
      : story_(story), session_(session), config_(config), replay_(session) {
    pov_ = session.findEntity(story.pov);
    if (pov_ < 0) {
      throw InputError(FileLoc{story.source, 0}, "the point of view '" + story.pov +
                                                     "' is not an entity of the session log " +
                                                     session.source);
    }
    for (const Tick& tick : session.ticks)
      for (const Event& event : tick.events)
        occurrences_.push_back({tick.t, &event, occurrences_.size()});
    frameBudget_ = config.maxFrames[static_cast<size_t>(levelIndex())];
  }

  DirectingScript direct() {
    DirectingScript script;
    script.scenedPath = config_.scenedPath;
    script.logPath = config_.logPath;
    script.pov = story_.pov;
    script.tickrate = story_.tickrate;
    if (config_.threshold) {
      script.threshold = *config_.threshold;
    } else {
      script.level = config_.level;
      script.threshold = scener::levelThreshold(story_, config_.level);
    }

    // Told coarsest first, and each level as it is told alone, so that a finer level tells all
    // a coarser one tells: level 1's key beats (the highlights), then for each finer level its
    // interesting events and its key beats. An explicit threshold tells the interesting events
    // of every coarser level and its own.
    std::vector<ScenePlan> plans;
    if (config_.threshold) {
      std::vector<double> thresholds;
      for (int level = 1; level <= scener::kLevelsOfDetail; ++level) {
        const double threshold = scener::levelThreshold(story_, level);
        if (threshold > script.threshold) thresholds.push_back(threshold);
      }
      std::sort(thresholds.begin(), thresholds.end(), std::greater<>());
      thresholds.push_back(script.threshold);
      for (const double threshold : thresholds) tellEventsAt(plans, threshold);
    } else {
      for (int level = 1; level <= config_.level; ++level) {
        if (level > 1) tellEventsAt(plans, scener::levelThreshold(story_, level));
        tellKeyBeats(plans, beatsForLevel(session_, story_, pov_, occurrences_, level,
                                          config_.highlightWindows));
      }
    }
    scene_ = nullptr;

    std::stable_sort(plans.begin(), plans.end(), [](const ScenePlan& a, const ScenePlan& b) {
      return a.scene.start < b.scene.start;
    });
    // Scenes made around beats of different levels may meet: they are one scene.
    std::vector<ScenePlan> merged;
    for (ScenePlan& plan : plans) {
      if (!merged.empty() && !plan.fromStory && !merged.back().fromStory &&
          plan.scene.start <= merged.back().scene.end) {
        ScenePlan& into = merged.back();
        into.scene.end = std::max(into.scene.end, plan.scene.end);
        into.used.insert(plan.used.begin(), plan.used.end());
        for (FrameDirective& frame : plan.frames) into.frames.push_back(std::move(frame));
        continue;
      }
      merged.push_back(std::move(plan));
    }
    plans = std::move(merged);
    for (ScenePlan& plan : plans) {
      if (plan.frames.empty()) continue;
      std::vector<FrameDirective>& frames = plan.frames;
      std::stable_sort(
          frames.begin(), frames.end(),
          [](const FrameDirective& a, const FrameDirective& b) { return a.tick < b.tick; });
      dropRepeatedFalls(frames, config_.eventLead);
      dropShotsBeforeKills(session_, occurrences_, plan.used, config_.eventLead, frames);
      tellFightsActionToAction(frames, killsTold(plan), session_, config_.fights);
      sayOverOwnShots(frames, session_, occurrences_, pov_, plan.scene.start, config_.fights);
      markPeaks(frames, session_);
      SceneDirective directive;
      directive.number = plan.scene.number;
      directive.start = plan.scene.start;
      directive.end = plan.scene.end;
      // The scene opens where its action begins, a moment before its first event.
      const int opening = std::clamp(frames.front().tick - config_.expositionLead, plan.scene.start,
                                     frames.front().tick);
      directive.zone = zoneIdAt(pov_, opening);
      directive.frames.push_back(expositionFrame(plan.scene, opening, script.scenes));
      for (FrameDirective& frame : frames) directive.frames.push_back(std::move(frame));
      captionLongGaps(directive.frames);
      varyShots(directive.frames);
      // A fall framed after the last kill of the scene is still its scene.
      directive.end = std::max(directive.end, directive.frames.back().tick);
      script.scenes.push_back(std::move(directive));
    }
    nameOnFirstAppearance(script, session_);
    // The book opens where the WAD says it is: "Waste Disposal — Green and Blue, in the upper
    // south yard…".
    if (!config_.levelName.empty() && !script.scenes.empty() &&
        !script.scenes.front().frames.empty()) {
      std::string& opening = script.scenes.front().frames.front().caption;
      if (!opening.empty()) opening = config_.levelName + " — " + opening;
    }
    if (!script.scenes.empty())
      closeTheStory(script.scenes.back(), session_, occurrences_, replay_, pov_, story_.lastTick);
    tellLaterDeathsByTheirBlow(script);
    sayWhoStrikesAgain(script, session_, pov_);
    narrateTheStrongestFall(script, session_);
    markBookPeaks(script, session_, kStrongMonsterHealth);
    narrateComebacks(script, session_, occurrences_, pov_);
    narrateKillsOffThePage(script, session_, occurrences_, pov_);
    varySoundEffects(script);
    return script;
  }

 private:
  // ---- names ----

  std::string nameOf(int entity) const { return entityName(session_, entity); }
  std::string namesOf(const std::vector<int>& entities) const {
    return entityNames(session_, entities);
  }
  std::string zoneName(const std::string& zoneId) const {
    return director::zoneName(session_, zoneId);
  }
  std::string zoneNameAt(int entity, int tick) const {
    if (entity < 0) return "";
    const std::vector<EntityState> state = replay_.stateAt(tick);
    const int zone = state[static_cast<size_t>(entity)].zone;
    return zone < 0 ? std::string() : placeName(session_.zones[static_cast<size_t>(zone)].name);
  }
  std::string describe(std::string text, const Cast& cast, int tick) const {
    if (cast.target < 0 && text.find("{target}") != std::string::npos) text = "{actor} in {zone}";
    std::string zone = zoneNameAt(cast.actor, tick);
    if (zone.empty()) zone = "the map";
    replaceAll(text, "{actor}", nameOf(cast.actor));
    replaceAll(text, "{target}", nameOf(cast.target));
    replaceAll(text, "{weapon}", cast.weapon.empty() ? "weapon" : cast.weapon);
    replaceAll(text, "{zone}", zone);
    return capitalized(text);
  }
  std::string idOf(int entity) const {
    return entity < 0 ? std::string() : session_.entities[static_cast<size_t>(entity)].id;
  }

  // The point of view's kills a scene tells.
  std::vector<ToldKill> killsTold(const ScenePlan& plan) const {
    std::vector<ToldKill> kills;
    for (const size_t order : plan.used) {
      const Occurrence& occurrence = occurrences_[order];
      if (occurrence.event->kind == "kill" && occurrence.event->a == pov_ &&
          occurrence.event->b >= 0)
        kills.push_back(
            {occurrence.tick, idOf(pov_), idOf(occurrence.event->b), occurrence.event->weapon});
    }
    return kills;
  }

  // ---- exposition ----

  FrameDirective expositionFrame(const scener::Scene& scene, int tick,
                                 const std::vector<SceneDirective>& before) const {
    FrameDirective frame;
    frame.tick = tick;
    frame.idiom = "exposition";
    frame.main = story_.pov;
    frame.shot = Shot::kWide;
    frame.transition = Transition::kScene;
    frame.hint = LayoutHint::kBig;
    std::vector<int> with;
    const std::vector<EntityState> state = replay_.stateAt(tick);
    for (const scener::Contribution& participant : scene.participants) {
      const int entity = session_.findEntity(participant.name);
      if (entity < 0 || entity == pov_ || !state[static_cast<size_t>(entity)].present) continue;
      frame.secondary.push_back(participant.name);
      with.push_back(entity);
      if (frame.secondary.size() == 3) break;
    }
    const std::string zoneId = zoneIdAt(pov_, tick);
    const std::string zone = zoneName(zoneId);
    frame.caption = openingCaption(before, zoneId, tick);
    frame.description = nameOf(pov_) + (zone.empty() ? "" : " in " + zone);
    if (!with.empty()) frame.description += ", with " + namesOf(with);
    return frame;
  }

  // How long after: "Moments later" (under ten seconds), "Soon after" (half a minute), "Later",
  // "A minute later", "Two minutes later"…
  std::string laterWords(int ticks) const {
    const double seconds = static_cast<double>(ticks) / session_.tickrate;
    if (seconds < 10) return "Moments later";
    if (seconds < 30) return "Soon after";
    if (seconds < 50) return "Later";
    const long minutes = std::max(1L, std::lround(seconds / 60));
    static const char* const kMinutes[] = {
        "", "A minute", "Two minutes", "Three minutes", "Four minutes", "Five minutes"};
    return (minutes <= 5 ? std::string(kMinutes[minutes]) : std::to_string(minutes) + " minutes") +
           " later";
  }

  // A scene's opening words: where, and when against the scenes before it (one point of view's
  // story never cuts back in time): "In the west room…"; "Still in …" (the same place, soon);
  // "Back in …" (where an earlier scene was); "Moments later, in …" and the other laterWords.
  std::string openingCaption(const std::vector<SceneDirective>& before, const std::string& zoneId,
                             int tick) const {
    const std::string zone = zoneName(zoneId);
    if (before.empty()) return zone.empty() ? "It begins…" : capitalized("in " + zone + "…");
    const SceneDirective& previous = before.back();
    const std::string when = laterWords(tick - previous.end);
    if (zone.empty()) return when + "…";
    if (zoneId == previous.zone) {
      return tick - previous.end < config_.stillGap ? "Still in " + zone + "…"
                                                    : when + ", still in " + zone + "…";
    }
    // Another place of the same name as the one before (the map has several north slime pits).
    if (zone == zoneName(previous.zone)) return when + ", elsewhere in " + zone + "…";
    const bool again = std::any_of(before.begin(), before.end(), [&](const SceneDirective& scene) {
      return scene.zone == zoneId;
    });
    return again ? when + ", back in " + zone + "…" : when + ", in " + zone + "…";
  }

  // ---- the ending ----

  // Inside a long scene, a frame that comes a while after the one before, with the point of
  // view somewhere else, says so.
  void captionLongGaps(std::vector<FrameDirective>& frames) const {
    for (size_t i = 1; i < frames.size(); ++i) {
      FrameDirective& frame = frames[i];
      const FrameDirective& before = frames[i - 1];
      if (!frame.caption.empty() || frame.continued || frame.tick - before.tick < config_.laterGap)
        continue;
      const std::string zone = zoneIdAt(pov_, frame.tick);
      // Nor where it was, or a place of the same name (it reads as the same place).
      if (zone.empty() || zoneName(zone) == zoneName(zoneIdAt(pov_, before.tick))) continue;
      frame.caption = laterWords(frame.tick - before.tick) + ", in " + zoneName(zone) + "…";
    }
  }

  std::string zoneIdAt(int entity, int tick) const {
    const int zone = replay_.stateAt(tick)[static_cast<size_t>(entity)].zone;
    return zone < 0 || zone >= static_cast<int>(session_.zones.size())
               ? std::string()
               : session_.zones[static_cast<size_t>(zone)].id;
  }

  // ---- key beats ----

  // The plan a beat at tick belongs in: the scene told around it, the story's scene around it,
  // or a scene made around beats that fall outside every scene of the story.
  ScenePlan& planOf(std::vector<ScenePlan>& plans, const scener::Scene& scene) {
    for (ScenePlan& plan : plans) {
      if (plan.fromStory && plan.scene.number == scene.number) return plan;
    }
    plans.push_back({scene, {}, {}, {}, true});
    return plans.back();
  }

  // A scene made around key beats lies between the story's scenes, never over one.
  ScenePlan& planAt(std::vector<ScenePlan>& plans, int tick) {
    int low = 0, high = story_.lastTick;
    for (const scener::Scene& scene : story_.scenes) {
      if (scene.start <= tick && tick <= scene.end) return planOf(plans, scene);
      if (scene.end < tick) low = std::max(low, scene.end + 1);
      if (scene.start > tick) high = std::min(high, scene.start - 1);
    }
    const int reach = config_.beatSceneReach;
    for (ScenePlan& plan : plans) {
      if (plan.fromStory || plan.scene.start > tick || tick - plan.scene.end > reach) continue;
      if (plan.scene.start < low) continue;  // on the other side of a scene of the story
      plan.scene.end = std::max(plan.scene.end, std::min(high, tick + reach));
      return plan;
    }
    ScenePlan plan;
    plan.fromStory = false;
    plan.scene.start = std::max(low, tick - reach);
    plan.scene.end = std::min(high, tick + reach);
    plans.push_back(std::move(plan));
    return plans.back();
  }

  // The level whose bounds apply: an explicit threshold is told as finely as level 4.
  int levelIndex() const {
    return config_.threshold ? scener::kLevelsOfDetail - 1 : std::clamp(config_.level, 1, 4) - 1;
  }

  // The book's frames are bounded (DirectorConfig::maxFrames): once it holds that many, nothing
  // more is told.
  bool full() const { return framesTold_ >= frameBudget_; }

  void tellEventsAt(std::vector<ScenePlan>& plans, double threshold) {
    for (scener::SceneEvents& found : scener::findInterestingEvents(story_, threshold)) {
      if (full()) return;
      ScenePlan& plan = planOf(plans, story_.scenes[static_cast<size_t>(found.scene)]);
      scene_ = &plan.scene;
      used_ = std::move(plan.used);
      for (const scener::InterestingEvent& event : found.events) {
        if (full()) break;
        const size_t before = plan.frames.size();
        if (plan.peaks.insert(event.peak).second) tellEvent(event, plan.frames);
        framesTold_ += plan.frames.size() - before;
      }
      plan.used = std::move(used_);
    }
  }

  void tellKeyBeats(std::vector<ScenePlan>& plans, const std::set<size_t>& beats) {
    std::set<size_t> told;
    for (const ScenePlan& plan : plans) told.insert(plan.used.begin(), plan.used.end());
    for (const Occurrence& occurrence : occurrences_) {
      if (full()) return;
      if (told.count(occurrence.order) || !beats.count(occurrence.order)) continue;
      ScenePlan& plan = planAt(plans, occurrence.tick);
      scene_ = &plan.scene;
      used_ = std::move(plan.used);
      const size_t before = plan.frames.size();
      tellBeat(occurrence, plan.frames);
      framesTold_ += plan.frames.size() - before;
      told.insert(used_.begin(), used_.end());
      plan.used = std::move(used_);
    }
  }

  const Idiom* idiomFor(const Event& event, const std::string& name = "") const {
    for (const Idiom& idiom : config_.idioms) {
      if ((name.empty() ? idiom.kind == event.kind : idiom.name == name) &&
          povRoleFits(idiom, event))
        return &idiom;
    }
    return nullptr;
  }

  void tellBeat(const Occurrence& beat, std::vector<FrameDirective>& frames) {
    const Event& event = *beat.event;
    used_.insert(beat.order);
    scener::InterestingEvent moment;
    moment.start = moment.end = moment.peak = beat.tick;
    if (event.kind == "say" && talkOverAction(event, beat.tick, frames)) return;
    Cast cast;
    cast.actor = event.a;
    cast.target = event.b;
    cast.tick = beat.tick;
    cast.weapon = event.weapon;
    const Occurrence* trigger = &beat;
    const Idiom* idiom = idiomFor(event);
    if (event.kind == "kill") {
      // Action to action: the shot that killed and the fall, when the shot is in the log.
      for (const Occurrence* shot : occurrencesIn(beat.tick - config_.eventLead, beat.tick)) {
        if (shot->event->kind == "shoot" && shot->event->a == event.a && shot->event->b == event.b)
          trigger = shot;
      }
      if (trigger != &beat) {
        idiom = idiomFor(*trigger->event, "firing");
        cast.tick = trigger->tick;
        used_.insert(trigger->order);
      }
    }
    if (!idiom) return;
    if (cast.weapon.empty() && cast.actor >= 0)
      cast.weapon = replay_.stateAt(cast.tick)[static_cast<size_t>(cast.actor)].weapon;
    expand(*idiom, cast, trigger, moment, frames);
  }

  // Talk over action: a short line said during a fight is a balloon on the fight's frame of the
  // speaker, not frames of its own.
  bool talkOverAction(const Event& say, int tick, std::vector<FrameDirective>& frames) const {
    // A warning has a picture of its own, with what it warns of.
    if (say.text.size() > config_.balloonCharacters || warnedOf(session_, replay_, say, tick) >= 0)
      return false;
    const std::string speaker = idOf(say.a);
    FrameDirective* best = nullptr;
    for (FrameDirective& frame : frames) {
      const bool action = frame.idiom == "firing" || frame.idiom == "kill" ||
                          frame.idiom == "killed" || frame.idiom == "melee";
      const bool shows = frame.main == speaker ||
                         std::find(frame.secondary.begin(), frame.secondary.end(), speaker) !=
                             frame.secondary.end();
      if (!action || !shows || !frame.balloons.empty() || frame.shot == Shot::kFirstPerson ||
          std::abs(frame.tick - tick) > config_.talkOverActionGap)
        continue;
      if (!best || talkDistance(frame.tick, tick) < talkDistance(best->tick, tick)) best = &frame;
    }
    if (!best) return false;
    best->balloons.push_back({speaker, idOf(say.b), say.text, balloonKindOf(say)});
    return true;
  }

  // ---- events ----

  std::vector<const Occurrence*> occurrencesIn(int start, int end) const {
    return director::occurrencesIn(occurrences_, start, end);
  }

  bool povRoleFits(const Idiom& idiom, const Event& event) const {
    switch (idiom.pov) {
      case PovRole::kActor:
        return event.a == pov_;
      case PovRole::kTarget:
        return event.b == pov_;
      case PovRole::kAny:
        return event.a == pov_ || event.b == pov_;
    }
    return false;
  }

  std::vector<int> crowdOf(const scener::InterestingEvent& event) const {
    std::vector<int> crowd;
    const double largest = event.participants.empty() ? 0 : event.participants.front().weight;
    for (const scener::Contribution& participant : event.participants) {
      if (participant.weight < config_.participantShare * largest) continue;
      const int entity = session_.findEntity(participant.name);
      if (entity >= 0 && entity != pov_) crowd.push_back(entity);
    }
    return crowd;
  }

  bool conditionHolds(const Idiom& idiom, const scener::InterestingEvent& event) const {
    switch (idiom.condition) {
      case Condition::kNone:
        return true;
      case Condition::kManyEntities:
        return static_cast<int>(crowdOf(event).size()) >= config_.manyEntities;
      case Condition::kShielded:
        return replay_.stateAt(event.peak)[static_cast<size_t>(pov_)].shielded;
    }
    return false;
  }

  int clampTick(int tick) const { return std::clamp(tick, scene_->start, scene_->end); }

  int roleEntity(Role role, const Cast& cast) const {
    switch (role) {
      case Role::kNone:
        return -1;
      case Role::kActor:
        return cast.actor;
      case Role::kTarget:
        return cast.target;
      case Role::kPov:
        return pov_;
      case Role::kOther:
        return cast.actor == pov_ ? cast.target : cast.actor;
    }
    return -1;
  }

  bool throughTheEyesNear(const std::vector<FrameDirective>& frames, int tick) const {
    return std::any_of(frames.begin(), frames.end(), [&](const FrameDirective& frame) {
      return frame.shot == Shot::kFirstPerson &&
             std::abs(frame.tick - tick) < config_.firstPersonGap;
    });
  }

  void tellEvent(const scener::InterestingEvent& event, std::vector<FrameDirective>& frames) {
    std::set<std::string> told;
    const std::vector<const Occurrence*> window =
        occurrencesIn(event.start - config_.eventLead, event.end);
    for (const Idiom& idiom : config_.idioms) {
      if (static_cast<int>(told.size()) >= config_.idiomsPerEvent) break;
      if (told.count(idiom.name)) continue;
      if (!conditionHolds(idiom, event)) continue;
      // Memory: a shield is seen through the eyes once in a while, not at every event it lasts.
      if (idiom.condition == Condition::kShielded && throughTheEyesNear(frames, event.peak))
        continue;
      const bool fallback = idiom.kind.empty() && idiom.condition == Condition::kNone;
      if (fallback && !told.empty()) continue;
      if (idiom.kind.empty()) {
        Cast cast;
        cast.actor = pov_;
        const std::vector<int> crowd = crowdOf(event);
        cast.target = crowd.empty() ? -1 : crowd.front();
        cast.tick = event.peak;
        expand(idiom, cast, nullptr, event, frames);
        told.insert(idiom.name);
        continue;
      }
      // The occurrence nearest the peak; of a fight, the shot that kills, if one does: a kill
      // inside a fight is the shot and the fall.
      const Occurrence* trigger = nullptr;
      bool triggerKills = false;
      for (const Occurrence* occurrence : window) {
        if (occurrence->event->kind != idiom.kind || used_.count(occurrence->order)) continue;
        if (!povRoleFits(idiom, *occurrence->event)) continue;
        const bool kills =
            idiom.kind == "shoot" && killsWith(occurrences_, *occurrence, idiom.outcomeWindow);
        if (!trigger || (kills && !triggerKills) ||
            (kills == triggerKills &&
             std::abs(occurrence->tick - event.peak) < std::abs(trigger->tick - event.peak))) {
          trigger = occurrence;
          triggerKills = kills;
        }
      }
      if (!trigger) continue;
      used_.insert(trigger->order);
      Cast cast;
      cast.actor = trigger->event->a;
      cast.target = trigger->event->b;
      cast.tick = trigger->tick;
      cast.weapon = trigger->event->weapon;
      if (cast.weapon.empty() && cast.actor >= 0)
        cast.weapon = replay_.stateAt(trigger->tick)[static_cast<size_t>(cast.actor)].weapon;
      expand(idiom, cast, trigger, event, frames);
      told.insert(idiom.name);
    }
  }

  void expand(const Idiom& idiom, const Cast& cast, const Occurrence* trigger,
              const scener::InterestingEvent& event, std::vector<FrameDirective>& frames) {
    switch (idiom.form) {
      case IdiomForm::kFrames:
        expandFrames(idiom, cast, trigger, event, frames);
        break;
      case IdiomForm::kConversation:
        expandConversation(idiom, *trigger, event, frames);
        break;
      case IdiomForm::kMomentToMoment:
        expandMoments(idiom, cast, trigger, frames);
        break;
      case IdiomForm::kWide:
        expandWide(idiom, cast, event, frames);
        break;
    }
  }

  FrameDirective fromTemplate(const Idiom& idiom, const FrameTemplate& look, const Cast& cast,
                              int tick) const {
    FrameDirective frame;
    frame.tick = clampTick(tick);
    frame.idiom = idiom.name;
    frame.main = idOf(roleEntity(look.main, cast));
    const int secondary = roleEntity(look.secondary, cast);
    if (secondary >= 0 && idOf(secondary) != frame.main) frame.secondary.push_back(idOf(secondary));
    frame.shot = look.shot;
    frame.transition = look.transition;
    frame.hint = look.hint;
    if (look.soundEffect) frame.soundEffect = soundEffectFor(cast.weapon);
    const int main = roleEntity(look.main, cast);
    const bool dead = main >= 0 && !look.deadDescription.empty() &&
                      replay_.stateAt(frame.tick)[static_cast<size_t>(main)].health <= 0;
    frame.description = describe(dead ? look.deadDescription : look.description, cast, frame.tick);
    return frame;
  }

  void expandFrames(const Idiom& idiom, const Cast& cast, const Occurrence* trigger,
                    const scener::InterestingEvent& event, std::vector<FrameDirective>& frames) {
    int outcome = cast.tick + idiom.missDelay;
    if (trigger) {
      for (const Occurrence* next : occurrencesIn(cast.tick, cast.tick + idiom.outcomeWindow)) {
        const Event& e = *next->event;
        if (next->order <= trigger->order) continue;
        if (e.a != cast.actor || e.b != cast.target) continue;
        if (std::find(idiom.outcomeKinds.begin(), idiom.outcomeKinds.end(), e.kind) ==
            idiom.outcomeKinds.end())
          continue;
        outcome = next->tick;
        break;
      }
      // The outcome, a kill with it, is told with the shot.
      for (const Occurrence* next : occurrencesIn(outcome, outcome)) {
        if (next->order > trigger->order && next->event->a == cast.actor &&
            next->event->b == cast.target &&
            (next->event->kind == "hit" || next->event->kind == "kill"))
          used_.insert(next->order);
      }
    }
    for (const FrameTemplate& look : idiom.frames) {
      if (roleEntity(look.main, cast) < 0) continue;
      int tick = cast.tick;
      if (look.anchor == Anchor::kOutcome) tick = outcome;
      if (look.anchor == Anchor::kPeak) tick = event.peak;
      frames.push_back(fromTemplate(idiom, look, cast, tick + look.offset));
    }
  }

  // Moment to moment, for the moment that deserves it: the point of view's first death. Its
  // second is told in two moments, the blow and the fall; a death after those in one, the blow,
  // a small panel: a session of many deaths is not page after page of falls.
  void expandMoments(const Idiom& idiom, const Cast& cast, const Occurrence* trigger,
                     std::vector<FrameDirective>& frames) {
    const FrameTemplate look = idiom.frames.empty() ? FrameTemplate{} : idiom.frames.front();
    const bool dying = trigger && trigger->event->kind == "die";
    const long before =
        dying ? std::count_if(occurrences_.begin(),
                              occurrences_.begin() + static_cast<long>(trigger->order),
                              [&](const Occurrence& o) {
                                return o.event->kind == "die" && o.event->a == trigger->event->a;
                              })
              : 0;
    const int count = std::max(1, before == 0   ? idiom.moments
                                  : before == 1 ? std::min(2, idiom.moments)
                                                : 1);
    // The fall itself, from the blow on: each moment a frame further down.
    for (int i = 0; i < count; ++i) {
      const int tick = count == 1 ? cast.tick : cast.tick + idiom.span * i / (count - 1);
      FrameDirective frame = fromTemplate(idiom, look, cast, tick);
      frame.transition = i == 0 ? Transition::kSubject : Transition::kMoment;
      if (i == 0 && cast.actor >= 0) {
        frame.soundEffect = deathCryOf(session_, cast.actor);
        // Who did it, which the picture of a body falling cannot say.
        frame.caption = cast.target >= 0 && cast.target != cast.actor
                            ? killsWords(session_, cast.target, cast.actor)
                            : nameOf(cast.actor) + " goes down!";
      }
      frames.push_back(std::move(frame));
    }
  }

  void expandWide(const Idiom& idiom, const Cast& cast, const scener::InterestingEvent& event,
                  std::vector<FrameDirective>& frames) {
    const FrameTemplate look = idiom.frames.empty() ? FrameTemplate{} : idiom.frames.front();
    FrameDirective frame = fromTemplate(idiom, look, cast, event.peak);
    const std::vector<EntityState> state = replay_.stateAt(frame.tick);
    std::vector<int> shown = {pov_};
    for (int entity : crowdOf(event))
      if (state[static_cast<size_t>(entity)].present) shown.push_back(entity);
    Point3 centre;
    for (int entity : shown) {
      const EntityState& s = state[static_cast<size_t>(entity)];
      centre.x += s.x / static_cast<double>(shown.size());
      centre.y += s.y / static_cast<double>(shown.size());
      centre.z += s.z / static_cast<double>(shown.size());
    }
    centre.z += 28;  // the middle of a body
    centre = {std::round(centre.x * 100) / 100, std::round(centre.y * 100) / 100,
              std::round(centre.z * 100) / 100};
    frame.main.clear();
    frame.point = centre;
    frame.secondary.clear();
    for (int entity : shown) frame.secondary.push_back(idOf(entity));
    frames.push_back(std::move(frame));
  }

  // Whom the speaker killed in the two seconds before the event at `order`, or else which
  // other player died then ("No! Blue is down!"); -1 when none.
  int recentVictimOf(int speaker, size_t order) const {
    const int since = occurrences_[order].tick - 2 * session_.tickrate;
    int fallen = -1;
    for (size_t k = order; k-- > 0 && occurrences_[k].tick >= since;) {
      const Event& event = *occurrences_[k].event;
      if (event.kind == "kill" && event.a == speaker && event.b >= 0) return event.b;
      if (event.kind == "die" && event.a != speaker && fallen < 0 &&
          session_.entities[static_cast<size_t>(event.a)].entityClass == "player")
        fallen = event.a;
    }
    return fallen;
  }

  // Who killed the entity in its last death before the event at `order`; -1 when none.
  int killerOf(int victim, size_t order) const {
    for (size_t k = order; k-- > 0;) {
      const Event& event = *occurrences_[k].event;
      if (event.kind == "die" && event.a == victim) return event.b;
    }
    return -1;
  }

  void expandConversation(const Idiom& idiom, const Occurrence& trigger,
                          const scener::InterestingEvent& event,
                          std::vector<FrameDirective>& frames) {
    // Every line of the stretch of talk around the trigger, in speech order.
    std::vector<const Occurrence*> lines;
    auto isLine = [&](const Occurrence& o) {
      return o.event->kind == idiom.kind && povRoleFits(idiom, *o.event) && !used_.count(o.order);
    };
    const auto at = occurrences_.begin() + static_cast<long>(trigger.order);
    int earliest = trigger.tick;
    for (auto it = at; it != occurrences_.begin();) {
      --it;
      if (it->tick < scene_->start || it->tick < earliest - config_.conversationGap) break;
      if (isLine(*it)) {
        lines.insert(lines.begin(), &*it);
        earliest = it->tick;
      }
    }
    lines.push_back(&trigger);
    int latest = trigger.tick;
    for (auto it = at + 1; it != occurrences_.end(); ++it) {
      if (it->tick > scene_->end ||
          it->tick > std::max(latest, event.end) + config_.conversationGap)
        break;
      if (isLine(*it)) {
        lines.push_back(&*it);
        latest = it->tick;
      }
    }
    // A long talk is told by the lines nearest the one that starts it; the others are left to
    // start conversations of their own.
    const size_t most = config_.conversationLines[static_cast<size_t>(levelIndex())];
    if (lines.size() > most) {
      const size_t at =
          static_cast<size_t>(std::find(lines.begin(), lines.end(), &trigger) - lines.begin());
      const size_t first = std::min(at > most / 2 ? at - most / 2 : 0, lines.size() - most);
      lines = std::vector<const Occurrence*>(lines.begin() + static_cast<long>(first),
                                             lines.begin() + static_cast<long>(first + most));
    }
    const FrameTemplate look = idiom.frames.empty() ? FrameTemplate{} : idiom.frames.front();
    int previousSpeaker = -1;
    for (const Occurrence* line : lines) {
      used_.insert(line->order);
      const Event& say = *line->event;
      Cast cast;
      cast.actor = say.a;
      cast.target = say.b;
      cast.tick = line->tick;
      const std::vector<std::string> pieces = splitBalloonText(say.text, config_.balloonCharacters);
      for (size_t i = 0; i < pieces.size(); ++i) {
        FrameDirective frame = fromTemplate(idiom, look, cast, line->tick);
        frame.shot = Shot::kMedium;
        frame.frontView = true;
        frame.hint = LayoutHint::kNeutral;  // talk gives or takes room where a row needs it
        frame.continued = i > 0;
        frame.transition =
            i > 0 || say.a == previousSpeaker ? Transition::kAction : Transition::kSubject;
        frame.balloons.push_back({idOf(say.a), idOf(say.b), pieces[i], balloonKindOf(say)});
        // Words just after a kill are about it ("Scratch one imp!"), and words just after a
        // player falls about that ("No! Blue is down!"): the body is in the picture. A
        // warning of another kind ("Heavy weapon dude ahead!") is about what comes.
        int warned = pieces.size() == 1 ? warnedOf(session_, replay_, say, line->tick) : -1;
        int victim = recentVictimOf(say.a, line->order);
        if (warned >= 0 && victim >= 0 &&
            session_.entities[static_cast<size_t>(warned)].kind ==
                session_.entities[static_cast<size_t>(victim)].kind)
          warned = -1;  // "Down you go, imp!" is about the imp downed, not another
        if (warned >= 0) victim = -1;
        // Another player down is news the words that name it react to ("No! Blue is down!"):
        // who did it, which no picture shows.
        const bool reacts =
            victim >= 0 && victim != pov_ && i == 0 &&
            session_.entities[static_cast<size_t>(victim)].entityClass == "player" &&
            say.text.find(nameOf(victim)) != std::string::npos;
        const int killer = reacts ? killerOf(victim, line->order) : -1;
        if (killer >= 0 && killer != victim) frame.narration = killsWords(session_, killer, victim);
        if (victim >= 0 && idOf(victim) != frame.main &&
            std::find(frame.secondary.begin(), frame.secondary.end(), idOf(victim)) ==
                frame.secondary.end()) {
          frame.secondary.push_back(idOf(victim));
        }
        // A warning shows what it warns of: the speaker and the monster in one picture, not the
        // speaker's face alone.
        if (warned >= 0) {
          frame.frontView = false;
          frame.secondary.insert(frame.secondary.begin(), idOf(warned));
        }
        frames.push_back(std::move(frame));
      }
      previousSpeaker = say.a;
    }
  }

  const scener::ScenedStory& story_;
  const Session& session_;
  const DirectorConfig& config_;
  Replay replay_;
  int pov_ = -1;
  size_t framesTold_ = 0;
  size_t frameBudget_ = 0;
  std::vector<Occurrence> occurrences_;
  const scener::Scene* scene_ = nullptr;
  std::set<size_t> used_;  // occurrences already told in this scene
};

}  // namespace

DirectingScript directStory(const scener::ScenedStory& story, const Session& session,
                            const DirectorConfig& config) {
  if (!config.threshold && (config.level < 1 || config.level > scener::kLevelsOfDetail))
    throw UsageError("the level of detail must be 1 to 4, not " + std::to_string(config.level));
  return StoryDirector(story, session, config).direct();
}

}  // namespace gamecomic::director
