// The page loop of publishing: every page is painted once per surface (PDF, SVG, PNG) by the
// same painter, and the PNG render feeds the CBZ and the HTML reader.
#include "publish/publish.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <future>
#include <map>
#include <memory>
#include <optional>

#include "core/atomic_file.h"
#include "core/output_paths.h"
#include "core/progress.h"
#include "core/svg_ids.h"
#include "core/text.h"
#include "publish/image_codec.h"
#include "publish/outputs.h"
#include "publish/page_painter.h"

namespace gamecomic::publish {
namespace {

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

struct ContextDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

void check(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(what + ": " + cairo_status_to_string(status));
  }
}

// A file opened for reading, closed when it goes.
struct OpenFile {
  int fd = -1;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

cairo_status_t readFromFile(void* closure, unsigned char* data, unsigned int length) {
  const int fd = static_cast<OpenFile*>(closure)->fd;
  for (unsigned int got = 0; got < length;) {
    const ssize_t read = ::read(fd, data + got, length - got);
    if (read < 0 && errno == EINTR) continue;
    if (read <= 0) return CAIRO_STATUS_READ_ERROR;
    got += static_cast<unsigned int>(read);
  }
  return CAIRO_STATUS_SUCCESS;
}

// The width and height a PNG's header gives, or (0, 0) when the bytes are no PNG's.
std::pair<long, long> pngHeaderSize(int fd) {
  unsigned char header[24];
  if (::pread(fd, header, sizeof header, 0) != static_cast<ssize_t>(sizeof header) ||
      std::memcmp(header, "\x89PNG\r\n\x1a\n", 8) != 0 || std::memcmp(header + 12, "IHDR", 4) != 0)
    return {0, 0};
  auto word = [&](int at) {
    return long{header[at]} << 24 | long{header[at + 1]} << 16 | long{header[at + 2]} << 8 |
           long{header[at + 3]};
  };
  return {word(16), word(20)};
}

std::string pageName(size_t index, const char* extension) {
  char name[32];
  std::snprintf(name, sizeof name, "%04zu.%s", index + 1, extension);
  return name;
}

// The panel images of one page. The next page's images are decoded on a second thread
// while this page is painted: decoding the panels' PNGs is the largest fixed cost. A panel
// placed larger than its image is drawn from the smallest of its prints that is large enough.
class PanelImages {
 public:
  PanelImages(const PanelSet& panels, std::filesystem::path dir) : dir_(std::move(dir)) {
    for (const auto& panel : panels.panels) byId_[panel.id] = &panel;
    if (panels.cover) byId_[panels.cover->id] = &*panels.cover;
  }
  ~PanelImages() {
    if (next_.valid()) next_.wait();
  }

  // The picture drawn for a placement, and where the panel's image lies in it: a pixel (x, y)
  // of the image is (x - origin.x, y - origin.y) * factor of the picture.
  struct Picture {
    cairo_surface_t* surface = nullptr;
    double factor = 1;
    Point origin;
  };

  // Takes the page's prefetched images, if any, and starts decoding the next page's.
  void beginPage(const BookPage* nextPage, const std::string& bookFile, double dpi) {
    images_.clear();
    if (next_.valid()) images_ = next_.get();  // rethrows the worker's InputError
    if (!nextPage) return;
    std::vector<Job> jobs;
    for (const BookPanel* placed : placedPanels(*nextPage)) {
      Job j = job(*placed, bookFile, dpi);
      if (!images_.count(j.image)) jobs.push_back(std::move(j));
    }
    next_ = std::async(std::launch::async, [jobs = std::move(jobs)] {
      std::map<std::string, SurfacePtr> loaded;
      for (const Job& j : jobs) {
        if (!loaded.count(j.image)) loaded.emplace(j.image, load(j));
      }
      return loaded;
    });
  }

  Picture get(const BookPanel& placed, const std::string& bookFile, double dpi) {
    const Job j = job(placed, bookFile, dpi);
    auto cached = images_.find(j.image);
    if (cached == images_.end()) cached = images_.emplace(j.image, load(j)).first;
    return {cached->second.get(), j.factor, j.origin};
  }

