#include "director/directing_io.h"

#include <tinyxml2.h>

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text.h"
#include "core/xml_fields.h"

namespace gamecomic::director {
namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLPrinter;

constexpr const char* kFormatName = "gamecomic-directing";

const std::vector<std::string> kShots = {"close-up", "medium", "long", "wide", "first-person"};
const std::vector<std::string> kTransitions = {"moment", "action", "subject", "scene"};
const std::vector<std::string> kHints = {"B", "S", "F", "N"};
const std::vector<std::string> kBalloonKinds = {"speech", "shout", "whisper"};

// ---- writing ----

class Writer {
 public:
  explicit Writer(XMLPrinter& printer) : printer_(printer) {}
  void open(const char* name) { printer_.OpenElement(name); }
  void close() { printer_.CloseElement(); }
  void text(const char* name, const std::string& value) {
    printer_.PushAttribute(name, value.c_str());
  }
  void textIfAny(const char* name, const std::string& value) {
    if (!value.empty()) text(name, value);
  }
  void number(const char* name, double value) { text(name, formatNumber(value)); }
  void integer(const char* name, long long value) { text(name, std::to_string(value)); }
  void flagIfSet(const char* name, bool value) {
    if (value) text(name, "1");
  }

  void frame(const FrameDirective& frame) {
    open("frame");
    integer("tick", frame.tick);
    text("idiom", frame.idiom);
    textIfAny("main", frame.main);
    text("shot", shotName(frame.shot));
    text("transition", transitionName(frame.transition));
    text("hint", layoutHintName(frame.hint));
    flagIfSet("front", frame.frontView);
    flagIfSet("continued", frame.continued);
    flagIfSet("peak", frame.peak);
    textIfAny("caption", frame.caption);
    textIfAny("narration", frame.narration);
    textIfAny("sound", frame.soundEffect);
    text("description", frame.description);
    if (frame.point) {
      open("point");
      number("x", frame.point->x);
      number("y", frame.point->y);
      number("z", frame.point->z);
      close();
    }
    for (const std::string& id : frame.secondary) {
      open("secondary");
      text("id", id);
      close();
    }
    for (const BalloonDirective& balloon : frame.balloons) {
      open("balloon");
      text("speaker", balloon.speaker);
      textIfAny("addressee", balloon.addressee);
      text("kind", balloonKindName(balloon.kind));
      text("text", balloon.text);
      close();
    }
    if (frame.camera) {
      const CameraPose& camera = *frame.camera;
      open("camera");
      number("x", camera.x);
      number("y", camera.y);
      number("z", camera.z);
      number("yaw", camera.yaw);
      number("pitch", camera.pitch);
      number("fov", camera.fov);
      integer("main-pixels", camera.mainPixels);
      flagIfSet("main-cut", camera.mainCut);
      close();
    }
    close();
  }

