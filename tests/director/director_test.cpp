// The director on hand-made stories: idioms, exposition, time order, levels of detail.
#include "director/director.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "director/directing_io.h"
#include "director/fights.h"
#include "director/frame_rules.h"
#include "director/idioms.h"
#include "director/naming.h"
#include "director/story_fixture.h"
#include "director/wording.h"

namespace gamecomic::director {
namespace {

using testing::StoryFixture;

std::vector<const FrameDirective*> framesOf(const DirectingScript& script,
                                            const std::string& idiom) {
  std::vector<const FrameDirective*> found;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames)
      if (frame.idiom == idiom) found.push_back(&frame);
  return found;
}

// The frames that say the text in a balloon, in reading order.
std::vector<const FrameDirective*> framesSaying(const DirectingScript& script,
                                                const std::string& text) {
  std::vector<const FrameDirective*> found;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames)
      if (std::any_of(frame.balloons.begin(), frame.balloons.end(),
                      [&](const BalloonDirective& balloon) { return balloon.text == text; }))
        found.push_back(&frame);
  return found;
}

// The frames that tell the point of view is back (in their narration or caption), in reading
// order.
std::vector<const FrameDirective*> framesSayingRespawns(const DirectingScript& script) {
  std::vector<const FrameDirective*> found;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames)
      if ((frame.narration + frame.caption).find("respawns") != std::string::npos)
        found.push_back(&frame);
  return found;
}

// The fixture's session with green (entity 0) shielded from tick t on.
Session shieldedFrom(const StoryFixture& fixture, int t) {
  Change shielded;
  shielded.entity = 0;
  shielded.mark(Attribute::kShielded);
  shielded.values.shielded = true;
  Session session = fixture.session();
  for (Tick& tick : session.ticks)
    if (tick.t == t) tick.changes.push_back(shielded);
  return session;
}

DirectingScript direct(const StoryFixture& fixture, int level) {
  DirectorConfig config;
  config.level = level;
  return directStory(fixture.story(), fixture.session(), config);
}

std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

TEST_CASE("a firing event is told action to action: the shot, then the one hit") {
  StoryFixture fixture(400);
  fixture.scene(0, 400, "z1", {"m1"}).bump(90, 105, 130, 45);
  fixture.event(100, "shoot", "green", "m1").weapon = "shotgun";
  fixture.event(103, "hit", "green", "m1").damage = 30;
  const DirectingScript script = direct(fixture, 2);
  const auto firing = framesOf(script, "firing");
  REQUIRE(firing.size() == 2);
  CHECK(firing[0]->main == "green");
  CHECK(firing[0]->secondary == std::vector<std::string>{"m1"});
  CHECK(firing[0]->tick == 99);  // the tick before the shot lands: the flash, the target standing
  CHECK(firing[0]->soundEffect == "KRAK!");
  CHECK(firing[0]->description == "Green fires the shotgun at the imp");
  CHECK(firing[0]->transition == Transition::kSubject);
  CHECK(firing[1]->main == "m1");
  CHECK(firing[1]->tick >= 103);  // its outcome
  CHECK(firing[1]->transition == Transition::kAction);
  CHECK(firing[1]->description == "The imp is hit");
}

TEST_CASE("a target the shot kills goes down, and the kill is not told again") {
  StoryFixture fixture(400);
  fixture.scene(0, 400, "z1", {"m1"}).bump(90, 105, 130, 45);
  fixture.event(100, "shoot", "green", "m1").weapon = "shotgun";
  fixture.event(103, "kill", "green", "m1").weapon = "shotgun";
  Session session = fixture.session();
  Change dies;
  dies.entity = 2;
  dies.mark(Attribute::kHealth);
  dies.values.health = 0;
  for (Tick& tick : session.ticks)
    if (tick.t == 103) tick.changes.push_back(dies);
  for (int level : {1, 4}) {
    DirectorConfig config;
    config.level = level;
    const DirectingScript script = directStory(fixture.story(), session, config);
    const auto firing = framesOf(script, "firing");
    REQUIRE(firing.size() == 2);
    CHECK(firing[1]->description == "The imp goes down");
    CHECK(framesOf(script, "kill").empty());
  }
}

TEST_CASE("names of several entities of a kind are counted and in the plural") {
  StoryFixture fixture(10);
  fixture.entity("a", "item", "box of rockets", 0, 0).entity("b", "item", "box of rockets", 0, 0);
  fixture.entity("c", "item", "health bonus", 0, 0).entity("d", "item", "health bonus", 0, 0);
  fixture.entity("e", "item", "shotgun shells", 0, 0).entity("f", "item", "shotgun shells", 0, 0);
  fixture.entity("g", "monster", "zombieman", 0, 0).entity("h", "monster", "zombieman", 0, 0);
  fixture.entity("i", "monster", "imp", 0, 0);
  const Session session = fixture.session();
  std::vector<int> all;
  for (const char* id : {"a", "b", "c", "d", "e", "f", "g", "h", "m1", "i", "blue"})
    all.push_back(session.findEntity(id));
  CHECK(entityNames(session, all) ==
        "two boxes of rockets, two health bonuses, two shotgun shells, two zombiemen, two imps and "
        "Blue");
}

TEST_CASE("a pistol shot sounds different from a shotgun's") {
  CHECK(soundEffectFor("pistol") == "BLAM!");
  CHECK(soundEffectFor("shotgun") == "KRAK!");
  CHECK(soundEffectFor("pistol") != soundEffectFor("shotgun"));
}

TEST_CASE("a conversation of n lines alternates the speakers and keeps every word in order") {
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"green", "Cover me, Blue!"},
      {"blue",
       "Right behind you. I have the shotgun, the shells and a plan that you are not going to "
       "like at all, Green, because it involves the imp over there and a lot of running."},
      {"green", "Tell me later."},
      {"blue", "Fine."},
      {"green", "Go!"}};
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"blue"}).bump(150, 200, 260, 45);
  int t = 160;
  for (const auto& [speaker, text] : lines) {
    fixture.say(t, speaker, speaker == "green" ? "blue" : "green", text);
    t += 20;
  }
  const DirectingScript script = direct(fixture, 2);
  const auto frames = framesOf(script, "conversation");
  REQUIRE(frames.size() > lines.size());  // the long line goes on in a second frame
  std::vector<std::string> speakers;
  std::vector<std::string> said;
  for (const FrameDirective* frame : frames) {
    REQUIRE(frame->balloons.size() == 1);
    const BalloonDirective& balloon = frame->balloons.front();
    CHECK(balloon.speaker == frame->main);
    CHECK(balloon.text.size() <= 90);
    CHECK(frame->frontView);
    CHECK(frame->hint == LayoutHint::kNeutral);  // talk is S or N: it gives or takes room
    if (!frame->continued) speakers.push_back(balloon.speaker);
    for (const std::string& word : wordsOf(balloon.text)) said.push_back(word);
  }
  REQUIRE(speakers.size() == lines.size());
  for (size_t i = 0; i < lines.size(); ++i) CHECK(speakers[i] == lines[i].first);
  for (size_t i = 1; i < speakers.size(); ++i) CHECK(speakers[i] != speakers[i - 1]);
  std::vector<std::string> expected;
  for (const auto& line : lines)
    for (const std::string& word : wordsOf(line.second)) expected.push_back(word);
  CHECK(said == expected);
  CHECK(frames[0]->balloons[0].kind == BalloonKind::kShout);
  CHECK(frames[2]->continued);
}

