// Perception in a small room with a pillar in its middle: sight, fields of view, see events
// and who hears a shot.
#include "sim/perception.h"

#include <catch2/catch.hpp>

#include "sim/small_world.h"

namespace gamecomic::sim {
namespace {

using testing::addMonster;
using testing::addPlayer;
using testing::eventsOfKind;
using testing::smallWorld;
using testing::twoPlayers;

TEST_CASE("the pillar blocks the line of sight across the middle of the room") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 256}, 0);
  const int blue = addPlayer(game, 1, {800, 256}, 180);
  CHECK_FALSE(canSee(game, game.actors[green], game.actors[blue], 360));
  game.actors[green].pos = {200, 470, 0};  // both beyond the pillar's end
  game.actors[blue].pos = {800, 470, 0};
  CHECK(canSee(game, game.actors[green], game.actors[blue], 360));
}

TEST_CASE("a player ahead is seen and one behind the looker's back is not") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470}, 0);
  const int blue = addPlayer(game, 1, {800, 470}, 0);
  const double view = fieldOfView(game, game.actors[green], game.actors[blue]);
  CHECK(view == 120);
  CHECK(canSee(game, game.actors[green], game.actors[blue], view));
  CHECK_FALSE(canSee(game, game.actors[blue], game.actors[green], view));
  CHECK(canSee(game, game.actors[blue], game.actors[green], 360));
}

TEST_CASE("a monster looks all round, and only players of a team are not enemies") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470}, 0);
  const int blue = addPlayer(game, 1, {200, 300}, 0);
  const int imp = addMonster(game, "imp", {800, 470}, 0);
  CHECK(fieldOfView(game, game.actors[imp], game.actors[green]) == 360);
  CHECK(enemies(game, game.actors[imp], game.actors[green]));
  CHECK_FALSE(enemies(game, game.actors[green], game.actors[blue]));
}

TEST_CASE("sight checks log a see event when sight begins and another when it ends") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470}, 0);
  const int blue = addPlayer(game, 1, {800, 470}, 0);
  game.logger.beginTick(5);
  updateSight(game);
  CHECK(game.actors[green].seeing == std::set<int>{blue});
  CHECK(game.actors[blue].seeing.empty());
  game.actors[blue].pos = {800, 256, 0};  // behind the pillar
  game.logger.beginTick(10);
  updateSight(game);
  CHECK(game.actors[green].seeing.empty());
  game.logger.finish();
  const Session& session = game.result.session;
  REQUIRE(session.ticks.size() == 2);
  REQUIRE(session.ticks[0].events.size() == 1);
  CHECK(session.ticks[0].events[0].kind == "see");
  CHECK(session.ticks[0].events[0].on == true);
  CHECK(session.ticks[1].events[0].kind == "see");
  CHECK(session.ticks[1].events[0].on == false);
}

TEST_CASE("an idle monster that sees a player wakes with that player as its target") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470}, 0);
  const int imp = addMonster(game, "imp", {700, 470}, 180);
  game.tick = 5;  // idle monsters look at every other check, this one now
  updateSight(game);
  CHECK(game.actors[imp].monster.awake);
  CHECK(game.actors[imp].monster.target == green);
  CHECK(game.actors[imp].cooldown >= 10);
  CHECK(game.actors[imp].cooldown <= 30);
}

TEST_CASE("a shot wakes the monsters of the shooter's zone but not an ambusher") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 100}, 0);
  const int imp = addMonster(game, "imp", {800, 256});  // out of sight, in the same room
  const int deaf = addMonster(game, "imp", {800, 100});
  game.actors[deaf].monster.ambush = true;
  noise(game, game.actors[green], green);
  CHECK(game.actors[imp].monster.awake);
  CHECK(game.actors[imp].monster.target == green);
  CHECK_FALSE(game.actors[deaf].monster.awake);
}

TEST_CASE("a shot is not heard by a monster more than 1000 units away") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {20, 20}, 0);
  const int imp = addMonster(game, "imp", {1000, 490});
  noise(game, game.actors[green], green);
  CHECK_FALSE(game.actors[imp].monster.awake);
}

TEST_CASE("in a deathmatch a player who hears a shot looks all round for a moment") {
  const Scenario scenario = twoPlayers(Mode::kDeathmatch);
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470}, 180);  // its back to Blue
  const int blue = addPlayer(game, 1, {800, 470}, 180);
  game.tick = 100;
  game.actors[green].player.route.replanAt = 400;
  CHECK(fieldOfView(game, game.actors[green], game.actors[blue]) == 120);
  noise(game, game.actors[blue], blue);
  CHECK(game.actors[green].player.heard == blue);
  CHECK(game.actors[green].player.route.replanAt == 105);
  CHECK(fieldOfView(game, game.actors[green], game.actors[blue]) == 360);
  game.tick = 100 + kTicsPerSecond;
  CHECK(fieldOfView(game, game.actors[green], game.actors[blue]) == 120);
  CHECK(eventsOfKind(game.result.session, "see") == 0);
}

}  // namespace
}  // namespace gamecomic::sim
