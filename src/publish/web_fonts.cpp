// The lettering's fonts shipped with the gallery (see outputs.h).
#include <fontconfig/fontconfig.h>

#include <fstream>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "publish/outputs.h"

namespace gamecomic::publish {
namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return in ? bytes.str() : std::string();
}

// The file fontconfig gives for the family at that weight, when it is that family (not a
// fallback); empty otherwise.
std::filesystem::path fontFile(const std::string& family, int weight) {
  FcPattern* pattern = FcPatternCreate();
  FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
  FcPatternAddInteger(pattern, FC_WEIGHT, weight);
  FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(nullptr, pattern, &result);
  FcPatternDestroy(pattern);
  std::filesystem::path file;
  if (match) {
    FcChar8* found = nullptr;
    FcChar8* file8 = nullptr;
    if (FcPatternGetString(match, FC_FAMILY, 0, &found) == FcResultMatch &&
        FcStrCmpIgnoreCase(found, reinterpret_cast<const FcChar8*>(family.c_str())) == 0 &&
        FcPatternGetString(match, FC_FILE, 0, &file8) == FcResultMatch)
      file = reinterpret_cast<const char*>(file8);
    FcPatternDestroy(match);
  }
  return file;
}

// The licence of a font installed by a Debian package: the package's copyright file, found by
// the font's folder (…/fonts/opentype/comic-neue/ -> /usr/share/doc/fonts-comic-neue/).
std::string licenceOf(const std::filesystem::path& font) {
  const std::string folder = font.parent_path().filename().string();
  for (const std::string& name : {"fonts-" + folder, folder}) {
    const std::string text = readFile(std::filesystem::path("/usr/share/doc") / name / "copyright");
    if (!text.empty()) return text;
  }
  return "";
}

}  // namespace

void shipFonts(const LetteringStyle& lettering, const std::filesystem::path& assetsDir) {
  std::string css =
      "/* The lettering's fonts, shipped with their licences (fonts/*-copyright.txt), so the\n"
      "   words over the pictures are drawn as in the printed book. */\n";
  std::set<std::string> shipped;
  for (const std::string& family : {lettering.font, lettering.soundFont}) {
    for (const int weight : {FC_WEIGHT_REGULAR, FC_WEIGHT_BOLD}) {
      const std::filesystem::path file = fontFile(family, weight);
      if (file.empty() || !shipped.insert(family + std::to_string(weight)).second) continue;
      const std::string licence = licenceOf(file);
      const std::string bytes = readFile(file);
      if (licence.empty() || bytes.empty()) continue;  // no font is shipped without its licence
      std::filesystem::create_directories(assetsDir / "fonts");
      writeFileAtomically(assetsDir / "fonts" / file.filename(), bytes);
      writeFileAtomically(assetsDir / "fonts" / (file.stem().string() + "-copyright.txt"), licence);
      const std::string format = file.extension() == ".otf"     ? "opentype"
                                 : file.extension() == ".woff2" ? "woff2"
                                                                : "truetype";
      css += "@font-face { font-family: \"" + family + "\"; src: url(\"fonts/" +
             file.filename().string() + "\") format(\"" + format +
             "\"); font-weight: " + (weight == FC_WEIGHT_BOLD ? "bold" : "normal") +
             "; font-display: swap; }\n";
    }
  }
  writeFileAtomically(assetsDir / "fonts.css", css);
}

}  // namespace gamecomic::publish
