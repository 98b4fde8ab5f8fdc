#include "scener/scened_io.h"

#include <tinyxml2.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text.h"
#include "core/xml_fields.h"

namespace gamecomic::scener {
namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLPrinter;

constexpr const char* kFormatName = "gamecomic-scened";
constexpr int kValuesPerLine = 35;

// ---- writing ----

class Writer {
 public:
  explicit Writer(XMLPrinter& printer) : printer_(printer) {}
  void open(const char* name) { printer_.OpenElement(name); }
  void close() { printer_.CloseElement(); }
  void text(const char* name, const std::string& value) {
    printer_.PushAttribute(name, value.c_str());
  }
  void number(const char* name, double value) { text(name, formatNumber(value)); }
  void integer(const char* name, long long value) { text(name, std::to_string(value)); }

  void contributions(const char* element, const char* key, const std::vector<Contribution>& list) {
    for (const Contribution& contribution : list) {
      open(element);
      text(key, contribution.name);
      number("weight", contribution.weight);
      close();
    }
  }
  void series(const char* name, const std::vector<double>& values) {
    open("series");
    text("name", name);
    std::string body = "\n";
    for (size_t i = 0; i < values.size(); ++i) {
      body += formatNumber(values[i]);
      body += (i + 1) % kValuesPerLine == 0 || i + 1 == values.size() ? '\n' : ' ';
    }
    printer_.PushText(body.c_str());
    close();
  }

