// gamecomic layout PANELS: lays the panels out in rows and pages (§8) and writes book.xml.
#include <cstdio>
#include <memory>
#include <string>

#include "artifacts/panel_set.h"
#include "cli/commands.h"
#include "core/style_sheet.h"
#include "layout/layout.h"
#include "publish/publish.h"

namespace gamecomic::cli {
namespace {

struct LayoutArguments {
  std::string panels;
  std::string styleSheet = "classic";
  uint64_t seed = 1;
  std::string output;
};

std::filesystem::path panelsFileOf(const std::string& argument) {
  std::filesystem::path path(argument);
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) path /= "panels.xml";
  return path;
}

}  // namespace

void addLayoutCommand(CLI::App& app) {
  auto args = std::make_shared<LayoutArguments>();
  CLI::App* command = app.add_subcommand("layout", "Lay panels out in rows and pages: book.xml");
  command->add_option("PANELS", args->panels, "panels.xml, or the folder holding it")->required();
  command
      ->add_option("--style-sheet", args->styleSheet,
                   std::string("a style sheet file, or a shipped style: ") + shippedStyleWords())
      ->capture_default_str();
  command->add_option("--seed", args->seed, "seed of the random panel sizes")
      ->check(kSeed)
      ->capture_default_str();
  command->add_option("-o,--output", args->output, "the book file to write (book.xml)")->required();
  command->callback([args] {
    const std::filesystem::path panelsPath = panelsFileOf(args->panels);
    const std::filesystem::path bookPath(args->output);
    // Everything is checked before anything is written.
    const StyleSheet sheet = StyleSheet::load(args->styleSheet, {publish::dataDir() / "styles"});
    const layout::LayoutStyle style = layout::readLayoutStyle(sheet);
    const PanelSet panels = readPanelSet(panelsPath);

    Book book = layout::layoutBook(panels, style, args->seed);
    std::filesystem::path bookDir = bookPath.parent_path();
    if (bookDir.empty()) bookDir = ".";
    book.panelsFile = std::filesystem::relative(std::filesystem::absolute(panelsPath),
                                                std::filesystem::absolute(bookDir))
                          .generic_string();
    book.styleSheet = recordedStyleSheet(args->styleSheet, bookDir);
    if (!bookPath.parent_path().empty())
      std::filesystem::create_directories(bookPath.parent_path());
    writeBook(book, bookPath);
    size_t story = 0;
    for (const auto& page : book.pages) story += page.kind == PageKind::kStory;
    std::printf("%s: %zu panels on %zu pages (%zu of story), style '%s', seed %llu\n",
                bookPath.string().c_str(), panels.panels.size(), book.pages.size(), story,
                sheet.name().c_str(), static_cast<unsigned long long>(args->seed));
  });
}

}  // namespace gamecomic::cli