TEST_CASE("words said just after a kill show the body too") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"blue", "m1"})
      .bump(100, 120, 140, 45)
      .bump(165, 180, 200, 45)
      .bump(380, 400, 420, 45);
  fixture.event(120, "kill", "green", "m1");
  fixture.say(180, "green", "blue", "Scratch one imp!");
  fixture.say(400, "green", "blue", "Onward.");  // long after: about nothing in particular
  const DirectingScript script = direct(fixture, 4);
  std::map<std::string, const FrameDirective*> byText;
  for (const FrameDirective* frame : framesOf(script, "conversation"))
    byText[frame->balloons.at(0).text] = frame;
  REQUIRE(byText.count("Scratch one imp!"));
  const auto& secondary = byText["Scratch one imp!"]->secondary;
  CHECK(std::find(secondary.begin(), secondary.end(), "m1") != secondary.end());
  if (byText.count("Onward.")) {
    const auto& later = byText["Onward."]->secondary;
    CHECK(std::find(later.begin(), later.end(), "m1") == later.end());
  }
}

TEST_CASE("balloon text is split on word boundaries within the limit and keeps every word") {
  const std::string text = "one two three four five six seven eight nine ten eleven twelve";
  const std::vector<std::string> pieces = splitBalloonText(text, 20);
  std::string joined;
  for (const std::string& piece : pieces) {
    CHECK(piece.size() <= 20);
    joined += (joined.empty() ? "" : " ") + piece;
  }
  CHECK(joined == text);
  CHECK(splitBalloonText("short", 90) == std::vector<std::string>{"short"});
  CHECK(splitBalloonText("averyveryverylongword x", 5).front() == "averyveryverylongword");
}

TEST_CASE("each scene opens a moment before its first event, captioned with where it is") {
  StoryFixture fixture(1000);
  fixture.scene(0, 400, "z1", {"m1"}).scene(401, 1000, "z2", {"blue"});
  fixture.bump(100, 120, 150, 45).bump(600, 620, 660, 45);
  fixture.event(110, "shoot", "green", "m1").weapon = "pistol";
  fixture.event(615, "pickup", "green", "m1");
  Session session = fixture.session();
  Change moves;  // green walks into the armoury before the second scene
  moves.entity = 0;
  moves.mark(Attribute::kZone);
  moves.values.zone = 1;
  Tick at450;
  at450.t = 450;
  at450.changes.push_back(moves);
  session.ticks.insert(std::find_if(session.ticks.begin(), session.ticks.end(),
                                    [](const Tick& tick) { return tick.t > 450; }),
                       at450);
  DirectorConfig config;
  config.level = 2;
  const DirectingScript script = directStory(fixture.story(), session, config);
  REQUIRE(script.scenes.size() == 2);
  for (const SceneDirective& scene : script.scenes) {
    REQUIRE(!scene.frames.empty());
    const FrameDirective& first = scene.frames.front();
    CHECK(first.idiom == "exposition");
    CHECK(first.shot == Shot::kWide);
    CHECK(first.transition == Transition::kScene);
    CHECK(first.hint == LayoutHint::kBig);
    REQUIRE(scene.frames.size() > 1);
    CHECK(first.tick >= scene.start);
    CHECK(first.tick <= scene.frames[1].tick);
    CHECK(scene.frames[1].tick - first.tick <= 10);
  }
  CHECK(script.scenes[0].frames[0].caption == "Green, in the courtyard…");  // who, first
  // The second scene opens six seconds after the first ends.
  CHECK(script.scenes[1].frames[0].caption == "Moments later, in the armoury…");
  CHECK(script.scenes[1].zone == "z2");
}

TEST_CASE("a scene's opening says how long after and whether the place was seen before") {
  // Three scenes: the courtyard, the armoury two minutes after, the courtyard again.
  StoryFixture fixture(9000);
  fixture.scene(0, 400, "z1", {"m1"}).scene(4800, 5600, "z2", {"blue"});
  fixture.scene(6800, 9000, "z1", {"blue"});
  fixture.bump(100, 120, 150, 45).bump(5000, 5020, 5060, 45).bump(7900, 7920, 7960, 45);
  fixture.event(110, "shoot", "green", "m1").weapon = "pistol";
  fixture.event(5010, "pickup", "green", "m1");
  fixture.event(7910, "pickup", "green", "m1");
  Session session = fixture.session();
  // Green walks into the armoury before the second scene and back before the third.
  for (const auto& [t, zone] : {std::pair{4500, 1}, std::pair{6500, 0}}) {
    Change moves;
    moves.entity = 0;
    moves.mark(Attribute::kZone);
    moves.values.zone = zone;
    Tick tick;
    tick.t = t;
    tick.changes.push_back(moves);
    session.ticks.insert(std::find_if(session.ticks.begin(), session.ticks.end(),
                                      [&](const Tick& other) { return other.t > t; }),
                         tick);
  }
  DirectorConfig config;
  config.level = 2;
  const DirectingScript script = directStory(fixture.story(), session, config);
  REQUIRE(script.scenes.size() == 3);
  CHECK(script.scenes[1].frames[0].caption == "Two minutes later, in the armoury…");
  CHECK_THAT(script.scenes[2].frames[0].caption, Catch::EndsWith(", back in the courtyard…"));
}

TEST_CASE("a kill no picture shows is said in a narration after it, and before the tally") {
  StoryFixture fixture(6000);
  fixture.scene(0, 600, "z1", {"m1"}).bump(150, 300, 350, 45);
  fixture.event(300, "kill", "green", "m1").weapon = "shotgun";
  // Twelve kills of as many kinds long after the scene: the highlights have no room for them.
  const char* const kinds[] = {"imp",         "spectre",  "revenant", "mancubus",
                               "arachnotron", "archvile", "baron",    "knight",
                               "soul",        "spider",   "cyborg",   "zombie"};
  for (int i = 0; i < 12; ++i) {
    fixture.entity("m" + std::to_string(i + 2), "monster", kinds[i], 100.0 * i, 300);
    fixture.event(2000 + 300 * i, "kill", "green", "m" + std::to_string(i + 2)).weapon = "shotgun";
  }
  const DirectingScript script = direct(fixture, 1);
  REQUIRE(!script.scenes.empty());
  std::vector<const FrameDirective*> frames;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames) frames.push_back(&frame);
  int narrated = 0;
  for (int i = 0; i < 12; ++i) {
    const std::string id = "m" + std::to_string(i + 2);
    const int tick = 2000 + 300 * i;
    INFO(kinds[i]);
    const bool shown = std::any_of(frames.begin(), frames.end(), [&](const FrameDirective* f) {
      return std::abs(f->tick - tick) <= 35 &&
             (f->main == id || std::count(f->secondary.begin(), f->secondary.end(), id));
    });
    // Said once, by a frame after it (the ending takes what comes after the last frame).
    const auto told = std::count_if(frames.begin(), frames.end(), [&](const FrameDirective* f) {
      return (f->tick > tick || f == frames.back()) &&
             f->narration.find(std::string(" ") + kinds[i]) != std::string::npos &&
             f->narration.find(" downs ") != std::string::npos;
    });
    CHECK(told == (shown ? 0 : 1));
    narrated += static_cast<int>(told);
  }
  CHECK(narrated > 0);
  // Narrations inside a scene are six frames apart at least.
  for (const SceneDirective& scene : script.scenes) {
    int last = -100;
    for (size_t i = 0; i < scene.frames.size(); ++i) {
      const FrameDirective& frame = scene.frames[i];
      if (frame.narration.empty() || frame.idiom == "exposition" || frame.idiom == "ending")
        continue;
      CHECK(static_cast<int>(i) - last >= 6);
      CHECK(frame.balloons.empty());
      last = static_cast<int>(i);
    }
  }
  const FrameDirective& last = *frames.back();
  REQUIRE(last.idiom == "ending");
  CHECK(last.caption == "In all, Green downed 13 foes and never fell. THE END");
}

