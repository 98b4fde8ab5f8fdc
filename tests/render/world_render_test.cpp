// The renderer on Freedoom's maps: views from player starts, things as sprites, player
// colours, and the snapshot command.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "core/atomic_file.h"
#include "log/reader.h"
#include "log/replay.h"
#include "render/png_output.h"
#include "render/renderer.h"
#include "render/session_views.h"
#include "render/test_scene.h"
#include "render/world_scene.h"
#include "support/test_paths.h"
#include "world/map_at_tick.h"
#include "world/world.h"

namespace gamecomic::render {
namespace {

namespace fs = std::filesystem;

const fs::path kFreedoom1 = "/usr/share/games/doom/freedoom1.wad";
const fs::path kFreedoom2 = "/usr/share/games/doom/freedoom2.wad";

Camera playerStart(const world::World& world, int player) {
  for (const world::Thing& thing : world.map.things) {
    if (thing.type == player) {
      const double floor = world.spatial.floorAt({thing.x, thing.y}).value_or(0.0);
      return firstPersonCamera({thing.x, thing.y, floor}, thing.angle);
    }
  }
  FAIL("the map has no start for player " << player);
  return {};
}

size_t distinctColors(const FrameBuffers& frame) {
  std::set<uint32_t> colors;
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    colors.insert(frame.color[4 * i] | frame.color[4 * i + 1] << 8 | frame.color[4 * i + 2] << 16);
  }
  return colors.size();
}

TEST_CASE("views from the first player start of MAP01 and E1M1 are neither blank nor one colour") {
  for (const auto& [wad, map] : {std::pair{kFreedoom2, "MAP01"}, std::pair{kFreedoom1, "E1M1"}}) {
    if (!fs::exists(wad)) FAIL(wad.string() << " is not installed (Debian package freedoom)");
    const world::World world = world::loadWorld(wad, map);
    const RenderScene scene = sceneFromWorld(world);
    Renderer renderer(testing::testContext(), scene);
    const FrameBuffers frame =
        renderer.render(playerStart(world, 1), mapThingSprites(world), {320, 240});
    INFO(map);
    CHECK(distinctColors(frame) > 100);
    size_t drawn = 0, walls = 0, floors = 0;
    for (size_t i = 0; i < frame.pixelCount(); ++i) {
      drawn += frame.material[i] != static_cast<uint8_t>(Material::kNone);
      walls += frame.material[i] == static_cast<uint8_t>(Material::kWall);
      floors += frame.material[i] == static_cast<uint8_t>(Material::kFloor);
    }
    CHECK(drawn > frame.pixelCount() * 95 / 100);
    CHECK(walls > 0);
    CHECK(floors > 0);
  }
}

TEST_CASE("every sprite of the map's things is in the scene, and a thing shows where it stands") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const world::World world = world::loadWorld(kFreedoom2, "MAP01");
  const RenderScene scene = sceneFromWorld(world);
  Renderer renderer(testing::testContext(), scene);
  std::vector<SpriteInstance> sprites = mapThingSprites(world);
  REQUIRE(sprites.size() > 10);
  for (const SpriteInstance& sprite : sprites)
    CHECK(renderer.hasSpriteFrame(sprite.sprite, sprite.frame));
  // An imp put 96 units in front of player 1, facing it.
  const Camera camera = playerStart(world, 1);
  SpriteInstance imp;
  imp.entity = 41;
  imp.sprite = "TROO";
  imp.position = camera.position + camera.forward() * 96.0;
  imp.position.z = camera.position.z - kPlayerEyeHeight;
  imp.angle = camera.yaw + 180;
  const FrameBuffers frame = renderer.render(camera, std::span(&imp, 1), {160, 120});
  const auto chest = projectToPixel(camera, 160, 120, imp.position + glm::dvec3(0, 0, 32));
  REQUIRE(chest);
  CHECK(frame.ids[static_cast<size_t>(chest->y) * 160 + static_cast<size_t>(chest->x)] == 42u);
}

