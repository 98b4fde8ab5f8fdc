// The directing script's file form: canonical writing, strict reading.
#include "director/directing_io.h"

#include <catch2/catch.hpp>

namespace gamecomic::director {
namespace {

DirectingScript sample() {
  DirectingScript script;
  script.scenedPath = "scened.xml";
  script.logPath = "session.xml";
  script.pov = "green";
  script.level = 2;
  script.threshold = 16.25;
  SceneDirective scene;
  scene.number = 3;
  scene.start = 100;
  scene.end = 900;
  scene.zone = "z4";
  FrameDirective exposition;
  exposition.tick = 100;
  exposition.idiom = "exposition";
  exposition.main = "green";
  exposition.secondary = {"m17", "blue"};
  exposition.shot = Shot::kWide;
  exposition.transition = Transition::kScene;
  exposition.hint = LayoutHint::kBig;
  exposition.caption = "Meanwhile, in the courtyard…";
  exposition.description = "Green in the courtyard, with the imp and Blue";
  exposition.camera = CameraPose{10.5, -20.25, 64, 45, -12.5, 64.011, 812, false};
  FrameDirective talk;
  talk.tick = 200;
  talk.idiom = "conversation";
  talk.main = "blue";
  talk.frontView = true;
  talk.continued = true;
  talk.peak = true;
  talk.hint = LayoutHint::kFixed;
  talk.balloons = {{"blue", "green", "Cover me & \"run\" <now>!", BalloonKind::kShout}};
  talk.soundEffect = "BLAM!";
  talk.description = "Blue speaks to Green";
  FrameDirective wide;
  wide.tick = 200;
  wide.idiom = "melee";
  wide.point = Point3{1, 2, 3.5};
  wide.shot = Shot::kWide;
  wide.description = "Green in the thick of the fight";
  wide.camera = CameraPose{1, 2, 3, 350, 0, 64, 0, true};
  scene.frames = {exposition, talk, wide};
  SceneDirective made;  // made around a key beat that no scene of the scened log holds
  made.number = 0;
  made.start = 1000;
  made.end = 1400;
  FrameDirective pickup;
  pickup.tick = 1200;
  pickup.idiom = "pickup";
  pickup.main = "green";
  pickup.secondary = {"i3"};
  pickup.description = "Green picks up the shotgun";
  made.frames = {pickup};
  script.scenes = {scene, made};
  return script;
}

TEST_CASE("a directing script reads back as written, and writes the same bytes again") {
  const DirectingScript script = sample();
  const std::string text = formatDirecting(script);
  const DirectingScript read = parseDirecting(text, "d.xml");
  CHECK(read == script);
  CHECK(formatDirecting(read) == text);
  CHECK(read.source == "d.xml");
  CHECK(text.find("format=\"gamecomic-directing\" version=\"1\"") != std::string::npos);
}

std::string withReplaced(const std::string& from, const std::string& to) {
  std::string text = formatDirecting(sample());
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

TEST_CASE("a directing script of another version is refused") {
  CHECK_THROWS_WITH(parseDirecting(withReplaced("version=\"1\"", "version=\"2\""), "d.xml"),
                    Catch::StartsWith("d.xml:2: version 2 is not supported"));
}

TEST_CASE("an unknown attribute is refused with its line and the nearest known name") {
  CHECK_THROWS_WITH(parseDirecting(withReplaced("shot=\"wide\"", "shoot=\"wide\""), "d.xml"),
                    Catch::StartsWith("d.xml:6:") && Catch::Contains("shot"));
}

TEST_CASE("an unknown shot word is refused with the words allowed") {
  CHECK_THROWS_WITH(parseDirecting(withReplaced("shot=\"wide\"", "shot=\"wider\""), "d.xml"),
                    Catch::Contains("close-up, medium, long, wide, first-person"));
}

TEST_CASE("a frame that goes back in time is refused") {
  CHECK_THROWS_WITH(
      parseDirecting(withReplaced("tick=\"200\" idiom=\"melee\"", "tick=\"150\" idiom=\"melee\""),
                     "d.xml"),
      Catch::Contains("goes back in time"));
}

TEST_CASE("a frame outside its scene is refused") {
  CHECK_THROWS_WITH(
      parseDirecting(withReplaced("tick=\"100\"", "tick=\"99\""), "d.xml"),
      Catch::Contains(
          "attribute 'tick' of <frame> must be a whole number from 100 to 900, not '99'"));
}

TEST_CASE("a frame with neither a main entity nor a point is refused") {
  CHECK_THROWS_WITH(
      parseDirecting(withReplaced("idiom=\"conversation\" main=\"blue\"", "idiom=\"conversation\""),
                     "d.xml"),
      Catch::Contains("needs a main entity"));
}

TEST_CASE("a script that names no session log is refused") {
  CHECK_THROWS_WITH(parseDirecting(withReplaced("<log path=\"session.xml\"/>", ""), "d.xml"),
                    Catch::Contains("missing <log"));
}

TEST_CASE("text that is not XML is refused with its line") {
  CHECK_THROWS_WITH(parseDirecting("<directing\n<", "d.xml"), Catch::StartsWith("d.xml:"));
}

}  // namespace
}  // namespace gamecomic::director