 private:
  struct Job {
    std::filesystem::path path;
    std::string image;
    int width = 0;
    int height = 0;
    double factor = 1;
    Point origin;
    FileLoc loc;
  };

  static std::vector<const BookPanel*> placedPanels(const BookPage& page) {
    std::vector<const BookPanel*> placed;
    for (const auto& art : page.art) placed.push_back(&art);
    for (const auto& row : page.rows) {
      for (const auto& panel : row.panels) placed.push_back(&panel);
    }
    return placed;
  }

  // The image drawn for a placement, read from inside the panels folder.
  Job job(const BookPanel& placed, const std::string& bookFile, double dpi) const {
    Job j = chooseImage(placed, bookFile, dpi);
    refuseLinksWithin(dir_, j.image);
    return j;
  }

  Job chooseImage(const BookPanel& placed, const std::string& bookFile, double dpi) const {
    const auto found = byId_.find(placed.panel);
    if (found == byId_.end()) {
      throw InputError(FileLoc{bookFile, 0}, "the book places panel '" + placed.panel +
                                                 "', which panels.xml does not have");
    }
    const Panel& panel = *found->second;
    Job j{dir_ / panel.image, panel.image, panel.width, panel.height, 1.0, {}, panel.loc};
    const double needed = placedScale(placed, dpi);
    const Rect& crop = placed.crop;
    auto covers = [&](const Rect& area) {
      return area.x <= crop.x + 0.5 && area.y <= crop.y + 0.5 &&
             area.right() >= crop.right() - 0.5 && area.bottom() >= crop.bottom() - 0.5;
    };
    if (needed <= 1.005 && covers(Rect{0, 0, double(panel.width), double(panel.height)})) return j;
    // The first print that covers the crop at the resolution needed, else the first that
    // covers it, else the last.
    const PanelPrint* chosen = nullptr;
    for (const PanelPrint& print : panel.prints) {
      if (covers(print.area()) && print.scale >= needed - 0.005) {
        chosen = &print;
        break;
      }
    }
    for (const PanelPrint& print : panel.prints) {
      if (!chosen && covers(print.area())) chosen = &print;
    }
    if (!chosen && !panel.prints.empty()) chosen = &panel.prints.back();
    if (chosen) {
      j = Job{
          dir_ / chosen->image,        chosen->image, chosen->width, chosen->height, chosen->scale,
          Point{chosen->x, chosen->y}, panel.loc};
    }
    return j;
  }

  // The image decoded, once its header says it has the size panels.xml gives: a picture of
  // another size is never decoded, however large it claims to be.
  static SurfacePtr load(const Job& j) {
    OpenFile file{::open(j.path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC)};
    if (file.fd < 0) {
      const std::string why =
          errno == ELOOP ? "a symbolic link, which is never followed" : std::strerror(errno);
      throw InputError(j.loc, "cannot read panel image '" + j.path.string() + "' (" + why + ")");
    }
    const auto [width, height] = pngHeaderSize(file.fd);
    if (width == 0) {
      throw InputError(j.loc,
                       "panel image '" + j.path.string() + "' is not a PNG (panel images are PNG)");
    }
    if (width != j.width || height != j.height) {
      throw InputError(j.loc, "panel image '" + j.image + "' is " + std::to_string(width) + "x" +
                                  std::to_string(height) + ", panels.xml says " +
                                  std::to_string(j.width) + "x" + std::to_string(j.height));
    }
    SurfacePtr image(cairo_image_surface_create_from_png_stream(readFromFile, &file));
    if (cairo_surface_status(image.get()) != CAIRO_STATUS_SUCCESS) {
      throw InputError(j.loc, "cannot read panel image '" + j.path.string() + "' (" +
                                  cairo_status_to_string(cairo_surface_status(image.get())) +
                                  "; panel images are PNG)");
    }
    return image;
  }

  std::filesystem::path dir_;
  std::map<std::string, const Panel*> byId_;
  std::map<std::string, SurfacePtr> images_;  // by file
  std::future<std::map<std::string, SurfacePtr>> next_;
};

// Rasters of the page's panels at one resolution, made on first use.
class RasterCache {
 public:
  // jpegQuality > 0: JPEG data is attached for vector surfaces to embed as it is.
  RasterCache(PanelImages& images, double dpi, const PublishStyle& style, const Book& book,
              std::string bookFile, int jpegQuality)
      : images_(images),
        dpi_(dpi),
        style_(style),
        book_(book),
        bookFile_(std::move(bookFile)),
        jpegQuality_(jpegQuality) {}

