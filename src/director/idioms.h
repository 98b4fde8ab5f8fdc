// Idioms (paper §6): each maps a pattern of events in an interesting event to a sequence of
// frames. They are data: a new kind of event gets an idiom by adding a row to the table, with
// no change to the director.
#pragma once

#include <string>
#include <vector>

#include "director/directing.h"
#include "log/session.h"

namespace gamecomic::director {

// Who a frame shows, in the roles of the event that triggered the idiom.
enum class Role {
  kNone,    // nobody (for a secondary)
  kActor,   // the event's a
  kTarget,  // the event's b
  kPov,     // the point of view
  kOther,   // whichever of a and b is not the point of view
};

// The tick a frame is taken at, before its offset.
enum class Anchor {
  kEvent,    // the triggering event's tick
  kOutcome,  // the first outcome event (Idiom::outcomeKinds, same actor and target) after the
             // trigger within Idiom::outcomeWindow ticks, else the trigger's tick + missDelay
  kPeak,     // the peak of the interesting event (the peak of the smoothed l)
};

struct FrameTemplate {
  Anchor anchor = Anchor::kEvent;
  int offset = 0;  // ticks after the anchor (negative: before)
  Role main = Role::kActor;
  Role secondary = Role::kTarget;
  Shot shot = Shot::kMedium;
  Transition transition = Transition::kAction;
  LayoutHint hint = LayoutHint::kSmall;
  bool soundEffect = false;  // carries the weapon's sound (soundEffectFor)
  // Plain words; {actor}, {target}, {weapon} and {zone} are replaced by names.
  std::string description;
  // Used instead when the main entity is dead at the frame's tick; empty: description.
  std::string deadDescription;
};

// How an idiom turns its trigger into frames.
enum class IdiomForm {
  kFrames,          // the templates, once
  kConversation,    // every say of the stretch: a front view of the speaker with its balloon
  kMomentToMoment,  // Idiom::moments frames equally spaced over Idiom::span ticks from the event
  kWide,            // one wide frame of the point between every participant, at the peak
};

// What must hold for an idiom to apply, besides its event kind.
enum class Condition {
  kNone,
  kManyEntities,  // the interesting event involves at least DirectorConfig::manyEntities others
  kShielded,      // the point of view is shielded at the peak
};

// Which side of the triggering event the point of view must be on.
enum class PovRole { kAny, kActor, kTarget };

struct Idiom {
  std::string name;  // written into every frame it makes ("firing")
  std::string kind;  // the event kind that triggers it; empty: no event needed (conditions)
  PovRole pov = PovRole::kAny;
  Condition condition = Condition::kNone;
  IdiomForm form = IdiomForm::kFrames;
  std::vector<std::string> outcomeKinds;  // for Anchor::kOutcome
  int outcomeWindow = 35;                 // ticks
  int missDelay = 6;                      // ticks
  int moments = 4;                        // kMomentToMoment: how many frames
  int span = 42;                          // kMomentToMoment: ticks from the event to the last
  std::vector<FrameTemplate> frames;      // kFrames; for other forms the first gives the look
};

// The table, in order of preference: the first idiom that applies to an interesting event
// tells it, and further ones (up to DirectorConfig::idiomsPerEvent) add to it.
const std::vector<Idiom>& defaultIdioms();

// A sound effect for a weapon's shot ("BLAM!" for the pistol, "KRAK!" for the shotgun …).
std::string soundEffectFor(const std::string& weapon);

// The cry of a body going down, by its kind ("imp"; "player" for a player): lettered at the
// victim in the frame of its fall, so that a kill reads as one.
std::string deathCryFor(const std::string& kind);
// The cry of an entity of the session: a player's, or its kind's.
std::string deathCryOf(const Session& session, int entity);

// Repeated sounds vary as a letterer varies them: in reading order, the n-th time a sound
// effect comes back in the book it is the n-th of its variants ("KRAK!", "BOOM!", "KA-BLAM!"
// for the shotgun; "URK!", "UGH!", "GAK!" for a zombieman's fall), so that a run of kills is
// not one word over and over. A frame that goes on with the picture before keeps its sound.
void varySoundEffects(DirectingScript& script);

// How many streaks a shot of the entity leaves in its picture, for its lines of fire: a bullet
// one, a chaingun's burst two, a shotgun's spread three, the super shotgun's five; 0 for a shot
// the picture shows itself (a missile, a fireball, a fist, a claw). weapon: what a player holds.
int shotStreaks(const Session& session, int entity, const std::string& weapon);

}  // namespace gamecomic::director
