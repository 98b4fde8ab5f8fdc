// Panels made for tests and benchmarks, before any renderer: images drawn with Cairo (a
// room, coloured shapes standing for players and monsters), a foreground box, balloons,
// captions and sound effects, and the panels.xml that describes them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "artifacts/panel_set.h"

namespace gamecomic::testing {

struct SyntheticPanelsOptions {
  int panels = 24;
  int scenes = 3;
  int width = 800;  // image pixels
  int height = 600;
  uint64_t seed = 1;
  // Names and words with markup and PDF string syntax in them, to check they stay text.
  bool hostileText = false;
  std::string levelName;  // the map's name in its WAD; empty: none
};

// Writes the images and panels.xml into dir (created) and returns the set.
PanelSet makeSyntheticPanels(const std::filesystem::path& dir,
                             const SyntheticPanelsOptions& options);

// A panel with no image, for layout tests: width x height, type, foreground and balloons.
Panel makePanel(const std::string& id, PanelType type, int width = 800, int height = 600);

}  // namespace gamecomic::testing
