#include "sim/dialogue.h"

#include <set>
#include <span>
#include <vector>

namespace gamecomic::sim {
namespace {

struct Lines {
  std::vector<const char*> said;
  std::vector<const char*> replies;
};

const Lines& linesFor(Situation situation) {
  static const Lines greeting{
      {"There you are, {name}!", "Good to see you, {name}.", "{name}! Stick with me.",
       "About time, {name}. This place is crawling."},
      {"Miss me?", "Right behind you.", "Let's clear this place out.", "Lead the way.",
       "Together, then.", "I was starting to worry."}};
  static const Lines warning{
      {"Watch out, {name}, {a kind}!", "{kind} ahead!", "Contact! There's {a kind}!",
       "Heads up, {name}, {kind} incoming!"},
      {"I see it!", "Cover me!", "On it!", "I've got your back.", "Where?", "Leave it to me!"}};
  static const Lines taunt{
      {"Got it!", "That's one less {kind}.", "Rest in pieces!", "Scratch one {kind}.", "Stay down!",
       "Next!", "Who's next?", "Down you go, {kind}!"},
      {"Nice shot!", "Good one.", "Keep it up!", "Show-off.", "Not bad!", "Save some for me!"}};
  static const Lines hurt{
      {"I need health, {name}!", "I'm hit bad!", "Cover me, I'm hurting!", "That one hurt!"},
      {"Hang on, I'm coming!", "Find a medikit!", "Fall back, I'll hold them.", "Stay with me!"}};
  static const Lines newWeapon{
      {"Found {a kind}!", "{a kind}! Now we're talking.", "Look what I found: {a kind}."},
      {"Save some for me.", "Put it to good use."}};
  static const Lines partnerDown{{"No! {name} is down!", "{name}! Hang in there!"}, {}};
  static const Lines fragged{
      {"Sorry, {name}!", "Too slow, {name}!", "Better luck next time, {name}."},
      {"Just wait till I respawn!", "Lucky shot.", "You'll pay for that!"}};
  static const Lines shielded{{"I'm shielded, {name}! Follow me!", "Nothing can touch me now!"},
                              {"Go, go, go!", "Make it count."}};
  static const Lines quiet{
      {"Quiet. Too quiet.", "Where is everybody?", "I don't like this, {name}.",
       "Do you hear that?", "Which way now, {name}?"},
      {"Keep your eyes open.", "Stay sharp.", "This way, I think.", "Just keep moving."}};
  switch (situation) {
    case Situation::kQuiet:
      return quiet;
    case Situation::kGreeting:
      return greeting;
    case Situation::kWarning:
      return warning;
    case Situation::kTaunt:
      return taunt;
    case Situation::kHurt:
      return hurt;
    case Situation::kNewWeapon:
      return newWeapon;
    case Situation::kPartnerDown:
      return partnerDown;
    case Situation::kFragged:
      return fragged;
    case Situation::kShielded:
      return shielded;
  }
  return greeting;
}

std::string withArticle(std::string_view kind) {
  const bool vowel =
      !kind.empty() && std::string_view("aeiou").find(kind[0]) != std::string_view::npos;
  return std::string(vowel ? "an " : "a ") + std::string(kind);
}

std::string fill(std::string text, std::string_view name, std::string_view kind) {
  const std::string articled = withArticle(kind);
  for (const auto& [key, value] : {std::pair<std::string_view, std::string_view>{"{name}", name},
                                   {"{a kind}", articled},
                                   {"{kind}", kind}}) {
    for (size_t at = text.find(key); at != std::string::npos;
         at = text.find(key, at + value.size())) {
      text.replace(at, key.size(), value);
    }
  }
  // A line that starts with a filled-in word starts with a capital.
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z')
    text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}

std::string pick(const std::vector<const char*>& lines, Rng& rng, std::string_view name,
                 std::string_view kind, const std::set<std::string>& said) {
  if (lines.empty()) return {};
  const size_t drawn =
      static_cast<size_t>(rng.uniformInt(0, static_cast<int64_t>(lines.size()) - 1));
  for (size_t step = 0; step < lines.size(); ++step) {
    std::string text = fill(lines[(drawn + step) % lines.size()], name, kind);
    if (!said.count(text)) return text;
  }
  return fill(lines[drawn], name, kind);
}

}  // namespace

std::string lineFor(Situation situation, Rng& rng, std::string_view name, std::string_view kind,
                    const std::set<std::string>& said) {
  return pick(linesFor(situation).said, rng, name, kind, said);
}

std::string replyFor(Situation situation, Rng& rng, std::string_view name, std::string_view kind,
                     const std::set<std::string>& said) {
  return pick(linesFor(situation).replies, rng, name, kind, said);
}

}  // namespace gamecomic::sim
