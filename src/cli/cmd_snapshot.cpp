// gamecomic snapshot: one rendered view of a map, from a session log at a tick or from a WAD,
// seen by an entity, from a player start or from a given camera; with --buffers also its
// depth, ids and materials as pictures.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "artifacts/camera.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/text.h"
#include "log/reader.h"
#include "log/replay.h"
#include "render/gl_context.h"
#include "render/png_output.h"
#include "render/renderer.h"
#include "render/world_scene.h"
#include "world/map_at_tick.h"
#include "world/wad_digest.h"
#include "world/world.h"

namespace gamecomic::cli {
namespace {

namespace fs = std::filesystem;

// Where Debian's freedoom and doom-wad packages put their WADs.

struct SnapshotOptions {
  std::string log;
  std::optional<int> tick;
  std::string wad;
  bool anyWad = false;
  std::string map;
  std::string follow;
  std::optional<int> start;
  std::string camera;
  std::string size = "1024x768";
  bool buffers = false;
  std::string output;
};

// "x,y,z,yaw,pitch" as numbers.
Camera parseCameraOption(const std::string& text) {
  std::vector<double> numbers;
  size_t begin = 0;
  while (begin <= text.size()) {
    size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    const auto number = parseFiniteNumber(text.substr(begin, end - begin));
    if (!number) throw UsageError("--camera " + text + ": expected five numbers x,y,z,yaw,pitch");
    numbers.push_back(*number);
    begin = end + 1;
  }
  if (numbers.size() != 5)
    throw UsageError("--camera " + text + ": expected five numbers x,y,z,yaw,pitch");
  if (numbers[4] <= -90 || numbers[4] >= 90)
    throw UsageError("--camera " + text + ": pitch must lie in (-90, 90)");
  Camera camera;
  camera.position = {numbers[0], numbers[1], numbers[2]};
  camera.yaw = numbers[3];
  camera.pitch = numbers[4];
  return camera;
}

void parseSize(const std::string& text, int& width, int& height) {
  const size_t x = text.find('x');
  const auto w = x == std::string::npos ? std::nullopt : parseInteger(text.substr(0, x));
  const auto h = x == std::string::npos ? std::nullopt : parseInteger(text.substr(x + 1));
  if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192) {
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT, each 16 to 8192");
  }
  width = static_cast<int>(*w);
  height = static_cast<int>(*h);
}

// view.png -> view.depth.png
fs::path companionPath(const fs::path& output, const std::string& what) {
  fs::path path = output;
  const std::string stem =
      output.extension() == ".png" ? output.stem().string() : output.filename().string();
  path.replace_filename(stem + "." + what + ".png");
  return path;
}

// The Nth start of the map: 1..4 the player starts, then the deathmatch starts in map order.
Camera startCamera(const world::World& world, int n) {
  std::vector<const world::Thing*> starts(4, nullptr);
  std::vector<const world::Thing*> deathmatch;
  for (const world::Thing& thing : world.map.things) {
    namespace doomednum = world::doomednum;
    if (thing.type >= doomednum::kPlayer1Start && thing.type <= doomednum::kPlayer4Start)
      starts[static_cast<size_t>(thing.type - doomednum::kPlayer1Start)] = &thing;
    if (thing.type == doomednum::kDeathmatchStart) deathmatch.push_back(&thing);
  }
  const world::Thing* start = nullptr;
  if (n >= 1 && n <= 4) start = starts[static_cast<size_t>(n - 1)];
  if (n > 4 && static_cast<size_t>(n - 4) <= deathmatch.size())
    start = deathmatch[static_cast<size_t>(n - 5)];
  if (!start) {
    throw UsageError("--start " + std::to_string(n) + ": map " + world.map.name +
                     " has no such start (1..4 are " + "the player starts, 5.." +
                     std::to_string(4 + deathmatch.size()) + " its " +
                     std::to_string(deathmatch.size()) + " deathmatch starts)");
  }
  const double floor = world.spatial.floorAt({start->x, start->y}).value_or(0.0);
  return firstPersonCamera({start->x, start->y, floor}, start->angle);
}

double eyeHeightOf(const Entity& entity) {
  if (entity.entityClass == "player") return kPlayerEyeHeight;
  for (const world::ThingKind& kind : world::thingKinds()) {
    if (kind.name == entity.kind) return kind.height * kPlayerEyeHeight / 56.0;
  }
  return kPlayerEyeHeight;
}

void runSnapshot(const SnapshotOptions& options) {
  // The command line first: which world, which camera, where the pictures go.
  const bool fromLog = !options.log.empty();
  if (!fromLog && options.wad.empty())
    throw UsageError("give a session LOG with --tick T, or --wad PATH with --map NAME");
  if (fromLog && !options.tick) throw UsageError("a LOG needs --tick T");
  if (fromLog && !options.map.empty())
    throw UsageError("--map goes with --wad, not with a LOG (the log names its map)");
  if (!fromLog && options.tick) throw UsageError("--tick goes with a LOG");
  if (!fromLog && (options.wad.empty() || options.map.empty()))
    throw UsageError("--wad PATH needs --map NAME");
  const int cameraChoices =
      !options.follow.empty() + options.start.has_value() + !options.camera.empty();
  if (cameraChoices != 1)
    throw UsageError("give one of --follow ID, --start N and --camera x,y,z,yaw,pitch");
  if (!options.follow.empty() && !fromLog) throw UsageError("--follow needs a session LOG");
  if (options.tick && *options.tick < 0) throw UsageError("--tick must be 0 or more");
  int width = 0, height = 0;
  parseSize(options.size, width, height);
  std::optional<Camera> camera;
  if (!options.camera.empty()) camera = parseCameraOption(options.camera);
  const fs::path output = options.output;
  if (!fs::is_directory(fs::absolute(output).parent_path())) {
    throw UsageError("-o " + options.output + ": the folder " +
                     fs::absolute(output).parent_path().string() + " does not exist");
  }

  // A machine that cannot render is told so before the map is read.
  render::GlContext context;

  std::optional<Session> session;
  if (fromLog) session = readSession(options.log);
  const world::Wad wad =
      session ? world::wadOfSession(*session, options.log, options.wad, options.anyWad)
              : world::Wad::open(options.wad);
  const std::string mapName = session ? session->world.map : options.map;
  const world::World world = world::loadWorld(wad, mapName, world::Navigation::kSkipped);

  std::vector<render::SpriteInstance> sprites;
  std::optional<world::Mesh> meshAtTick;  // doors and lifts where the log has them
  if (session) {
    if (*options.tick > session->lastTick()) {
      throw UsageError("--tick " + std::to_string(*options.tick) + ": the session ends at tick " +
                       std::to_string(session->lastTick()));
    }
    const Replay replay(*session);
    const std::vector<EntityState> state = replay.stateAt(*options.tick);
    int followed = -1;
    if (!options.follow.empty()) {
      followed = session->findEntity(options.follow);
      if (followed < 0) {
        std::vector<std::string> ids;
        for (const Entity& entity : session->entities) ids.push_back(entity.id);
        throw UsageError("--follow " + options.follow + ": no such entity in " + options.log +
                         didYouMean(options.follow, ids));
      }
      const EntityState& now = state[static_cast<size_t>(followed)];
      if (!now.present) {
        throw UsageError("--follow " + options.follow +
                         ": the entity is not in the world at tick " +
                         std::to_string(*options.tick));
      }
      camera = firstPersonCamera({now.x, now.y, now.z}, now.angle,
                                 eyeHeightOf(session->entities[static_cast<size_t>(followed)]));
    }
    sprites = render::entitySprites(world, *session, state, followed, *options.tick);
    meshAtTick = world::buildMesh(world::mapAtTick(world, *session, *options.tick), world.textures);
  } else {
    sprites = render::mapThingSprites(world);
  }
  if (options.start) camera = startCamera(world, *options.start);

  const render::RenderScene scene =
      render::sceneFromWorld(world, meshAtTick ? *meshAtTick : world.mesh);
  render::Renderer renderer(context, scene);
  FrameRequest request;
  request.width = width;
  request.height = height;
  request.buffers = options.buffers ? kAllBuffers : kColorBuffer;
  const FrameBuffers frame = renderer.render(*camera, sprites, request);
  render::writeColorPng(output, frame);
  if (options.buffers) {
    render::writeDepthPng(companionPath(output, "depth"), frame);
    render::writeIdPng(companionPath(output, "ids"), frame);
    render::writeMaterialPng(companionPath(output, "material"), frame);
  }
}

}  // namespace