 private:
  XMLPrinter& printer_;
};

// ---- reading ----

int requiredChoice(XmlFields& fields, const char* name, const std::vector<std::string>& allowed) {
  const int index = fields.choice(name, allowed, -1);
  if (index < 0) fields.fail(std::string("missing attribute '") + name + "'");
  return index;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  DirectingScript read(const XMLElement& root) {
    DirectingScript script;
    script.source = file_;
    XmlFields fields(root, file_);
    if (std::string(root.Name()) != "directing")
      fields.fail(std::string("the root element is <") + root.Name() + ">, expected <directing>");
    const std::string format = fields.required("format");
    if (format != kFormatName)
      fields.fail("format is '" + format + "', expected '" + kFormatName + "'");
    const long long version = fields.requiredInteger("version", 0, 1'000'000);
    if (version != kDirectingFormatVersion) {
      fields.fail("version " + std::to_string(version) + " is not supported (this program reads " +
                  std::to_string(kDirectingFormatVersion) + ")");
    }
    script.pov = fields.required("pov");
    if (script.pov.empty()) fields.fail("pov is empty");
    script.level = static_cast<int>(fields.integer("level", 0, 0, 4));
    script.threshold = fields.requiredNumber("threshold");
    script.tickrate = static_cast<int>(fields.requiredInteger("tickrate", 1, 1000));
    fields.finish();
    rejectUnknownChildren(root, file_, {"scened", "log", "scene"});

    bool haveScened = false, haveLog = false;
    int lastNumber = 0;
    for (const XMLElement* child = root.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string name = child->Name();
      XmlFields childFields(*child, file_);
      if (name == "scened" || name == "log") {
        bool& have = name == "scened" ? haveScened : haveLog;
        if (have) childFields.fail("a second <" + name + ">");
        if (!script.scenes.empty()) childFields.fail("<" + name + "> after the first <scene>");
        have = true;
        (name == "scened" ? script.scenedPath : script.logPath) = childFields.required("path");
        childFields.finish();
        continue;
      }
      SceneDirective scene = readScene(*child);
      // Scenes of the scened log keep its order; a scene made around key beats (number 0) may
      // come between them. All come in time order.
      if (scene.number != 0 && scene.number <= lastNumber) {
        throw InputError(FileLoc{file_, child->GetLineNum()},
                         "scene number " + std::to_string(scene.number) +
                             " does not follow scene " + std::to_string(lastNumber));
      }
      if (!script.scenes.empty() && scene.start <= script.scenes.back().end) {
        throw InputError(FileLoc{file_, child->GetLineNum()},
                         "the scene starting at tick " + std::to_string(scene.start) +
                             " overlaps the one before, which ends at " +
                             std::to_string(script.scenes.back().end));
      }
      lastNumber = std::max(lastNumber, scene.number);
      script.scenes.push_back(std::move(scene));
    }
    if (!haveScened) fields.fail("missing <scened path=...>");
    if (!haveLog) fields.fail("missing <log path=...>");
    return script;
  }

 private:
  SceneDirective readScene(const XMLElement& element) {
    XmlFields fields(element, file_);
    SceneDirective scene;
    scene.number = static_cast<int>(fields.requiredInteger("number", 0, 1'000'000'000));
    scene.start = static_cast<int>(fields.requiredInteger("start", 0, 1'000'000'000));
    scene.end = static_cast<int>(fields.requiredInteger("end", scene.start, 1'000'000'000));
    scene.zone = fields.text("zone");
    fields.finish();
    rejectUnknownChildren(element, file_, {"frame"});
    int lastTick = scene.start;
    for (const XMLElement* child = element.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      FrameDirective frame = readFrame(*child, scene);
      if (frame.tick < lastTick) {
        throw InputError(FileLoc{file_, child->GetLineNum()},
                         "frame tick " + std::to_string(frame.tick) +
                             " goes back in time (the frame before is at " +
                             std::to_string(lastTick) + ")");
      }
      lastTick = frame.tick;
      scene.frames.push_back(std::move(frame));
    }
    return scene;
  }

  FrameDirective readFrame(const XMLElement& element, const SceneDirective& scene) {
    XmlFields fields(element, file_);
    FrameDirective frame;
    frame.tick = static_cast<int>(fields.requiredInteger("tick", scene.start, scene.end));
    frame.idiom = fields.required("idiom");
    frame.main = fields.text("main");
    frame.shot = static_cast<Shot>(requiredChoice(fields, "shot", kShots));
    frame.transition = static_cast<Transition>(requiredChoice(fields, "transition", kTransitions));
    frame.hint = static_cast<LayoutHint>(requiredChoice(fields, "hint", kHints));
    frame.frontView = fields.flag("front", false);
    frame.continued = fields.flag("continued", false);
    frame.peak = fields.flag("peak", false);
    frame.caption = fields.text("caption");
    frame.narration = fields.text("narration");
    frame.soundEffect = fields.text("sound");
    frame.description = fields.required("description");
    fields.finish();
    rejectUnknownChildren(element, file_, {"point", "secondary", "balloon", "camera"});
    for (const XMLElement* child = element.FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string name = child->Name();
      XmlFields childFields(*child, file_);
      if (name == "point") {
        if (frame.point) childFields.fail("a second <point> in one <frame>");
        frame.point = Point3{childFields.requiredNumber("x"), childFields.requiredNumber("y"),
                             childFields.requiredNumber("z")};
      } else if (name == "secondary") {
        frame.secondary.push_back(childFields.required("id"));
      } else if (name == "balloon") {
        BalloonDirective balloon;
        balloon.speaker = childFields.required("speaker");
        balloon.addressee = childFields.text("addressee");
        balloon.kind = static_cast<BalloonKind>(requiredChoice(childFields, "kind", kBalloonKinds));
        balloon.text = childFields.required("text");
        frame.balloons.push_back(std::move(balloon));
      } else {
        if (frame.camera) childFields.fail("a second <camera> in one <frame>");
        CameraPose camera;
        camera.x = childFields.requiredNumber("x");
        camera.y = childFields.requiredNumber("y");
        camera.z = childFields.requiredNumber("z");
        camera.yaw = childFields.requiredNumber("yaw", -360, 360);
        camera.pitch = childFields.requiredNumber("pitch", -89, 89);
        camera.fov = childFields.requiredNumber("fov", 1, 179);
        camera.mainPixels =
            static_cast<int>(childFields.integer("main-pixels", 0, 0, 1'000'000'000));
        camera.mainCut = childFields.flag("main-cut", false);
        frame.camera = camera;
      }
      childFields.finish();
    }
    if (frame.main.empty() && !frame.point)
      fields.fail("a <frame> needs a main entity (main=...) or a <point>");
    return frame;
  }

  std::string file_;
};

}  // namespace

std::string formatDirecting(const DirectingScript& script) {
  XMLPrinter printer;
  printer.PushHeader(false, true);
  Writer writer(printer);
  writer.open("directing");
  writer.text("format", kFormatName);
  writer.integer("version", kDirectingFormatVersion);
  writer.text("pov", script.pov);
  if (script.level > 0) writer.integer("level", script.level);
  writer.number("threshold", script.threshold);
  writer.integer("tickrate", script.tickrate);
  writer.open("scened");
  writer.text("path", script.scenedPath);
  writer.close();
  writer.open("log");
  writer.text("path", script.logPath);
  writer.close();
  for (const SceneDirective& scene : script.scenes) {
    writer.open("scene");
    writer.integer("number", scene.number);
    writer.integer("start", scene.start);
    writer.integer("end", scene.end);
    writer.textIfAny("zone", scene.zone);
    for (const FrameDirective& frame : scene.frames) writer.frame(frame);
    writer.close();
  }
  writer.close();
  return printer.CStr();
}

void writeDirectingFile(const DirectingScript& script, const std::filesystem::path& path) {
  writeFileAtomically(path, formatDirecting(script));
}

DirectingScript readDirecting(const std::filesystem::path& path) {
  return parseDirecting(readWholeFile(path), path.string());
}

DirectingScript parseDirecting(const std::string& text, const std::string& name) {
  tinyxml2::XMLDocument document(true, tinyxml2::PRESERVE_WHITESPACE);
  return Reader(name).read(parseXmlDocument(document, text, name));
}

}  // namespace gamecomic::director
