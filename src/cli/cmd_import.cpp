// gamecomic import: plays a Doom demo in a real Doom engine and writes the session log of it.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "artifacts/truth.h"
#include "cli/commands.h"
#include "cli/session_output.h"
#include "core/atomic_file.h"
#include "core/progress.h"
#include "importer/demo.h"
#include "importer/engine.h"
#include "importer/importer.h"
#include "log/player_colors.h"
#include "log/writer.h"
#include "world/wad_digest.h"
#include "world/wad_search.h"

namespace gamecomic::cli {
namespace {

struct ImportOptions {
  std::string demo;
  std::string wad = "freedoom2.wad";
  std::string truth;
  std::string output;
};

std::filesystem::path programDir() {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot tell where the program is: " + error.message());
  return program.parent_path();
}

void runImport(const ImportOptions& options) {
  // Everything is checked before the engine starts: the demo, the WAD, the engine, the outputs.
  const importer::Demo demo = importer::readDemo(options.demo);
  const std::filesystem::path wadPath = world::findWad(options.wad, {}, FileLoc{"--wad", 0});
  const world::Wad wad = world::Wad::open(wadPath);
  importer::requirePlayableIn(demo, wad);
  const std::filesystem::path engine = importer::findEngine(programDir());
  AtomicFile log(options.output);
  std::optional<AtomicFile> truth;
  if (!options.truth.empty()) truth.emplace(options.truth);
  ProgressBar bar("import", 1000);
  importer::ImportResult result = importer::importDemo(
      demo, wad, wadPath, wadPath.filename().string(), engine, [&bar](int done, int total) {
        bar.update(static_cast<long>(done) * 1000 / std::max(1, total));
      });
  bar.finish();
  commitSession(result.session, result.truth, wad, log, truth);

  const char* ending = result.ending == "exit"   ? "the level was finished"
                       : result.ending == "demo" ? "the demo ended"
                                                 : "the level began again";
  std::string kills;
  for (size_t i = 0; i < result.engine.size(); ++i) {
    const int slot = result.engine[i].slot;
    kills += fmt::format("{}{} {} (the engine counted {})", kills.empty() ? "" : ", ",
                         playerColorInfo(static_cast<PlayerColor>(slot)).name, result.logKills[i],
                         result.engine[i].kills);
  }
  std::printf("%s: %s of %s, %d tics (%.1f s), %d player%s; %s%s%s\n", options.demo.c_str(),
              result.session.world.map.c_str(), wadPath.filename().c_str(), result.tics,
              result.tics / 35.0, demo.players(), demo.players() == 1 ? "" : "s", ending,
              kills.empty() ? "" : "; kills: ", kills.c_str());
}

}  // namespace

void addImportCommand(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* command = app.add_subcommand(
      "import", "Play a Doom demo (.lmp) in a real Doom engine and log what happened");
  command->add_option("demo", options->demo, "the demo: a vanilla Doom 1.9 .lmp file")->required();
  command->add_option("--wad", options->wad, "the IWAD the demo was recorded in")
      ->capture_default_str();
  command->add_option("--truth", options->truth,
                      "also write the players' key beats (kills, deaths, power-ups) here, as XML");
  command->add_option("-o,--output", options->output, "session log to write")->required();
  command->callback([options] { runImport(*options); });
}

}  // namespace gamecomic::cli
