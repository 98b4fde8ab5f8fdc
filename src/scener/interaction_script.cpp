#include "scener/interaction_script.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

#include "core/hash.h"
#include "core/progress.h"
#include "core/text.h"
#include "log/replay.h"

namespace gamecomic::scener {
namespace {

constexpr int32_t kOpenEnd = std::numeric_limits<int32_t>::max();

// The interactions of one (kind, a, b) triple that are open at the current tick.
struct OpenInteraction {
  int32_t start = 0;
  int32_t end = 0;  // kOpenEnd while a durative interaction waits for its off
};

uint64_t tripleKey(int kind, int a, int b) {
  return (static_cast<uint64_t>(kind) << 48) |
         (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 24) |
         static_cast<uint64_t>(static_cast<uint32_t>(b + 1) & 0xffffffu);
}

// Finds the pairs of entities within the radius of each other with a uniform grid of square
// cells one radius wide in x and y: only entities in the same or an adjacent cell can be that
// close (the test itself is in 3D; Doom worlds are flat next to the radius, so cells in z would
// only add empty neighbours). The occupied cells are sorted by (column, row), so the cells of
// the next column are found by a pointer that only moves forward: no hashing, no all pairs.
class ProximityGrid {
 public:
  explicit ProximityGrid(double radius) : radius_(radius), radiusSquared_(radius * radius) {}

  // pairs[e] receives the entities e' > e within the radius, sorted. member[e]: e takes part
  // (present, and not a corpse).
  void findPairs(const std::vector<EntityState>& state, const std::vector<char>& member,
                 std::vector<std::vector<int32_t>>& pairs) {
    for (auto& list : pairs) list.clear();
    members_.clear();
    for (int e = 0; e < static_cast<int>(state.size()); ++e) {
      if (member[e]) members_.push_back({cellKey(state[e]), e});
    }
    std::sort(members_.begin(), members_.end());
    cells_.clear();
    for (uint32_t i = 0; i < members_.size(); ++i) {
      if (i == 0 || members_[i].first != members_[i - 1].first)
        cells_.push_back({members_[i].first, i, i});
      cells_.back().end = i + 1;
    }
    size_t nextColumn = 0;
    for (size_t c = 0; c < cells_.size(); ++c) {
      const uint64_t key = cells_[c].key;
      testCells(cells_[c], cells_[c], state, pairs);
      if (c + 1 < cells_.size() && cells_[c + 1].key == key + 1) {
        testCells(cells_[c], cells_[c + 1], state, pairs);  // the row above
      }
      // The next column, rows below, level and above: keys key + kColumn - 1 .. + 1.
      const uint64_t first = key + kColumn - 1;
      while (nextColumn < cells_.size() && cells_[nextColumn].key < first) ++nextColumn;
      for (size_t n = nextColumn; n < cells_.size() && cells_[n].key <= first + 2; ++n) {
        testCells(cells_[c], cells_[n], state, pairs);
      }
    }
    for (auto& list : pairs) std::sort(list.begin(), list.end());
  }

 private:
  struct Cell {
    uint64_t key;
    uint32_t begin, end;  // members_[begin, end)
  };
  static constexpr int64_t kBias = int64_t{1} << 30;
  static constexpr uint64_t kColumn = uint64_t{1} << 32;

  static int64_t cellOf(double value) {
    return static_cast<int64_t>(
        std::clamp(std::floor(value), -double(kBias - 2), double(kBias - 2)));
  }
  // Column in the high 32 bits, row in the low: the row above is key + 1, the next column
  // key + kColumn.
  uint64_t cellKey(const EntityState& s) const {
    return (static_cast<uint64_t>(cellOf(s.x / radius_) + kBias) << 32) |
           static_cast<uint64_t>(cellOf(s.y / radius_) + kBias);
  }

  void testCells(const Cell& first, const Cell& second, const std::vector<EntityState>& state,
                 std::vector<std::vector<int32_t>>& pairs) const {
    const bool same = &first == &second;
    for (uint32_t i = first.begin; i < first.end; ++i) {
      const int a = members_[i].second;
      for (uint32_t j = same ? i + 1 : second.begin; j < second.end; ++j) {
        const int b = members_[j].second;
        const double dx = state[a].x - state[b].x, dy = state[a].y - state[b].y,
                     dz = state[a].z - state[b].z;
        if (dx * dx + dy * dy + dz * dz > radiusSquared_) continue;
        pairs[std::min(a, b)].push_back(std::max(a, b));
      }
    }
  }