  cairo_surface_t* operator()(const BookPanel& panel) {
    const auto cached = rasters_.find(&panel);
    if (cached != rasters_.end()) return cached->second.get();
    const PanelImages::Picture picture = images_.get(panel, bookFile_, dpi_);
    BookPanel scaled = panel;  // the crop in the picture's pixels
    scaled.crop = Rect{(panel.crop.x - picture.origin.x) * picture.factor,
                       (panel.crop.y - picture.origin.y) * picture.factor,
                       panel.crop.width * picture.factor, panel.crop.height * picture.factor};
    SurfacePtr raster(
        rasterizeCrop(picture.surface, scaled, dpi_, style_.paper, book_.geometry.grayscale));
    if (jpegQuality_ > 0) attachJpeg(raster.get(), jpegQuality_, book_.geometry.grayscale);
    cairo_surface_t* raw = raster.get();
    rasters_.emplace(&panel, std::move(raster));
    return raw;
  }
  void clear() { rasters_.clear(); }

 private:
  PanelImages& images_;
  double dpi_;
  const PublishStyle& style_;
  const Book& book_;
  std::string bookFile_;
  int jpegQuality_;
  std::map<const BookPanel*, SurfacePtr> rasters_;
};

bool isSafeId(const std::string& id) {
  if (id.empty() || id.size() > 100) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_';
  });
}

// A panel's tile in the page render, and its place on the page in percent.
ReaderPanel cutTile(cairo_surface_t* page, const Rect& area, const Book& book, double scale,
                    const std::filesystem::path& tilesDir, const std::string& baseName,
                    std::vector<std::string>& files, const std::string& filesPrefix) {
  const int surfaceWidth = cairo_image_surface_get_width(page);
  const int surfaceHeight = cairo_image_surface_get_height(page);
  const int x0 = std::clamp(static_cast<int>(std::floor(area.x * scale)), 0, surfaceWidth - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor(area.y * scale)), 0, surfaceHeight - 1);
  const int x1 =
      std::clamp(static_cast<int>(std::ceil(area.right() * scale)), x0 + 1, surfaceWidth);
  const int y1 =
      std::clamp(static_cast<int>(std::ceil(area.bottom() * scale)), y0 + 1, surfaceHeight);
  const int width = x1 - x0;
  const int height = y1 - y0;

  // The page's picture is at 3x: the tile is cut from it, then made smaller, 2x from 3x and 1x
  // from 2x (bilinear: fast, and at these ratios it averages the pixels it drops).
  SurfacePtr larger(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  {
    ContextPtr cr(cairo_create(larger.get()));
    cairo_set_source_surface(cr.get(), page, -x0, -y0);
    cairo_paint(cr.get());
  }
  ReaderPanel tile;
  for (const int times : {3, 2, 1}) {
    const int tileWidth = std::max(1, (width * times + 2) / 3);
    const int tileHeight = std::max(1, (height * times + 2) / 3);
    if (times < 3) {
      SurfacePtr smaller(cairo_image_surface_create(CAIRO_FORMAT_RGB24, tileWidth, tileHeight));
      {
        ContextPtr cr(cairo_create(smaller.get()));
        cairo_scale(cr.get(), double(tileWidth) / cairo_image_surface_get_width(larger.get()),
                    double(tileHeight) / cairo_image_surface_get_height(larger.get()));
        cairo_set_source_surface(cr.get(), larger.get(), 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr.get()), CAIRO_FILTER_BILINEAR);
        cairo_paint(cr.get());
      }
      larger = std::move(smaller);
    }
    // JPEG: panels are pictures, and a reader's browser fetches a quarter of PNG's bytes.
    const std::string name =
        baseName + (times == 2 ? "" : "-" + std::to_string(times) + "x") + ".jpg";
    writeFileAtomically(tilesDir / name, encodeJpeg(larger.get(), 88, false));
    files.push_back(filesPrefix + name);
    (times == 3 ? tile.src3x : times == 2 ? tile.src : tile.src1x) = "tiles/" + name;
    tile.width = tileWidth;
    tile.height = tileHeight;
  }
  const double pageWidth = book.geometry.width * scale;
  const double pageHeight = book.geometry.height * scale;
  tile.left = 100.0 * x0 / pageWidth;
  tile.top = 100.0 * y0 / pageHeight;
  tile.widthPercent = 100.0 * width / pageWidth;
  tile.heightPercent = 100.0 * height / pageHeight;
  tile.pixels = Rect{double(x0), double(y0), double(width), double(height)};
  return tile;
}

