// Small session logs with planted structure for the scener's tests: a builder that takes what
// happens, in any order, and makes a valid Session of it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "log/session.h"

namespace gamecomic::testing {

class SessionBuilder {
 public:
  SessionBuilder();
  SessionBuilder& zone(const std::string& id);
  SessionBuilder& entity(const std::string& id, const std::string& entityClass, double x, double y,
                         double z = 0);
  SessionBuilder& move(int t, const std::string& id, double x, double y, double z = 0);
  SessionBuilder& event(int t, const std::string& kind, const std::string& a,
                        const std::string& b = "", std::optional<bool> on = std::nullopt);
  // An enter event and the zone change it makes.
  SessionBuilder& enter(int t, const std::string& id, const std::string& zone,
                        const std::string& via);
  // The story ends at lastTick (a small turn of the first entity marks it).
  Session build(int lastTick);

 private:
  Tick& tickAt(int t);
  Session session_;
  std::map<int, Tick> ticks_;
  int line_ = 10;
};

// Three fights of green against a monster each (m1, m2, m3), separated by quiet walks through
// a door and down stairs. Blue fights only m2, at the same time as green.
struct PlantedStory {
  Session session;
  std::vector<int> passages;                // ticks of green's door and stairs
  std::vector<std::pair<int, int>> fights;  // [start, end) of each fight
};
PlantedStory plantedFights();

}  // namespace gamecomic::testing