TEST_CASE("players are drawn in every colour of the log format, each its own") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const world::World world = world::loadWorld(kFreedoom2, "MAP01");
  const RenderScene scene = sceneFromWorld(world);
  Renderer renderer(testing::testContext(), scene);
  const Camera camera = playerStart(world, 1);
  std::set<std::vector<uint8_t>> looks;
  for (const std::string& color : playerColorNames()) {
    SpriteInstance player;
    player.entity = 0;
    player.sprite = "PLAY";
    player.position = camera.position + camera.forward() * 80.0;
    player.position.z = camera.position.z - kPlayerEyeHeight;
    player.angle = camera.yaw + 180;
    player.translation = translationForColor(color);
    player.fullBright = true;
    const FrameBuffers frame = renderer.render(camera, std::span(&player, 1),
                                               {160, 120, kAllBuffers, Antialiasing::kNone});
    std::vector<uint8_t> look;
    for (size_t i = 0; i < frame.pixelCount(); ++i) {
      if (frame.ids[i] == 1) look.insert(look.end(), &frame.color[4 * i], &frame.color[4 * i + 3]);
    }
    REQUIRE(!look.empty());
    looks.insert(look);
  }
  CHECK(looks.size() == static_cast<size_t>(kPlayerColorCount));
}

TEST_CASE("an entity of a kind without a sprite is drawn as a plain marker, not left out") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const world::World world = world::loadWorld(kFreedoom2, "MAP01");
  Session session;
  for (const auto& [entityClass, kind] : std::vector<std::pair<std::string, std::string>>{
           {"monster", "imp"}, {"monster", "alien"}, {"item", "mystery orb"}, {"other", ""}}) {
    Entity entity;
    entity.id = kind;
    entity.entityClass = entityClass;
    entity.kind = kind;
    session.entities.push_back(entity);
  }
  CHECK(drawnKind(session.entities[0])->sprite == "TROO");
  CHECK_FALSE(drawnKind(session.entities[1]));
  std::vector<EntityState> state(session.entities.size());
  for (EntityState& alive : state) alive.health = 100;
  const auto sprites = entitySprites(world, session, state);
  REQUIRE(sprites.size() == 4);
  CHECK(sprites[1].sprite == "PLAY");
  CHECK(sprites[1].translation != PlayerTranslation::kGreen);
  CHECK(sprites[2].sprite == "TFOG");
  CHECK(sprites[3].sprite == "TFOG");
}

TEST_CASE("the log format lists every kind the renderer draws, with its sprite") {
  std::string doc;  // one line, whatever the wrapping
  for (const char c : readWholeFile(gamecomic::testing::sourceDir() / "docs/log-format.md")) {
    if (c != '\n') {
      doc += c;
    } else if (!doc.empty() && doc.back() != ' ') {
      doc += ' ';
    }
  }
  while (doc.find("  ") != std::string::npos) doc.replace(doc.find("  "), 2, " ");
  for (const world::ThingKind& kind : world::thingKinds()) {
    if (kind.sprite.empty() || kind.thingClass == world::ThingClass::kPlayerStart) continue;
    INFO(kind.name);
    CHECK_THAT(doc, Catch::Contains("`" + std::string(kind.name) + "` (" +
                                    std::string(kind.sprite) + kind.frame + ")"));
  }
  for (const std::string_view kind : projectileKinds()) {
    INFO(kind);
    CHECK_THAT(doc, Catch::Contains("`" + std::string(kind) + "` ("));
  }
}