std::string altText(const Book& book, const BookPanel& panel) {
  std::string alt = panel.description.empty() ? "A panel" : panel.description;
  for (const auto& balloon : panel.balloons) {
    if (balloon.kind == BalloonKind::kSound) {
      alt += ". Sound: " + balloon.text;
    } else if (balloon.kind == BalloonKind::kCaption) {
      alt += ". Caption: " + balloon.text;
    } else {
      alt += ". " + speakerName(book, balloon.speaker, balloon.speakerName) + ": " + balloon.text;
    }
  }
  return alt;
}

}  // namespace

const std::vector<std::string>& formatNames() {
  static const std::vector<std::string> names = {"pdf", "svg", "png", "html", "cbz"};
  return names;
}

std::filesystem::path dataDir() {
  const char* fromEnvironment = std::getenv("GAMECOMIC_DATA_DIR");
  if (fromEnvironment && *fromEnvironment) return fromEnvironment;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot tell where the program is: " + error.message());
  // Installed: <prefix>/bin/gamecomic and <prefix>/share/gamecomic; in the build tree, the
  // links of share/gamecomic beside the program.
  const std::filesystem::path installed =
      (program.parent_path() / GAMECOMIC_DATA_FROM_PROGRAM).lexically_normal();
  const std::filesystem::path buildTree = program.parent_path() / "share" / "gamecomic";
  for (const std::filesystem::path& candidate : {installed, buildTree}) {
    if (std::filesystem::is_directory(candidate / "styles", error)) return candidate;
  }
  throw UsageError("GameComic's styles and templates are neither in " + installed.string() +
                   " nor in " + buildTree.string() +
                   ": install the program with its data, or set GAMECOMIC_DATA_DIR");
}

std::vector<std::string> checkedFormats(const std::vector<std::string>& asked) {
  const auto& known = formatNames();
  for (const std::string& format : asked) {
    if (std::find(known.begin(), known.end(), format) == known.end()) {
      throw UsageError("--formats: unknown format '" + format + "'" + didYouMean(format, known) +
                       "; formats: " + join(known, ","));
    }
  }
  return asked;
}

std::optional<int64_t> sourceDateEpoch() {
  const char* text = std::getenv("SOURCE_DATE_EPOCH");
  if (!text || !*text) return std::nullopt;
  const auto value = parseInteger(text);
  if (!value || *value < 0) {
    throw UsageError(std::string("SOURCE_DATE_EPOCH='") + text + "' is not a count of seconds");
  }
  // Dates are written with four-digit years (PDF, ComicInfo): the last second of 9999 at most.
  constexpr int64_t kLastSecondOf9999 = 253'402'300'799;
  if (*value > kLastSecondOf9999) {
    throw UsageError(std::string("SOURCE_DATE_EPOCH='") + text +
                     "' is after the year 9999; dates are written with four-digit years (at most " +
                     std::to_string(kLastSecondOf9999) + ")");
  }
  return *value;
}

double placedScale(const BookPanel& panel, double dpi) {
  return panel.rect.width / 72.0 * dpi / std::max(panel.crop.width, 1e-9);
}

std::string bookIdFor(const Book& book) {
  std::string id = book.pov.empty() ? std::string("book") : fileNameFor(book.pov);
  if (book.levelOfDetail > 0) id += "-lod" + std::to_string(book.levelOfDetail);
  return id;
}

