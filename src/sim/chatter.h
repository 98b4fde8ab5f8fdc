// Chatter: what the players say and when: warnings, greetings when they meet, taunts, the
// scenario's scripted lines, and replies a little later (dialogue.cpp holds the words).
#pragma once

#include <string>

#include "sim/dialogue.h"

namespace gamecomic::sim {

struct Game;

inline constexpr int kReplyDelay = 55;  // tics from a line to its reply, at least
inline constexpr double kMeetDistance = 320;

struct PendingLine {
  int tick = 0;
  int speaker = -1;  // actor
  int to = -1;       // actor, -1: said to nobody in particular
  std::string text;
  Situation situation = Situation::kGreeting;
  std::string kind;
  bool reply = false;  // a reply, or a scripted line: none follows it
};

// The scenario's lines said at a time.
void scheduleTimedLines(Game& game);
// Queues a line; one without a speaker is dropped.
void schedule(Game& game, PendingLine line);
// The speaker says a line for the situation next tic, unless it spoke a moment ago.
void talk(Game& game, int speaker, int to, Situation situation, const std::string& kind);
// Says the lines due now; a line to a player gets a reply after kReplyDelay and a bit.
void sayLines(Game& game);
// Players who come close: scripted lines when they first meet, greetings, and small talk
// in a quiet stretch.
void meetings(Game& game);
// A player saw someone for the first time in a while: a warning or a greeting.
void noticed(Game& game, int playerIndex, int otherIndex);

}  // namespace gamecomic::sim
