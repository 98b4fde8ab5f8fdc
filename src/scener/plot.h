// The paper's Figure 3 for one story: (a) the interaction level l, (b) h with the granularity
// and the scene cuts, (c) the smoothed l with the thresholds of the four levels of detail and
// the interesting events. Drawn with Cairo; the file name's extension picks SVG or PNG.
#pragma once

#include <filesystem>

#include "scener/scened.h"

namespace gamecomic::scener {

// Throws UsageError for an extension other than .svg or .png, std::runtime_error when the file
// cannot be written. Atomic.
void plotStory(const ScenedStory& story, const std::filesystem::path& path);

}  // namespace gamecomic::scener