PublishedBook publishBook(const Book& book, const PanelSet& panels,
                          const std::filesystem::path& panelsDir, const PublishStyle& style,
                          const PublishOptions& options) {
  for (const auto& format : options.formats) {
    if (std::find(formatNames().begin(), formatNames().end(), format) == formatNames().end()) {
      throw UsageError("unknown format '" + format + "'" + didYouMean(format, formatNames()) +
                       "; formats: " + join(formatNames(), ","));
    }
  }
  if (!isSafeId(options.bookId))
    throw UsageError("book id '" + options.bookId + "' is not a folder name");
  auto wants = [&](const char* format) {
    return std::find(options.formats.begin(), options.formats.end(), format) !=
           options.formats.end();
  };
  const bool pdf = wants("pdf"), svg = wants("svg"), png = wants("png"), html = wants("html"),
             cbz = wants("cbz");

  PublishedBook published;
  published.id = options.bookId;
  published.title = book.title;
  published.pov = book.pov;
  published.povName = book.povName;
  published.levelOfDetail = book.levelOfDetail;
  published.pageCount = static_cast<int>(
      std::count_if(book.pages.begin(), book.pages.end(),
                    [](const BookPage& page) { return page.kind != PageKind::kBlank; }));

  const auto bookDir = options.outDir / options.bookId;
  const std::string prefix = options.bookId + "/";
  std::filesystem::create_directories(bookDir);
  if (svg) std::filesystem::create_directories(bookDir / "svg");
  if (png) std::filesystem::create_directories(bookDir / "png");
  if (html) std::filesystem::create_directories(bookDir / "reader" / "tiles");

  PagePainter painter(book, style);
  const BookDate date = bookDate(book, options.sourceDateEpoch);
  const PageGeometry& g = book.geometry;
  const std::string& bookFile = options.bookFile;

  std::string pdfBytes;
  SurfacePtr pdfSurface;
  std::vector<std::string> keywords = options.keywords;
  if (keywords.empty()) keywords = {book.map, book.povName.empty() ? book.pov : book.povName};
  if (pdf) {
    pdfSurface.reset(cairo_pdf_surface_create_for_stream(appendToString, &pdfBytes, g.mediaWidth(),
                                                         g.mediaHeight()));
    check(cairo_surface_status(pdfSurface.get()), "creating the PDF");
    setPdfMetadata(pdfSurface.get(), book, style, keywords, date);
  }
  PdfColours colours{options.outputProfile, ""};
  if (pdf && style.pdfStandard == "x4") {
    if (colours.rgb.empty()) {
      throw InputError(FileLoc{style.name, 0},
                       "[pdf] standard = \"x4\" needs the sRGB profile of Debian's "
                       "icc-profiles-free, which is not installed");
    }
    colours.printer = printerProfile(style.name);
  }

  PanelImages images(panels, panelsDir);
  // Screen pages (PNG, CBZ, the reader) at the style's resolution, but never longer than
  // kMaxPagePixels a side: a poster-sized page is drawn coarser rather than not at all.
  constexpr double kMaxPagePixels = 8192;
  const double scale =
      std::min(style.pngDpi / 72.0, kMaxPagePixels / std::max({g.width, g.height, 1.0}));
  if (scale < style.pngDpi / 72.0 && (png || html || cbz)) {
    published.warnings.push_back(options.bookId + ": its pages are too large for screen pages at " +
                                 formatNumber(style.pngDpi) +
                                 " dpi; PNG, CBZ and reader pages are drawn at " +
                                 formatNumber(std::floor(scale * 72)) + " dpi (" +
                                 formatNumber(kMaxPagePixels) + " pixels a side at most)");
  }
  RasterCache printRasters(images, style.printDpi, style, book, bookFile, style.jpegQuality);
  RasterCache screenRasters(images, scale * 72.0, style, book, bookFile,
                            svg ? style.jpegQuality : 0);
  // The reader's page pictures are its 3x tiles: half as fine again as the screen pages.
  const double readerScale =
      std::min(scale * 1.5, kMaxPagePixels / std::max({g.width, g.height, 1.0}));
  RasterCache readerRasters(images, html ? readerScale * 72.0 : 0, style, book, bookFile, 0);
  const PanelRaster printRaster = [&](const BookPanel& panel) { return printRasters(panel); };
  const PanelRaster screenRaster = [&](const BookPanel& panel) { return screenRasters(panel); };
  const PanelRaster readerRaster = [&](const BookPanel& panel) { return readerRasters(panel); };
  const int pixelWidth = static_cast<int>(std::lround(g.width * scale));
  const int pixelHeight = static_cast<int>(std::lround(g.height * scale));
  const int readerWidth = static_cast<int>(std::lround(g.width * readerScale));
  const int readerHeight = static_cast<int>(std::lround(g.height * readerScale));

  std::vector<PageImage> cbzPages;
  std::vector<size_t> pdfPages;  // the book's pages in the PDF, in order
  std::vector<ReaderPage> readerPages;
  std::map<std::string, const Panel*> panelOf;  // by id
  for (const Panel& panel : panels.panels) panelOf[panel.id] = &panel;
  if (panels.cover) panelOf[panels.cover->id] = &*panels.cover;
  std::optional<ProgressBar> progress;
  if (options.showProgress)
    progress.emplace("publish " + options.bookId, static_cast<long>(book.pages.size()));
  for (size_t index = 0; index < book.pages.size(); ++index) {
    const BookPage& page = book.pages[index];
    images.beginPage(index + 1 < book.pages.size() ? &book.pages[index + 1] : nullptr, bookFile,
                     pdf ? style.printDpi : scale * 72.0);
    // A cover printed apart is not a page of the interior; blank pages are not read on screens.
    if (pdf && !(g.separateCover && page.kind == PageKind::kTitle)) {
      ContextPtr cr(cairo_create(pdfSurface.get()));
      cairo_translate(cr.get(), g.trimLeft(pdfPages.size()), g.bleed + g.slug);
      pdfPages.push_back(index);
      painter.paint(cr.get(), page, printRaster);
      painter.paintCropMarks(cr.get());
      cairo_show_page(cr.get());
      for (const int scene : page.scenesStarting) {
        const std::string name = scene < static_cast<int>(book.scenes.size()) &&
                                         !book.scenes[size_t(scene)].title.empty()
                                     ? book.scenes[size_t(scene)].title
                                     : "Scene " + std::to_string(scene + 1);
        const std::string link = "page=" + std::to_string(pdfPages.size());
        cairo_pdf_surface_add_outline(pdfSurface.get(), CAIRO_PDF_OUTLINE_ROOT, name.c_str(),
                                      link.c_str(), static_cast<cairo_pdf_outline_flags_t>(0));
      }
    }
    if ((png || cbz || html) && page.kind != PageKind::kBlank) {
      // The page as a picture; for the reader, without the balloons' words, which it lays over
      // the picture as live text (`lettering`, the lines in the picture's pixels).
      std::vector<DrawnLine> lettering;
      const auto paintRaster = [&](bool words, int width, int height, const PanelRaster& art) {
        SurfacePtr raster(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
        {
          ContextPtr cr(cairo_create(raster.get()));
          cairo_scale(cr.get(), width / g.width, height / g.height);
          painter.drawWords(words);
          painter.collectLettering(words ? nullptr : &lettering);
          painter.paint(cr.get(), page, art);
          painter.collectLettering(nullptr);
          painter.drawWords(true);
        }
        cairo_surface_flush(raster.get());
        return raster;
      };
      if (png || cbz) {
        const SurfacePtr raster = paintRaster(true, pixelWidth, pixelHeight, screenRaster);
        if (png) {
          const std::string name = pageName(index, "png");
          writeFileAtomically(bookDir / "png" / name, encodePng(raster.get()));
          published.files.push_back(prefix + "png/" + name);
        }
        // Comic readers take JPEG pages: a quarter of PNG's bytes; gray for gray books.
        if (cbz) {
          cbzPages.push_back({pageName(index, "jpg"),
                              encodeJpeg(raster.get(), style.cbzJpegQuality, g.grayscale),
                              pixelWidth, pixelHeight});
        }
      }
      if (html) {
        const SurfacePtr raster = paintRaster(false, readerWidth, readerHeight, readerRaster);
        ReaderPage reader;
        reader.page = &page;
        reader.file = pageName(index, "html");
        reader.lettering = liveLettering(
            lettering, Rect{0, 0, double(readerWidth), double(readerHeight)}, style.lettering.ink);
        for (const BookRow& row : page.rows) {
          for (const BookPanel& placed : row.panels) {
            const auto found = panelOf.find(placed.panel);
            if (found != panelOf.end() && (reader.tick < 0 || found->second->tick < reader.tick))
              reader.tick = found->second->tick;
          }
        }
        const auto tilesDir = bookDir / "reader" / "tiles";
        const std::string tilesPrefix = prefix + "reader/tiles/";
        const std::string pageStem = pageName(index, "x");
        const std::string stem = pageStem.substr(0, pageStem.size() - 2);
        if (index == 0) {
          const int thumbWidth = style.thumbnailWidth;
          const int thumbHeight =
              std::max(1, static_cast<int>(std::lround(thumbWidth * g.height / g.width)));
          SurfacePtr thumb(cairo_image_surface_create(CAIRO_FORMAT_RGB24, thumbWidth, thumbHeight));
          {
            ContextPtr cr(cairo_create(thumb.get()));
            cairo_scale(cr.get(), double(thumbWidth) / readerWidth,
                        double(thumbHeight) / readerHeight);
            cairo_set_source_surface(cr.get(), raster.get(), 0, 0);
            cairo_pattern_set_filter(cairo_get_source(cr.get()), CAIRO_FILTER_GOOD);
            cairo_paint(cr.get());
          }
          writeFileAtomically(bookDir / "reader" / "thumbnail.png", encodePng(thumb.get()));
          published.thumbnail = prefix + "reader/thumbnail.png";
          published.thumbnailWidth = thumbWidth;
          published.thumbnailHeight = thumbHeight;
          published.files.push_back(published.thumbnail);
        }
        if (page.kind == PageKind::kTitle) {
          ReaderPanel cover =
              cutTile(raster.get(), Rect{0, 0, g.width, g.height}, book, readerScale, tilesDir,
                      stem + "-cover", published.files, tilesPrefix);
          cover.id = "cover";
          cover.alt = "Cover: " + (book.title.empty() ? std::string("A GameComic") : book.title) +
                      ". " + storyWords(book);
          reader.panels.push_back(std::move(cover));
        } else {
          int number = 0;
          for (const auto& row : page.rows) {
            for (const auto& panel : row.panels) {
              const double edge = style.border / 2 + 0.5;
              const Rect area{panel.rect.x - edge, panel.rect.y - edge, panel.rect.width + 2 * edge,
                              panel.rect.height + 2 * edge};
              char name[32];
              std::snprintf(name, sizeof name, "%s-%02d", stem.c_str(), ++number);
              ReaderPanel tile = cutTile(raster.get(), area, book, readerScale, tilesDir, name,
                                         published.files, tilesPrefix);
              tile.alt = altText(book, panel);
              tile.id = panel.panel;
              if (const auto found = panelOf.find(panel.panel); found != panelOf.end()) {
                tile.tick = found->second->tick;
                tile.scene = found->second->scene;
              }
              if (style.strip)
                tile.lettering = liveLettering(lettering, tile.pixels, style.lettering.ink);
              reader.panels.push_back(std::move(tile));
            }
          }
        }
        readerPages.push_back(std::move(reader));
      }
    }
    if (svg && page.kind != PageKind::kBlank) {
      std::string svgBytes;
      {
        SurfacePtr surface(
            cairo_svg_surface_create_for_stream(appendToString, &svgBytes, g.width, g.height));
        cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
        std::vector<DrawnLine> lettering;
        {
          ContextPtr cr(cairo_create(surface.get()));
          painter.collectLettering(&lettering);
          painter.paint(cr.get(), page, screenRaster);
          painter.collectLettering(nullptr);
        }
        cairo_surface_finish(surface.get());
        check(cairo_surface_status(surface.get()), "writing an SVG page");
        // The words as text over the drawn letters, last in the page.
        const size_t end = svgBytes.rfind("</svg>");
        if (end != std::string::npos) svgBytes.insert(end, svgTextLayer(lettering));
      }
      const std::string name = pageName(index, "svg");
      writeFileAtomically(bookDir / "svg" / name, canonicalSvgIds(svgBytes));
      published.files.push_back(prefix + "svg/" + name);
    }
    // A page's rasters are its own: memory is bounded by a page, not by the book.
    printRasters.clear();
    screenRasters.clear();
    readerRasters.clear();
    if (progress) progress->update(static_cast<long>(index + 1));
  }
  if (progress) progress->finish();

  if (pdf) {
    cairo_surface_finish(pdfSurface.get());
    check(cairo_surface_status(pdfSurface.get()), "writing the PDF");
    pdfSurface.reset();
    writeFileAtomically(bookDir / (options.bookId + ".pdf"),
                        finishPdf(pdfBytes, book, date, colours, pdfPages));
    published.pdf = prefix + options.bookId + ".pdf";
    published.files.push_back(published.pdf);
    const auto title = std::find_if(book.pages.begin(), book.pages.end(),
                                    [](const BookPage& p) { return p.kind == PageKind::kTitle; });
    if (g.separateCover && title != book.pages.end()) {
      // The cover spread: back cover, spine, front cover, with bleed all round.
      const double spine = static_cast<double>(pdfPages.size()) * g.paperThickness;
      std::string coverBytes;
      {
        SurfacePtr surface(cairo_pdf_surface_create_for_stream(
            appendToString, &coverBytes, 2 * g.width + spine + 2 * (g.bleed + g.slug),
            g.mediaHeight()));
        check(cairo_surface_status(surface.get()), "creating the cover PDF");
        setPdfMetadata(surface.get(), book, style, keywords, date);
        {
          ContextPtr cr(cairo_create(surface.get()));
          cairo_translate(cr.get(), g.bleed + g.slug, g.bleed + g.slug);
          painter.paintCoverSpread(cr.get(), *title, spine, printRaster);
        }
        cairo_surface_finish(surface.get());
        check(cairo_surface_status(surface.get()), "writing the cover PDF");
      }
      const std::string name = options.bookId + "-cover.pdf";
      writeFileAtomically(bookDir / name, finishCoverPdf(coverBytes, book, spine, date, colours));
      published.coverPdf = prefix + name;
      published.files.push_back(published.coverPdf);
    }
  }
  if (cbz) {
    writeCbz(bookDir / (options.bookId + ".cbz"), book, style, cbzPages, date);
    published.cbz = prefix + options.bookId + ".cbz";
    published.files.push_back(published.cbz);
  }
  if (html && !readerPages.empty()) {
    writeReader(book, panels, style, options, readerPages, published.files);
    published.reader = prefix + "reader/" + readerPages.front().file;
    published.transcript = prefix + "reader/transcript.html";
  }
  // What the painter found: missing fonts, and words that did not fit.
  const std::vector<std::string> painted = painter.warnings();
  published.warnings.insert(published.warnings.begin(), painted.begin(), painted.end());
  return published;
}

std::string BookDate::pdf() const {
  char text[32];
  std::snprintf(text, sizeof text, "D:%04d%02d%02d%02d%02d%02dZ", year, month, day, hour, minute,
                second);
  return text;
}

std::string srgbProfile(std::string& warning) {
  const std::filesystem::path path = "/usr/share/color/icc/sRGB.icc";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    warning = "no sRGB colour profile at " + path.string() +
              " (Debian's icc-profiles-free): the PDFs say nothing of what their colours mean";
    return {};
  }
  return readWholeFile(path);
}

std::string BookDate::iso() const {
  char text[32];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d", year, month, day, hour, minute,
                second);
  return text;
}

BookDate bookDate(const Book& book, const std::optional<int64_t>& sourceDateEpoch) {
  BookDate date;
  if (sourceDateEpoch) {
    const std::time_t seconds =
        static_cast<std::time_t>(std::max<int64_t>(*sourceDateEpoch, 315532800));
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    date = BookDate{utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                    utc.tm_hour,        utc.tm_min,     utc.tm_sec};
  } else if (!book.date.empty()) {
    const std::string& d = book.date;
    date.year = std::stoi(d.substr(0, 4));
    date.month = std::stoi(d.substr(5, 2));
    date.day = std::stoi(d.substr(8, 2));
    if (d.size() > 10) {
      date.hour = std::stoi(d.substr(11, 2));
      date.minute = std::stoi(d.substr(14, 2));
      date.second = std::stoi(d.substr(17, 2));
    }
    date.year = std::clamp(date.year, 1980, 2107);
  }
  return date;
}

}  // namespace gamecomic::publish
