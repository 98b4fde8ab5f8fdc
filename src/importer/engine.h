// The Doom engine as a separate process: the patched chocolate-doom (engine/README.md) plays a
// demo headless and writes its trace to a pipe, which is read a line at a time, so memory stays
// bounded however long the demo.
//
//   EngineProcess engine(findEngine(programPath), "freedoom2.wad", demo);
//   std::string line;
//   while (engine.nextLine(line)) ...;
//   engine.finish();
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "importer/demo.h"

namespace gamecomic::importer {

inline constexpr const char* kEngineName = "gamecomic-doom";

// The engine beside the program: PROGRAM_DIR/libexec/gamecomic-doom in the build tree, then
// PROGRAM_DIR/<the install's bin-to-libexec path>/gamecomic-doom. GAMECOMIC_ENGINE, when set,
// names it instead. An InputError saying how to build it when there is none.
std::filesystem::path findEngine(const std::filesystem::path& programDir);

class EngineProcess {
 public:
  // Starts the engine on the demo in the IWAD. Its files (a copy of the demo, its settings, its
  // messages) live in a scratch folder of its own, removed when this is destroyed.
  EngineProcess(const std::filesystem::path& engine, const std::filesystem::path& iwad,
                const Demo& demo);
  ~EngineProcess();
  EngineProcess(const EngineProcess&) = delete;
  EngineProcess& operator=(const EngineProcess&) = delete;

  // The next line of the trace, without its newline; false at the end of the trace.
  bool nextLine(std::string& line);
  // Stops the engine (when it still runs) and waits for it.
  void stop();
  // The engine's last message (what it printed before it ended), for errors.
  std::string lastMessage() const;

 private:
  std::filesystem::path scratch_;
  pid_t pid_ = -1;
  FILE* trace_ = nullptr;
  char* buffer_ = nullptr;
  size_t capacity_ = 0;
};

}  // namespace gamecomic::importer