// A busy story: fights, talk, pickups and a death, overlapping.
StoryFixture busyStory() {
  StoryFixture fixture(2400);
  fixture.entity("m2", "monster", "zombieman", 200, 200).entity("m3", "monster", "imp", -200, 100);
  fixture.entity("i1", "item", "shotgun", 40, 40);
  fixture.scene(0, 1200, "z1", {"m1", "blue", "m2", "m3"}).scene(1201, 2400, "z2", {"m2", "blue"});
  fixture.bump(100, 130, 170, 45)
      .bump(171, 190, 230, 35)
      .bump(300, 340, 420, 25)
      .bump(500, 520, 560, 15);
  fixture.bump(1300, 1350, 1420, 45).bump(1600, 1700, 1800, 28).bump(2100, 2200, 2300, 41);
  for (int t = 100; t < 1200; t += 30) {
    fixture.event(t, "shoot", t % 60 ? "green" : "m1", t % 60 ? "m1" : "green").weapon = "pistol";
    fixture.event(t + 3, "hit", t % 60 ? "green" : "m1", t % 60 ? "m1" : "green");
    fixture.move(t, "green", t / 10.0, 0);
  }
  fixture.say(335, "green", "blue", "Over here!").say(345, "blue", "green", "Coming.");
  fixture.event(515, "pickup", "green", "i1");
  fixture.event(1340, "kill", "green", "m2").weapon = "pistol";
  fixture.event(1341, "die", "m2", "green");
  fixture.event(1700, "shield", "green");
  fixture.kill(2200, "m3", "green");
  return fixture;
}

TEST_CASE("frames never go back in time within a scene and stay inside it") {
  const StoryFixture fixture = busyStory();
  for (int level = 1; level <= 4; ++level) {
    const DirectingScript script = direct(fixture, level);
    INFO("level " << level);
    for (const SceneDirective& scene : script.scenes) {
      for (size_t i = 0; i < scene.frames.size(); ++i) {
        CHECK(scene.frames[i].tick >= scene.start);
        CHECK(scene.frames[i].tick <= scene.end);
        if (i > 0) CHECK(scene.frames[i].tick >= scene.frames[i - 1].tick);
      }
    }
  }
}

TEST_CASE("a finer level of detail tells every event a coarser one tells") {
  const StoryFixture fixture = busyStory();
  using Told = std::tuple<int, std::string, std::string, int>;
  std::vector<std::set<Told>> told(5);
  std::vector<size_t> frames(5);
  for (int level = 1; level <= 4; ++level) {
    const DirectingScript script = direct(fixture, level);
    frames[level] = script.frameCount();
    // Every frame but the openings, which each level places before its own first event.
    for (const SceneDirective& scene : script.scenes)
      for (const FrameDirective& frame : scene.frames)
        if (frame.idiom != "exposition")
          told[level].insert({scene.number, frame.idiom, frame.main, frame.tick});
  }
  for (int level = 2; level <= 4; ++level) {
    INFO("level " << level);
    CHECK(frames[level] > frames[level - 1]);
    for (const Told& frame : told[level - 1]) {
      INFO("frame at tick " << std::get<3>(frame) << " of idiom " << std::get<1>(frame));
      CHECK(told[level].count(frame) == 1);
    }
  }
}

TEST_CASE("the point of view's death is told moment to moment: the blow, then the fall") {
  const DirectingScript script = direct(busyStory(), 1);
  const auto death = framesOf(script, "death");
  REQUIRE(death.size() == 3);
  const int step = death[1]->tick - death[0]->tick;
  CHECK(step > 0);
  for (size_t i = 1; i < death.size(); ++i) {
    CHECK(death[i]->tick - death[i - 1]->tick == Approx(step).margin(1));
    CHECK(death[i]->transition == Transition::kMoment);
  }
  CHECK(death.front()->tick == 2200);                       // the blow, then the fall
  CHECK(death.front()->caption == "The imp kills Green!");  // who did it, in words
}

TEST_CASE("a third death by the same killer is one small frame that says it struck again") {
  StoryFixture fixture(2400);
  fixture.scene(0, 2400, "z1", {"m1"})
      .bump(250, 300, 350, 45)
      .bump(900, 1000, 1100, 45)
      .bump(1700, 1800, 1900, 45);
  for (const int t : {300, 1000, 1800}) {
    fixture.kill(t, "m1", "green");
    fixture.event(t + 120, "spawn", "green");
  }
  const DirectingScript script = direct(fixture, 4);
  std::vector<std::vector<const FrameDirective*>> deaths;  // frames of each death, in order
  for (const FrameDirective* frame : framesOf(script, "death")) {
    if (isDeathBlow(*frame)) deaths.emplace_back();
    REQUIRE_FALSE(deaths.empty());
    deaths.back().push_back(frame);
  }
  REQUIRE(deaths.size() == 3);
  CHECK(deaths[0].size() > deaths[1].size());
  CHECK(deaths[1].size() == 2);
  CHECK(deaths[2].size() == 1);
  CHECK(deaths[0].front()->caption == "The imp kills Green!");
  CHECK_THAT(deaths[1].front()->caption, Catch::Matchers::EndsWith("The imp kills Green again!"));
  CHECK_THAT(deaths[2].front()->caption,
             Catch::Matchers::EndsWith("The imp kills Green yet again!"));
  CHECK(deaths[0].front()->hint == LayoutHint::kBig);
  CHECK(deaths[2].front()->hint == LayoutHint::kSmall);
  CHECK_FALSE(deaths[2].front()->peak);
  // The first is struck before it falls; the third is told by its blow alone.
  const auto striking = framesOf(script, "killed");
  auto struckBefore = [&](const FrameDirective* blow) {
    return std::any_of(striking.begin(), striking.end(), [&](const FrameDirective* frame) {
      return frame->tick < blow->tick && frame->tick >= blow->tick - 35;
    });
  };
  CHECK(struckBefore(deaths[0].front()));
  CHECK_FALSE(struckBefore(deaths[2].front()));
}

TEST_CASE("kills no picture showed before the death blow are said with it, first") {
  StoryFixture fixture = busyStory();
  fixture.entity("m4", "monster", "imp", -100, 50);
  fixture.event(2150, "kill", "green", "m4").weapon = "pistol";
  fixture.event(2151, "die", "m4", "green");
  const DirectingScript script = direct(fixture, 1);
  const auto death = framesOf(script, "death");
  REQUIRE(!death.empty());
  // The imp downed is not the one that kills Green: "another".
  CHECK(death.front()->caption == "Green downs an imp. Another imp kills Green!");
}

