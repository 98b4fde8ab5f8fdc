// The render stage as a whole (paper §7): every frame of a directing script rendered from its
// camera, stylized and lettered into a panel, written as a folder of images and panels.xml.
//
//   PanelsConfig config = readPanelsConfig(styleSheet);
//   PanelSet set = makePanels(script, session, views, config, "out/panels");
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "artifacts/panel_set.h"
#include "artifacts/view_renderer.h"
#include "core/style_sheet.h"
#include "director/directing.h"
#include "lettering/letterer.h"
#include "log/session.h"
#include "stylize/stylize.h"

namespace gamecomic::panels {

struct PanelsConfig {
  int width = 1024;                       // panel image, pixels ([render] width)
  int height = 768;                       // ([render] height)
  stylize::StylizeOptions stylize;        // [stylize]
  lettering::LetteringOptions lettering;  // [placement], text from [lettering]
  int jobs = 2;                           // threads for stylization and image writing
  std::string title;      // the book's title; empty: made from the point of view and level
  std::string levelName;  // the map's name in its WAD (world/level_names.h); empty: none
};

// Reads [render], [stylize] and [placement] (and the font of [lettering]) of a style sheet.
// Unknown keys in [render], [stylize] and [placement] are InputErrors with their line.
PanelsConfig readPanelsConfig(const StyleSheet& sheet);

// Frames already rendered, so that a frame several books need is rendered and stylized once.
// Keyed by what decides the picture: the tick, the camera, the size and the style.
class PanelCache;

// Renders, stylizes and letters every frame into outputDir (created if missing): one image a
// frame (PNG), its entity mask (16-bit PNG) and panels.xml. Text that does not fit a frame goes
// on in an equivalent frame after it. Files are written atomically; pictures an earlier run left
// there that this set does not name are removed.
// Pictures come from views, the world of session at each frame's tick. REQUIRES: script was
// directed from a story of session, and views show that session.
// cache may be null. progress, when set, gets (frames done, frames in all).
PanelSet makePanels(const director::DirectingScript& script, const Session& session,
                    ViewRenderer& views, const PanelsConfig& config,
                    const std::filesystem::path& outputDir, PanelCache* cache = nullptr,
                    const std::function<void(int, int)>& progress = {});

// Print pictures: the PDF places some panels larger than their image (a big panel, a stretched
// row, the cover art). Every book that places a picture says how much larger it must be
// (PanelCache::needPrint), then addPrints renders each picture once at the largest scale any
// book needs, and adds it to each panel set as a PanelPrint.
//
//   cache.needPrint(dir / panel.image, 2.4);   // for every placement of every book
//   addPrints(script, session, views, config, set, dir, cache);   // for every book
inline constexpr double kMaxPrintScale = 4;

// Renders (or copies from an earlier book) the prints of the pictures of set that cache says
// are needed, adds them to set's panels, and rewrites outputDir/panels.xml. REQUIRES: set was
// made by makePanels(script, session, views, config, outputDir, &cache).
void addPrints(const director::DirectingScript& script, const Session& session, ViewRenderer& views,
               const PanelsConfig& config, PanelSet& set, const std::filesystem::path& outputDir,
               PanelCache& cache);

class PanelCache {
 public:
  PanelCache();
  ~PanelCache();
  int hits() const;
  int misses() const;
  int printsRendered() const;
  // The picture in `image` (a file makePanels wrote) is placed scale times its size, and its
  // panel reaches reachX past the image on the left and right and reachY above and below
  // (image pixels). Scales up to 1.005 and reaches under half a pixel need nothing; the
  // largest scale (up to kMaxPrintScale) and the furthest reach count.
  void needPrint(const std::filesystem::path& image, double scale, double reachX = 0,
                 double reachY = 0);

 private:
  friend PanelSet makePanels(const director::DirectingScript&, const Session&, ViewRenderer&,
                             const PanelsConfig&, const std::filesystem::path&, PanelCache*,
                             const std::function<void(int, int)>&);
  friend void addPrints(const director::DirectingScript&, const Session&, ViewRenderer&,
                        const PanelsConfig&, PanelSet&, const std::filesystem::path&, PanelCache&);
  struct Data;
  std::unique_ptr<Data> data_;
};

}  // namespace gamecomic::panels
