// Conversion of a world::World into the renderer's plain scene data (see world_scene.h).
#include "render/world_scene.h"

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "core/text.h"

namespace gamecomic::render {

namespace {

IndexedPicture pictureOf(const world::Texture& texture) {
  IndexedPicture picture;
  picture.width = texture.width;
  picture.height = texture.height;
  picture.leftOffset = texture.leftOffset;
  picture.topOffset = texture.topOffset;
  picture.index = texture.indices;
  picture.opaque = texture.opaque;
  return picture;
}

// The least light level (of Doom's 0..255) an entity of the log is drawn in.
constexpr int kLeastEntityLight = 192;

int lightAt(const world::World& world, glm::dvec2 point) {
  const int sector = world.spatial.sectorAt(point);
  if (sector < 0 || static_cast<size_t>(sector) >= world.map.sectors.size()) return 255;
  return world.map.sectors[static_cast<size_t>(sector)].light;
}

// Sprites whose standing frames Doom draws unlit (FF_FULLBRIGHT in its state table): lamps,
// candles, torches, burning barrels, the evil eye, and the glowing power-ups.
bool fullBright(std::string_view sprite) {
  static constexpr std::string_view kLit[] = {"CAND", "CBRA", "CEYE", "COLU", "FCAN", "FSKU",
                                              "MEGA", "PINS", "PINV", "SMBT", "SMGT", "SMRT",
                                              "SOUL", "TBLU", "TGRN", "TLMP", "TLP2", "TRED"};
  for (std::string_view lit : kLit) {
    if (sprite == lit) return true;
  }
  return false;
}

// The flying sprite of each projectile kind the simulator logs (Doom's missile states; all are
// drawn unlit).
constexpr std::pair<std::string_view, std::string_view> kMissiles[] = {
    {"imp fireball", "BAL1"},
    {"cacodemon ball", "BAL2"},
    {"baron ball", "BAL7"},
    {"revenant missile", "FATB"},
    {"mancubus fireball", "MANF"},
    {"arachnotron plasma", "APLS"},
    {"rocket", "MISL"},
    {"plasma", "PLSS"},
    {"bfg ball", "BFS1"},
};

std::string_view projectileSprite(std::string_view kind) {
  for (const auto& [name, sprite] : kMissiles) {
    if (kind == name) return sprite;
  }
  return {};
}

// Doom's attack, muzzle-flash, pain and first death frames of the player and monster sprites
// (info.c); flash 0 where the attack has no lit frame.
struct Poses {
  std::string_view sprite;
  char attack;
  char flash;
  char pain;
  char death;
};
constexpr Poses kPoses[] = {
    {"PLAY", 'E', 'F', 'G', 'H'}, {"POSS", 'E', 'F', 'G', 'H'}, {"SPOS", 'E', 'F', 'G', 'H'},
    {"CPOS", 'E', 'F', 'G', 'H'}, {"SSWV", 'F', 'G', 'H', 'I'}, {"TROO", 'G', 0, 'H', 'I'},
    {"SARG", 'F', 0, 'H', 'I'},   {"HEAD", 'C', 'D', 'E', 'G'}, {"SKUL", 'C', 0, 'E', 'F'},
    {"BOSS", 'F', 0, 'H', 'I'},   {"BOS2", 'F', 0, 'H', 'I'},   {"SKEL", 'K', 0, 'L', 'M'},
    {"FATT", 'H', 'H', 'J', 'K'}, {"BSPI", 'G', 'G', 'I', 'J'}, {"SPID", 'G', 'G', 'I', 'J'},
    {"CYBR", 'F', 0, 'G', 'H'},   {"PAIN", 'E', 0, 'G', 'H'},   {"VILE", 'H', 0, 'Q', 'R'},
};
constexpr int kAttackTicks = 6;  // an attack pose lasts this long after the shot
constexpr int kFlashTicks = 2;   // the muzzle flash this long
// The gun is drawn flashing this long before its shot lands too: a bullet hits in the tick it
// is fired, so the moment of firing, with the target still standing, is the tick before.
constexpr int kFlashLeadTicks = 1;
constexpr int kPainTicks = 4;
constexpr int kDyingTicksPerFrame = 4;  // a falling body's frames, before it lies still
constexpr int kDyingFrames = 4;

const Poses* posesOf(std::string_view sprite) {
  for (const Poses& poses : kPoses) {
    if (poses.sprite == sprite) return &poses;
  }
  return nullptr;
}

// The last tick in (tick - within, tick] at which entity did (or suffered) an event of kind,
// or nullopt.
std::optional<int> lastEvent(const Session& session, int tick, int within, const char* kind,
                             int entity, bool asA) {
  auto it = std::upper_bound(session.ticks.begin(), session.ticks.end(), tick,
                             [](int t, const Tick& logged) { return t < logged.t; });
  while (it != session.ticks.begin()) {
    --it;
    if (it->t <= tick - within) break;
    for (const Event& event : it->events) {
      if (event.kind == kind && (asA ? event.a : event.b) == entity) return it->t;
    }
  }
  return std::nullopt;
}

bool hasFrame(const world::World& world, std::string_view sprite, char frame) {
  const world::Sprite* found = world.textures.sprite(sprite);
  if (!found) return false;
  const size_t index = static_cast<size_t>(frame - 'A');
  return index < found->frames.size() && found->frames[index].texture[0] != world::kNoTexture;
}

}  // namespace

RenderScene sceneFromWorld(const world::World& world) { return sceneFromWorld(world, world.mesh); }

RenderScene sceneFromWorld(const world::World& world, const world::Mesh& mesh) {
  const world::TextureSet& textures = world.textures;
  RenderScene scene;
  for (size_t i = 0; i < 256; ++i) {
    for (size_t c = 0; c < 3; ++c) scene.palette[i * 3 + c] = textures.palette[i][c];
  }
  scene.colormap.reserve(textures.colormaps.size() * 256);
  for (const auto& map : textures.colormaps)
    scene.colormap.insert(scene.colormap.end(), map.begin(), map.end());

  // Only the pictures the mesh uses go into the world atlas.
  std::map<int, int> pictureOfTexture;
  auto pictureFor = [&](int texture) {
    const auto [it, added] =
        pictureOfTexture.emplace(texture, static_cast<int>(scene.pictures.size()));
    if (added)
      scene.pictures.push_back(pictureOf(textures.textures.at(static_cast<size_t>(texture))));
    return it->second;
  };
  scene.vertices.reserve(mesh.vertices.size());
  for (const world::MeshVertex& v : mesh.vertices) {
    scene.vertices.push_back({{v.position[0], v.position[1], v.position[2]},
                              {v.uv[0], v.uv[1]},
                              {v.normal[0], v.normal[1], v.normal[2]}});
  }
  scene.indices = mesh.indices;
  for (const world::MeshBatch& batch : mesh.batches) {
    if (batch.texture == world::kNoTexture || batch.indexCount == 0) continue;
    SceneSurface surface;
    surface.picture = pictureFor(batch.texture);
    surface.material = batch.material;
    surface.light = batch.light;
    surface.masked = batch.masked;
    surface.firstIndex = batch.firstIndex;
    surface.indexCount = batch.indexCount;
    scene.surfaces.push_back(surface);
  }

  std::map<int, int> spritePictureOfTexture;
  for (const auto& [name, sprite] : textures.sprites) {
    for (size_t f = 0; f < sprite.frames.size(); ++f) {
      const world::SpriteFrame& frame = sprite.frames[f];
      if (frame.texture[0] == world::kNoTexture) continue;
      SpriteFrame rotations;
      bool complete = true;
      for (size_t r = 0; r < 8; ++r) {
        const int texture = frame.texture[r];
        if (texture == world::kNoTexture) {
          complete = false;
          break;
        }
        const auto [it, added] =
            spritePictureOfTexture.emplace(texture, static_cast<int>(scene.spritePictures.size()));
        if (added)
          scene.spritePictures.push_back(
              pictureOf(textures.textures.at(static_cast<size_t>(texture))));
        rotations[r] = {it->second, frame.mirrored[r]};
      }
      if (complete) scene.spriteFrames[sprite.prefix + static_cast<char>('A' + f)] = rotations;
    }
  }
  return scene;
}

std::vector<SpriteInstance> mapThingSprites(const world::World& world) {
  std::vector<SpriteInstance> sprites;
  for (size_t i = 0; i < world.map.things.size(); ++i) {
    const world::Thing& thing = world.map.things[i];
    const world::ThingKind* kind = world::thingKind(thing.type);
    if (!kind || kind->sprite.empty() || kind->thingClass == world::ThingClass::kPlayerStart ||
        !world::thingAppears(thing.flags, 4, true) || !hasFrame(world, kind->sprite, kind->frame)) {
      continue;
    }
    const glm::dvec2 at(thing.x, thing.y);
    const auto floor = world.spatial.floorAt(at);
    const auto ceiling = world.spatial.ceilingAt(at);
    if (!floor || !ceiling) continue;
    SpriteInstance sprite;
    sprite.entity = static_cast<int>(i);
    sprite.position = {thing.x, thing.y, kind->hanging ? *ceiling - kind->height : *floor};
    sprite.angle = thing.angle;
    sprite.sprite = std::string(kind->sprite);
    sprite.frame = kind->frame;
    sprite.light = lightAt(world, at);
    sprite.fullBright = fullBright(sprite.sprite);
    sprites.push_back(std::move(sprite));
  }
  return sprites;
}

namespace {

// The frame a monster lies still in, for monsters Doom has no corpse decoration for; 0 for
// the others.
char lastDeathFrame(std::string_view kind) {
  static constexpr std::pair<std::string_view, char> kFrames[] = {
      {"heavy weapon dude", 'N'}, {"baron of hell", 'O'},     {"hell knight", 'O'},
      {"arachnotron", 'P'},       {"mancubus", 'T'},          {"revenant", 'Q'},
      {"arch-vile", 'Z'},         {"spider mastermind", 'S'}, {"cyberdemon", 'P'},
      {"spectre", 'N'},           {"wolfenstein ss", 'M'},    {"commander keen", 'L'}};
  for (const auto& [name, frame] : kFrames) {
    if (name == kind) return frame;
  }
  return 0;
}

}  // namespace

std::optional<DrawnKind> drawnKind(const Entity& entity) {
  if (entity.entityClass == "player") return DrawnKind{"PLAY", 'A'};
  if (const std::string_view missile = projectileSprite(entity.kind);
      entity.entityClass == "projectile" && !missile.empty())
    return DrawnKind{std::string(missile), 'A'};
  if (const world::ThingKind* kind = world::thingKindNamed(entity.kind);
      kind && !kind->sprite.empty())
    return DrawnKind{std::string(kind->sprite), kind->frame};
  return std::nullopt;
}

std::vector<std::string_view> projectileKinds() {
  std::vector<std::string_view> kinds;
  for (const auto& missile : kMissiles) kinds.push_back(missile.first);
  return kinds;
}

std::vector<SpriteInstance> entitySprites(const world::World& world, const Session& session,
                                          const std::vector<EntityState>& state, int hiddenEntity,
                                          int tick) {
  std::vector<SpriteInstance> sprites;
  for (size_t i = 0; i < session.entities.size() && i < state.size(); ++i) {
    const Entity& entity = session.entities[i];
    const EntityState& now = state[i];
    if (!now.present || static_cast<int>(i) == hiddenEntity) continue;
    const bool player = entity.entityClass == "player";
    const bool dead = (player || entity.entityClass == "monster") && now.health <= 0;
    std::string sprite;
    char frame = 'A';
    bool marker = false;
    const std::optional<DrawnKind> living = drawnKind(entity);
    const Poses* poses = living ? posesOf(living->sprite) : nullptr;
    // A body that fell a moment ago is still falling: its death frames, one after another.
    std::optional<int> fell;
    if (dead && poses && tick >= 0)
      fell = lastEvent(session, tick, kDyingFrames * kDyingTicksPerFrame, "die",
                       static_cast<int>(i), true);
    if (fell && hasFrame(world, living->sprite,
                         static_cast<char>(poses->death + (tick - *fell) / kDyingTicksPerFrame))) {
      sprite = living->sprite;
      frame = static_cast<char>(poses->death + (tick - *fell) / kDyingTicksPerFrame);
    } else if (dead) {
      if (const world::ThingKind* corpse =
              world::thingKindNamed("dead " + (player ? std::string("player") : entity.kind))) {
        sprite = std::string(corpse->sprite);
        frame = corpse->frame;
      } else if (const world::ThingKind* kind = world::thingKindNamed(entity.kind);
                 kind && lastDeathFrame(entity.kind)) {
        sprite =
            std::string(kind->sprite);  // no corpse decoration of its own: its last death frame
        frame = lastDeathFrame(entity.kind);
      } else {
        continue;  // gone when dead (a lost soul, a pain elemental)
      }
    } else if (living) {
      sprite = living->sprite;
      frame = living->frame;
    } else {
      // A kind this program does not know still shows where it is: a plain figure for a
      // monster, a shimmer for anything else.
      const bool figure = entity.entityClass == "monster";
      sprite = figure ? "PLAY" : "TFOG";
      frame = figure ? 'A' : 'B';
      marker = figure;
    }
    if (!hasFrame(world, sprite, frame)) continue;
    bool lit = false;
    if (tick >= 0 && !dead && poses && living->sprite == sprite) {
      const int entityIndex = static_cast<int>(i);
      char pose = 0;
      if (const auto shot = lastEvent(session, tick + kFlashLeadTicks,
                                      kAttackTicks + kFlashLeadTicks, "shoot", entityIndex, true)) {
        const bool flash = poses->flash && tick - *shot < kFlashTicks;
        pose = flash ? poses->flash : poses->attack;
        lit = flash;
      } else if (lastEvent(session, tick, kPainTicks, "hit", entityIndex, false)) {
        pose = poses->pain;
      }
      if (pose && hasFrame(world, sprite, pose)) {
        frame = pose;
      } else {
        lit = false;
      }
    }
    SpriteInstance instance;
    instance.entity = static_cast<int>(i);
    instance.position = {now.x, now.y, now.z};
    instance.angle = now.angle;
    instance.sprite = sprite;
    instance.frame = frame;
    if (player) instance.translation = translationForColor(entity.color);
    if (marker) instance.translation = PlayerTranslation::kBrown;
    // A colourist lights the characters: the room may be night, but whoever acts in it, and
    // what it carries or leaves, is seen.
    instance.light = std::max(lightAt(world, {now.x, now.y}), kLeastEntityLight);
    instance.fullBright = lit || fullBright(instance.sprite) || entity.entityClass == "projectile";
    sprites.push_back(std::move(instance));
  }
  return sprites;
}

}  // namespace gamecomic::render
