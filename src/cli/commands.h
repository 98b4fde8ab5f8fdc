// The subcommands of the program. Each lives in its own cmd_<name>.cpp and adds itself to the
// app; its callback throws InputError (exit 1), UsageError (exit 2) or lets other exceptions
// through (exit 3), and main turns them into messages.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <string>

namespace gamecomic::cli {

// Refuses a seed that is not a whole number from 0 to 2^64 - 1 ("-1" would wrap around).
inline const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
      const bool digits = !text.empty() && text.size() <= 20 &&
                          text.find_first_not_of("0123456789") == std::string::npos;
      if (digits && (text.size() < 20 || text <= "18446744073709551615")) return "";
      return "a seed is a whole number from 0 to 18446744073709551615, not '" + text + "'";
    },
    "SEED");

// Refuses nan and inf, which the CLI's own number parsing lets through.
inline const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (!text.empty() && end && *end == '\0' && std::isfinite(value)) return "";
      return "expected a finite number, not '" + text + "'";
    },
    "NUMBER");

// The shipped styles, as a command's help names them: "classic, a4, manga, pod, web", read
// from the styles folder; "see the styles folder" where it cannot be found.
std::string shippedStyleWords();

void addValidateCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addBookCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addLayoutCommand(CLI::App& app);
void addPublishCommand(CLI::App& app);
void addSceneCommand(CLI::App& app);
void addDirectCommand(CLI::App& app);
void addSnapshotCommand(CLI::App& app);
void addBatchCommand(CLI::App& app);
void addGalleryCommand(CLI::App& app);
void addImportCommand(CLI::App& app);

}  // namespace gamecomic::cli
