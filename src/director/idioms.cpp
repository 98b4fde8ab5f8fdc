// The default idiom table and the weapons' sound effects.
#include "director/idioms.h"

#include <map>
#include <string>
#include <vector>

#include "world/things.h"

namespace gamecomic::director {

namespace {

FrameTemplate frame(Anchor anchor, int offset, Role main, Role secondary, Shot shot,
                    Transition transition, LayoutHint hint, std::string description,
                    bool sound = false) {
  FrameTemplate result;
  result.anchor = anchor;
  result.offset = offset;
  result.main = main;
  result.secondary = secondary;
  result.shot = shot;
  result.transition = transition;
  result.hint = hint;
  result.soundEffect = sound;
  result.description = std::move(description);
  return result;
}

std::vector<Idiom> makeIdioms() {
  using enum Anchor;
  using enum Role;
  std::vector<Idiom> idioms;

  // The point of view's own death, stressed moment to moment.
  Idiom death;
  death.name = "death";
  death.kind = "die";
  death.pov = PovRole::kActor;
  death.form = IdiomForm::kMomentToMoment;
  death.moments = 3;
  death.span = 12;  // the fall: the blow, going down, nearly down (a later death: the blow, down)
  death.frames = {frame(kEvent, 0, kPov, kTarget, Shot::kMedium, Transition::kMoment,
                        LayoutHint::kSmall, "{actor} falls")};
  idioms.push_back(death);

  // Talk replaces the single events with one prolonged idiom (Figure 9).
  Idiom conversation;
  conversation.name = "conversation";
  conversation.kind = "say";
  conversation.form = IdiomForm::kConversation;
  conversation.frames = {frame(kEvent, 0, kActor, kTarget, Shot::kMedium, Transition::kAction,
                               LayoutHint::kNeutral, "{actor} speaks to {target}")};
  idioms.push_back(conversation);

  // A shielded point of view sees the fight through its own eyes.
  Idiom shielded;
  shielded.name = "shielded";
  shielded.condition = Condition::kShielded;
  shielded.frames = {frame(kPeak, -8, kPov, kTarget, Shot::kFirstPerson, Transition::kSubject,
                           LayoutHint::kNeutral, "Through {actor}'s eyes, shielded"),
                     frame(kPeak, 8, kPov, kTarget, Shot::kFirstPerson, Transition::kAction,
                           LayoutHint::kSmall, "{actor} charges on, untouchable")};
  idioms.push_back(shielded);

  // A peak with many entities: one wide shot (frame 10 of Figure 11).
  Idiom crowd;
  crowd.name = "melee";
  crowd.condition = Condition::kManyEntities;
  crowd.form = IdiomForm::kWide;
  crowd.frames = {frame(kPeak, 0, kPov, kNone, Shot::kWide, Transition::kSubject, LayoutHint::kBig,
                        "{actor} in the thick of the fight")};
  idioms.push_back(crowd);

  // Firing (Figure 5), action to action: the shot, the shooter with the one aimed at, then the
  // outcome on the one hit.
  for (PovRole role : {PovRole::kActor, PovRole::kTarget}) {
    Idiom firing;
    firing.name = "firing";
    firing.kind = "shoot";
    firing.pov = role;
    firing.outcomeKinds = {"hit", "kill"};
    // The shot a tick before it lands (a bullet hits in the tick it is fired): the target
    // still standing, the gun flashing.
    firing.frames = {frame(kEvent, -1, kActor, kTarget, Shot::kMedium, Transition::kSubject,
                           LayoutHint::kSmall, "{actor} fires the {weapon} at {target}", true),
                     frame(kOutcome, 2, kTarget, kActor, Shot::kMedium, Transition::kAction,
                           LayoutHint::kSmall, "{target} is hit")};
    firing.frames[1].deadDescription = "{target} goes down";
    idioms.push_back(firing);
  }

  Idiom kill;
  kill.name = "kill";
  kill.kind = "kill";
  kill.pov = PovRole::kActor;
  // The killer over its victim: the victim is down already, and not every corpse is drawn.
  kill.frames = {frame(kEvent, 6, kActor, kTarget, Shot::kMedium, Transition::kSubject,
                       LayoutHint::kNeutral, "{actor} kills {target}")};
  idioms.push_back(kill);

  Idiom killed;
  killed.name = "killed";
  killed.kind = "kill";
  killed.pov = PovRole::kTarget;
  // The killer striking, the tick before the blow lands: then the fall (the death idiom).
  killed.frames = {frame(kEvent, -1, kActor, kTarget, Shot::kLong, Transition::kSubject,
                         LayoutHint::kNeutral, "{actor} strikes {target} down", true)};
  idioms.push_back(killed);

  Idiom powerUp;
  powerUp.name = "shield";
  powerUp.kind = "shield";
  powerUp.pov = PovRole::kActor;
  powerUp.frames = {frame(kEvent, 2, kActor, kNone, Shot::kCloseUp, Transition::kSubject,
                          LayoutHint::kNeutral, "{actor} glows with a shield")};
  idioms.push_back(powerUp);

  Idiom pickup;
  pickup.name = "pickup";
  pickup.kind = "pickup";
  pickup.pov = PovRole::kActor;
  pickup.frames = {frame(kEvent, -4, kActor, kTarget, Shot::kMedium, Transition::kSubject,
                         LayoutHint::kNeutral, "{actor} picks up {target}")};
  idioms.push_back(pickup);

  Idiom arrival;
  arrival.name = "arrival";
  arrival.kind = "enter";
  arrival.pov = PovRole::kActor;
  arrival.frames = {frame(kEvent, 4, kActor, kNone, Shot::kLong, Transition::kSubject,
                          LayoutHint::kNeutral, "{actor} enters {zone}")};
  idioms.push_back(arrival);

  // Whatever else raised the level: the point of view and who it was with, at the peak.
  Idiom moment;
  moment.name = "moment";
  moment.frames = {frame(kPeak, 0, kPov, kOther, Shot::kMedium, Transition::kSubject,
                         LayoutHint::kNeutral, "{actor} faces {target}")};
  idioms.push_back(moment);
  return idioms;
}

}  // namespace

const std::vector<Idiom>& defaultIdioms() {
  static const std::vector<Idiom> idioms = makeIdioms();
  return idioms;
}

std::string soundEffectFor(const std::string& weapon) {
  static const std::map<std::string, std::string> effects = {
      {"fist", "WHAM!"},
      {"chainsaw", "RRRRRNN!"},
      {"pistol", "BLAM!"},
      {"shotgun", "KRAK!"},
      {"super shotgun", "KA-BOOM!"},
      {"chaingun", "RAT-TAT-TAT!"},
      {"rocket launcher", "WHOOSH!"},
      {"plasma gun", "ZZAP!"},
      {"bfg9000", "VRRROOOM!"},
      {"bullets", "BLAM!"},
      {"claws", "SLASH!"},
      {"bite", "CHOMP!"},
      {"imp fireball", "FWOOSH!"},
      {"cacodemon ball", "FWOOSH!"},
      {"baron ball", "FWOOSH!"},
      {"mancubus fireball", "FWOOSH!"},
      {"revenant missile", "WHOOSH!"},
      {"rocket", "WHOOSH!"},
      {"arachnotron plasma", "ZZAP!"},
  };
  const auto found = effects.find(weapon);
  return found != effects.end() ? found->second : "BANG!";
}

std::string deathCryFor(const std::string& kind) {
  static const std::map<std::string, std::string> cries = {
      {"player", "AAAGH!"},
      {"zombieman", "URK!"},
      {"shotgun guy", "AAARGH!"},
      {"heavy weapon dude", "AAARGH!"},
      {"wolfenstein ss", "MEIN LEBEN!"},
      {"imp", "SKREEE!"},
      {"demon", "GROOAR!"},
      {"spectre", "GROOAR!"},
      {"lost soul", "FWOOMP!"},
      {"cacodemon", "BLORRGH!"},
      {"hell knight", "RAAARGH!"},
      {"baron of hell", "RAAARGH!"},
      {"revenant", "KRRRAK!"},
      {"mancubus", "HUUURGH!"},
      {"arachnotron", "SKRRRK!"},
      {"pain elemental", "SKREEE!"},
      {"arch-vile", "GHAAAH!"},
      {"spider mastermind", "SKRRRAAK!"},
      {"cyberdemon", "RRROOOAAR!"},
  };
  const auto found = cries.find(kind);
  return found != cries.end() ? found->second : "AAARGH!";
}

std::string deathCryOf(const Session& session, int entity) {
  if (entity < 0) return deathCryFor("");
  const Entity& e = session.entities[static_cast<size_t>(entity)];
  return deathCryFor(e.entityClass == "player" ? "player" : e.kind);
}

void varySoundEffects(DirectingScript& script) {
  // Each sound of soundEffectFor and deathCryFor, first, then the words that may stand for it.
  static const std::map<std::string, std::vector<std::string>> variants = {
      {"BLAM!", {"BLAM!", "BANG!", "POW!"}},
      {"KRAK!", {"KRAK!", "BOOM!", "KA-BLAM!"}},
      {"KA-BOOM!", {"KA-BOOM!", "KRA-KOOM!", "BLAMMM!"}},
      {"RAT-TAT-TAT!", {"RAT-TAT-TAT!", "BRRRAP!", "TAKATAKA!"}},
      {"WHAM!", {"WHAM!", "THUD!", "SMACK!"}},
      {"WHOOSH!", {"WHOOSH!", "FWOOM!"}},
      {"ZZAP!", {"ZZAP!", "ZZZT!", "FZZAP!"}},
      {"URK!", {"URK!", "UGH!", "GAK!"}},
      {"AAARGH!", {"AAARGH!", "OOF!", "GNNH!"}},
      {"SKREEE!", {"SKREEE!", "YEEEK!", "SKRAAH!"}},
      {"GROOAR!", {"GROOAR!", "GRAWWR!"}},
      {"AAAGH!", {"AAAGH!", "NNNGH!"}},
  };
  std::map<std::string, size_t> heard;  // how many times each sound has come
  const FrameDirective* before = nullptr;
  for (SceneDirective& scene : script.scenes) {
    for (FrameDirective& frame : scene.frames) {
      const std::string sound = frame.soundEffect;
      const auto found = variants.find(sound);
      if (found != variants.end()) {
        const bool same = frame.continued && before && before->main == frame.main;
        if (same && !before->soundEffect.empty()) {
          frame.soundEffect = before->soundEffect;
        } else {
          const std::vector<std::string>& words = found->second;
          frame.soundEffect = words[heard[sound]++ % words.size()];
        }
      }
      before = &frame;
    }
  }
}

int shotStreaks(const Session& session, int entity, const std::string& weapon) {
  if (entity < 0) return 0;
  static const std::map<std::string, int> streaks = {
      {"pistol", 1},    {"chaingun", 2},    {"shotgun", 3},           {"super shotgun", 5},
      {"zombieman", 1}, {"shotgun guy", 3}, {"heavy weapon dude", 2}, {"spider mastermind", 2},
  };
  const Entity& e = session.entities[static_cast<size_t>(entity)];
  if (e.entityClass == "player") {
    const auto found = streaks.find(weapon);
    return found != streaks.end() ? found->second : 0;
  }
  const world::ThingKind* kind = world::thingKindNamed(e.kind);
  if (!kind || kind->attack != world::AttackKind::kHitscan) return 0;  // the arch-vile's flame too
  const auto found = streaks.find(e.kind);
  return found != streaks.end() ? found->second : 0;
}

}  // namespace gamecomic::director
