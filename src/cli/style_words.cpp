// The shipped styles as the commands' help names them (commands.h).
#include "cli/commands.h"
#include "core/style_sheet.h"
#include "core/text.h"
#include "publish/publish.h"

namespace gamecomic::cli {

std::string shippedStyleWords() {
  // Read once, though three commands' help says it.
  static const std::string words = [] {
    try {
      const std::vector<std::string> names = styleNamesIn(publish::dataDir() / "styles");
      if (!names.empty()) return join(names, ", ");
    } catch (const std::exception&) {
      // No data folder: the command that needs a style says so when it runs.
    }
    return std::string("see the styles folder");
  }();
  return words;
}

}  // namespace gamecomic::cli