TEST_CASE("snapshot writes a view and its buffers") {
  if (!fs::exists(kFreedoom1))
    FAIL(kFreedoom1.string() << " is not installed (Debian package freedoom)");
  const fs::path dir = gamecomic::testing::scratchDir("render-snapshot");
  const auto result = gamecomic::testing::runProgram(
      "snapshot --wad " + kFreedoom1.string() +
      " --map E1M1 --start 1 --size 200x150 --buffers -o '" + (dir / "view.png").string() + "'");
  INFO(result.output);
  REQUIRE(result.status == 0);
  for (const char* name : {"view.png", "view.depth.png", "view.ids.png", "view.material.png"}) {
    CHECK(fs::exists(dir / name));
  }
  const RgbaImage view = readPng(dir / "view.png");
  CHECK(view.width == 200);
  CHECK(view.height == 150);
  // The depth picture has 16-bit samples (the IHDR's bit depth, byte 24 of the file).
  const std::string depth = readWholeFile(dir / "view.depth.png");
  REQUIRE(depth.size() > 25);
  CHECK(static_cast<int>(depth[24]) == 16);
  std::vector<fs::path> leftovers;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp") != std::string::npos)
      leftovers.push_back(entry.path());
  }
  CHECK(leftovers.empty());
}

TEST_CASE("snapshot refuses a command line that does not fit together") {
  const auto noWorld = gamecomic::testing::runProgram("snapshot --start 1 -o never.png");
  CHECK(noWorld.status == 2);
  CHECK_THAT(noWorld.output, Catch::Contains("--wad PATH with --map NAME"));
  const auto twoCameras = gamecomic::testing::runProgram(
      "snapshot --wad x.wad --map MAP01 --start 1 --camera 0,0,0,0,0 -o never.png");
  CHECK(twoCameras.status == 2);
  CHECK_THAT(twoCameras.output, Catch::Contains("give one of --follow ID, --start N and --camera"));
  const auto badSize = gamecomic::testing::runProgram(
      "snapshot --wad x.wad --map MAP01 --start 1 --size 12 -o v.png");
  CHECK(badSize.status == 2);
  CHECK_THAT(badSize.output, Catch::Contains("--size 12"));
  const auto badCamera = gamecomic::testing::runProgram(
      "snapshot --wad x.wad --map MAP01 --camera 1,2,three,4,5 -o v.png");
  CHECK(badCamera.status == 2);
  CHECK_THAT(badCamera.output, Catch::Contains("expected five numbers x,y,z,yaw,pitch"));
}

TEST_CASE("snapshot with no OpenGL driver names the packages to install") {
  if (!fs::exists(kFreedoom1))
    FAIL(kFreedoom1.string() << " is not installed (Debian package freedoom)");
  const fs::path dir = gamecomic::testing::scratchDir("render-no-driver");
  // An EGL vendor list naming no real vendor: libEGL finds no driver at all.
  const std::string command = "env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json '" +
                              gamecomic::testing::program().string() + "' snapshot --wad " +
                              kFreedoom1.string() + " --map E1M1 --start 1 -o '" +
                              (dir / "none.png").string() + "'";
  const auto [status, output] = gamecomic::testing::runCommand(command);
  INFO(output);
  CHECK(status == 4);  // the machine cannot render: not bad input, not our bug
  CHECK_THAT(output, Catch::Contains("libegl-mesa0") && Catch::Contains("libgl1-mesa-dri"));
  CHECK_FALSE(fs::exists(dir / "none.png"));
}

TEST_CASE("entities of a log become sprites: players in their colour, the followed one left out") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const Session session =
      readSession(gamecomic::testing::sourceDir() / "samples/logs/courtyard.xml");
  const world::World world = world::loadWorld(kFreedoom2, session.world.map);
  const Replay replay(session);
  const int green = session.findEntity("green"), blue = session.findEntity("blue");
  const int zombie = session.findEntity("m1");
  const std::vector<SpriteInstance> sprites =
      entitySprites(world, session, replay.stateAt(105), green);
  bool sawBlue = false, sawZombie = false;
  for (const SpriteInstance& sprite : sprites) {
    CHECK(sprite.entity != green);
    if (sprite.entity == blue) {
      sawBlue = true;
      CHECK(sprite.sprite == "PLAY");
      CHECK(sprite.translation == PlayerTranslation::kBlue);
      CHECK(sprite.position.x == -104);
    }
    if (sprite.entity == zombie) {
      sawZombie = true;
      CHECK(sprite.sprite == "POSS");
    }
  }
  CHECK(sawBlue);
  CHECK(sawZombie);
}

