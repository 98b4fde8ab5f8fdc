// The ground truth of a simulated session: each player's key beats (kills, deaths, power-ups,
// conversations) as the simulator saw them, to measure the stories told from the log against.
// The file form is docs/formats/truth.md.
//
//   writeTruthFile(truthOf(result.truth, session.tickrate, playerIds), "truth.xml");
//   const Truth truth = readTruthFile("truth.xml");
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gamecomic {

inline constexpr int kTruthFormatVersion = 1;

// One key beat of a player's story.
struct KeyBeat {
  int tick = 0;
  std::string player;  // entity id
  std::string kind;    // one of keyBeatKinds()
  std::string with;    // entity id of the other party: the victim, the killer, the power-up, the
                       // one spoken to; empty when there is none (said to nobody in particular)
  std::string detail;  // what was killed or killed them, the power-up's kind, the words said

  bool operator==(const KeyBeat&) const = default;
};

// kill, death, powerup, conversation
const std::vector<std::string>& keyBeatKinds();

struct Truth {
  std::string source;  // where it was read from, for messages
  int tickrate = 35;
  std::map<std::string, std::vector<KeyBeat>> players;  // every player, by id; beats in tick order
};

// Every player named gets an entry, with or without beats (ids of the session's entities).
Truth truthOf(const std::vector<KeyBeat>& beats, int tickrate,
              const std::vector<std::string>& players);

std::string formatTruth(const Truth& truth);
void writeTruthFile(const Truth& truth, const std::filesystem::path& path);

// Strict: unknown elements, attributes and kinds, ticks out of order, a beat outside its
// player, are InputErrors at their line.
Truth parseTruth(const std::string& text, const std::string& name);
Truth readTruthFile(const std::filesystem::path& path);

}  // namespace gamecomic
