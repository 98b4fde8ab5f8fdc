// Chatter: lines said when due, replies after the delay, quiet after speaking, scripted
// lines and meetings.
#include "sim/chatter.h"

#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "sim/dialogue.h"
#include "sim/small_world.h"

namespace gamecomic::sim {
namespace {

using testing::addMonster;
using testing::addPlayer;
using testing::eventsOfKind;
using testing::smallWorld;
using testing::twoPlayers;

TEST_CASE("a line said to a player is answered after the reply delay") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int blue = addPlayer(game, 1, {300, 470});
  game.tick = 100;
  talk(game, green, blue, Situation::kGreeting, "");
  REQUIRE(game.lines.size() == 1);
  CHECK(game.lines[0].tick == 101);
  CHECK_FALSE(game.lines[0].reply);
  game.tick = 101;
  sayLines(game);
  REQUIRE(game.lines.size() == 1);
  const PendingLine& reply = game.lines[0];
  CHECK(reply.reply);
  CHECK(reply.speaker == blue);
  CHECK(reply.to == green);
  CHECK(reply.tick >= 101 + kReplyDelay);
  CHECK(reply.tick <= 101 + kReplyDelay + 20);
  CHECK(game.actors[green].player.talkAfter >= 101 + kReplyDelay);
  REQUIRE(game.result.truth.size() == 1);
  CHECK(game.result.truth[0].kind == "conversation");
  CHECK(game.result.truth[0].with == "blue");
  // The reply is said when due, and gets no reply of its own.
  game.tick = reply.tick;
  sayLines(game);
  CHECK(game.lines.empty());
  game.logger.finish();
  CHECK(eventsOfKind(game.result.session, "say") == 2);
}

TEST_CASE("a bot does not say the same words twice while it has others for the moment") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int blue = addPlayer(game, 1, {300, 470});
  std::set<std::string> heard;
  for (int i = 0; i < 4; ++i) {  // the taunts after four kills: four lines, four answers
    game.tick = 1000 * (i + 1);
    game.actors[green].player.talkAfter = 0;
    talk(game, green, blue, Situation::kTaunt, "imp");
    REQUIRE(game.lines.size() == 1);
    CHECK(heard.insert(game.lines[0].text).second);
    game.tick += 1;
    sayLines(game);
    REQUIRE(game.lines.size() == 1);  // the answer
    CHECK(heard.insert(game.lines[0].text).second);
    game.tick = game.lines[0].tick;
    sayLines(game);
  }
  const Rng before = game.rng;
  Rng same = before;
  // The words chosen take one draw, whatever was said: the game plays the same.
  (void)lineFor(Situation::kTaunt, game.rng, "Blue", "imp", game.said);
  (void)lineFor(Situation::kTaunt, same, "Blue", "imp");
  CHECK(game.rng.uniformInt(0, 1000000) == same.uniformInt(0, 1000000));
}

TEST_CASE("a player who has just spoken says nothing more for a while") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int blue = addPlayer(game, 1, {300, 470});
  game.tick = 100;
  talk(game, green, blue, Situation::kGreeting, "");
  talk(game, green, blue, Situation::kHurt, "");
  CHECK(game.lines.size() == 1);
}

TEST_CASE("a line about a partner down gets no reply") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int blue = addPlayer(game, 1, {300, 470});
  game.tick = 100;
  talk(game, green, blue, Situation::kPartnerDown, "");
  game.tick = 101;
  sayLines(game);
  CHECK(game.lines.empty());
}

TEST_CASE("a scripted line is said at its time and is not answered") {
  Scenario scenario = twoPlayers();
  scenario.lines.push_back({"green", "blue", "Stay close.", 2.0});
  Game game(scenario, smallWorld());
  addPlayer(game, 0, {200, 470});
  addPlayer(game, 1, {300, 470});
  scheduleTimedLines(game);
  REQUIRE(game.lines.size() == 1);
  CHECK(game.lines[0].tick == 2 * kTicsPerSecond);
  game.tick = 2 * kTicsPerSecond - 1;
  sayLines(game);
  CHECK(game.lines.size() == 1);
  game.tick = 2 * kTicsPerSecond;
  game.logger.beginTick(game.tick);
  sayLines(game);
  CHECK(game.lines.empty());
  game.logger.finish();
  REQUIRE(game.result.session.ticks.size() == 1);
  CHECK(game.result.session.ticks[0].events.at(0).text == "Stay close.");
}

TEST_CASE("two team mates who meet for the first time greet each other") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int blue = addPlayer(game, 1, {300, 470});
  game.tick = 100;
  meetings(game);
  CHECK(game.actors[green].player.met.count(blue));
  CHECK(game.actors[blue].player.met.count(green));
  CHECK(game.actors[green].player.lastMeetTick == 100);
  REQUIRE(game.lines.size() == 1);
  CHECK(game.lines[0].situation == Situation::kGreeting);
  CHECK(game.lines[0].speaker == green);
}

TEST_CASE("team mates on either side of the pillar do not meet") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {400, 256});
  addPlayer(game, 1, {620, 256});
  game.tick = 100;
  meetings(game);
  CHECK(game.actors[green].player.met.empty());
  CHECK(game.lines.empty());
}

TEST_CASE("a player warns its partner of a kind of monster once") {
  const Scenario scenario = twoPlayers();
  Game game(scenario, smallWorld());
  const int green = addPlayer(game, 0, {200, 470});
  const int blue = addPlayer(game, 1, {300, 470});
  const int imp = addMonster(game, "imp", {700, 470});
  const int otherImp = addMonster(game, "imp", {700, 400});
  game.tick = 100;
  noticed(game, green, imp);
  REQUIRE(game.lines.size() == 1);
  CHECK(game.lines[0].situation == Situation::kWarning);
  CHECK(game.lines[0].to == blue);
  CHECK(game.lines[0].kind == "imp");
  game.tick = 1000;  // long after: it may speak again, but not of imps
  noticed(game, green, otherImp);
  CHECK(game.lines.size() == 1);
}

}  // namespace
}  // namespace gamecomic::sim