TEST_CASE("after the point of view's death the story says it respawns") {
  StoryFixture fixture(2000);
  fixture.entity("i1", "item", "shotgun", 40, 40);
  fixture.scene(0, 2000, "z1", {"m1"}).bump(250, 300, 350, 45).bump(900, 1000, 1100, 45);
  fixture.kill(300, "m1", "green");
  fixture.event(1000, "pickup", "green", "i1");
  const DirectingScript script = direct(fixture, 4);
  const FrameDirective* back = nullptr;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames)
      if (!back && frame.tick > 370) back = &frame;
  REQUIRE(back);
  CHECK(back->narration == "Green respawns.");
}

TEST_CASE("a point of view that comes back says so where it is first seen back on its feet") {
  StoryFixture fixture(2000);
  fixture.entity("i1", "item", "shotgun", 40, 40);
  fixture.scene(0, 2000, "z1", {"m1"}).bump(250, 300, 350, 45).bump(900, 1000, 1100, 45);
  fixture.kill(300, "m1", "green");
  fixture.event(420, "spawn", "green");
  fixture.event(1000, "pickup", "green", "i1");
  const DirectingScript script = direct(fixture, 4);
  const std::vector<const FrameDirective*> said = framesSayingRespawns(script);
  REQUIRE(said.size() == 1);
  CHECK_THAT(said[0]->narration + said[0]->caption, Catch::Matchers::Contains("Green respawns."));
  CHECK(said[0]->main == "green");
  CHECK(said[0]->tick > 420);  // after it spawns, not over its body
  CHECK(said[0]->tick <= 1000);
}

TEST_CASE("a sound that comes back in a book is lettered in its next variant") {
  DirectingScript script;
  SceneDirective scene;
  for (int i = 0; i < 4; ++i) {
    FrameDirective frame;
    frame.tick = i;
    frame.main = "green";
    frame.soundEffect = soundEffectFor("shotgun");
    scene.frames.push_back(frame);
  }
  scene.frames[2].continued = true;        // the same picture as the one before
  scene.frames[3].soundEffect = "SPLAT!";  // no variants
  script.scenes = {scene};
  varySoundEffects(script);
  const std::vector<FrameDirective>& frames = script.scenes[0].frames;
  CHECK(frames[0].soundEffect == soundEffectFor("shotgun"));
  CHECK(frames[1].soundEffect != frames[0].soundEffect);
  CHECK(frames[2].soundEffect == frames[1].soundEffect);
  CHECK(frames[3].soundEffect == "SPLAT!");
}

TEST_CASE("words said once the point of view is down are not said over a shot before it") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"blue", "m1"}).bump(150, 300, 450, 45);
  fixture.entity("m2", "monster", "zombieman", 200, 60);
  fixture.kill(296, "blue", "m2").weapon = "shotgun";  // Blue's own kill just before
  fixture.kill(300, "m1", "green");
  fixture.say(305, "blue", "green", "No! Green is down!");
  const DirectingScript script = direct(fixture, 4);
  const auto said = framesSaying(script, "No! Green is down!");
  REQUIRE(said.size() == 1);
  CHECK_FALSE(isShot(*said[0]));
  CHECK(said[0]->tick >= 300);
}

TEST_CASE("a point of view that dies twice comes back once after each death") {
  StoryFixture fixture(2400);
  fixture.scene(0, 2400, "z1", {"m1", "m2"})
      .bump(250, 300, 350, 45)
      .bump(600, 700, 800, 45)
      .bump(1100, 1200, 1300, 45)
      .bump(1700, 1800, 1900, 45);
  fixture.kill(300, "m1", "green");
  fixture.event(420, "spawn", "green");
  fixture.kill(1200, "m2", "green");
  fixture.event(1320, "spawn", "green");
  const DirectingScript script = direct(fixture, 4);
  const std::vector<const FrameDirective*> said = framesSayingRespawns(script);
  REQUIRE(said.size() == 2);
  CHECK(said[0]->tick > 420);
  CHECK(said[0]->tick < 1200);  // before the second death, not after it
  CHECK(said[1]->tick > 1320);
}

TEST_CASE("another player's words about its own kill are said over its shot") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"blue", "m1"}).bump(150, 300, 450, 45);
  fixture.kill(300, "blue", "m1").weapon = "shotgun";
  fixture.say(330, "blue", "green", "Down you go, imp!");
  const DirectingScript script = direct(fixture, 4);
  const auto saying = framesSaying(script, "Down you go, imp!");
  REQUIRE(saying.size() == 1);
  const FrameDirective* said = saying.front();
  CHECK(said->tick == 299);  // the moment before the imp falls
  CHECK(isShot(*said));
  CHECK(said->main == "blue");
  CHECK(said->secondary == std::vector<std::string>{"m1"});
  CHECK(said->soundEffect == soundEffectFor("shotgun"));
  CHECK(said->description == "Blue fires the shotgun at the imp");
  // And the imp is seen going down after it, with its cry.
  const auto falls = framesOf(script, "firing");
  const auto fall = std::find_if(falls.begin(), falls.end(), [](const FrameDirective* frame) {
    return frame->main == "m1" && frame->tick > 300;
  });
  REQUIRE(fall != falls.end());
  CHECK((*fall)->soundEffect == deathCryFor("imp"));
  CHECK((*fall)->secondary == std::vector<std::string>{"blue"});
}

TEST_CASE("a strong monster's fall is seen later than a weak one's, once it is going down") {
  StoryFixture fixture(900);
  fixture.entity("m2", "monster", "baron of hell", 300, 40, 1000);
  fixture.scene(0, 900, "z1", {"m1", "m2"}).bump(150, 300, 450, 45).bump(500, 600, 750, 45);
  fixture.event(299, "shoot", "green", "m1").weapon = "shotgun";
  fixture.kill(300, "green", "m1").weapon = "shotgun";
  fixture.event(599, "shoot", "green", "m2").weapon = "shotgun";
  fixture.kill(600, "green", "m2").weapon = "shotgun";
  const DirectingScript script = direct(fixture, 4);
  std::map<std::string, int> fallTick;
  for (const FrameDirective* frame : framesOf(script, "firing"))
    if (!isShot(*frame) && frame->transition != Transition::kMoment)
      fallTick.try_emplace(frame->main, frame->tick);
  REQUIRE(fallTick.count("m1"));
  REQUIRE(fallTick.count("m2"));
  CHECK(fallTick["m2"] - 600 == 2 * (fallTick["m1"] - 300));
}

TEST_CASE("a warning shows the speaker and the monster it names") {
  StoryFixture fixture(600);
  fixture.entity("m2", "monster", "heavy weapon dude", 300, 40);
  fixture.scene(0, 600, "z1", {"blue", "m2"}).bump(150, 300, 450, 45);
  fixture.say(300, "blue", "green", "Heavy weapon dude ahead!");
  const DirectingScript script = direct(fixture, 4);
  const auto saying = framesSaying(script, "Heavy weapon dude ahead!");
  REQUIRE(saying.size() == 1);
  CHECK(saying[0]->main == "blue");
  REQUIRE_FALSE(saying[0]->secondary.empty());
  CHECK(saying[0]->secondary.front() == "m2");
  CHECK_FALSE(saying[0]->frontView);

  SECTION("said in a fight, it keeps its own picture instead of going over a shot") {
    fixture.event(290, "shoot", "green", "m1").weapon = "shotgun";
    fixture.kill(292, "green", "m1").weapon = "shotgun";
    fixture.say(296, "green", "blue", "Heavy weapon dude ahead!");
    const DirectingScript fight = direct(fixture, 4);
    const auto said = framesSaying(fight, "Heavy weapon dude ahead!");
    INFO(formatDirecting(fight));
    REQUIRE_FALSE(said.empty());
    for (const FrameDirective* frame : said) {
      CHECK_FALSE(isShot(*frame));
      CHECK(std::find(frame->secondary.begin(), frame->secondary.end(), "m2") !=
            frame->secondary.end());
    }
  }
}

