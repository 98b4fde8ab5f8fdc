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
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/output_paths.h"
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

// Whether a folder holds what publish makes of the book `id` (its PDF, its CBZ, its pages), or
// nothing at all.
bool holdsPublishedBook(const std::filesystem::path& folder, const std::string& id) {
  std::error_code error;
  for (const std::string& name :
       {id + ".pdf", id + ".cbz", std::string("reader"), std::string("png"), std::string("svg")}) {
    if (std::filesystem::exists(folder / name, error)) return true;
  }
  return std::filesystem::is_empty(folder, error);
}

// Before any work: each book's folder in outDir is replaced whole, so it must hold a book that
// publish made, and no book or panels read may lie inside it.
void checkBookFolders(const std::vector<LoadedBook>& loaded, const std::filesystem::path& outDir) {
  std::vector<NamedInput> inputs;
  std::vector<std::filesystem::path> replaced = {outDir / ".incoming"};
  for (const LoadedBook& entry : loaded) {
    inputs.push_back({"the book", entry.path});
    inputs.push_back({"its panels", entry.panelsDir});
    replaced.push_back(outDir / entry.id);
    replaced.push_back(outDir / ("." + entry.id + ".old"));
  }
  refuseInputsInside(inputs, replaced);
  for (const LoadedBook& entry : loaded) {
    const std::filesystem::path folder = outDir / entry.id;
    std::error_code error;
    if (!std::filesystem::exists(std::filesystem::symlink_status(folder, error)) ||
        holdsPublishedBook(folder, entry.id))
      continue;
    throw InputError({folder.string(), 0},
                     "holds no book that publish made (no " + entry.id + ".pdf, " + entry.id +
                         ".cbz, reader/, png/ or svg/), and a book's folder is replaced whole; "
                         "move it away or give another -o");
  }
}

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
    checkBookFolders(loaded, outDir);
    // Each book is published beside its place and then takes it whole, so no page of an older
    // book of the same name survives beside the new one.
    const ScratchFolder scratch(outDir / ".incoming");
    const std::filesystem::path& incoming = scratch.path();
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
        if (namesStyleFile(styleName) && std::filesystem::path(styleName).is_relative()) {
          const auto bookDir = entry.path.parent_path();
          styleName = (bookDir / styleName).string();
        }
      }
      const StyleSheet sheet = StyleSheet::load(styleName, {stylesDir});
      const publish::PublishStyle style = publish::readPublishStyle(sheet);
      publish::PublishOptions options;
      options.formats = formats;
      options.outDir = incoming;
      options.bookId = entry.id;
      options.bookFile = entry.path.string();
      options.templatesDir = templatesDir;
      options.sourceDateEpoch = epoch;
      options.levels = levelsByPov[entry.book.pov];
      options.outputProfile = profile;
      publish::PublishedBook done =
          publish::publishBook(entry.book, entry.panels, entry.panelsDir, style, options);
      replaceFolder(incoming / entry.id, outDir / entry.id);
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
