// The render stage on synthetic views (tests/support/synthetic_views.h): which pictures it asks
// for, the files it writes, its lettering, text carried on to equivalent frames, and the cache
// that renders a frame several books need once.
#include "panels/panels.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/atomic_file.h"
#include "support/synthetic_log.h"
#include "support/synthetic_views.h"
#include "support/test_paths.h"

namespace gamecomic::panels {
namespace {

namespace fs = std::filesystem;

Session twoOfThem() {
  Session session;
  session.source = "room.xml";
  session.world.map = "MAP01";
  session.entities = {testing::entityAt("green", "player", 100, 100),
                      testing::entityAt("imp", "monster", 420, 100)};
  return session;
}

// A camera south of both, looking north at them.
director::CameraPose lookingAtBoth() {
  const Camera camera = lookAt({260, -260, 48}, {260, 100, 30});
  return {camera.position.x, camera.position.y, camera.position.z,
          camera.yaw,        camera.pitch,      camera.verticalFov};
}

director::FrameDirective frameAt(int tick, const std::string& main) {
  director::FrameDirective frame;
  frame.tick = tick;
  frame.main = main;
  frame.camera = lookingAtBoth();
  return frame;
}

director::DirectingScript scriptOf(std::vector<director::FrameDirective> frames) {
  director::DirectingScript script;
  script.logPath = "room.xml";
  script.pov = "green";
  script.level = 2;
  director::SceneDirective scene;
  scene.frames = std::move(frames);
  scene.end = 100;
  script.scenes = {scene};
  return script;
}

PanelsConfig smallPanels() {
  PanelsConfig config;
  config.width = 320;
  config.height = 240;
  config.jobs = 1;
  return config;
}

TEST_CASE("every frame becomes a picture, its entity mask and a panel of panels.xml") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  const fs::path dir = testing::scratchDir("panels-files");
  const director::DirectingScript script = scriptOf({frameAt(0, "green"), frameAt(10, "imp")});
  const PanelSet set = makePanels(script, session, views, smallPanels(), dir);

  REQUIRE(set.panels.size() == 2);
  CHECK(set.title == "Green in MAP01");  // the WAD names no level
  CHECK(set.pov == "green");
  for (const Panel& panel : set.panels) {
    CHECK(fs::file_size(dir / panel.image) > 0);
    CHECK(fs::file_size(dir / panel.mask) > 0);
    CHECK(panel.width == 320);
    CHECK(panel.height == 240);
  }
  CHECK(set.panels[1].tick == 10);
  CHECK(set.panels[1].mainEntity == "imp");
  REQUIRE(views.calls().size() == 3);  // the two frames, then the cover
  CHECK(views.calls()[1].tick == 10);
  CHECK(views.calls()[0].width == 320);
  // Both boxes are in the picture, found from the id buffer.
  std::vector<std::string> seen;
  for (const PanelEntity& entity : set.panels[0].entities) seen.push_back(entity.id);
  CHECK_THAT(seen, Catch::Matchers::UnorderedEquals(std::vector<std::string>{"green", "imp"}));
  const PanelSet read = readPanelSet(dir / "panels.xml");
  CHECK(read.panels.size() == 2);
  CHECK(read.panels[0].image == set.panels[0].image);
}

TEST_CASE("the book's title names the point of view and the level as its WAD names it") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  const fs::path dir = testing::scratchDir("panels-title");
  PanelsConfig config = smallPanels();
  config.levelName = "Hydroelectric Plant";
  const PanelSet set = makePanels(scriptOf({frameAt(0, "green")}), session, views, config, dir);
  CHECK(set.title == "Green in the Hydroelectric Plant");
  CHECK(set.levelName == "Hydroelectric Plant");
  CHECK(readPanelSet(dir / "panels.xml").levelName == "Hydroelectric Plant");
  // A name with its article, or a number at its end, takes no other.
  config.levelName = "The Citadel";
  CHECK(makePanels(scriptOf({frameAt(0, "green")}), session, views, config, dir).title ==
        "Green in The Citadel");
  config.levelName = "Fortress 31";
  CHECK(makePanels(scriptOf({frameAt(0, "green")}), session, views, config, dir).title ==
        "Green in Fortress 31");
  // A title that names no place is quoted; a place with "of" takes its article.
  config.levelName = "Be Quiet";
  CHECK(makePanels(scriptOf({frameAt(0, "green")}), session, views, config, dir).title ==
        "Green in \u201cBe Quiet\u201d");
  CHECK(placeWords("Land of the Lost", "MAP19") == "the Land of the Lost");
  CHECK(placeWords("No Regrets", "MAP25") == "\u201cNo Regrets\u201d");
}