TEST_CASE("the book's first caption opens with the level's name in its WAD") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"blue"}).bump(150, 300, 450, 45);
  fixture.say(300, "green", "blue", "Stay close.");
  DirectorConfig config;
  config.level = 4;
  config.levelName = "Waste Disposal";
  const DirectingScript named = directStory(fixture.story(), fixture.session(), config);
  const DirectingScript plain = direct(fixture, 4);
  REQUIRE_FALSE(plain.scenes.empty());
  const std::string& opening = plain.scenes.front().frames.front().caption;
  REQUIRE_FALSE(opening.empty());
  CHECK(named.scenes.front().frames.front().caption == "Waste Disposal — " + opening);
}

TEST_CASE("a line that names the kind shot at names it: no caption says it again") {
  const Session session = StoryFixture(600).session();
  FrameDirective shot;
  shot.idiom = "firing";
  shot.transition = Transition::kSubject;
  shot.main = "green";
  shot.secondary = {"m1"};
  FrameDirective said = shot, later = shot, plain = shot;
  said.balloons.push_back({"green", "blue", "Contact! An imp!", BalloonKind::kShout});
  DirectingScript script;
  SceneDirective scene;
  scene.frames = {said, later};
  script.scenes = {scene};
  nameOnFirstAppearance(script, session);
  CHECK(script.scenes[0].frames[1].caption.empty());
  // Without the line, the first shot at an imp names it.
  script.scenes[0].frames = {plain};
  nameOnFirstAppearance(script, session);
  CHECK(script.scenes[0].frames[0].caption == "Green opens fire on an imp.");
}

TEST_CASE("places are named without the numbers that tell them apart on the map") {
  CHECK(placeName("the north slime pit 5") == "the north slime pit");
  CHECK(placeName("the north slime pit") == "the north slime pit");
  CHECK(placeName("room 101b") == "room 101b");
  CHECK(placeName("42") == "42");
}

TEST_CASE("words just after another player falls have its body in the picture") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"blue", "m1"}).bump(150, 300, 450, 45);
  fixture.kill(300, "m1", "blue");
  fixture.say(330, "green", "blue", "No! Blue is down!");
  const DirectingScript script = direct(fixture, 4);
  const auto said = framesSaying(script, "No! Blue is down!");
  REQUIRE(said.size() == 1);
  CHECK(std::find(said[0]->secondary.begin(), said[0]->secondary.end(), "blue") !=
        said[0]->secondary.end());
  CHECK(said[0]->narration == "The imp kills Blue!");  // who did it, which no picture showed

  SECTION("where it is seen back, the story says it respawned") {
    StoryFixture back(900);
    back.scene(0, 900, "z1", {"blue", "m1"}).bump(150, 300, 450, 45).bump(550, 650, 800, 45);
    back.kill(300, "m1", "blue");
    back.say(330, "green", "blue", "No! Blue is down!");
    back.event(400, "spawn", "blue");
    back.say(650, "blue", "green", "Miss me?");
    const auto again = framesSaying(direct(back, 4), "Miss me?");
    REQUIRE(again.size() == 1);
    CHECK_THAT(again[0]->narration + again[0]->caption,
               Catch::Matchers::Contains("Blue respawns."));
  }

  SECTION("words that do not name it say nothing of its death") {
    StoryFixture other(600);
    other.scene(0, 600, "z1", {"blue", "m1"}).bump(150, 300, 450, 45);
    other.kill(300, "m1", "blue");
    other.say(330, "green", "blue", "Show-off.");
    const auto joke = framesSaying(direct(other, 4), "Show-off.");
    REQUIRE(joke.size() == 1);
    CHECK(joke[0]->narration.empty());
  }
}

TEST_CASE("the point of view's own words about its kill keep their frame") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"m1"}).bump(150, 300, 450, 45);
  fixture.kill(300, "green", "m1").weapon = "shotgun";
  fixture.say(330, "green", "blue", "Scratch one imp!");
  const DirectingScript script = direct(fixture, 4);
  int shots = 0;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames)
      shots += isShot(frame) && frame.main == "green";
  CHECK(framesSaying(script, "Scratch one imp!").size() == 1);
  CHECK(shots == 1);  // the kill's own shot, not a second one for the words
}

TEST_CASE("a shielded point of view is shown in first person") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"m1"}).bump(200, 250, 300, 45);
  fixture.event(180, "shield", "green").on = true;
  const Session session = shieldedFrom(fixture, 180);
  DirectorConfig config;
  config.level = 2;
  const DirectingScript script = directStory(fixture.story(), session, config);
  const auto frames = framesOf(script, "shielded");
  REQUIRE(frames.size() == 2);
  for (const FrameDirective* frame : frames) {
    CHECK(frame->shot == Shot::kFirstPerson);
    CHECK(frame->main == "green");
  }
}

TEST_CASE(
    "a long shield is seen through the eyes once in a while, and the fights in it as fights") {
  StoryFixture fixture(1200);
  fixture.scene(0, 1200, "z1", {"m1"})
      .bump(200, 250, 300, 45)
      .bump(420, 450, 480, 45)
      .bump(900, 950, 1000, 45);
  fixture.event(180, "shield", "green").on = true;
  fixture.event(450, "shoot", "green", "m1").weapon = "shotgun";
  fixture.event(452, "hit", "green", "m1").damage = 30;
  const Session session = shieldedFrom(fixture, 180);
  DirectorConfig config;
  config.level = 4;
  const DirectingScript script = directStory(fixture.story(), session, config);
  std::set<int> looks;  // peaks looked at through the eyes
  for (const FrameDirective* frame : framesOf(script, "shielded"))
    looks.insert(frame->tick < 600 ? 0 : 1);
  CHECK(looks == std::set<int>{0, 1});  // 250 and 450 are one look; 950 is ten seconds on
  CHECK(framesOf(script, "shielded").size() == 4);
  CHECK_FALSE(framesOf(script, "firing").empty());  // the shot at 450 is told as a shot
}

TEST_CASE("a peak with many entities is one wide frame of the point between them") {
  StoryFixture fixture(600);
  fixture.entity("m2", "monster", "imp", 100, 300).entity("m3", "monster", "imp", -100, 300);
  fixture.scene(0, 600, "z1", {"m1", "m2", "m3", "blue"}).bump(200, 250, 300, 45);
  const DirectingScript script = direct(fixture, 2);
  const auto frames = framesOf(script, "melee");
  REQUIRE(frames.size() == 1);
  CHECK(frames[0]->shot == Shot::kWide);
  CHECK(frames[0]->main.empty());
  REQUIRE(frames[0]->point);
  CHECK(frames[0]->secondary.size() == 4);  // green and the three imps; blue is too far off
  CHECK(frames[0]->tick == 250);
}

TEST_CASE("the same shot of the same subject is not repeated back to back") {
  for (int level = 1; level <= 4; ++level) {
    const DirectingScript script = direct(busyStory(), level);
    for (const SceneDirective& scene : script.scenes) {
      for (size_t i = 1; i < scene.frames.size(); ++i) {
        const FrameDirective& a = scene.frames[i - 1];
        const FrameDirective& b = scene.frames[i];
        if (b.continued || b.transition == Transition::kMoment || b.shot == Shot::kFirstPerson)
          continue;
        INFO("level " << level << ", tick " << b.tick);
        CHECK_FALSE((a.shot == b.shot && a.main == b.main));
      }
    }
  }
}

