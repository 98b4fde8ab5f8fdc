// Style sheets: loading a chain of TOML files joined by `extends` and merging them by section.
#include "core/style_sheet.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cassert>
#include <map>

#include "core/atomic_file.h"
#include "core/text.h"

namespace gamecomic {

struct StyleSheet::Data {
  toml::table merged;
  std::map<std::string, std::string> sectionFile;  // section -> most derived file setting it
  std::string mainFile;
};

namespace {

const std::vector<std::string> kSections = {
    "render",     // the renderer's panel size and camera
    "stylize",    // the stylizer's style and parameters
    "placement",  // the letterer's balloon placement
    "page",       // page size, bleed, margins, marks, reading direction
    "layout",     // rows, gutters, B/S/F/N ratios
    "panel",      // panel borders and resolution
    "lettering",  // fonts and the looks of balloons, captions and sound effects
    "title",      // the title page
    "pdf",        // PDF metadata and print boxes
    "png",        // PNG pages
    "html",       // the HTML gallery
    "cbz",        // the comic book archive
};

toml::table parseToml(const std::string& text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    throw InputError(FileLoc{name, static_cast<int>(error.source().begin.line)},
                     std::string(error.description()));
  }
}

// Moves every key of from into into; tables are merged key by key, anything else replaced.
void mergeInto(toml::table& into, toml::table& from) {
  for (auto&& [key, node] : from) {
    toml::node* existing = into.get(key.str());
    if (existing && existing->is_table() && node.is_table()) {
      mergeInto(*existing->as_table(), *node.as_table());
      continue;
    }
    node.visit(
        [&, &k = key](auto& concrete) { into.insert_or_assign(k.str(), std::move(concrete)); });
  }
}

bool looksLikeName(const std::string& text) {
  return text.find('/') == std::string::npos && text.find('\\') == std::string::npos &&
         std::filesystem::path(text).extension() != ".toml";
}

std::filesystem::path resolveStyle(const std::string& nameOrPath,
                                   const std::filesystem::path& relativeTo,
                                   const std::vector<std::filesystem::path>& searchDirs,
                                   const FileLoc& where) {
  if (looksLikeName(nameOrPath)) {
    std::vector<std::string> known;
    for (const auto& dir : searchDirs) {
      const auto candidate = dir / (nameOrPath + ".toml");
      std::error_code error;
      if (std::filesystem::is_regular_file(candidate, error)) return candidate;
      for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
        if (entry.path().extension() == ".toml") known.push_back(entry.path().stem().string());
      }
    }
    // A plain file name in the current folder works too.
    std::error_code error;
    if (std::filesystem::is_regular_file(nameOrPath, error)) return nameOrPath;
    std::sort(known.begin(), known.end());
    throw InputError(where, "no style sheet named '" + nameOrPath + "'" +
                                didYouMean(nameOrPath, known) +
                                (known.empty() ? "" : "; shipped styles: " + join(known, ", ")));
  }
  std::filesystem::path path(nameOrPath);
  if (path.is_relative() && !relativeTo.empty()) path = relativeTo / path;
  return path;
}

// Reads one file of the chain and everything it extends, merged, into data.
void loadChain(const std::string& text, const std::string& name,
               const std::vector<std::filesystem::path>& searchDirs,
               std::vector<std::string>& visiting, StyleSheet::Data& data,
               std::vector<std::string>& files, std::string& styleName) {
  toml::table table = parseToml(text, name);
  StrictTable root(table, name, "");
  const std::string extends = root.string("extends", "");
  const std::string ownName = root.string("name", "");
  root.string("description", "");
  for (const auto& section : kSections) root.table(section);
  root.finish();

  if (!extends.empty()) {
    const auto parentPath = resolveStyle(extends, std::filesystem::path(name).parent_path(),
                                         searchDirs, root.loc("extends"));
    const std::string parentName = parentPath.lexically_normal().string();
    if (std::find(visiting.begin(), visiting.end(), parentName) != visiting.end()) {
      root.fail("extends", "style sheets extend each other in a circle: " + join(visiting, " -> ") +
                               " -> " + parentName);
    }
    visiting.push_back(parentName);
    std::string parentText;
    try {
      parentText = readWholeFile(parentPath);
    } catch (const InputError& error) {
      root.fail("extends", "cannot read '" + parentPath.string() + "': " + error.message());
    }
    std::string parentStyle;
    loadChain(parentText, parentPath.string(), searchDirs, visiting, data, files, parentStyle);
    visiting.pop_back();
  }
  files.insert(files.begin(), name);
  for (const auto& section : kSections) {
    if (table.contains(section)) data.sectionFile[section] = name;
  }
  table.erase("extends");
  table.erase("name");
  table.erase("description");
  mergeInto(data.merged, table);
  styleName = ownName.empty() ? std::filesystem::path(name).stem().string() : ownName;
}

}  // namespace

StyleSheet::StyleSheet(std::unique_ptr<Data> data) : data_(std::move(data)) {}
StyleSheet::StyleSheet(StyleSheet&&) noexcept = default;
StyleSheet& StyleSheet::operator=(StyleSheet&&) noexcept = default;
StyleSheet::~StyleSheet() = default;

const std::vector<std::string>& StyleSheet::sectionNames() { return kSections; }

StyleSheet StyleSheet::parse(const std::string& text, const std::string& name,
                             const std::vector<std::filesystem::path>& searchDirs) {
  auto data = std::make_unique<Data>();
  data->mainFile = name;
  std::vector<std::string> visiting{std::filesystem::path(name).lexically_normal().string()};
  std::vector<std::string> files;
  std::string styleName;
  loadChain(text, name, searchDirs, visiting, *data, files, styleName);
  StyleSheet sheet(std::move(data));
  sheet.name_ = styleName;
  sheet.files_ = std::move(files);
  return sheet;
}

std::vector<std::string> styleNamesIn(const std::filesystem::path& stylesDir) {
  std::vector<std::string> names;
  std::error_code error;
  for (std::filesystem::directory_iterator it(stylesDir, error), end; !error && it != end;
       it.increment(error)) {
    if (it->path().extension() == ".toml") names.push_back(it->path().stem().string());
  }
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return std::make_pair(a != "classic", a) < std::make_pair(b != "classic", b);
  });
  return names;
}

bool namesStyleFile(const std::string& nameOrPath) {
  return nameOrPath.find('/') != std::string::npos ||
         std::filesystem::path(nameOrPath).extension() == ".toml";
}

std::string recordedStyleSheet(const std::string& nameOrPath,
                               const std::filesystem::path& bookDir) {
  if (!namesStyleFile(nameOrPath)) return nameOrPath;
  return std::filesystem::relative(std::filesystem::absolute(nameOrPath),
                                   std::filesystem::absolute(bookDir))
      .generic_string();
}

StyleSheet StyleSheet::load(const std::string& nameOrPath,
                            const std::vector<std::filesystem::path>& searchDirs) {
  const auto path = resolveStyle(nameOrPath, {}, searchDirs, FileLoc{nameOrPath, 0});
  return parse(readWholeFile(path), path.string(), searchDirs);
}

StrictTable StyleSheet::section(const std::string& name) const {
  assert(std::find(kSections.begin(), kSections.end(), name) != kSections.end());
  // An absent section reads as an empty one, so every default applies.
  static const toml::table kEmpty;
  const toml::table* table = data_->merged.get_as<toml::table>(name);
  const auto file = data_->sectionFile.find(name);
  return StrictTable(table ? *table : kEmpty,
                     file != data_->sectionFile.end() ? file->second : data_->mainFile, name);
}

}  // namespace gamecomic