void addSnapshotCommand(CLI::App& app) {
  auto options = std::make_shared<SnapshotOptions>();
  CLI::App* command =
      app.add_subcommand("snapshot", "Render one view of a map (and its depth, ids and materials)");
  command->add_option("LOG", options->log, "session log (XML); with --tick");
  command->add_option("--tick", options->tick, "the tick of the log to show");
  command->add_option("--wad", options->wad,
                      "a Doom WAD (instead of a LOG, or to override the log's)");
  command->add_flag("--any-wad", options->anyWad,
                    "go on when the WAD's SHA-1 is not the one the log gives (wad-sha1)");
  command->add_option("--map", options->map, "the map of --wad (E1M1, MAP01)");
  command->add_option("--follow", options->follow,
                      "look out of this entity's eyes (an id of the log)");
  command->add_option("--start", options->start,
                      "look from the Nth start: 1..4 the player starts, 5.. the deathmatch starts");
  command->add_option("--camera", options->camera,
                      "x,y,z,yaw,pitch: eye position in map units, angles in degrees");
  command->add_option("--size", options->size, "WIDTHxHEIGHT (default 1024x768)");
  command->add_flag(
      "--buffers", options->buffers,
      "also write OUT.depth.png (16-bit, 4 steps a map unit), OUT.ids.png, OUT.material.png");
  command->add_option("-o,--output", options->output, "the picture to write (PNG)")->required();
  command->callback([options] { runSnapshot(*options); });
}

}  // namespace gamecomic::cli
