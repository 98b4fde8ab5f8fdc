// The GL side of the seam (artifacts/view_renderer.h): views of a session's world drawn by the
// renderer, with doors and lifts as they stand at each view's tick (world::mapAtTick).
//
//   render::GlContext context;
//   render::SessionViews views(world, session, context);
//   director::CameraSolver solver(world, session, views);
#pragma once

#include <memory>
#include <vector>

#include "artifacts/view_renderer.h"
#include "log/replay.h"
#include "log/session.h"
#include "render/gl_context.h"
#include "render/renderer.h"
#include "world/world.h"

namespace gamecomic::render {

class SessionViews final : public ViewRenderer {
 public:
  // REQUIRES: world, session and context outlive the views.
  SessionViews(const world::World& world, const Session& session, GlContext& context);
  ~SessionViews() override;
  SessionViews(const SessionViews&) = delete;
  SessionViews& operator=(const SessionViews&) = delete;

  void renderInto(const Camera& camera, int tick, int hiddenEntity, const FrameRequest& request,
                  FrameBuffers& out) override;

 private:
  // The map's mesh and a renderer of it, for one set of sector heights: frames come in time
  // order and doors move seldom, so the last one is kept.
  struct MapState;

  const world::World& world_;
  const Session& session_;
  GlContext& context_;
  std::unique_ptr<MapState> mapState_;
  Replay replay_;
  std::vector<EntityState> state_;
  // The sprites of the last view's tick and hidden entity: the camera solver asks for many
  // views of one moment.
  int spritesTick_ = -1;
  int spritesHidden_ = -1;
  std::vector<SpriteInstance> sprites_;
};

}  // namespace gamecomic::render
