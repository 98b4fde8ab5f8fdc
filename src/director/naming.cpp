// Names said where a reader first meets them (see naming.h).
#include "director/naming.h"

#include <set>
#include <string>
#include <vector>

#include "director/wording.h"

namespace gamecomic::director {
namespace {

const Entity* entityOf(const Session& session, const std::string& id) {
  const int index = session.findEntity(id);
  return index < 0 ? nullptr : &session.entities[static_cast<size_t>(index)];
}

}  // namespace

void nameOnFirstAppearance(DirectingScript& script, const Session& session) {
  std::set<std::string> named;  // monster and item kinds said already
  bool opened = false;
  for (SceneDirective& scene : script.scenes) {
    for (FrameDirective& frame : scene.frames) {
      const Entity* main = entityOf(session, frame.main);
      const Entity* other =
          frame.secondary.empty() ? nullptr : entityOf(session, frame.secondary.front());
      if (!opened && frame.idiom == "exposition" && main) {
        opened = true;
        // "In the west room…" becomes "Green and Blue, in the west room…".
        std::vector<int> players = {session.findEntity(frame.main)};
        for (const std::string& id : frame.secondary) {
          const Entity* with = entityOf(session, id);
          if (with && with->entityClass == "player") players.push_back(session.findEntity(id));
        }
        std::string caption = frame.caption;
        if (caption.rfind("In ", 0) == 0) caption[0] = 'i';
        frame.caption = entityNames(session, players) + ", " + caption;
        continue;
      }
      // A line that names the kind it shoots at ("Contact! There's a shotgun guy!") names it.
      if (isShot(frame) && other && other->entityClass == "monster" && !other->kind.empty()) {
        for (const BalloonDirective& balloon : frame.balloons)
          if (asciiLower(balloon.text).find(other->kind) != std::string::npos)
            named.insert(other->kind);
      }
      // Words of its own already fill the panel: more would push them into a second one.
      if (!frame.caption.empty() || !frame.balloons.empty() || !main || !other) continue;
      const bool shot = isShot(frame);
      if (shot && other->entityClass == "monster" && !other->kind.empty() &&
          named.insert(other->kind).second) {
        frame.caption = entityName(session, session.findEntity(frame.main)) + " opens fire on " +
                        withIndefiniteArticle(other->kind) + ".";
      } else if (frame.idiom == "pickup" && other->entityClass == "item" && !other->kind.empty() &&
                 named.insert(other->kind).second) {
        // Who takes it, in words: a caption of the item alone left readers asking what it meant.
        frame.caption = entityName(session, session.findEntity(frame.main)) + " grabs " +
                        withIndefiniteArticle(other->kind) + "!";
      }
    }
  }
}

}  // namespace gamecomic::director
