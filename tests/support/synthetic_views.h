// A renderer for tests with neither GL nor a WAD: every entity present at the tick is drawn as
// an upright box the size of a body, in a colour of its own, over a sky above the horizon and a
// floor below it. Boxes hide one another by depth; there are no walls (the camera solver's sight
// lines come from the map, not from the pictures).
#pragma once

#include <vector>

#include "artifacts/view_renderer.h"
#include "log/replay.h"
#include "log/session.h"

namespace gamecomic::testing {

class SyntheticViews final : public ViewRenderer {
 public:
  // REQUIRES: session outlives the views.
  explicit SyntheticViews(const Session& session);

  void renderInto(const Camera& camera, int tick, int hiddenEntity, const FrameRequest& request,
                  FrameBuffers& out) override;

  struct Call {
    int tick = 0;
    int hiddenEntity = -1;
    int width = 0;
    int height = 0;
    unsigned buffers = 0;
    Camera camera;
  };
  const std::vector<Call>& calls() const { return calls_; }

 private:
  const Session& session_;
  Replay replay_;
  std::vector<EntityState> state_;
  std::vector<Call> calls_;
};

}  // namespace gamecomic::testing