TEST_CASE("a dead monster lies where it fell, also one with no corpse decoration of its own") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const world::World world = world::loadWorld(kFreedoom2, "MAP01");
  Session session;
  for (const char* kind : {"zombieman", "heavy weapon dude", "mancubus", "pain elemental"}) {
    Entity monster;
    monster.id = std::string("m") + std::to_string(session.entities.size());
    monster.entityClass = "monster";
    monster.kind = kind;
    monster.initial.health = 0;
    session.entities.push_back(monster);
  }
  std::vector<EntityState> state;
  for (const Entity& entity : session.entities) state.push_back(entity.initial);
  std::map<std::string, std::string> shown;  // kind -> sprite and frame
  for (const SpriteInstance& sprite : entitySprites(world, session, state, -1)) {
    shown[session.entities[static_cast<size_t>(sprite.entity)].kind] = sprite.sprite + sprite.frame;
  }
  CHECK(shown["zombieman"] == "POSSL");  // Doom's "dead zombieman"
  CHECK(shown["heavy weapon dude"] == "CPOSN");
  CHECK(shown["mancubus"] == "FATTT");
  CHECK_FALSE(shown.count("pain elemental"));  // it bursts and is gone
}

TEST_CASE("snapshot of a log at a tick looks out of an entity's eyes") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const fs::path dir = gamecomic::testing::scratchDir("render-snapshot-log");
  const std::string log = (gamecomic::testing::sourceDir() / "samples/logs/courtyard.xml").string();
  const auto result = gamecomic::testing::runProgram(
      "snapshot '" + log + "' --tick 105 --follow blue --size 160x120 -o '" +
      (dir / "blue.png").string() + "'");
  INFO(result.output);
  CHECK(result.status == 0);
  CHECK(fs::exists(dir / "blue.png"));
  const auto unknown = gamecomic::testing::runProgram(
      "snapshot '" + log + "' --tick 105 --follow bleu -o '" + (dir / "x.png").string() + "'");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.output, Catch::Contains("--follow bleu: no such entity"));
  const auto noTick = gamecomic::testing::runProgram("snapshot '" + log + "' --start 1 -o '" +
                                                     (dir / "x.png").string() + "'");
  CHECK(noTick.status == 2);
  CHECK_THAT(noTick.output, Catch::Contains("a LOG needs --tick T"));
}

TEST_CASE("doors stand open between the on and off of their door events") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const world::World world = world::loadWorld(kFreedoom2, "MAP01");
  int door = -1;
  for (size_t i = 0; i < world.motions.size() && door < 0; ++i) {
    if (world.motions[i].door) door = static_cast<int>(i);
  }
  REQUIRE(door >= 0);
  Session session;
  session.entities.resize(1);
  auto doorEvent = [&](int t, bool on) {
    Tick tick;
    tick.t = t;
    Event event;
    event.kind = "door";
    event.a = 0;
    event.on = on;
    event.extra["sector"] = std::to_string(door);
    tick.events.push_back(event);
    session.ticks.push_back(tick);
  };
  doorEvent(10, true);
  doorEvent(200, false);
  const auto closed = static_cast<size_t>(door);
  const int shut = world.map.sectors[closed].ceilingHeight;
  CHECK(world::mapAtTick(world, session, 5).sectors[closed].ceilingHeight == shut);
  CHECK(world::mapAtTick(world, session, 10).sectors[closed].ceilingHeight ==
        static_cast<int>(world.motions[closed].openCeiling));
  CHECK(world::mapAtTick(world, session, 200).sectors[closed].ceilingHeight == shut);
  // The open door's mesh has walls the closed one lacks, and it renders.
  const world::Mesh open = world::buildMesh(world::mapAtTick(world, session, 100), world.textures);
  CHECK(open.indices.size() > world.mesh.indices.size());
  const RenderScene scene = sceneFromWorld(world, open);
  Renderer renderer(testing::testContext(), scene);
  CHECK(renderer.render(playerStart(world, 1), {}, {64, 48}).ids.size() == 64u * 48u);
}

