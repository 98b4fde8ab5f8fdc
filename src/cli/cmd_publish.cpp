// gamecomic publish BOOK...: the books as PDF, SVG pages, PNG pages, an HTML gallery and CBZ.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "artifacts/book.h"
#include "artifacts/panel_set.h"
#include "cli/commands.h"
#include "core/style_sheet.h"
#include "core/text.h"
#include "publish/publish.h"

namespace gamecomic::cli {
namespace {

struct PublishArguments {
  std::vector<std::string> books;
  std::string formats = "pdf,svg,png,html,cbz";
  std::string styleSheet;  // empty: the one each book was laid out with
  std::string output;
};

struct LoadedBook {
  std::filesystem::path path;
  Book book;
  PanelSet panels;
  std::filesystem::path panelsDir;
  std::string id;
};

}  // namespace

void addPublishCommand(CLI::App& app) {
  auto args = std::make_shared<PublishArguments>();
  CLI::App* command = app.add_subcommand("publish", "Publish books as PDF, SVG, PNG, HTML and CBZ");
  command->add_option("BOOK", args->books, "book.xml files (several make one gallery)")->required();
  command->add_option("--formats", args->formats, "comma-separated: pdf,svg,png,html,cbz")
      ->capture_default_str();
  command->add_option("--style-sheet", args->styleSheet,
                      "publish with this style sheet instead of the book's own");
  command->add_option("-o,--output", args->output, "the output folder")->required();
  command->callback([args] {
    const auto formats = publish::checkedFormats(splitList(args->formats));
    if (formats.empty()) throw UsageError("--formats names no format");
    const auto epoch = publish::sourceDateEpoch();
    const auto stylesDir = publish::dataDir() / "styles";
    const auto templatesDir = publish::dataDir() / "templates" / "html";

    // Read and check every input before writing anything.
    std::vector<LoadedBook> loaded;
    std::set<std::string> ids;
    for (const auto& bookArgument : args->books) {
      LoadedBook entry;
      entry.path = bookArgument;
      entry.book = readBook(entry.path);
      const auto bookDir =
          entry.path.parent_path().empty() ? std::filesystem::path(".") : entry.path.parent_path();
      const std::filesystem::path panelsPath = bookDir / entry.book.panelsFile;
      entry.panels = readPanelSet(panelsPath);
      entry.panelsDir = panelsPath.parent_path();
      std::string id = publish::bookIdFor(entry.book);
      for (int n = 2; ids.count(id); ++n)
        id = publish::bookIdFor(entry.book) + "-" + std::to_string(n);
      ids.insert(id);
      entry.id = id;
      loaded.push_back(std::move(entry));
    }
    std::map<std::string, std::vector<publish::LevelLink>> levelsByPov;
    for (const auto& entry : loaded) {
      levelsByPov[entry.book.pov].push_back({entry.id, entry.book.levelOfDetail});
    }

    const std::filesystem::path outDir(args->output);
    std::vector<publish::PublishedBook> published;
    std::optional<publish::PublishStyle> galleryStyle;
    std::string profileWarning;
    const bool pdf = std::find(formats.begin(), formats.end(), "pdf") != formats.end();
    const std::string profile = pdf ? publish::srgbProfile(profileWarning) : "";
    if (!profileWarning.empty())
      std::fprintf(stderr, "gamecomic: warning: %s\n", terminalSafe(profileWarning).c_str());
    for (const auto& entry : loaded) {
      std::string styleName = args->styleSheet;
      if (styleName.empty()) {
        styleName = entry.book.styleSheet.empty() ? "classic" : entry.book.styleSheet;
        const bool isFile = styleName.find('/') != std::string::npos ||
                            std::filesystem::path(styleName).extension() == ".toml";
        if (isFile && std::filesystem::path(styleName).is_relative()) {
          const auto bookDir = entry.path.parent_path();
          styleName = (bookDir / styleName).string();
        }
      }
      const StyleSheet sheet = StyleSheet::load(styleName, {stylesDir});
      const publish::PublishStyle style = publish::readPublishStyle(sheet);
      publish::PublishOptions options;
      options.formats = formats;
      options.outDir = outDir;
      options.bookId = entry.id;
      options.templatesDir = templatesDir;
      options.sourceDateEpoch = epoch;
      options.levels = levelsByPov[entry.book.pov];
      options.outputProfile = profile;
      publish::PublishedBook done =
          publish::publishBook(entry.book, entry.panels, entry.panelsDir, style, options);
      for (const auto& warning : done.warnings)
        std::fprintf(stderr, "gamecomic: warning: %s\n", terminalSafe(warning).c_str());
      std::printf("%s: %d pages into %s\n", entry.path.string().c_str(), done.pageCount,
                  (outDir / entry.id).string().c_str());
      if (!galleryStyle) galleryStyle = style;
      published.push_back(std::move(done));
    }
    if (std::find(formats.begin(), formats.end(), "html") != formats.end()) {
      publish::writeGallery(published, *galleryStyle, templatesDir, outDir);
      std::printf("gallery: %s\n", (outDir / "index.html").string().c_str());
    }
  });
}

}  // namespace gamecomic::cli
