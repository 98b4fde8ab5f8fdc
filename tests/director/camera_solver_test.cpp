// The camera solver with neither GL nor a WAD: a synthetic room (tests/world/wad_builder.h) and
// synthetic views (tests/support/synthetic_views.h), so each rule of Figure 7 is checked alone.
#include "director/camera_solver.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>

#include "support/synthetic_log.h"
#include "support/synthetic_views.h"
#include "world/map.h"
#include "world/spatial.h"
#include "world/wad_builder.h"

namespace gamecomic::director {
namespace {

// The 512x512 room of wad_builder.h, with its raised 128x128 box in the middle.
world::World roomWorld() {
  const world::testing::SyntheticMap source;
  world::World world;
  world.map = world::readMap(
      world::Wad::fromBytes("room.wad", world::testing::makeWad(source.lumps())), "MAP01");
  world.spatial = world::Spatial(world.map);
  world.motions = world::sectorMotions(world.map);
  return world;
}

// Green in the south-west of the room facing east, an imp in the south-east facing west.
Session roomSession() {
  Session session;
  session.source = "room.xml";
  session.world.map = "MAP01";
  session.entities = {testing::entityAt("green", "player", 100, 100, 0),
                      testing::entityAt("imp", "monster", 420, 100, 180)};
  return session;
}

FrameDirective frameOf(const std::string& main, Shot shot,
                       std::vector<std::string> secondary = {}) {
  FrameDirective frame;
  frame.main = main;
  frame.shot = shot;
  frame.secondary = std::move(secondary);
  return frame;
}

// Green's script of one scene of these frames.
DirectingScript scriptOf(std::vector<FrameDirective> frames) {
  DirectingScript script;
  script.pov = "green";
  SceneDirective scene;
  scene.frames = std::move(frames);
  script.scenes = {scene};
  return script;
}

// Whether two poses look from the same eye (where they look and how wide may differ).
bool sameEye(const CameraPose& a, const CameraPose& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

struct Solver {
  explicit Solver(Session session = roomSession()) : session(std::move(session)) {}
  world::World world = roomWorld();
  Session session;
  testing::SyntheticViews views{session};
  CameraSolver solver{world, session, views};
};

TEST_CASE("a medium shot is taken from inside the room and shows its main entity whole") {
  Solver s;
  SceneMemory memory{"green", {}};
  const CameraSolution solution = s.solver.solve(frameOf("green", Shot::kMedium), memory, {});
  REQUIRE(solution.chosen >= 0);
  const CandidateCamera& chosen = solution.candidates[static_cast<size_t>(solution.chosen)];
  CHECK(chosen.usable);
  CHECK(s.world.spatial.sectorAt(glm::dvec2(solution.camera.position)) == 0);
  CHECK(solution.pose.mainPixels > 0);
  CHECK_FALSE(solution.pose.mainCut);
  CHECK(solution.candidates.size() == 18);
}

// The share of a picture of the classic style's panel shape (537x656) that an entity's box
// covers, seen from a camera.
double boxShareOf(testing::SyntheticViews& views, const Camera& camera, int entity) {
  FrameRequest request;
  request.width = 537;
  request.height = 656;
  request.buffers = kIdBuffer;
  FrameBuffers buffers;
  views.renderInto(camera, 0, -1, request, buffers);
  int x0 = buffers.width, y0 = buffers.height, x1 = -1, y1 = -1;
  for (int y = 0; y < buffers.height; ++y) {
    for (int x = 0; x < buffers.width; ++x) {
      if (buffers.ids[static_cast<size_t>(y) * buffers.width + x] !=
          static_cast<uint32_t>(entity) + 1)
        continue;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return 0;
  return static_cast<double>(x1 - x0 + 1) * (y1 - y0 + 1) / (buffers.width * buffers.height);
}

TEST_CASE("the point of view's death blow keeps its killer in the picture") {
  const Session session = roomSession();
  world::World world = roomWorld();
  testing::SyntheticViews views{session};
  CameraSolver solver{world, session, views, solverConfigFor(537, 656)};
  for (const Shot shot : {Shot::kMedium, Shot::kLong}) {
    FrameDirective blow = frameOf("green", shot, {"imp"});
    blow.idiom = "death";
    blow.transition = Transition::kSubject;
    SceneMemory memory{"green", {}};
    const Camera camera = solver.solve(blow, memory, {}).camera;
    CAPTURE(shotName(shot));
    // The one striking, seen over its shoulder, and the one struck no speck behind it (keeping
    // all of the killer's box left Green at 1.6% of the picture).
    CHECK(boxShareOf(views, camera, 1) > 0);
    CHECK(boxShareOf(views, camera, 0) >= 0.05);
  }
}

TEST_CASE("a camera keeps clear of what the frame does not show filling its picture") {
  // Where the camera stands for a medium shot of Green in an empty room.
  Session alone = roomSession();
  Solver first(alone);
  SceneMemory memory{"green", {}};
  const Camera free = first.solver.solve(frameOf("green", Shot::kMedium), memory, {}).camera;
  // A barrel on the floor just before that lens, off the line to Green.
  const glm::dvec2 green{100, 100}, lens = glm::dvec2(free.position);
  const glm::dvec2 across = glm::normalize(glm::dvec2(-(lens - green).y, (lens - green).x));
  const glm::dvec2 at = glm::mix(green, lens, 0.7) + across * 24.0;
  Session cluttered = roomSession();
  cluttered.entities.push_back(testing::entityAt("barrel", "item", at.x, at.y, 0));
  Solver second(cluttered);
  const int barrel = static_cast<int>(cluttered.entities.size()) - 1;
  CHECK(boxShareOf(second.views, free, barrel) > 0.2);  // it would fill that picture
  SceneMemory again{"green", {}};
  const Camera moved = second.solver.solve(frameOf("green", Shot::kMedium), again, {}).camera;
  INFO("in the free view " << boxShareOf(second.views, free, barrel) << ", Green "
                           << boxShareOf(second.views, free, 0) << "; moved "
                           << boxShareOf(second.views, moved, barrel));
  CHECK(boxShareOf(second.views, moved, barrel) < 0.1);
  CHECK(boxShareOf(second.views, moved, 0) > 0);
}

TEST_CASE("shots are framed to their size on a panel of the style's shape") {
  const Session session = roomSession();
  world::World world = roomWorld();
  testing::SyntheticViews views{session};
  CameraSolver solver{world, session, views, solverConfigFor(537, 656)};
  for (const auto& [shot, least, most] :
       {std::tuple{Shot::kCloseUp, 0.35, 1.0}, std::tuple{Shot::kMedium, 0.15, 0.5},
        std::tuple{Shot::kLong, 0.05, 0.2}}) {
    INFO("shot " << shotName(shot));
    SceneMemory memory{"green", {}};
    const CameraSolution solution = solver.solve(frameOf("green", shot), memory, {});
    const double share = boxShareOf(views, solution.camera, 0);
    CHECK(share >= least);
    CHECK(share <= most);
  }
  // The shooter is framed with its target: both stay in the picture.
  SceneMemory memory{"green", {}};
  FrameDirective shot = frameOf("green", Shot::kMedium, {"imp"});
  shot.idiom = "firing";
  shot.soundEffect = "BLAM!";
  const CameraSolution solution = solver.solve(shot, memory, {});
  CHECK(boxShareOf(views, solution.camera, 0) > 0.02);
  CHECK(boxShareOf(views, solution.camera, 1) > 0);
}

TEST_CASE("candidates are scored on low-resolution id renders at the frame's tick") {
  Solver s;
  SceneMemory memory{"green", {}};
  FrameDirective frame = frameOf("green", Shot::kMedium);
  frame.tick = 7;
  s.solver.solve(frame, memory, {});
  REQUIRE_FALSE(s.views.calls().empty());
  for (const auto& call : s.views.calls()) {
    CHECK(call.tick == 7);
    CHECK(call.hiddenEntity == -1);
    CHECK(call.width == 160);
    CHECK(call.height == 120);
    CHECK(call.buffers == kIdBuffer);
  }
}

TEST_CASE("a camera whose circle runs through a wall advances toward the centre") {
  Solver s;
  SceneMemory memory{"green", {}};
  // Green stands 100 units from the west and south walls: a wide shot's circle (480) is outside
  // the room on most rays.
  const CameraSolution solution = s.solver.solve(frameOf("green", Shot::kWide), memory, {});
  int advanced = 0;
  for (const CandidateCamera& candidate : solution.candidates) {
    if (!candidate.usable) continue;
    advanced += candidate.advanced;
    CHECK(s.world.spatial.sectorAt(glm::dvec2(candidate.camera.position)) >= 0);
  }
  CHECK(advanced > 0);
  CHECK(solution.pose.mainPixels > 0);
}

TEST_CASE("the second frame of a scene keeps the camera on the side of the line it took first") {
  Solver s;
  SceneMemory memory{"green", {}};
  const CameraSolution first = s.solver.solve(frameOf("green", Shot::kMedium, {"imp"}), memory, {});
  REQUIRE(memory.sides.count("green|imp") == 1);
  const int side = memory.sides.at("green|imp");
  const CameraSolution second =
      s.solver.solve(frameOf("imp", Shot::kMedium, {"green"}), memory, {});
  // The line runs west to east along y = 100: left of it is north.
  const auto sideOf = [](const Camera& camera) { return camera.position.y > 100 ? 1 : -1; };
  CHECK(sideOf(first.camera) == side);
  CHECK(sideOf(second.camera) == side);
  for (const CandidateCamera& candidate : second.candidates) {
    const bool onTheLine = std::abs(candidate.camera.position.y - 100) < 1e-3;
    if (candidate.usable && !onTheLine && sideOf(candidate.camera) != side)
      CHECK(candidate.offSide);
  }
}

TEST_CASE("a first-person shot is taken at the main entity's eyes, looking where it faces") {
  Solver s;
  SceneMemory memory{"green", {}};
  const CameraSolution solution =
      s.solver.solve(frameOf("green", Shot::kFirstPerson, {"imp"}), memory, {});
  REQUIRE(solution.candidates.size() == 1);
  CHECK_FALSE(solution.outsideTheEyes);
  CHECK(solution.camera.position.x == 100);
  CHECK(solution.camera.position.y == 100);
  CHECK(solution.camera.position.z == Approx(kPlayerEyeHeight));
  CHECK(solution.camera.yaw == Approx(0));
  // One look through the eyes, green itself left out, to see that the imp is in view.
  REQUIRE(s.views.calls().size() == 1);
  CHECK(s.views.calls()[0].hiddenEntity == 0);
}

TEST_CASE("a first-person frame whose eyes see nobody of the frame is taken from outside") {
  Session westward = roomSession();
  westward.entities[0].initial.angle = 180;  // green looks west, away from the imp
  Solver s(westward);
  SceneMemory memory{"green", {}};
  DirectingScript script;
  script.pov = "green";
  SceneDirective scene;
  scene.frames = {frameOf("green", Shot::kFirstPerson, {"imp"})};
  script.scenes = {scene};
  solveCameras(script, s.solver);
  const FrameDirective& frame = script.scenes[0].frames[0];
  CHECK(frame.shot == Shot::kMedium);
  REQUIRE(frame.camera.has_value());
  CHECK(frame.camera->mainPixels > 0);  // green is in the picture now
}

TEST_CASE("a frame that names an entity the session lacks is an input error at the script") {
  Solver s;
  SceneMemory memory{"green", {}};
  CHECK_THROWS_WITH(s.solver.solve(frameOf("red", Shot::kMedium), memory, {"script.xml", 3}),
                    Catch::Contains("script.xml:3") && Catch::Contains("'red'"));
}

TEST_CASE("the same frame solved twice gives the same camera") {
  Solver a, b;
  SceneMemory memoryA{"green", {}}, memoryB{"green", {}};
  const FrameDirective frame = frameOf("imp", Shot::kLong, {"green"});
  CHECK(a.solver.solve(frame, memoryA, {}).pose == b.solver.solve(frame, memoryB, {}).pose);
}

TEST_CASE("solving a script gives every frame a camera and reuses it for text that goes on") {
  Solver s;
  DirectingScript script;
  script.pov = "green";
  SceneDirective scene;
  scene.frames = {frameOf("green", Shot::kMedium), frameOf("green", Shot::kMedium),
                  frameOf("imp", Shot::kCloseUp)};
  scene.frames[1].continued = true;
  script.scenes = {scene};
  solveCameras(script, s.solver);
  for (const FrameDirective& frame : script.scenes[0].frames) CHECK(frame.camera.has_value());
  CHECK(script.scenes[0].frames[1].camera == script.scenes[0].frames[0].camera);
  CHECK(script.scenes[0].frames[2].camera != script.scenes[0].frames[0].camera);
}

TEST_CASE("the moments of a fall are seen from one eye, so that only time moves") {
  Solver s;
  DirectingScript script;
  script.pov = "green";
  SceneDirective scene;
  scene.frames = {frameOf("green", Shot::kMedium, {"imp"}),
                  frameOf("green", Shot::kMedium, {"imp"}),
                  frameOf("green", Shot::kMedium, {"imp"})};
  for (FrameDirective& frame : scene.frames) frame.idiom = "death";
  scene.frames[0].transition = Transition::kSubject;
  scene.frames[1].transition = Transition::kMoment;
  scene.frames[2].transition = Transition::kMoment;
  scene.frames[2].idiom = "firing";  // another idiom's frame: a view of its own
  scene.frames[2].shot = Shot::kLong;
  script.scenes = {scene};
  solveCameras(script, s.solver);
  const CameraPose& blow = *script.scenes[0].frames[0].camera;
  const CameraPose& fall = *script.scenes[0].frames[1].camera;
  CHECK(sameEye(fall, blow));  // turned and narrowed at most
  CHECK(fall.fov <= blow.fov);
  CHECK(blow.x > 420);  // struck from across the room: seen over the killer's shoulder
  CHECK(script.scenes[0].frames[2].camera != script.scenes[0].frames[0].camera);

  SECTION("the killer's fall between the blow and the fall does not change the eye") {
    DirectingScript fall = script;
    std::vector<FrameDirective>& frames = fall.scenes[0].frames;
    for (FrameDirective& frame : frames) frame.camera.reset();
    frames[2] = frames[1];
    frames[1] = frameOf("imp", Shot::kMedium, {"green"});
    frames[1].idiom = "firing";
    frames[1].transition = Transition::kAction;
    solveCameras(fall, s.solver);
    CHECK(frames[2].camera->x == frames[0].camera->x);
    CHECK(frames[2].camera->y == frames[0].camera->y);
    CHECK(frames[1].camera != frames[0].camera);
  }
}

TEST_CASE("another's words over its shot at one no eye sees are said as words, with no shot") {
  Session session = roomSession();
  session.entities.push_back(testing::entityAt("gone", "monster", 300, 300, 0));
  session.entities.back().initial.present = false;  // nowhere to be seen
  Solver s(session);
  FrameDirective shot = frameOf("imp", Shot::kMedium, {"gone"});
  shot.idiom = "firing";
  shot.transition = Transition::kSubject;
  shot.soundEffect = "BLAM!";
  shot.balloons.push_back({"imp", "green", "Down you go!", BalloonKind::kShout});
  DirectingScript script = scriptOf({shot});
  solveCameras(script, s.solver);
  const FrameDirective& said = script.scenes[0].frames[0];
  CHECK(said.idiom == "conversation");
  CHECK_FALSE(isShot(said));
  CHECK(said.soundEffect.empty());
  CHECK(said.description == "Imp speaks to Green");  // the test imp has no kind: its id
  REQUIRE(said.balloons.size() == 1);
  CHECK(said.camera.has_value());
}

TEST_CASE("a kill's fall is seen from the eye of the shot at it, narrowed onto the victim") {
  Solver s;
  std::vector<FrameDirective> frames = {frameOf("green", Shot::kMedium, {"imp"}),
                                        frameOf("imp", Shot::kMedium, {"green"})};
  for (FrameDirective& frame : frames) frame.idiom = "firing";
  frames[0].transition = Transition::kSubject;  // the shot
  frames[1].transition = Transition::kAction;   // the fall
  DirectingScript script = scriptOf(frames);
  solveCameras(script, s.solver);
  const CameraPose& shot = *script.scenes[0].frames[0].camera;
  const CameraPose& fall = *script.scenes[0].frames[1].camera;
  CHECK(sameEye(fall, shot));
  CHECK(fall.fov < shot.fov);  // narrowed onto the victim
  CHECK(fall.mainPixels > 0);
}

}  // namespace
}  // namespace gamecomic::director
