// Writing session logs in canonical form: attributes in a fixed order, numbers in their
// shortest exact form, so that the same Session always gives the same bytes and reading the
// output gives the same Session back.
#pragma once

#include <filesystem>
#include <ostream>

#include "log/session.h"

namespace gamecomic {

void writeSession(const Session& session, std::ostream& out);
// Atomic: the file appears complete or not at all.
void writeSessionFile(const Session& session, const std::filesystem::path& path);

}  // namespace gamecomic