TEST_CASE("a shooter shows Doom's attack pose and muzzle flash, then stands again") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  const Session session =
      readSession(gamecomic::testing::sourceDir() / "samples/logs/courtyard.xml");
  const world::World world = world::loadWorld(kFreedoom2, session.world.map);
  const Replay replay(session);
  const Tick* shotTick = nullptr;
  const Event* shot = nullptr;
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) {
      if (!shot && event.kind == "shoot") {
        shotTick = &tick;
        shot = &event;
      }
    }
  }
  REQUIRE(shot);
  auto shooterAt = [&](int t) {
    for (const SpriteInstance& sprite : entitySprites(world, session, replay.stateAt(t), -1, t)) {
      if (sprite.entity == shot->a) return sprite;
    }
    FAIL("the shooter has no sprite at tick " << t);
    return SpriteInstance{};
  };
  // Zombiemen and players alike: E aims, F is the lit muzzle flash, from the tick before the
  // shot lands (the moment of firing, its target still standing).
  const SpriteInstance flash = shooterAt(shotTick->t);
  CHECK(flash.frame == 'F');
  CHECK(flash.fullBright);
  CHECK(shooterAt(shotTick->t - 1).frame == 'F');
  const SpriteInstance aim = shooterAt(shotTick->t + 3);
  CHECK(aim.frame == 'E');
  CHECK_FALSE(aim.fullBright);
  CHECK(shooterAt(shotTick->t + 30).frame == 'A');
}

TEST_CASE("a victim falls through its death frames, then lies still, in the views panels use") {
  if (!fs::exists(kFreedoom2))
    FAIL(kFreedoom2.string() << " is not installed (Debian package freedoom)");
  Session session = readSession(gamecomic::testing::sourceDir() / "samples/logs/courtyard.xml");
  const world::World world = world::loadWorld(kFreedoom2, session.world.map);
  int victim = -1;
  for (size_t i = 0; i < session.entities.size() && victim < 0; ++i)
    if (session.entities[i].kind == "zombieman") victim = static_cast<int>(i);
  REQUIRE(victim >= 0);
  // The zombieman dies at tick 40 of the courtyard.
  Change dies;
  dies.entity = victim;
  dies.mark(Attribute::kHealth);
  dies.values.health = 0;
  Event die;
  die.kind = "die";
  die.a = victim;
  Tick at;
  at.t = 40;
  at.changes.push_back(dies);
  at.events.push_back(die);
  std::erase_if(session.ticks, [](const Tick& tick) { return tick.t >= 40; });
  session.ticks.push_back(at);
  const Replay replay(session);
  auto victimAt = [&](int t) {
    for (const SpriteInstance& sprite : entitySprites(world, session, replay.stateAt(t), -1, t))
      if (sprite.entity == victim) return sprite;
    FAIL("the victim has no sprite at tick " << t);
    return SpriteInstance{};
  };
  CHECK(victimAt(40).sprite == "POSS");
  CHECK(victimAt(40).frame == 'H');
  CHECK(victimAt(46).frame == 'I');
  const SpriteInstance still = victimAt(200);
  CHECK((still.sprite != "POSS" || still.frame > 'I'));

  // The views the panels are rendered with draw the pose of the frame's tick: the falling body
  // differs from the one lying still.
  // A copy: stateAt returns the states by value, a temporary.
  const EntityState body = replay.stateAt(40)[static_cast<size_t>(victim)];
  const Camera camera = lookAt({body.x - 120, body.y, body.z + 40}, {body.x, body.y, body.z + 20});
  SessionViews views(world, session, testing::testContext());
  FrameRequest request;
  request.width = 64;
  request.height = 48;
  request.buffers = kIdBuffer;
  auto pixelsOf = [&](int t) {
    FrameBuffers buffers;
    views.renderInto(camera, t, -1, request, buffers);
    return std::count(buffers.ids.begin(), buffers.ids.end(), static_cast<uint32_t>(victim) + 1);
  };
  CHECK(pixelsOf(40) != pixelsOf(200));
}

}  // namespace
}  // namespace gamecomic::render
