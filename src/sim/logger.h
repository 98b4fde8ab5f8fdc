// Recording: the Logger turns the world's state each tic into a session log, the state at tic
// 0 and then per tic only what changed beyond a small epsilon, with the tic's events.
#pragma once

#include <string>
#include <vector>

#include "log/session.h"

namespace gamecomic::sim {

class Logger {
 public:
  explicit Logger(Session& session) : session_(session) {}

  // An entity present from tic 0; its index in the session's entities.
  int addEntity(Entity entity);
  // An entity that appears at tick (a projectile), listed among the tic's spawns.
  int spawn(int tick, Entity entity);
  // Starts tic t; what the previous tic recorded goes into the session unless it is empty.
  void beginTick(int t);
  Event& event(std::string kind, int a, int b = -1);
  // Compares the entity's state with what the log last said and writes the difference.
  void update(int entity, EntityState state);
  void finish() { flush(); }

 private:
  void flush();

  Session& session_;
  std::vector<EntityState> logged_;  // per entity: its state as the log has it so far
  Tick pending_;
};

}  // namespace gamecomic::sim
