// gamecomic: the program. A thin frame over the stages; each subcommand is in cmd_<name>.cpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>

#include "cli/commands.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/text.h"
#include "core/version.h"
#include "render/gl_context.h"

int main(int argc, char** argv) {
  gamecomic::stopCleanlyOnSignals();
  CLI::App app{
      "GameComic turns a recorded session of a 3D game into comic books.\n"
      "Exit status: 0 done, 1 bad input, 2 bad usage, 3 internal error, 4 this machine cannot\n"
      "render (no OpenGL through EGL).",
      "gamecomic"};
  app.set_version_flag("--version", std::string("gamecomic ") + gamecomic::kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);

  gamecomic::cli::addDemoCommand(app);
  gamecomic::cli::addBookCommand(app);
  gamecomic::cli::addBatchCommand(app);
  gamecomic::cli::addGalleryCommand(app);
  gamecomic::cli::addValidateCommand(app);
  gamecomic::cli::addSimulateCommand(app);
  gamecomic::cli::addImportCommand(app);
  gamecomic::cli::addSceneCommand(app);
  gamecomic::cli::addDirectCommand(app);
  gamecomic::cli::addRenderCommand(app);
  gamecomic::cli::addLayoutCommand(app);
  gamecomic::cli::addPublishCommand(app);
  gamecomic::cli::addSnapshotCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "gamecomic: %s\nRun with --help for more information.\n", e.what());
    return 2;
  } catch (const gamecomic::Interrupted& stop) {
    std::fprintf(stderr, "gamecomic: %s; what the run was making is removed\n", stop.what());
    return 128 + stop.signal();
  } catch (const gamecomic::InputError& e) {
    std::fprintf(stderr, "gamecomic: %s\n", gamecomic::terminalSafe(e.what()).c_str());
    return 1;
  } catch (const gamecomic::UsageError& e) {
    std::fprintf(stderr, "gamecomic: %s\n", gamecomic::terminalSafe(e.what()).c_str());
    return 2;
  } catch (const gamecomic::render::GlUnavailableError& e) {
    std::fprintf(stderr, "gamecomic: %s\n", e.what());
    return 4;
  } catch (const std::filesystem::filesystem_error& e) {
    // A folder that cannot be made or moved: the user's disk, permissions or paths.
    const std::string path = e.path1().empty() ? "" : e.path1().string() + ": ";
    std::fprintf(stderr, "gamecomic: %s%s\n", gamecomic::terminalSafe(path).c_str(),
                 gamecomic::terminalSafe(e.code().message()).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(
        stderr, "gamecomic: out of memory; a shorter session, fewer books or --jobs 1 need less\n");
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gamecomic: internal error: %s\n",
                 gamecomic::terminalSafe(e.what()).c_str());
    return 3;
  }
  return 0;
}
