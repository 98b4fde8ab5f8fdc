// Names of the directive words, shared by the writer, the reader and messages.
#include "director/directing.h"

namespace gamecomic::director {

const char* shotName(Shot shot) {
  switch (shot) {
    case Shot::kCloseUp:
      return "close-up";
    case Shot::kMedium:
      return "medium";
    case Shot::kLong:
      return "long";
    case Shot::kWide:
      return "wide";
    case Shot::kFirstPerson:
      return "first-person";
  }
  return "medium";
}

const char* transitionName(Transition transition) {
  switch (transition) {
    case Transition::kMoment:
      return "moment";
    case Transition::kAction:
      return "action";
    case Transition::kSubject:
      return "subject";
    case Transition::kScene:
      return "scene";
  }
  return "action";
}

const char* layoutHintName(LayoutHint hint) {
  switch (hint) {
    case LayoutHint::kBig:
      return "B";
    case LayoutHint::kSmall:
      return "S";
    case LayoutHint::kFixed:
      return "F";
    case LayoutHint::kNeutral:
      return "N";
  }
  return "N";
}

const char* balloonKindName(BalloonKind kind) {
  switch (kind) {
    case BalloonKind::kSpeech:
      return "speech";
    case BalloonKind::kShout:
      return "shout";
    case BalloonKind::kWhisper:
      return "whisper";
  }
  return "speech";
}

bool DirectingScript::operator==(const DirectingScript& other) const {
  return scenedPath == other.scenedPath && logPath == other.logPath && pov == other.pov &&
         level == other.level && threshold == other.threshold && tickrate == other.tickrate &&
         scenes == other.scenes;
}

size_t DirectingScript::frameCount() const {
  size_t count = 0;
  for (const SceneDirective& scene : scenes) count += scene.frames.size();
  return count;
}

}  // namespace gamecomic::director
