#include "sim/scenario.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/strict_toml.h"
#include "core/text.h"
#include "log/player_colors.h"
#include "sim/arsenal.h"

namespace gamecomic::sim {
namespace {

// The colours of players whose id names none, in turn.
const std::vector<std::string> kDefaultColors = {"green", "blue", "brown", "red"};

std::string colorFor(const std::string& id, size_t index) {
  if (playerColorNamed(id)) return id;
  return kDefaultColors[index % kDefaultColors.size()];
}

std::string nameFor(const std::string& id) {
  std::string name = id;
  if (!name.empty()) name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  return name;
}

Personality personalityFrom(const std::string& word) {
  if (word == "cautious") return Personality::kCautious;
  if (word == "reckless") return Personality::kReckless;
  return Personality::kSteady;
}

}  // namespace

const char* modeName(Mode mode) { return mode == Mode::kCoop ? "coop" : "deathmatch"; }

std::vector<PlayerSpec> defaultPlayers(const std::vector<std::string>& ids) {
  std::vector<PlayerSpec> players;
  for (size_t i = 0; i < ids.size(); ++i) {
    PlayerSpec player;
    player.id = ids[i];
    player.name = nameFor(ids[i]);
    player.color = colorFor(ids[i], i);
    player.skill = i % 2 == 0 ? 0.65 : 0.55;
    player.personality = i % 2 == 0 ? Personality::kReckless : Personality::kCautious;
    players.push_back(player);
  }
  return players;
}

namespace {

Scenario scenarioFrom(const TomlDocument& document, const std::string& name) {
  StrictTable root = document.root();
  Scenario scenario;
  scenario.source = name;
  scenario.wad = root.string("wad", scenario.wad.string());
  scenario.map = root.string("map", scenario.map);
  scenario.wadLoc = root.loc(root.has("wad") ? "wad" : "");
  scenario.mapLoc = root.loc(root.has("map") ? "map" : "");
  scenario.mode = root.choice("mode", "coop", {"coop", "deathmatch"}) == "coop" ? Mode::kCoop
                                                                                : Mode::kDeathmatch;
  scenario.skill = static_cast<int>(root.integer("skill", scenario.skill, {1, 5}));
  scenario.monsters = root.boolean("monsters", scenario.monsters);
  scenario.seconds = root.number("seconds", scenario.seconds, {1, 3600});
  scenario.seed = static_cast<uint64_t>(root.integer("seed", 1, {0, 9.2e18}));
  scenario.date = root.string("date", "");
  if (!scenario.date.empty() && !isIsoDate(scenario.date))
    root.fail("date", "'" + scenario.date + "' is not YYYY-MM-DD or YYYY-MM-DDThh:mm:ss");

  std::set<std::string> ids;
  auto players = root.tableArray("player");
  for (size_t i = 0; i < players.size(); ++i) {
    StrictTable& table = players[i];
    PlayerSpec player;
    player.id = table.string("id", "");
    if (player.id.empty()) table.fail("id", "every [[player]] needs an id");
    if (!ids.insert(player.id).second)
      table.fail("id", "a second player with id '" + player.id + "'");
    player.name = table.string("name", nameFor(player.id));
    player.color = table.choice("color", colorFor(player.id, i), playerColorNames());
    player.skill = table.number("skill", player.skill, {0, 1});
    player.personality =
        personalityFrom(table.choice("personality", "steady", {"cautious", "steady", "reckless"}));
    table.finish();
    scenario.players.push_back(player);
  }
  if (scenario.players.empty()) scenario.players = defaultPlayers({"green", "blue"});
  if (scenario.players.size() > 4)
    root.fail("player", "at most 4 players, as Doom has 4 player starts");
  for (const auto& player : scenario.players) ids.insert(player.id);

  for (StrictTable& table : root.tableArray("line")) {
    ScriptedLine line;
    line.speaker = table.string("speaker", "");
    if (!ids.count(line.speaker))
      table.fail("speaker", "'" + line.speaker + "' is not one of the players");
    line.to = table.string("to", "");
    if (!line.to.empty() && !ids.count(line.to))
      table.fail("to", "'" + line.to + "' is not one of the players");
    line.text = table.string("text", "");
    if (line.text.empty()) table.fail("text", "a line needs some text");
    if (table.has("at")) line.atSeconds = table.number("at", 0, {0, scenario.seconds});
    const std::string when =
        table.choice("when", line.atSeconds ? "time" : "meet", {"time", "meet"});
    if (when == "time" && !line.atSeconds)
      table.fail("when", "a line said at a time needs 'at' (seconds)");
    if (when == "meet") {
      if (line.to.empty()) table.fail("when", "a line said on meeting needs 'to'");
      line.atSeconds.reset();
    }
    table.finish();
    scenario.lines.push_back(line);
  }
  for (StrictTable& table : root.tableArray("item")) {
    PlacedItem item;
    if (!table.has("kind"))
      table.fail("kind", "an [[item]] needs a kind, one of " + join(pickupKinds(), ", "));
    item.kind = table.choice("kind", "", pickupKinds());
    if (!table.has("x") || !table.has("y")) table.fail("", "an [[item]] needs x and y (map units)");
    item.x = table.number("x", 0, {-32768, 32767});
    item.y = table.number("y", 0, {-32768, 32767});
    item.loc = table.loc("kind");
    table.finish();
    scenario.items.push_back(item);
  }
  root.finish();
  return scenario;
}

}  // namespace

Scenario readScenario(const std::filesystem::path& path) {
  return scenarioFrom(TomlDocument::load(path), path.string());
}

Scenario parseScenario(const std::string& text, const std::string& name) {
  return scenarioFrom(TomlDocument::parse(text, name), name);
}

}  // namespace gamecomic::sim
