// Views of a session's world through the GL renderer (see session_views.h).
#include "render/session_views.h"

#include <utility>

#include "render/renderer.h"
#include "render/world_scene.h"
#include "world/map_at_tick.h"

namespace gamecomic::render {

struct SessionViews::MapState {
  std::vector<std::pair<int, int>> heights;  // floor and ceiling of every sector
  world::Mesh mesh;
  RenderScene scene;
  std::unique_ptr<Renderer> renderer;  // draws scene, so it goes first
  ~MapState() { renderer.reset(); }
};

SessionViews::SessionViews(const world::World& world, const Session& session, GlContext& context)
    : world_(world), session_(session), context_(context), replay_(session) {}

SessionViews::~SessionViews() = default;

void SessionViews::renderInto(const Camera& camera, int tick, int hiddenEntity,
                              const FrameRequest& request, FrameBuffers& out) {
  if (tick != spritesTick_ || !mapState_) {
    // Doors and lifts as they stand at this tick: the mesh is rebuilt only when they moved.
    const world::Map map = world::mapAtTick(world_, session_, tick);
    const std::vector<std::pair<int, int>> heights = world::sectorHeights(map);
    if (!mapState_ || mapState_->heights != heights) {
      mapState_.reset();
      auto state = std::make_unique<MapState>();
      state->heights = heights;
      state->mesh = world::buildMesh(map, world_.textures);
      state->scene = sceneFromWorld(world_, state->mesh);
      context_.makeCurrent();
      state->renderer = std::make_unique<Renderer>(context_, state->scene);
      mapState_ = std::move(state);
    }
  }
  if (tick != spritesTick_ || hiddenEntity != spritesHidden_) {
    replay_.stateAt(tick, state_);
    sprites_ = entitySprites(world_, session_, state_, hiddenEntity, tick);
    spritesTick_ = tick;
    spritesHidden_ = hiddenEntity;
  }
  mapState_->renderer->render(camera, sprites_, request, out);
}

}  // namespace gamecomic::render
