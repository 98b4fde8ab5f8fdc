// Chatter: lines scheduled, said, replied to, and the meetings that start them.
#include "sim/chatter.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "sim/game.h"
#include "sim/perception.h"

namespace gamecomic::sim {
namespace {

constexpr int kTalkCooldown = 6 * kTicsPerSecond;

}  // namespace

void scheduleTimedLines(Game& game) {
  for (const ScriptedLine& line : game.scenario.lines) {
    if (line.atSeconds) {
      schedule(game, {static_cast<int>(std::lround(*line.atSeconds * kTicsPerSecond)),
                      game.actorOf(line.speaker), game.actorOf(line.to), line.text,
                      Situation::kGreeting, "", true});
    }
  }
}

void schedule(Game& game, PendingLine line) {
  if (line.speaker < 0) return;
  game.said.insert(line.text);
  game.lines.push_back(std::move(line));
}

void talk(Game& game, int speaker, int to, Situation situation, const std::string& kind) {
  PlayerState& player = game.actors[speaker].player;
  if (game.tick < player.talkAfter) return;
  player.talkAfter = game.tick + kTalkCooldown;
  const std::string name = to >= 0 ? game.actors[to].name : "";
  schedule(game, {game.tick + 1, speaker, to, lineFor(situation, game.rng, name, kind, game.said),
                  situation, kind, false});
}

void sayLines(Game& game) {
  auto& lines = game.lines;
  for (size_t i = 0; i < lines.size();) {
    if (lines[i].tick > game.tick) {
      ++i;
      continue;
    }
    const PendingLine line = lines[i];
    lines.erase(lines.begin() + static_cast<long>(i));
    Actor& speaker = game.actors[line.speaker];
    if (!speaker.alive || line.text.empty()) continue;
    const int b = line.to >= 0 ? game.actors[line.to].entity : -1;
    game.logger.event("say", speaker.entity, b).text = line.text;
    game.beat(line.speaker, "conversation", b, line.text);
    speaker.player.talkAfter = std::max(speaker.player.talkAfter, game.tick + kReplyDelay);
    if (!line.reply && line.to >= 0 && game.actors[line.to].role == Role::kPlayer) {
      const std::string reply =
          replyFor(line.situation, game.rng, speaker.name, line.kind, game.said);
      if (!reply.empty()) {
        schedule(game, {game.tick + kReplyDelay + static_cast<int>(game.rng.uniformInt(0, 20)),
                        line.to, line.speaker, reply, line.situation, line.kind, true});
        game.actors[line.to].player.talkAfter = game.tick + kTalkCooldown;
      }
    }
  }
}

void meetings(Game& game) {
  auto& actors = game.actors;
  const int tick = game.tick;
  for (size_t i = 0; i < actors.size(); ++i) {
    Actor& a = actors[i];
    if (a.role != Role::kPlayer || !a.alive) continue;
    for (size_t j = i + 1; j < actors.size(); ++j) {
      Actor& b = actors[j];
      if (b.role != Role::kPlayer || !b.alive) continue;
      const bool near =
          glm::distance(a.pos, b.pos) < kMeetDistance && game.spatial.lineOfSight(eye(a), eye(b));
      if (!near) continue;
      const bool firstTime = !a.player.met.count(static_cast<int>(j));
      const bool reunion =
          tick - std::max(a.player.lastMeetTick, b.player.lastMeetTick) > 25 * kTicsPerSecond;
      if (firstTime || reunion) {
        for (const ScriptedLine& line : game.scenario.lines) {
          if (line.atSeconds) continue;
          const int speaker = game.actorOf(line.speaker), to = game.actorOf(line.to);
          if ((speaker == static_cast<int>(i) && to == static_cast<int>(j)) ||
              (speaker == static_cast<int>(j) && to == static_cast<int>(i))) {
            if (firstTime)
              schedule(game, {tick + 1, speaker, to, line.text, Situation::kGreeting, "", true});
          }
        }
        if (game.scenario.mode == Mode::kCoop && (reunion || firstTime)) {
          talk(game, static_cast<int>(i), static_cast<int>(j), Situation::kGreeting, "");
        }
      } else if (game.scenario.mode == Mode::kCoop && a.seeing.empty() && b.seeing.empty() &&
                 tick - std::max(a.player.lastFiredTick, b.player.lastFiredTick) >
                     20 * kTicsPerSecond &&
                 game.rng.chance(0.002)) {
        // A quiet stretch together: they talk about it.
        talk(game, static_cast<int>(i), static_cast<int>(j), Situation::kQuiet, "");
      }
      a.player.met.insert(static_cast<int>(j));
      b.player.met.insert(static_cast<int>(i));
      a.player.lastMeetTick = b.player.lastMeetTick = tick;
    }
  }
}

void noticed(Game& game, int playerIndex, int otherIndex) {
  Actor& player = game.actors[playerIndex];
  const Actor& other = game.actors[otherIndex];
  const int partner = game.partnerOf(playerIndex);
  if (other.role == Role::kMonster) {
    if (partner < 0 || player.player.warnedOf.count(other.monster.kindName)) return;
    player.player.warnedOf.insert(other.monster.kindName);
    talk(game, playerIndex, partner, Situation::kWarning, other.monster.kindName);
  }
}

}  // namespace gamecomic::sim
