// From the world stage to the renderer: a map's mesh and pictures as a RenderScene, and the
// sprites to draw for a map's things or for the entities of a session at some tick.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "log/session.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "world/world.h"

namespace gamecomic::render {

// The map's walls, floors, ceilings and sky with the pictures they use, every sprite of the
// WAD (player sprites once: the renderer recolours them), PLAYPAL and COLORMAP.
RenderScene sceneFromWorld(const world::World& world);
// Same with another mesh of the map (one built from mapAtTick, say).
RenderScene sceneFromWorld(const world::World& world, const world::Mesh& mesh);

// The sprite of each thing placed on the map that has one and appears in multiplayer at skill
// 4 (monsters, items, decorations; starts and markers have none); entity = the thing's index.
std::vector<SpriteInstance> mapThingSprites(const world::World& world);

// The sprite of each present entity of a session state: players as Doom's player sprite in
// their colour, monsters and items by kind (the names of world/things.h), projectiles as
// Doom's missiles (imp fireball, rocket, plasma, ...), dead players and monsters as their
// corpse where Doom has one; a kind without a sprite as a plain marker (see drawnKind).
// hiddenEntity (the one a first-person camera looks out of) is left out.
// With tick >= 0 (the tick state is of), players and monsters take Doom's poses from the
// session's events: the attack frame (its muzzle flash, unlit, right at the shot) for a few
// ticks after a "shoot" by them, the pain frame just after a "hit" on them; otherwise they
// stand (frame A).
// The sprite and frame an entity is drawn with while alive: players PLAY; projectiles their
// missile (projectileKinds()); monsters, items and decorations their kind in Doom's thing table
// (world/things.h, by name). nullopt for a kind this program does not know: entitySprites then
// draws a plain marker (a brown figure for a monster, teleport fog for anything else).
struct DrawnKind {
  std::string sprite;
  char frame = 'A';
};
std::optional<DrawnKind> drawnKind(const Entity& entity);
// The projectile kinds that have a sprite of their own.
std::vector<std::string_view> projectileKinds();

std::vector<SpriteInstance> entitySprites(const world::World& world, const Session& session,
                                          const std::vector<EntityState>& state,
                                          int hiddenEntity = -1, int tick = -1);

}  // namespace gamecomic::render