 private:
  XMLPrinter& printer_;
};

// ---- reading ----

// One element's attributes, as XmlFields reads them, with the scened log's convention that an
// attribute is required unless said otherwise.
class Attributes : public XmlFields {
 public:
  using XmlFields::XmlFields;
  std::string text(const char* name) { return required(name); }
  std::string optionalText(const char* name) { return XmlFields::text(name, ""); }
  double number(const char* name) { return requiredNumber(name); }
  int integer(const char* name, long long min, long long max) {
    return static_cast<int>(requiredInteger(name, min, max));
  }
  bool flag(const char* name) { return XmlFields::flag(name, false); }
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  ScenedStory read(const XMLElement& root) {
    ScenedStory story;
    story.source = file_;
    Attributes attributes(root, file_);
    if (std::string(root.Name()) != "scened")
      attributes.fail(std::string("expected <scened>, not <") + root.Name() + ">");
    if (attributes.text("format") != kFormatName)
      attributes.fail(std::string("this is not a scened log (format is not '") + kFormatName +
                      "')");
    const int version = attributes.integer("version", 1, 1'000'000);
    if (version != kScenedFormatVersion) {
      attributes.fail("scened log version " + std::to_string(version) +
                      " is not supported; this program reads version " +
                      std::to_string(kScenedFormatVersion));
    }
    story.pov = attributes.text("pov");
    story.tickrate = attributes.integer("tickrate", 1, 10'000);
    story.lastTick = attributes.integer("last-tick", 0, 100'000'000);
    attributes.finish();

    std::set<std::string> seen;
    std::set<std::string> series;
    int levels = 0;
    for (const XMLElement* child = root.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string name = child->Name();
      Attributes element(*child, file_);
      const bool repeatable = name == "level" || name == "series" || name == "scene";
      if (!repeatable && !seen.insert(name).second)
        element.fail("a second <" + name + "> in <scened>");
      if (name == "log") {
        story.logPath = element.text("path");
        story.logHash = element.text("hash");
        element.finish();
      } else if (name == "parameters") {
        story.sceneSigma = positive(element, "scene-sigma");
        story.eventSigma = positive(element, "event-sigma");
        story.eventFloor = element.number("event-floor");
        if (story.eventFloor < 0) element.fail("attribute 'event-floor' must be at least 0");
        story.granularity = element.number("granularity");
        element.finish();
      } else if (name == "level") {
        const int n = element.integer("n", 1, kLevelsOfDetail);
        if (n != levels + 1)
          element.fail("expected <level n=\"" + std::to_string(levels + 1) + "\">");
        story.thresholds[n - 1] = element.number("threshold");
        if (n > 1 && story.thresholds[n - 1] > story.thresholds[n - 2]) {
          element.fail("the threshold of level " + std::to_string(n) + " is above that of level " +
                       std::to_string(n - 1));
        }
        levels = n;
        element.finish();
      } else if (name == "series") {
        const std::string which = element.text("name");
        element.finish();
        std::vector<double>* target = which == "l"          ? &story.interactionLevel
                                      : which == "h"        ? &story.sceneSignal
                                      : which == "l-smooth" ? &story.smoothedLevel
                                                            : nullptr;
        if (!target)
          element.fail("unknown series '" + which + "'" +
                       didYouMean(which, {"l", "h", "l-smooth"}));
        if (!series.insert(which).second) element.fail("a second series '" + which + "'");
        *target = numbers(*child, element);
        if (target->size() != static_cast<size_t>(story.lastTick) + 1) {
          element.fail("series '" + which + "' has " + std::to_string(target->size()) +
                       " values, not one per tick (" + std::to_string(story.lastTick + 1) + ")");
        }
      } else if (name == "cuts") {
        element.finish();
        for (const double cut : numbers(*child, element)) {
          if (cut != static_cast<int>(cut) || cut < 1 || cut > story.lastTick ||
              (!story.cuts.empty() && cut <= story.cuts.back())) {
            element.fail("cuts must be increasing ticks from 1 to " +
                         std::to_string(story.lastTick) + ", not " + formatNumber(cut));
          }
          story.cuts.push_back(static_cast<int>(cut));
        }
      } else if (name == "ihood") {
        element.finish();
        readInteractions(*child, story);
      } else if (name == "scene") {
        if (!seen.count("cuts") || !seen.count("ihood"))
          element.fail("<scene> before <cuts> and <ihood>");
        story.scenes.push_back(readScene(*child, element, story));
      } else {
        element.fail(
            "unknown element <" + name + "> in <scened>" +
            didYouMean(name, {"log", "parameters", "level", "series", "cuts", "ihood", "scene"}));
      }
    }
    const FileLoc whole{file_, root.GetLineNum()};
    for (const char* required : {"log", "parameters", "cuts", "ihood"}) {
      if (!seen.count(required))
        throw InputError(whole, std::string("missing <") + required + "> in <scened>");
    }
    if (levels != kLevelsOfDetail)
      throw InputError(whole, "expected 4 <level> elements in <scened>");
    for (const char* required : {"l", "h", "l-smooth"}) {
      if (!series.count(required))
        throw InputError(whole, std::string("missing series '") + required + "'");
    }
    return story;
  }

 private:
  static double positive(Attributes& element, const char* name) {
    const double value = element.number(name);
    if (value <= 0) element.fail(std::string("attribute '") + name + "' must be above 0");
    return value;
  }

  std::vector<double> numbers(const XMLElement& element, Attributes& attributes) const {
    if (element.FirstChildElement())
      attributes.fail(std::string("<") + element.Name() + "> holds only numbers");
    std::vector<double> out;
    const char* text = element.GetText();
    std::istringstream words(text ? text : "");
    std::string word;
    while (words >> word) {
      const auto value = parseFiniteNumber(word);
      if (!value)
        attributes.fail(std::string("<") + element.Name() + "> holds '" + word + "', not a number");
      out.push_back(*value);
    }
    return out;
  }

  void noChildren(const XMLElement& element, Attributes& attributes) const {
    if (element.FirstChildElement() || element.GetText()) {
      attributes.fail(std::string("<") + element.Name() + "> has no content");
    }
  }

  void readInteractions(const XMLElement& ihood, ScenedStory& story) {
    for (const XMLElement* child = ihood.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      Attributes element(*child, file_);
      if (std::string(child->Name()) != "interaction") {
        element.fail(std::string("unknown element <") + child->Name() + "> in <ihood>");
      }
      PovInteraction interaction;
      interaction.kind = element.text("kind");
      interaction.other = element.optionalText("with");
      interaction.target = element.flag("target");
      interaction.start = element.integer("start", 0, story.lastTick);
      interaction.end = element.integer("end", interaction.start, story.lastTick);
      interaction.weight = element.number("weight");
      if (interaction.weight <= 0)
        element.fail("attribute 'weight' of <interaction> must be above 0");
      if (!story.interactions.empty() && interaction.start < story.interactions.back().start) {
        element.fail("<interaction> elements must be in order of start");
      }
      element.finish();
      noChildren(*child, element);
      story.interactions.push_back(std::move(interaction));
    }
  }

  void readContribution(const XMLElement& child, Attributes& element, const char* key,
                        std::vector<Contribution>& out) {
    Contribution contribution;
    contribution.name = element.text(key);
    contribution.weight = element.number("weight");
    element.finish();
    noChildren(child, element);
    out.push_back(std::move(contribution));
  }

  Scene readScene(const XMLElement& node, Attributes& attributes, const ScenedStory& story) {
    Scene scene;
    scene.number = attributes.integer("n", 1, static_cast<long long>(story.cuts.size()) + 1);
    const int first = scene.number == 1 ? 0 : story.cuts[scene.number - 2];
    const int last = scene.number == static_cast<int>(story.cuts.size()) + 1
                         ? story.lastTick
                         : story.cuts[scene.number - 1] - 1;
    scene.start = attributes.integer("start", 0, story.lastTick);
    scene.end = attributes.integer("end", scene.start, story.lastTick);
    if (scene.start != first || scene.end != last) {
      attributes.fail("scene " + std::to_string(scene.number) + " must run from tick " +
                      std::to_string(first) + " to " + std::to_string(last) + " as the cuts say");
    }
    if (!story.scenes.empty() && scene.number <= story.scenes.back().number) {
      attributes.fail("scenes must be in order");
    }
    scene.level = attributes.integer("level", 1, kLevelsOfDetail);
    attributes.finish();
    bool syncSeen = false;
    for (const XMLElement* child = node.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string name = child->Name();
      Attributes element(*child, file_);
      if (name == "zone") {
        scene.zones.push_back(element.text("id"));
        element.finish();
        noChildren(*child, element);
      } else if (name == "participant") {
        readContribution(*child, element, "e", scene.participants);
      } else if (name == "sync") {
        if (syncSeen) element.fail("a second <sync> in <scene>");
        syncSeen = true;
        element.finish();
        readSync(*child, scene);
      } else if (name == "event") {
        scene.events.push_back(readEvent(*child, element, scene));
      } else {
        element.fail("unknown element <" + name + "> in <scene>" +
                     didYouMean(name, {"zone", "participant", "sync", "event"}));
      }
    }
    if (!syncSeen) attributes.fail("missing <sync> in <scene>");
    if (scene.events.empty())
      attributes.fail("a scene with no <event> has no place in a scened log");
    return scene;
  }

  void readSync(const XMLElement& node, Scene& scene) {
    for (const XMLElement* child = node.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      Attributes element(*child, file_);
      if (std::string(child->Name()) != "state")
        element.fail(std::string("unknown element <") + child->Name() + "> in <sync>");
      SyncState state;
      state.entity = element.text("e");
      state.x = element.number("x");
      state.y = element.number("y");
      state.z = element.number("z");
      state.angle = element.number("angle");
      state.health = element.integer("health", -1'000'000, 1'000'000);
      state.armor = element.integer("armor", -1'000'000, 1'000'000);
      state.weapon = element.optionalText("weapon");
      state.zone = element.optionalText("zone");
      state.shielded = element.flag("shielded");
      element.finish();
      noChildren(*child, element);
      scene.sync.push_back(std::move(state));
    }
  }

  InterestingEvent readEvent(const XMLElement& node, Attributes& attributes, const Scene& scene) {
    InterestingEvent event;
    event.start = attributes.integer("start", scene.start, scene.end);
    event.peak = attributes.integer("peak", event.start, scene.end);
    event.end = attributes.integer("end", event.peak, scene.end);
    if (!scene.events.empty() && event.start <= scene.events.back().end)
      attributes.fail("events must be in order and apart");
    event.level = attributes.integer("level", 1, kLevelsOfDetail);
    event.peakLevel = attributes.number("peak-level");
    attributes.finish();
    for (const XMLElement* child = node.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string name = child->Name();
      Attributes element(*child, file_);
      if (name == "participant") {
        readContribution(*child, element, "e", event.participants);
      } else if (name == "kind") {
        readContribution(*child, element, "name", event.kinds);
      } else {
        element.fail("unknown element <" + name + "> in <event>" +
                     didYouMean(name, {"participant", "kind"}));
      }
    }
    return event;
  }

  std::string file_;
};

}  // namespace

std::string formatScened(const ScenedStory& story) {
  XMLPrinter printer;
  printer.PushHeader(false, true);
  Writer out(printer);
  out.open("scened");
  out.text("format", kFormatName);
  out.integer("version", kScenedFormatVersion);
  out.text("pov", story.pov);
  out.integer("tickrate", story.tickrate);
  out.integer("last-tick", story.lastTick);

  out.open("log");
  out.text("path", story.logPath);
  out.text("hash", story.logHash);
  out.close();
  out.open("parameters");
  out.number("scene-sigma", story.sceneSigma);
  out.number("event-sigma", story.eventSigma);
  out.number("event-floor", story.eventFloor);
  out.number("granularity", story.granularity);
  out.close();
  for (int level = 1; level <= kLevelsOfDetail; ++level) {
    out.open("level");
    out.integer("n", level);
    out.number("threshold", story.thresholds[level - 1]);
    out.close();
  }
  out.series("l", story.interactionLevel);
  out.series("h", story.sceneSignal);
  out.series("l-smooth", story.smoothedLevel);
  out.open("cuts");
  std::string cuts;
  for (const int cut : story.cuts) cuts += (cuts.empty() ? "" : " ") + std::to_string(cut);
  printer.PushText(cuts.c_str());
  out.close();

  out.open("ihood");
  for (const PovInteraction& interaction : story.interactions) {
    out.open("interaction");
    out.text("kind", interaction.kind);
    if (!interaction.other.empty()) out.text("with", interaction.other);
    if (interaction.target) out.integer("target", 1);
    out.integer("start", interaction.start);
    out.integer("end", interaction.end);
    out.number("weight", interaction.weight);
    out.close();
  }
  out.close();

  for (const Scene& scene : story.scenes) {
    out.open("scene");
    out.integer("n", scene.number);
    out.integer("start", scene.start);
    out.integer("end", scene.end);
    out.integer("level", scene.level);
    for (const std::string& zone : scene.zones) {
      out.open("zone");
      out.text("id", zone);
      out.close();
    }
    out.contributions("participant", "e", scene.participants);
    out.open("sync");
    for (const SyncState& state : scene.sync) {
      out.open("state");
      out.text("e", state.entity);
      out.number("x", state.x);
      out.number("y", state.y);
      out.number("z", state.z);
      out.number("angle", state.angle);
      out.integer("health", state.health);
      out.integer("armor", state.armor);
      if (!state.weapon.empty()) out.text("weapon", state.weapon);
      if (!state.zone.empty()) out.text("zone", state.zone);
      if (state.shielded) out.integer("shielded", 1);
      out.close();
    }
    out.close();
    for (const InterestingEvent& event : scene.events) {
      out.open("event");
      out.integer("start", event.start);
      out.integer("peak", event.peak);
      out.integer("end", event.end);
      out.integer("level", event.level);
      out.number("peak-level", event.peakLevel);
      out.contributions("participant", "e", event.participants);
      out.contributions("kind", "name", event.kinds);
      out.close();
    }
    out.close();
  }
  out.close();
  return printer.CStr();
}

void writeScenedFile(const ScenedStory& story, const std::filesystem::path& path) {
  writeFileAtomically(path, formatScened(story));
}

ScenedStory readScened(const std::filesystem::path& path) {
  return parseScened(readWholeFile(path), path.string());
}

ScenedStory parseScened(const std::string& text, const std::string& name) {
  tinyxml2::XMLDocument document(true, tinyxml2::PRESERVE_WHITESPACE);
  return Reader(name).read(parseXmlDocument(document, text, name));
}

}  // namespace gamecomic::scener