TEST_CASE("a new kind of event gets an idiom by adding a row to the table") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"blue"}).bump(200, 250, 300, 45);
  fixture.event(240, "wave", "green", "blue");
  DirectorConfig config;
  config.level = 2;
  Idiom wave;
  wave.name = "greeting";
  wave.kind = "wave";
  wave.frames.push_back({Anchor::kEvent, 0, Role::kActor, Role::kTarget, Shot::kMedium,
                         Transition::kSubject, LayoutHint::kNeutral, false,
                         "{actor} waves at {target}"});
  config.idioms.insert(config.idioms.begin(), wave);
  const DirectingScript script = directStory(fixture.story(), fixture.session(), config);
  const auto frames = framesOf(script, "greeting");
  REQUIRE(frames.size() == 1);
  CHECK(frames[0]->description == "Green waves at Blue");
  CHECK(frames[0]->tick == 240);
}

TEST_CASE("a point of view the session lacks is an input error") {
  StoryFixture fixture(100);
  scener::ScenedStory story = fixture.story();
  story.pov = "red";
  CHECK_THROWS_WITH(directStory(story, fixture.session(), {}),
                    Catch::Contains("fixture-scened.xml") && Catch::Contains("'red'"));
}

// Every frame of the script at a tick within `reach` of t.
std::vector<const FrameDirective*> framesNear(const DirectingScript& script, int t, int reach) {
  std::vector<const FrameDirective*> found;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames)
      if (std::abs(frame.tick - t) <= reach && frame.idiom != "exposition") found.push_back(&frame);
  return found;
}

bool shows(const FrameDirective& frame, const std::string& id) {
  return frame.main == id ||
         std::find(frame.secondary.begin(), frame.secondary.end(), id) != frame.secondary.end();
}

TEST_CASE("the detailed level tells every key beat, even one outside every interesting event") {
  StoryFixture fixture(3000);
  fixture.entity("m2", "monster", "zombieman", 300, 0).entity("i1", "item", "shotgun", 50, 50);
  fixture.entity("i2", "item", "clip", 60, 60);
  fixture.scene(0, 400, "z1", {"m1"}).bump(90, 105, 130, 45);
  fixture.event(100, "shoot", "green", "m1").weapon = "pistol";
  // Quiet as far as the smoothed l goes, and in no scene of the story.
  fixture.event(1500, "pickup", "green", "i1");
  fixture.event(1600, "pickup", "green", "i2");
  fixture.event(2000, "shoot", "green", "m2").weapon = "shotgun";
  fixture.event(2002, "kill", "green", "m2").weapon = "shotgun";
  fixture.say(2500, "blue", "green", "Nice shot.");
  const DirectingScript detailed = direct(fixture, 4);
  const auto pickup = framesNear(detailed, 1500, 35);
  REQUIRE(pickup.size() == 1);
  CHECK(pickup[0]->idiom == "pickup");
  CHECK(shows(*pickup[0], "i1"));
  CHECK(pickup[0]->tick < 1500);                  // the shotgun still lies there
  CHECK(framesNear(detailed, 1600, 35).empty());  // a clip is no key beat
  const auto kill = framesNear(detailed, 2001, 35);
  REQUIRE(kill.size() == 2);  // the shot and the fall
  CHECK(kill[0]->main == "green");
  CHECK(kill[1]->main == "m2");
  const auto line = framesNear(detailed, 2500, 35);
  REQUIRE(line.size() == 1);
  REQUIRE(line[0]->balloons.size() == 1);
  CHECK(line[0]->balloons[0].text == "Nice shot.");
  // Beats outside the story's scenes get scenes of their own, in time order, apart.
  for (size_t i = 1; i < detailed.scenes.size(); ++i)
    CHECK(detailed.scenes[i - 1].end < detailed.scenes[i].start);
  // Later stages read it back.
  CHECK(parseDirecting(formatDirecting(detailed), "d.xml") == detailed);
}

TEST_CASE("the highlights are the strongest beats of the whole session, not its first burst") {
  StoryFixture fixture(7000);
  fixture.scene(0, 600, "z1", {"m1"}).bump(90, 105, 130, 45);
  for (int i = 0; i < 8; ++i) {  // a burst of kills at the start
    const std::string victim = "k" + std::to_string(i);
    fixture.entity(victim, "monster", "zombieman", 100 + 20 * i, 0);
    fixture.event(100 + 50 * i, "shoot", "green", victim).weapon = "pistol";
    fixture.event(102 + 50 * i, "kill", "green", victim).weapon = "pistol";
  }
  for (int t = 1500; t <= 6500; t += 1000) fixture.say(t, "blue", "green", "Still there?");
  fixture.entity("k9", "monster", "imp", 0, 300);
  fixture.event(4200, "shoot", "green", "k9").weapon = "shotgun";
  fixture.event(4203, "kill", "green", "k9").weapon = "shotgun";
  const DirectingScript highlights = direct(fixture, 1);
  int first = 7000, last = 0;
  size_t frames = 0;
  for (const SceneDirective& scene : highlights.scenes) {
    for (const FrameDirective& frame : scene.frames) {
      first = std::min(first, frame.tick);
      last = std::max(last, frame.tick);
      ++frames;
    }
  }
  CHECK(last - first >= 0.6 * (6500 - 100));            // spread over the span of the beats
  CHECK(frames <= 24);                                  // two pages at most
  CHECK(framesNear(highlights, 4201, 35).size() == 2);  // the late kill beats a line
  // Each finer level tells more of the burst, down to every kill.
  std::vector<size_t> burst(5);
  for (int level = 1; level <= 4; ++level) {
    const DirectingScript script = direct(fixture, level);
    std::set<std::string> down;
    for (const FrameDirective* frame : framesNear(script, 300, 250)) {
      for (int i = 0; i < 8; ++i)
        if (frame->idiom == "firing" && shows(*frame, "k" + std::to_string(i)))
          down.insert("k" + std::to_string(i));
    }
    burst[level] = down.size();
  }
  CHECK(burst[1] >= 1);
  CHECK(burst[1] < burst[3]);
  CHECK(burst[4] == 8);
}

TEST_CASE("a line goes over a frame after it rather than one as near before it") {
  CHECK(talkDistance(110, 100) < talkDistance(95, 100));  // 10 after beats 5 before
  CHECK(talkDistance(100, 100) == 0);
  CHECK(talkDistance(97, 100) == 9);
}

TEST_CASE("a line said during a fight is a balloon on the fight's frame, not frames of its own") {
  StoryFixture fixture(3000);
  fixture.entity("m2", "monster", "zombieman", 300, 0);
  fixture.scene(0, 400, "z1", {"m1"}).bump(90, 105, 130, 45);
  fixture.event(100, "shoot", "green", "m1").weapon = "pistol";
  fixture.event(2000, "shoot", "green", "m2").weapon = "shotgun";
  fixture.event(2002, "kill", "green", "m2").weapon = "shotgun";
  fixture.say(2010, "green", "blue", "Got one!");
  const DirectingScript detailed = direct(fixture, 4);
  CHECK(framesOf(detailed, "conversation").empty());
  const auto fight = framesNear(detailed, 2005, 35);
  REQUIRE(fight.size() == 2);
  int balloons = 0;
  for (const FrameDirective* frame : fight) {
    for (const BalloonDirective& balloon : frame->balloons) {
      CHECK(balloon.speaker == "green");
      CHECK(balloon.text == "Got one!");
      CHECK(shows(*frame, "green"));
      ++balloons;
    }
  }
  CHECK(balloons == 1);
}

