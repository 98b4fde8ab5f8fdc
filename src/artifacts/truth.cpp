#include "artifacts/truth.h"

#include <tinyxml2.h>

#include "core/atomic_file.h"
#include "core/text.h"
#include "core/xml_fields.h"

namespace gamecomic {

namespace {

constexpr const char* kFormatName = "gamecomic-truth";

}  // namespace

const std::vector<std::string>& keyBeatKinds() {
  static const std::vector<std::string> kinds{"kill", "death", "powerup", "conversation"};
  return kinds;
}

Truth truthOf(const std::vector<KeyBeat>& beats, int tickrate,
              const std::vector<std::string>& players) {
  Truth truth;
  truth.tickrate = tickrate;
  for (const std::string& player : players) truth.players[player];
  for (const KeyBeat& beat : beats) truth.players[beat.player].push_back(beat);
  return truth;
}

std::string formatTruth(const Truth& truth) {
  tinyxml2::XMLPrinter printer;
  printer.PushHeader(false, true);
  printer.OpenElement("truth");
  printer.PushAttribute("format", kFormatName);
  printer.PushAttribute("version", kTruthFormatVersion);
  printer.PushAttribute("tickrate", truth.tickrate);
  for (const auto& [player, beats] : truth.players) {
    printer.OpenElement("player");
    printer.PushAttribute("id", player.c_str());
    for (const KeyBeat& beat : beats) {
      printer.OpenElement("beat");
      printer.PushAttribute("tick", beat.tick);
      printer.PushAttribute("kind", beat.kind.c_str());
      if (!beat.with.empty()) printer.PushAttribute("with", beat.with.c_str());
      printer.PushAttribute("detail", beat.detail.c_str());
      printer.CloseElement();
    }
    printer.CloseElement();
  }
  printer.CloseElement();
  return printer.CStr();
}

void writeTruthFile(const Truth& truth, const std::filesystem::path& path) {
  writeFileAtomically(path, formatTruth(truth));
}

Truth parseTruth(const std::string& text, const std::string& name) {
  tinyxml2::XMLDocument document(true, tinyxml2::PRESERVE_WHITESPACE);
  const tinyxml2::XMLElement& root = parseXmlDocument(document, text, name, XmlText::kRefused);
  XmlFields fields(root, name);
  if (std::string(root.Name()) != "truth")
    fields.fail("the root element is <" + std::string(root.Name()) + ">, not <truth>");
  if (fields.required("format") != kFormatName)
    fields.fail("format is not \"" + std::string(kFormatName) + "\"");
  if (fields.requiredInteger("version", 1, 1000) != kTruthFormatVersion) {
    fields.fail("version " + std::to_string(kTruthFormatVersion) +
                " is the only one this program reads");
  }
  Truth truth;
  truth.source = name;
  truth.tickrate = static_cast<int>(fields.requiredInteger("tickrate", 1, 1000));
  fields.finish();
  rejectUnknownChildren(root, name, {"player"});
  for (const tinyxml2::XMLElement* player = root.FirstChildElement(); player;
       player = player->NextSiblingElement()) {
    XmlFields playerFields(*player, name);
    const std::string id = playerFields.required("id");
    playerFields.finish();
    if (truth.players.count(id)) playerFields.fail("a second <player id=\"" + id + "\">");
    std::vector<KeyBeat>& beats = truth.players[id];
    rejectUnknownChildren(*player, name, {"beat"});
    for (const tinyxml2::XMLElement* element = player->FirstChildElement(); element;
         element = element->NextSiblingElement()) {
      XmlFields beatFields(*element, name);
      KeyBeat beat;
      beat.player = id;
      beat.tick = static_cast<int>(beatFields.requiredInteger("tick", 0, 1'000'000'000));
      const int kind = beatFields.choice("kind", keyBeatKinds(), -1);
      if (kind < 0) beatFields.fail("a <beat> needs a kind (" + join(keyBeatKinds(), ", ") + ")");
      beat.kind = keyBeatKinds()[static_cast<size_t>(kind)];
      beat.with = beatFields.text("with");
      beat.detail = beatFields.text("detail");
      beatFields.finish();
      if (!beats.empty() && beat.tick < beats.back().tick) {
        beatFields.fail("tick " + std::to_string(beat.tick) + " comes after tick " +
                        std::to_string(beats.back().tick));
      }
      beats.push_back(std::move(beat));
    }
  }
  return truth;
}

Truth readTruthFile(const std::filesystem::path& path) {
  return parseTruth(readWholeFile(path), path.string());
}

}  // namespace gamecomic
