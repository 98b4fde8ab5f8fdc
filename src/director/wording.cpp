// The words of frames (see wording.h).
#include "director/wording.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/text.h"
#include "director/director.h"

namespace gamecomic::director {

std::string entityName(const Session& session, int entity) {
  if (entity < 0) return "";
  const Entity& e = session.entities[static_cast<size_t>(entity)];
  if (e.entityClass == "player" || (e.name != e.id && !e.name.empty())) return bidiIsolated(e.name);
  if (!e.kind.empty()) return "the " + e.kind;
  return e.id;
}

namespace {

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// "zombiemen", "imps", "boxes of rockets", "health bonuses", "shotgun shells".
std::string plural(const std::string& name) {
  const size_t of = name.find(" of ");
  if (of != std::string::npos) return plural(name.substr(0, of)) + name.substr(of);
  if (endsWith(name, "man")) return name.substr(0, name.size() - 3) + "men";
  if (endsWith(name, "x") || endsWith(name, "ch") || endsWith(name, "sh") || endsWith(name, "us") ||
      endsWith(name, "ss"))
    return name + "es";
  if (endsWith(name, "s")) return name;  // already a plural: "shotgun shells"
  return name + "s";
}

}  // namespace

std::string withIndefiniteArticle(const std::string& name) {
  const bool vowel = !name.empty() && std::string("aeiou").find(name.front()) != std::string::npos;
  return (vowel ? "an " : "a ") + name;
}

std::string entityNames(const Session& session, const std::vector<int>& entities, bool indefinite) {
  std::vector<std::pair<std::string, int>> counted;
  for (int entity : entities) {
    const std::string name = entityName(session, entity);
    auto found = std::find_if(counted.begin(), counted.end(),
                              [&](const auto& c) { return c.first == name; });
    if (found == counted.end())
      counted.push_back({name, 1});
    else
      ++found->second;
  }
  std::string text;
  for (size_t i = 0; i < counted.size(); ++i) {
    auto [name, count] = counted[i];
    if (count > 1 && name.rfind("the ", 0) == 0) {
      name = plural(name.substr(4));
      name = countWord(static_cast<size_t>(count)) + " " + name;
    } else if (indefinite && name.rfind("the ", 0) == 0) {
      name = withIndefiniteArticle(name.substr(4));
    }
    text += (i == 0 ? "" : i + 1 == counted.size() ? " and " : ", ") + name;
  }
  return text;
}

std::string killsWords(const Session& session, int killer, int victim) {
  return capitalized(entityName(session, killer)) + " kills " + entityName(session, victim) + "!";
}

int warnedOf(const Session& session, const Replay& replay, const Event& say, int tick) {
  constexpr double kWarnedReach = 1536;
  constexpr size_t kWarningCharacters = 40;
  if (say.text.size() > kWarningCharacters || say.a < 0) return -1;
  const std::string text = asciiLower(say.text);
  auto holds = [&](const std::string& kind) {
    for (size_t at = text.find(kind); at != std::string::npos; at = text.find(kind, at + 1))
      if (at == 0 || !std::isalpha(static_cast<unsigned char>(text[at - 1]))) return true;
    return false;
  };
  const std::vector<EntityState> state = replay.stateAt(tick);
  const EntityState& speaker = state[static_cast<size_t>(say.a)];
  int best = -1;
  size_t bestName = 0;
  double bestDistance = 0;
  for (size_t e = 0; e < session.entities.size(); ++e) {
    const Entity& entity = session.entities[e];
    const EntityState& s = state[e];
    if (entity.entityClass != "monster" || entity.kind.empty() || !s.present || s.health <= 0 ||
        !holds(entity.kind))
      continue;
    const double distance = std::hypot(s.x - speaker.x, s.y - speaker.y);
    const size_t name = entity.kind.size();
    if (distance >= kWarnedReach || name < bestName ||
        (name == bestName && distance >= bestDistance))
      continue;
    best = static_cast<int>(e);
    bestName = name;
    bestDistance = distance;
  }
  return best;
}

std::string countWord(size_t count) {
  static const char* const kCounts[] = {"zero", "one", "two", "three", "four", "five", "six"};
  return count < 7 ? kCounts[count] : std::to_string(count);
}

std::string zoneName(const Session& session, const std::string& zoneId) {
  const int zone = session.findZone(zoneId);
  return zone < 0 ? std::string() : placeName(session.zones[static_cast<size_t>(zone)].name);
}

std::string placeName(const std::string& name) {
  const size_t space = name.find_last_of(' ');
  if (space == std::string::npos || space == 0 || space + 1 == name.size()) return name;
  const bool number = std::all_of(name.begin() + static_cast<long>(space) + 1, name.end(),
                                  [](unsigned char c) { return std::isdigit(c) != 0; });
  return number ? name.substr(0, space) : name;
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

BalloonKind balloonKindOf(const Event& event) {
  const auto tone = event.extra.find("tone");
  if (tone != event.extra.end()) {
    if (tone->second == "shout") return BalloonKind::kShout;
    if (tone->second == "whisper") return BalloonKind::kWhisper;
    return BalloonKind::kSpeech;
  }
  const std::string& text = event.text;
  if (text.size() >= 3 && text.compare(text.size() - 3, 3, "...") == 0)
    return BalloonKind::kWhisper;
  if (!text.empty() && text.back() == '!') return BalloonKind::kShout;
  return BalloonKind::kSpeech;
}

std::vector<std::string> splitBalloonText(const std::string& text, size_t limit) {
  std::vector<std::string> pieces;
  std::istringstream words(text);
  std::string word, piece;
  while (words >> word) {
    if (!piece.empty() && piece.size() + 1 + word.size() > limit) {
      pieces.push_back(piece);
      piece.clear();
    }
    piece += (piece.empty() ? "" : " ") + word;
  }
  if (!piece.empty()) pieces.push_back(piece);
  if (pieces.empty()) pieces.push_back(text);
  return pieces;
}

}  // namespace gamecomic::director