// Frames within a second (35 ticks) of each of the ticks, on average.
double framesPerKill(const DirectingScript& script, const std::vector<int>& kills) {
  size_t frames = 0;
  for (const int kill : kills) frames += framesNear(script, kill, 34).size();
  return static_cast<double>(frames) / static_cast<double>(kills.size());
}

TEST_CASE("a run of kills is told by each kill's shot and fall, without the rest of the fight") {
  StoryFixture fixture(1000);
  fixture.scene(0, 1000, "z1", {"m1"}).bump(150, 300, 450, 45);
  std::vector<int> kills;
  for (int i = 0; i < 5; ++i) {  // a kill every 40 ticks, with hits that kill nobody between
    const std::string victim = "k" + std::to_string(i);
    const int t = 200 + 40 * i;
    fixture.entity(victim, "monster", "zombieman", 200 + 30 * i, 50);
    fixture.event(t, "shoot", "green", victim).weapon = "shotgun";
    fixture.event(t + 2, "kill", "green", victim).weapon = "shotgun";
    fixture.event(t + 20, "shoot", "green", "m1").weapon = "shotgun";
    fixture.event(t + 22, "hit", "green", "m1").damage = 10;
    kills.push_back(t + 2);
  }
  fixture.event(250, "pickup", "green", "m1");  // nothing worth a frame in the fight
  for (const int level : {2, 4}) {
    const DirectingScript script = direct(fixture, level);
    INFO("level " << level);
    const auto fight = framesNear(script, 280, 150);
    for (const FrameDirective* frame : fight) {
      CHECK(frame->idiom == "firing");
      CHECK(frame->main != "m1");  // the hits that kill nobody are left out
    }
    CHECK(framesPerKill(script, kills) <= 3.0);
  }
  const DirectingScript detailed = direct(fixture, 4);
  for (int i = 0; i < 5; ++i) {
    const std::string victim = "k" + std::to_string(i);
    const int kill = kills[static_cast<size_t>(i)];
    // Its shot: the killer and the victim in one frame before the kill; then its fall.
    const auto shot = framesNear(detailed, kill - 18, 17);
    CHECK(std::any_of(shot.begin(), shot.end(), [&](const auto* f) {
      return f->tick < kill && f->main == "green" && shows(*f, victim) && !f->soundEffect.empty();
    }));
    const auto fall = framesNear(detailed, kill + 17, 17);
    CHECK(std::any_of(fall.begin(), fall.end(), [&](const auto* f) {
      return f->tick >= kill && f->main == victim && f->description == "The zombieman goes down";
    }));
  }
  CHECK(framesOf(detailed, "firing").size() == 10);  // five shots and five falls
}

TEST_CASE("a monster kind is named at the first shot at it, an item in the panel it is taken") {
  StoryFixture fixture(1000);
  fixture.scene(0, 1000, "z1", {"m1"}).bump(150, 300, 700, 45);
  fixture.entity("k1", "monster", "imp", 300, 0).entity("k2", "monster", "imp", 0, 300);
  fixture.entity("w", "item", "super shotgun", 100, 100);
  fixture.event(300, "kill", "green", "k1").weapon = "pistol";
  fixture.event(500, "pickup", "green", "w");
  fixture.event(700, "kill", "green", "k2").weapon = "super shotgun";
  const DirectingScript script = direct(fixture, 4);
  std::vector<std::string> captions;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames)
      if (!frame.caption.empty() && frame.idiom != "ending") captions.push_back(frame.caption);
  CHECK(captions == std::vector<std::string>{"Green, in the courtyard…",
                                             "Green opens fire on an imp.",
                                             "Green grabs a super shotgun!"});
}

TEST_CASE("the story ends with the point of view's last moment and the tally of the session") {
  StoryFixture fixture(1000);
  fixture.scene(0, 600, "z1", {"m1"}).bump(150, 300, 350, 45);
  fixture.event(300, "kill", "green", "m1").weapon = "chaingun";
  fixture.event(320, "pickup", "green", "m1");
  fixture.event(400, "kill", "blue", "m1");
  fixture.event(410, "kill", "blue", "m1");
  for (const int level : {1, 4}) {
    const DirectingScript script = direct(fixture, level);
    REQUIRE(!script.scenes.empty());
    const FrameDirective& last = script.scenes.back().frames.back();
    CHECK(last.idiom == "ending");
    CHECK(last.main == "green");
    CHECK(last.hint == LayoutHint::kBig);
    CHECK(last.tick == 1000);
    CHECK(last.caption == "In all, Green downed 1 foe and never fell. Blue downed 2. THE END");
    CHECK(script.scenes.back().end >= last.tick);
  }
}

// At level 4: Green kills an imp, then a baron of hell (1000 health), then takes a power-up.
DirectingScript directBaronStory() {
  StoryFixture fixture(1000);
  fixture.scene(0, 1000, "z1", {"m1"}).bump(150, 300, 700, 45);
  fixture.entity("baron", "monster", "baron of hell", 300, 0);
  fixture.event(300, "kill", "green", "m1").weapon = "shotgun";
  fixture.event(500, "kill", "green", "baron").weapon = "rocket launcher";
  fixture.event(700, "shield", "green").on = true;
  Session session = fixture.session();
  session.entities[static_cast<size_t>(session.findEntity("baron"))].initial.health = 1000;
  DirectorConfig config;
  config.level = 4;
  return directStory(fixture.story(), session, config);
}

TEST_CASE("the frames where a scene peaks are big: the strongest kill's fall, a power-up") {
  const DirectingScript script = directBaronStory();
  for (const SceneDirective& scene : script.scenes) {
    for (const FrameDirective& frame : scene.frames) {
      INFO(frame.tick << " " << frame.description);
      const bool peak = (frame.main == "baron" && !isShot(frame)) || frame.idiom == "shield" ||
                        frame.idiom == "exposition" || frame.idiom == "ending";
      CHECK((frame.hint == LayoutHint::kBig) == peak);
    }
  }
}

TEST_CASE("a short book's one peak is its strongest kill's shot and fall") {
  const DirectingScript script = directBaronStory();
  std::vector<const FrameDirective*> frames;
  for (const SceneDirective& scene : script.scenes)
    for (const FrameDirective& frame : scene.frames) frames.push_back(&frame);
  REQUIRE(frames.size() > 4);
  REQUIRE(frames.size() < 24);  // a book of two pages' frames or fewer: one peak
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameDirective& frame = *frames[i];
    INFO(frame.tick << " " << frame.description);
    const bool baron =
        frame.main == "baron" ||
        (isShot(frame) && frame.secondary.size() == 1 && frame.secondary.front() == "baron" &&
         i + 1 < frames.size() && frames[i + 1]->main == "baron" && !isShot(*frames[i + 1]));
    CHECK(frame.peak == baron);
  }
}