TEST_CASE("a first-person frame leaves out whoever it looks out of") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  director::FrameDirective frame = frameAt(0, "green");
  frame.shot = director::Shot::kFirstPerson;
  frame.camera.reset();  // the panels stage takes the eyes itself
  const PanelSet set = makePanels(scriptOf({frame}), session, views, smallPanels(),
                                  testing::scratchDir("panels-first-person"));
  REQUIRE(views.calls().size() == 2);  // the frame and the cover
  CHECK(views.calls()[0].hiddenEntity == 0);
  REQUIRE(set.panels.size() == 1);
  CHECK(set.panels[0].mainEntity.empty());
  for (const PanelEntity& entity : set.panels[0].entities) CHECK(entity.id != "green");
}

TEST_CASE("a frame with words said keeps the director's type, its balloon inside the picture") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  director::FrameDirective frame = frameAt(0, "green");
  frame.hint = director::LayoutHint::kBig;
  frame.balloons = {{"green", "imp", "Over here!", director::BalloonKind::kShout}};
  PanelsConfig fullSize = smallPanels();  // lettering's sizes are made for panels this big
  fullSize.width = 1024;
  fullSize.height = 768;
  const PanelSet set = makePanels(scriptOf({frame}), session, views, fullSize,
                                  testing::scratchDir("panels-balloon"));
  REQUIRE(set.panels.size() == 1);
  const Panel& panel = set.panels[0];
  CHECK(panel.type == PanelType::kBig);  // words do not make a panel fixed (§8's types kept)
  REQUIRE(panel.balloons.size() == 1);
  const Balloon& balloon = panel.balloons[0];
  CHECK(balloon.kind == BalloonKind::kShout);
  CHECK(balloon.speaker == "green");
  CHECK(balloon.box.x >= 0);
  CHECK(balloon.box.y >= 0);
  CHECK(balloon.box.x + balloon.box.width <= panel.width);
  CHECK(balloon.box.y + balloon.box.height <= panel.height);
}

TEST_CASE("words that do not fit one frame go on in closer pictures after it, never the same") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  director::FrameDirective frame = frameAt(0, "green");
  std::string speech;
  for (int i = 0; i < 12; ++i) speech += "This sentence goes on about the imp and the door. ";
  frame.balloons = {{"green", "", speech, director::BalloonKind::kSpeech}};
  const PanelSet set = makePanels(scriptOf({frame}), session, views, smallPanels(),
                                  testing::scratchDir("panels-carried"));
  REQUIRE(set.panels.size() > 1);
  CHECK(set.panels[1].id == set.panels[0].id + "-1");
  CHECK(set.panels[1].image == set.panels[0].id + "-1.png");  // a picture of its own
  REQUIRE(views.calls().size() == set.panels.size() + 1);     // and the cover
  // Each from the same eye, never the picture before; the first after the frame closer on the
  // speaker.
  for (size_t i = 1; i < set.panels.size(); ++i) {
    const Camera& before = views.calls()[i - 1].camera;
    const Camera& camera = views.calls()[i].camera;
    CHECK(camera.position == before.position);
    CHECK((camera.verticalFov != before.verticalFov || camera.yaw != before.yaw ||
           camera.pitch != before.pitch));
  }
  CHECK(views.calls()[1].camera.verticalFov < views.calls()[0].camera.verticalFov);
  const auto green = std::find_if(set.panels[1].entities.begin(), set.panels[1].entities.end(),
                                  [](const PanelEntity& e) { return e.id == "green"; });
  REQUIRE(green != set.panels[1].entities.end());
  CHECK(std::abs(green->box.x + green->box.width / 2 - set.panels[1].width / 2.0) <
        set.panels[1].width / 4.0);
}

TEST_CASE("the longest line a log may hold keeps every word, in as many frames as it needs") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  director::FrameDirective frame = frameAt(0, "green");
  std::string speech;
  for (int i = 0; speech.size() < 1'990; ++i) speech += "word" + std::to_string(i) + " ";
  frame.balloons = {{"green", "", speech, director::BalloonKind::kSpeech}};
  PanelsConfig config = smallPanels();
  config.width = 200;
  config.height = 150;
  const PanelSet set = makePanels(scriptOf({frame}), session, views, config,
                                  testing::scratchDir("panels-every-word"));
  std::string told;
  for (const Panel& panel : set.panels) {
    for (const Balloon& balloon : panel.balloons) told += balloon.text + " ";
  }
  CHECK(set.panels.size() > 9);
  for (const char* word : {"word0 ", "word100 ", "word200 "})
    CHECK_THAT(told, Catch::Contains(word));
  const std::string last = speech.substr(speech.rfind(' ', speech.size() - 2) + 1);
  CHECK_THAT(told, Catch::Contains(last));
}

