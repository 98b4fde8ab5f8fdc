// Reading and writing scened logs (docs/formats/scened.md). Writing is canonical: the same
// story always gives the same bytes. Reading is strict: a file that is not a scened log of
// this version is refused with an InputError "FILE:LINE: what is wrong".
#pragma once

#include <filesystem>
#include <string>

#include "scener/scened.h"

namespace gamecomic::scener {

std::string formatScened(const ScenedStory& story);
// Atomic: the file appears complete or not at all.
void writeScenedFile(const ScenedStory& story, const std::filesystem::path& path);

ScenedStory readScened(const std::filesystem::path& path);
// name is used in messages in place of a path.
ScenedStory parseScened(const std::string& text, const std::string& name);

}  // namespace gamecomic::scener