TEST_CASE("the point of view's death blow and its first fall are peaks, the rest of it not") {
  const DirectingScript script = direct(busyStory(), 1);
  const auto death = framesOf(script, "death");
  REQUIRE(death.size() == 3);
  CHECK(death[0]->peak);
  CHECK(death[1]->peak);
  CHECK_FALSE(death[2]->peak);
}

TEST_CASE("a shot's outcome is a fall only where its subject dies within a second of it") {
  StoryFixture fixture(1000);
  fixture.scene(0, 1000, "z1", {"m1"}).bump(150, 300, 450, 45);
  fixture.event(300, "kill", "green", "m1").weapon = "pistol";
  FrameDirective outcome;
  outcome.idiom = "firing";
  outcome.main = "m1";
  outcome.transition = Transition::kAction;
  outcome.tick = 306;
  CHECK(isFall(outcome, fixture.session()));
  outcome.tick = 100;  // hurt, long before it dies
  CHECK_FALSE(isFall(outcome, fixture.session()));
  outcome.tick = 306;
  outcome.transition = Transition::kSubject;  // the shot itself
  CHECK_FALSE(isFall(outcome, fixture.session()));
}

TEST_CASE("the strongest monster's fall is said where it happens, as the title promised") {
  const DirectingScript script = directBaronStory();
  int said = 0;
  for (const SceneDirective& scene : script.scenes) {
    for (const FrameDirective& frame : scene.frames) {
      const bool fall = frame.main == "baron" && frame.idiom == "firing" && !isShot(frame);
      CHECK((frame.caption == "Green brings down the baron of hell!") == fall);
      said += fall;
    }
  }
  CHECK(said == 1);
}

TEST_CASE("no kill is told by a body alone: a kill with no shot in the log is framed with one") {
  StoryFixture fixture(600);
  fixture.scene(0, 600, "z1", {"m1"}).bump(150, 300, 350, 45);
  fixture.event(300, "kill", "green", "m1").weapon = "chaingun";
  const DirectingScript detailed = direct(fixture, 4);
  const auto fight = framesNear(detailed, 300, 35);
  REQUIRE(fight.size() == 2);
  CHECK(fight[0]->tick == 299);
  CHECK(fight[0]->main == "green");
  CHECK(fight[0]->secondary == std::vector<std::string>{"m1"});
  CHECK(fight[0]->soundEffect == soundEffectFor("chaingun"));
  CHECK(fight[0]->description == "Green fires the chaingun at the imp");
  CHECK(fight[1]->tick > 300);
  CHECK(fight[1]->main == "m1");
  CHECK(fight[1]->description == "The imp goes down");
  CHECK(fight[1]->soundEffect == deathCryFor("imp"));  // its cry, lettered at it
  CHECK(isShot(*fight[0]));
  CHECK_FALSE(isShot(*fight[1]));
}

TEST_CASE(
    "kills close together go down in one frame, and a line said by the shooter is a balloon") {
  StoryFixture fixture(1000);
  fixture.scene(0, 1000, "z1", {"m1"}).bump(150, 230, 350, 45);
  std::vector<int> kills;
  for (int i = 0; i < 3; ++i) {
    const std::string victim = "k" + std::to_string(i);
    fixture.entity(victim, "monster", "imp", 200 + 30 * i, 50);
    fixture.event(200 + 6 * i, "shoot", "green", victim).weapon = "chaingun";
    fixture.event(202 + 6 * i, "kill", "green", victim).weapon = "chaingun";
    kills.push_back(202 + 6 * i);
  }
  fixture.say(208, "green", "blue", "Eat this!");
  fixture.say(240, "blue", "green", "Behind you!");
  const DirectingScript detailed = direct(fixture, 4);
  const auto fight = framesNear(detailed, 220, 60);
  REQUIRE(fight.size() == 3);  // the shot, all three down, and Blue, who is in neither
  CHECK(fight[0]->main == "green");
  REQUIRE(fight[0]->balloons.size() == 1);
  CHECK(fight[0]->balloons[0].text == "Eat this!");  // said over the shot
  for (int i = 0; i < 3; ++i) CHECK(shows(*fight[1], "k" + std::to_string(i)));
  CHECK(fight[1]->description == "Three imps go down");
  CHECK(fight[2]->idiom == "conversation");
  CHECK(fight[2]->main == "blue");
  CHECK(framesPerKill(detailed, kills) <= 3.0);
}

TEST_CASE("a line that calls its addressee by name is not said over a shot at another") {
  StoryFixture fixture(1000);
  fixture.scene(0, 1000, "z1", {"m1"}).bump(150, 230, 350, 45);
  fixture.entity("k0", "monster", "imp", 200, 50);
  fixture.event(200, "shoot", "green", "k0").weapon = "chaingun";
  fixture.event(202, "kill", "green", "k0").weapon = "chaingun";
  fixture.say(204, "green", "blue", "There you are, Blue!");
  const DirectingScript detailed = direct(fixture, 4);
  const auto said = framesSaying(detailed, "There you are, Blue!");
  REQUIRE(said.size() == 1);
  CHECK_FALSE(isShot(*said[0]));
}

TEST_CASE(
    "only the first death is told moment to moment; the highlights prefer kills to deaths after "
    "it") {
  StoryFixture fixture(6000);
  fixture.scene(0, 6000, "z1", {"m1"});
  for (const int t : {1000, 3000, 5000}) fixture.event(t, "die", "green", "m1");
  fixture.entity("k1", "monster", "zombieman", 300, 0).entity("k2", "monster", "zombieman", 0, 300);
  fixture.event(2990, "shoot", "green", "k1").weapon = "pistol";
  fixture.event(2992, "kill", "green", "k1").weapon = "pistol";
  fixture.event(4990, "shoot", "green", "k2").weapon = "pistol";
  fixture.event(4992, "kill", "green", "k2").weapon = "pistol";
  DirectorConfig config;
  config.level = 4;
  const DirectingScript detailed = directStory(fixture.story(), fixture.session(), config);
  CHECK(framesNear(detailed, 980, 50).size() == 4);
  size_t later = 0;
  for (const FrameDirective* frame : framesOf(detailed, "death")) later += frame->tick > 2000;
  CHECK(later == 4);  // two moments for each later death
  config.level = 1;
  config.highlightWindows = 3;
  const DirectingScript highlights = directStory(fixture.story(), fixture.session(), config);
  for (const FrameDirective* frame : framesOf(highlights, "death")) CHECK(frame->tick < 2000);
  CHECK(!framesOf(highlights, "firing").empty());
}

TEST_CASE("a session of endless talk gives a bounded book, level 1 its highlights") {
  StoryFixture fixture(40'000);
  fixture.scene(0, 40'000, "z1", {"blue"});
  for (int i = 0; i < 2000; ++i) {
    const bool green = i % 2 == 0;
    fixture.say(20 + 20 * i, green ? "green" : "blue", green ? "blue" : "green",
                "Line " + std::to_string(i) + ".");
  }
  DirectorConfig config;
  for (const int level : {1, 2, 4}) {
    const DirectingScript script = direct(fixture, level);
    INFO("level " << level);
    CHECK(script.frameCount() <= config.maxFrames[static_cast<size_t>(level - 1)] +
                                     config.conversationLines[static_cast<size_t>(level - 1)]);
    CHECK(script.frameCount() > 10);
  }
  // Level 1: the strongest line of each of six stretches, with the few lines around it.
  CHECK(direct(fixture, 1).frameCount() <= 6 * (config.conversationLines[0] + 1));
}

}  // namespace
}  // namespace gamecomic::director