TEST_CASE("pictures an earlier run left in the panels folder are removed, other files kept") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  const fs::path dir = testing::scratchDir("panels-stale");
  fs::create_directories(dir);
  for (const char* name : {"s01-f009.png", "s01-f009.ids.png", "s01-f001@2x.png", "notes.png"})
    writeFileAtomically(dir / name, "old");
  const PanelSet set =
      makePanels(scriptOf({frameAt(0, "green")}), session, views, smallPanels(), dir);
  REQUIRE(set.panels.size() == 1);
  CHECK(fs::exists(dir / set.panels[0].image));
  CHECK(fs::exists(dir / set.panels[0].mask));
  for (const char* name : {"s01-f009.png", "s01-f009.ids.png", "s01-f001@2x.png"}) {
    INFO(name);
    CHECK_FALSE(fs::exists(dir / name));
  }
  CHECK(fs::exists(dir / "notes.png"));
}

TEST_CASE("a frame two books need is rendered once and both get the same picture") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  PanelCache cache;
  const director::DirectingScript script = scriptOf({frameAt(0, "green"), frameAt(10, "imp")});
  const fs::path first = testing::scratchDir("panels-cache-1");
  const fs::path second = testing::scratchDir("panels-cache-2");
  const PanelSet a = makePanels(script, session, views, smallPanels(), first, &cache);
  const PanelSet b = makePanels(script, session, views, smallPanels(), second, &cache);
  CHECK(views.calls().size() == 3);  // the two frames and the cover
  CHECK(cache.misses() == 3);
  CHECK(cache.hits() == 3);
  for (size_t i = 0; i < a.panels.size(); ++i) {
    CHECK(readWholeFile(first / a.panels[i].image) == readWholeFile(second / b.panels[i].image));
  }
}

TEST_CASE("the cover's picture is the story's strongest moment, framed wider for the cover") {
  Session session = twoOfThem();
  Tick killed;  // Green kills the imp at tick 8
  killed.t = 8;
  killed.events.push_back(Event{.kind = "kill", .a = 0, .b = 1});
  session.ticks.push_back(killed);
  testing::SyntheticViews views(session);
  director::FrameDirective quiet = frameAt(0, "green");
  director::FrameDirective fall = frameAt(10, "imp");
  fall.idiom = "firing";  // the imp going down
  fall.transition = director::Transition::kAction;
  const fs::path dir = testing::scratchDir("panels-cover");
  const PanelSet set = makePanels(scriptOf({quiet, fall}), session, views, smallPanels(), dir);
  REQUIRE(set.cover.has_value());
  CHECK(set.cover->tick == 10);
  CHECK(set.cover->balloons.empty());
  CHECK(fs::exists(dir / set.cover->image));
  REQUIRE(views.calls().size() == 3);
  CHECK(views.calls()[2].camera.position == views.calls()[1].camera.position);
  CHECK(views.calls()[2].camera.verticalFov > views.calls()[1].camera.verticalFov);
  // panels.xml holds it apart from the story.
  const PanelSet read = readPanelSet(dir / "panels.xml");
  REQUIRE(read.cover.has_value());
  CHECK(read.cover->id == set.cover->id);
  CHECK(read.panels.size() == set.panels.size());
  CHECK(set.title == "Green in MAP01");  // an imp is no title's foe
  // A strong monster's fall names the book.
  Session strong = session;
  Entity& imp = strong.entities[static_cast<size_t>(strong.findEntity("imp"))];
  imp.kind = "baron of hell";
  imp.initial.health = 1000;
  PanelsConfig named = smallPanels();
  named.levelName = "Nukage Pool";
  CHECK(makePanels(scriptOf({quiet, fall}), strong, views, named, dir).title ==
        "Green and the Baron of Hell of the Nukage Pool");
  // Of a weak monster, the point of view firing at it makes the cover (its hero is big in it),
  // not its fall.
  director::FrameDirective shot = frameAt(7, "green");
  shot.idiom = "firing";
  shot.transition = director::Transition::kSubject;
  shot.secondary = {"imp"};
  const PanelSet hero = makePanels(scriptOf({quiet, shot, fall}), session, views, smallPanels(),
                                   testing::scratchDir("panels-cover-hero"));
  REQUIRE(hero.cover.has_value());
  CHECK(hero.cover->tick == 7);
}

