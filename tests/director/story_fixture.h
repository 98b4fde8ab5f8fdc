// Small hand-made sessions and scened stories for the director's tests: what happens is planted
// tick by tick, and the smoothed l the scener would have found is planted as bumps.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "log/session.h"
#include "scener/scened.h"

namespace gamecomic::director::testing {

class StoryFixture {
 public:
  // A session of green and blue (players) and an imp m1, in zones z1 ("the courtyard") and z2
  // ("the armoury"); a story of `lastTick` ticks from green's point of view, with thresholds
  // 40, 30, 20, 10 for levels 1 to 4.
  explicit StoryFixture(int lastTick);

  StoryFixture& entity(const std::string& id, const std::string& entityClass,
                       const std::string& kind, double x, double y, int health = 100);
  StoryFixture& move(int t, const std::string& id, double x, double y);
  Event& event(int t, const std::string& kind, const std::string& a, const std::string& b = "");
  // The killer kills the victim at t, as the log says it: a kill, then the victim's die. The kill
  // event is returned (for its weapon).
  Event& kill(int t, const std::string& killer, const std::string& victim);
  StoryFixture& say(int t, const std::string& a, const std::string& b, const std::string& text);
  // A triangular bump of the smoothed l from start to end, highest (height) at peak.
  StoryFixture& bump(int start, int peak, int end, double height);
  // A scene from start to end (inclusive) in a zone, green interacting with `others` over it.
  StoryFixture& scene(int start, int end, const std::string& zone,
                      const std::vector<std::string>& others);

  Session session() const;
  scener::ScenedStory story() const;

 private:
  Tick& tickAt(int t);
  Session session_;
  std::map<int, Tick> ticks_;
  scener::ScenedStory story_;
};

}  // namespace gamecomic::director::testing