  double radius_;
  double radiusSquared_;
  std::vector<std::pair<uint64_t, int>> members_;  // (cell key, entity), sorted
  std::vector<Cell> cells_;                        // occupied cells, by key
};

class ScriptBuilder {
 public:
  ScriptBuilder(const Session& session, const Profile& profile, uint64_t key)
      : session_(session),
        profile_(profile),
        perEntity_(session.entities.size()),
        movesPerEntity_(session.entities.size()) {
    script_.key = key;
    script_.lastTick = session.lastTick();
    script_.entityCount = static_cast<int>(session.entities.size());
    script_.kinds.push_back("near");
    for (const Entity& entity : session.entities) mortal_.push_back(entity.initial.health > 0);
    member_.resize(session.entities.size());
    for (const auto& [kind, weight] : profile.kinds) {
      kindIndex_.emplace(kind, static_cast<int>(script_.kinds.size()));
      durationTicks_.push_back(std::max<int32_t>(
          1, static_cast<int32_t>(std::lround(weight.duration * session.tickrate))));
      script_.kinds.push_back(kind);
    }
  }

  InteractionScript build() {
    const int32_t endOfStory = script_.lastTick + 1;
    std::vector<EntityState> state = initialState(session_);
    const bool proximity = profile_.radius > 0;
    ProximityGrid grid(profile_.radius);
    std::vector<std::vector<int32_t>> pairs(state.size());
    // near[e]: (e' > e, since) for the pairs near at the previous tick, sorted by e'.
    std::vector<std::vector<std::pair<int32_t, int32_t>>> near(state.size());
    if (proximity) updateProximity(grid, state, pairs, near, 0);
    // Only a log of an hour or more takes long enough to show progress for.
    std::optional<ProgressBar> progress;
    if (session_.ticks.size() > 100'000)
      progress.emplace("iHoods", static_cast<long>(session_.ticks.size()));
    long done = 0;
    for (const Tick& tick : session_.ticks) {
      if (progress && ++done % 4096 == 0) progress->update(done);
      applyTick(session_, tick, state);
      for (const Event& event : tick.events) addEvent(event, tick.t);
      if (proximity) updateProximity(grid, state, pairs, near, tick.t);
    }
    for (int32_t a = 0; a < static_cast<int32_t>(near.size()); ++a) {
      for (const auto& [b, since] : near[a]) emit(kProximityKind, a, b, since, endOfStory);
    }
    for (const auto& [key, open] : open_) {
      const int kind = static_cast<int>(key >> 48);
      const int a = static_cast<int>((key >> 24) & 0xffffffu);
      const int b = static_cast<int>(key & 0xffffffu) - 1;
      emit(kind, a, b, open.start, std::min(open.end, endOfStory));
    }
    if (progress) progress->finish();
    flatten();
    return std::move(script_);
  }

 private:
  void updateProximity(ProximityGrid& grid, const std::vector<EntityState>& state,
                       std::vector<std::vector<int32_t>>& pairs,
                       std::vector<std::vector<std::pair<int32_t, int32_t>>>& near, int32_t t) {
    for (size_t e = 0; e < state.size(); ++e) {
      member_[e] = state[e].present && !(mortal_[e] && state[e].health <= 0);
    }
    grid.findPairs(state, member_, pairs);
    std::vector<std::pair<int32_t, int32_t>> next;
    for (int32_t a = 0; a < static_cast<int32_t>(near.size()); ++a) {
      const auto& now = pairs[a];
      auto& before = near[a];
      if (now.empty() && before.empty()) continue;
      next.clear();
      size_t i = 0, j = 0;
      while (i < before.size() || j < now.size()) {
        if (j == now.size() || (i < before.size() && before[i].first < now[j])) {
          emit(kProximityKind, a, before[i].first, before[i].second, t);  // left the vicinity
          ++i;
        } else if (i == before.size() || now[j] < before[i].first) {
          next.push_back({now[j], t});  // came into it
          ++j;
        } else {
          next.push_back(before[i]);
          ++i;
          ++j;
        }
      }
      before.swap(next);
    }
  }

  void addEvent(const Event& event, int32_t t) {
    if (event.kind == "enter" && event.a >= 0) {
      movesPerEntity_[event.a].push_back({t, event.zone, event.from, passageIndex(event)});
    }
    const auto found = kindIndex_.find(event.kind);
    if (found == kindIndex_.end()) {
      if (unnamedSeen_.emplace(event.kind, 0).second)
        script_.unnamedKinds.push_back({event.kind, event.loc.line});
      return;
    }
    const int kind = found->second;
    const int b = event.b == event.a ? -1 : event.b;
    const uint64_t key = tripleKey(kind, event.a, b);
    if (event.on.has_value()) {
      const auto open = open_.find(key);
      if (*event.on) {
        if (open == open_.end())
          open_.emplace(key, OpenInteraction{t, kOpenEnd});
        else
          open->second.end = kOpenEnd;
      } else if (open != open_.end()) {
        emit(kind, event.a, b, open->second.start, std::max(t, open->second.start + 1));
        open_.erase(open);
      }
      return;
    }
    const int32_t until = t + durationTicks_[kind - 1];
    auto [open, inserted] = open_.try_emplace(key, OpenInteraction{t, until});
    if (inserted) return;
    if (t <= open->second.end) {
      open->second.end = std::max(open->second.end, until);
    } else {
      emit(kind, event.a, b, open->second.start, open->second.end);
      open->second = {t, until};
    }
  }

  int32_t passageIndex(const Event& event) {
    if (event.via.empty()) return -1;
    const auto [found, inserted] =
        passageIndex_.emplace(event.via, static_cast<int>(script_.passages.size()));
    if (inserted) script_.passages.push_back({event.via, event.loc.line});
    return found->second;
  }

  void emit(int kind, int32_t a, int32_t b, int32_t start, int32_t end) {
    if (end <= start) return;
    perEntity_[a].push_back({start, end, b, static_cast<uint16_t>(kind), 0, 0});
    // Proximity is symmetric: neither side is the target.
    const uint8_t target = kind == kProximityKind ? 0 : 1;
    if (b >= 0) perEntity_[b].push_back({start, end, a, static_cast<uint16_t>(kind), target, 0});
  }

  void flatten() {
    script_.interactionStart.push_back(0);
    script_.moveStart.push_back(0);
    for (size_t e = 0; e < perEntity_.size(); ++e) {
      auto& list = perEntity_[e];
      std::sort(list.begin(), list.end(), [](const Interaction& x, const Interaction& y) {
        if (x.start != y.start) return x.start < y.start;
        if (x.kind != y.kind) return x.kind < y.kind;
        if (x.other != y.other) return x.other < y.other;
        return x.target < y.target;
      });
      script_.interactions.insert(script_.interactions.end(), list.begin(), list.end());
      script_.interactionStart.push_back(static_cast<uint32_t>(script_.interactions.size()));
      script_.moves.insert(script_.moves.end(), movesPerEntity_[e].begin(),
                           movesPerEntity_[e].end());
      script_.moveStart.push_back(static_cast<uint32_t>(script_.moves.size()));
    }
  }

  const Session& session_;
  const Profile& profile_;
  InteractionScript script_;
  std::unordered_map<std::string, int> kindIndex_;
  std::vector<int32_t> durationTicks_;  // by kind - 1
  std::unordered_map<std::string, int> passageIndex_;
  std::unordered_map<std::string, int> unnamedSeen_;
  std::unordered_map<uint64_t, OpenInteraction> open_;
  std::vector<std::vector<Interaction>> perEntity_;
  std::vector<std::vector<LocationChange>> movesPerEntity_;
  std::vector<bool> mortal_;  // by entity: it had hit points at its start, so it can die
  std::vector<char> member_;  // by entity: it takes part in proximity now
};

}  // namespace

uint64_t scriptKey(uint64_t logHash, const Profile& profile) {
  ContentHash hash;
  hash.add("gamecomic interaction script").add(uint64_t{kInteractionScriptVersion});
  hash.add(logHash);
  hash.add("radius=" + formatNumber(profile.radius) + "\n");
  for (const auto& [kind, weight] : profile.kinds) {
    hash.add("kind=" + kind + " duration=" + formatNumber(weight.duration) + "\n");
  }
  return hash.value();
}

InteractionScript buildInteractionScript(const Session& session, const Profile& profile,
                                         uint64_t key) {
  return ScriptBuilder(session, profile, key).build();
}

}  // namespace gamecomic::scener