TEST_CASE("a picture placed larger is rendered again once, at the largest size a book needs") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  PanelCache cache;
  const director::DirectingScript script = scriptOf({frameAt(0, "green"), frameAt(10, "imp")});
  const fs::path first = testing::scratchDir("panels-print-1");
  const fs::path second = testing::scratchDir("panels-print-2");
  PanelSet a = makePanels(script, session, views, smallPanels(), first, &cache);
  PanelSet b = makePanels(script, session, views, smallPanels(), second, &cache);
  REQUIRE(a.panels.size() == 2);
  // The first book places the first picture 1.6 times its size, the second 2.1 times; the
  // second picture is placed at its size (within half a percent) by both.
  cache.needPrint(first / a.panels[0].image, 1.6);
  cache.needPrint(second / b.panels[0].image, 2.1);
  cache.needPrint(first / a.panels[1].image, 1.004);
  cache.needPrint(first / "not-a-picture.png", 3);
  const size_t before = views.calls().size();
  addPrints(script, session, views, smallPanels(), a, first, cache);
  addPrints(script, session, views, smallPanels(), b, second, cache);
  REQUIRE(views.calls().size() == before + 1);
  CHECK(views.calls().back().width == 680);  // 320 x 2.125, the next eighth up
  CHECK(views.calls().back().height == 510);
  CHECK(cache.printsRendered() == 1);
  // A panel far wider than the second picture reaches 40 pixels past it on either side: the
  // print at the picture's own scale covers it, centred on it.
  cache.needPrint(second / b.panels[1].image, 1.0, 40.2, 0);
  addPrints(script, session, views, smallPanels(), b, second, cache);
  REQUIRE(b.panels[1].prints.size() == 1);
  CHECK(b.panels[1].prints[0].width == 400);
  CHECK(b.panels[1].prints[0].height == 240);
  CHECK(b.panels[1].prints[0].x == Approx(-40));
  CHECK(b.panels[1].prints[0].area().right() == Approx(360));
  REQUIRE(a.panels[0].prints.size() == 1);
  CHECK(a.panels[0].prints[0].image == "s01-f001@2.125x.png");
  CHECK(a.panels[0].prints[0].width == 680);
  CHECK(a.panels[1].prints.empty());
  CHECK(readWholeFile(first / a.panels[0].prints[0].image) ==
        readWholeFile(second / b.panels[0].prints[0].image));
  // panels.xml names the print, and reads back with it.
  const PanelSet read = readPanelSet(second / "panels.xml");
  REQUIRE(read.panels[0].prints.size() == 1);
  CHECK(read.panels[0].prints[0].height == 510);
}

}  // namespace
}  // namespace gamecomic::panels

namespace gamecomic::panels {
namespace {

// Pixels of a picture in the tracer's yellow, the colour of a line of fire.
int tracerPixels(const fs::path& image) {
  const cv::Mat picture = cv::imread(image.string(), cv::IMREAD_COLOR);
  int count = 0;
  for (int y = 0; y < picture.rows; ++y)
    for (int x = 0; x < picture.cols; ++x)
      count += picture.at<cv::Vec3b>(y, x) == cv::Vec3b(170, 245, 255);
  return count;
}

TEST_CASE("the ending tells the last kills before its tally and THE END") {
  const Session session = twoOfThem();
  testing::SyntheticViews views(session);
  director::FrameDirective last = frameAt(0, "green");
  last.idiom = "ending";
  last.caption = "In all, Green downed 3 foes and never fell. THE END";
  last.narration = "Before the end, Green downs an imp.";
  const PanelSet set = makePanels(scriptOf({last}), session, views, smallPanels(),
                                  testing::scratchDir("panels-ending-order"));
  // The words as a reader meets them, over as many pictures as they take.
  std::string said;
  for (const Panel& panel : set.panels)
    for (const Balloon& balloon : panel.balloons) said += (said.empty() ? "" : " ") + balloon.text;
  CHECK(said == last.narration + " " + last.caption);
}

TEST_CASE("a shot's picture draws its line of fire from the gun to the one it hits") {
  Session session = twoOfThem();
  session.entities[0].initial.weapon = "shotgun";
  testing::SyntheticViews views(session);
  director::FrameDirective shot = frameAt(0, "green");
  shot.idiom = "firing";
  shot.transition = director::Transition::kSubject;
  shot.secondary = {"imp"};
  director::FrameDirective after = shot;
  after.tick = 1;
  after.transition = director::Transition::kAction;  // the outcome: no line
  const fs::path dir = testing::scratchDir("panels-line-of-fire");
  const PanelSet set = makePanels(scriptOf({shot, after}), session, views, smallPanels(), dir);
  REQUIRE(set.panels.size() == 2);
  CHECK(tracerPixels(dir / set.panels[0].image) > 100);
  CHECK(tracerPixels(dir / set.panels[1].image) == 0);

  SECTION("a fist's blow needs none: the picture shows it") {
    session.entities[0].initial.weapon = "fist";
    testing::SyntheticViews fists(session);
    const fs::path other = testing::scratchDir("panels-line-of-fire-fist");
    const PanelSet punched = makePanels(scriptOf({shot}), session, fists, smallPanels(), other);
    CHECK(tracerPixels(other / punched.panels[0].image) == 0);
  }
}

}  // namespace
}  // namespace gamecomic::panels
