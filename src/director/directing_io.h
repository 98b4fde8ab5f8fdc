// Reading and writing directing scripts (docs/formats/directing.md). Writing is canonical: the
// same script always gives the same bytes. Reading is strict: a file that is not a directing
// script of this version is refused with an InputError "FILE:LINE: what is wrong".
#pragma once

#include <filesystem>
#include <string>

#include "director/directing.h"

namespace gamecomic::director {

std::string formatDirecting(const DirectingScript& script);
// Atomic: the file appears complete or not at all.
void writeDirectingFile(const DirectingScript& script, const std::filesystem::path& path);

DirectingScript readDirecting(const std::filesystem::path& path);
// name is used in messages in place of a path.
DirectingScript parseDirecting(const std::string& text, const std::string& name);

}  // namespace gamecomic::director
