// Cairo numbers the images and surfaces of an SVG with a counter shared by the whole process, so
// the same picture drawn after other work gets other ids. Renumbering them in order of first
// appearance gives the same bytes for the same picture, whatever ran before in the process.
//
//   writeFileAtomically(path, canonicalSvgIds(cairoSvgBytes));
#pragma once

#include <string>

namespace gamecomic {

std::string canonicalSvgIds(const std::string& svg);

}  // namespace gamecomic
