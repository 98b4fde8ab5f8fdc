#include "panels/panels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <regex>
#include <set>
#include <string_view>
#include <thread>

#include "artifacts/camera.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/math.h"
#include "core/text.h"
#include "director/frame_rules.h"
#include "director/idioms.h"
#include "director/narration.h"
#include "director/wording.h"
#include "lettering/panel_entities.h"
#include "log/player_colors.h"
#include "log/replay.h"

namespace gamecomic::panels {
namespace {

PanelType panelType(director::LayoutHint hint) {
  switch (hint) {
    case director::LayoutHint::kBig:
      return PanelType::kBig;
    case director::LayoutHint::kSmall:
      return PanelType::kSmall;
    case director::LayoutHint::kFixed:
      return PanelType::kFixed;
    case director::LayoutHint::kNeutral:
      return PanelType::kNeutral;
  }
  return PanelType::kNeutral;
}

BalloonKind balloonKind(director::BalloonKind kind) {
  switch (kind) {
    case director::BalloonKind::kShout:
      return BalloonKind::kShout;
    case director::BalloonKind::kWhisper:
      return BalloonKind::kWhisper;
    case director::BalloonKind::kSpeech:
      return BalloonKind::kSpeech;
  }
  return BalloonKind::kSpeech;
}

std::vector<lettering::Utterance> utterancesOf(const director::FrameDirective& frame) {
  std::vector<lettering::Utterance> utterances;
  // The narrator's words read in the order they tell: the ending's tally and "THE END" last,
  // in a box of its own.
  const bool ending = frame.idiom == "ending";
  if (!frame.narration.empty() && ending)
    utterances.push_back({BalloonKind::kCaption, "", frame.narration});
  const std::string_view caption = frame.caption, theEnd = director::kTheEnd;
  if (ending && caption.size() > theEnd.size() && caption.ends_with(theEnd)) {
    utterances.push_back({BalloonKind::kCaption, "",
                          std::string(caption.substr(0, caption.size() - theEnd.size() - 1))});
    utterances.push_back({BalloonKind::kCaption, "", std::string(theEnd), true});
  } else if (!frame.caption.empty()) {
    utterances.push_back({BalloonKind::kCaption, "", frame.caption});
  }
  if (!frame.narration.empty() && !ending)
    utterances.push_back({BalloonKind::kCaption, "", frame.narration});
  for (const auto& balloon : frame.balloons) {
    utterances.push_back({balloonKind(balloon.kind), balloon.speaker, balloon.text});
  }
  if (!frame.soundEffect.empty())
    utterances.push_back({BalloonKind::kSound, frame.main, frame.soundEffect});
  return utterances;
}

Camera cameraFor(const director::FrameDirective& frame, const Session& session,
                 const std::vector<EntityState>& state) {
  if (frame.camera) return director::cameraOf(*frame.camera);
  // A frame the solver left without a camera looks out of its main entity's eyes.
  const int main = session.findEntity(frame.main);
  if (main >= 0) {
    const EntityState& s = state[static_cast<size_t>(main)];
    return firstPersonCamera({s.x, s.y, s.z}, s.angle);
  }
  const director::Point3 p = frame.point.value_or(director::Point3{});
  return lookAt({p.x - 256, p.y, p.z + 96}, {p.x, p.y, p.z + 32});
}

// Where a frame's picture is taken from, and who is left out of it.
struct FrameView {
  Camera camera;
  int hidden = -1;  // entity index left out (the eyes of a first-person picture), -1 for none
};

FrameView frameView(const director::FrameDirective& frame, const Session& session,
                    const Replay& replay, std::vector<EntityState>& state) {
  replay.stateAt(frame.tick, state);
  const bool firstPerson = frame.shot == director::Shot::kFirstPerson;
  return {cameraFor(frame, session, state), firstPerson ? session.findEntity(frame.main) : -1};
}

// How many times Doom's sprites are magnified (Scale2x, on palette indices) in a picture height
// pixels tall: by the pixels a texel of the frame's subject covers there, so that a close shot
// is drawn rather than blocked out.
int spriteMagnifyFor(const Camera& camera, const director::FrameDirective& frame,
                     const Session& session, const std::vector<EntityState>& state, double height) {
  const int main = session.findEntity(frame.main);
  double distance = 256;  // a point between entities: as far as a wide shot
  if (main >= 0 && frame.shot != director::Shot::kFirstPerson) {
    const EntityState& s = state[static_cast<size_t>(main)];
    distance = std::max(16.0, glm::distance(glm::dvec3(s.x, s.y, s.z + 32), camera.position));
  }
  const double texel = height / 2 / (distance * std::tan(radians(camera.verticalFov) / 2));
  return texel >= 3 ? 4 : texel >= 1.5 ? 2 : 1;
}

// Who fires at whom in a frame: the firing idiom's shot (its subject at the ones it aims at),
// the point of view's death blow (its killer at it); nullopt for any other frame.
struct ShotOf {
  std::string shooter;
  std::vector<std::string> targets;
};
std::optional<ShotOf> shotOf(const director::FrameDirective& frame) {
  if (director::isShot(frame)) return ShotOf{frame.main, frame.secondary};
  if (director::isDeathBlow(frame) && !frame.secondary.empty() &&
      frame.secondary.front() != frame.main)
    return ShotOf{frame.secondary.front(), {frame.main}};
  return std::nullopt;
}

// The lines of fire of a shot frame (shotOf): from the shooter's gun to each one it aims at that
// the picture shows, in shares of a picture width x height pixels taken with
// camera (state holding the frame's tick); seen: the entities the picture shows. None for a
// weapon whose shot the picture draws itself (a missile, a fist).
std::vector<stylize::ActionLine> actionLinesOf(const director::FrameDirective& frame,
                                               const Session& session,
                                               const std::vector<EntityState>& state,
                                               const Camera& camera, int width, int height,
                                               const std::vector<PanelEntity>& seen) {
  std::vector<stylize::ActionLine> lines;
  const std::optional<ShotOf> shot = shotOf(frame);
  const int shooter = shot ? session.findEntity(shot->shooter) : -1;
  if (shooter < 0) return lines;
  const EntityState& from = state[static_cast<size_t>(shooter)];
  const int streaks = director::shotStreaks(session, shooter, from.weapon);
  if (streaks == 0) return lines;
  const bool firstPerson = frame.shot == director::Shot::kFirstPerson;
  for (const std::string& id : shot->targets) {
    const int victim = session.findEntity(id);
    if (victim < 0) continue;
    const EntityState& to = state[static_cast<size_t>(victim)];
    stylize::ActionLine line;
    line.streaks = streaks;
    line.target = static_cast<uint32_t>(victim) + 1;
    // The hit: the victim's chest as the picture shows it, else where it stands.
    const auto shown = std::find_if(seen.begin(), seen.end(),
                                    [&](const PanelEntity& entity) { return entity.id == id; });
    if (shown != seen.end()) {
      line.toX = (shown->box.x + shown->box.width / 2) / width;
      line.toY = (shown->box.y + 0.4 * shown->box.height) / height;
      line.burst = std::clamp(0.4 * shown->box.width * 1024 / width, 12.0, 24.0);
    } else {
      const auto hit = projectToPixel(camera, width, height, {to.x, to.y, to.z + 30});
      if (!hit || hit->x < 0 || hit->y < 0 || hit->x > width || hit->y > height) continue;
      line.toX = hit->x / width;
      line.toY = hit->y / height;
      line.burst = 12;
    }
    // The gun: out of the shooter's chest toward the victim (Doom fires from 32 units up), or
    // below the picture's bottom edge when the picture is the shooter's eyes.
    if (firstPerson && shot->shooter == frame.main) {
      line.fromX = 0.5;
      line.fromY = 1.05;
    } else {
      const glm::dvec2 toward = glm::dvec2(to.x - from.x, to.y - from.y);
      const glm::dvec2 step =
          glm::length(toward) > 1 ? glm::normalize(toward) * 16.0 : glm::dvec2(0, 0);
      const auto gun =
          projectToPixel(camera, width, height, {from.x + step.x, from.y + step.y, from.z + 34});
      if (!gun) {
        line.fromX = line.toX;  // the shooter behind the camera: the burst alone
        line.fromY = line.toY;
      } else {
        line.fromX = gun->x / width;
        line.fromY = gun->y / height;
      }
    }
    lines.push_back(line);
  }
  return lines;
}

// The name of a frame's picture (and panel): the copy-th that goes on with its words after the
// first.
std::string pictureBase(size_t scene, size_t frame, int copy = 0) {
  return fmt::format("s{:02}-f{:03}{}", scene + 1, frame + 1,
                     copy ? fmt::format("-{}", copy) : std::string());
}

// The picture that goes on with words the one before could not hold: from the same eye (nothing
// new comes in the way), closer on who speaks them, or on whom they are said to where the
// speaker is out of the first picture, or on the subject; so that no picture is shown twice in a
// row. seen: the entities of the frame's first picture, taken with camera; copy counts the
// pictures the words have taken after the first.
Camera closerView(const Camera& camera, const director::FrameDirective& frame,
                  const std::vector<PanelEntity>& seen, int width, int height, int copy) {
  std::vector<std::string> subjects;
  if (!frame.balloons.empty()) {
    subjects.push_back(frame.balloons.front().speaker);
    subjects.push_back(frame.balloons.front().addressee);
  }
  subjects.push_back(frame.main);
  // Closer at each copy, kZoomSteps steps; a line that takes more starts closing in again (so
  // two pictures in a row never match), on the next of the subjects seen.
  constexpr int kZoomSteps = 5;
  const int step = (copy - 1) % kZoomSteps + 1;
  const size_t round = static_cast<size_t>((copy - 1) / kZoomSteps);
  std::rotate(subjects.begin(), subjects.begin() + static_cast<long>(round % subjects.size()),
              subjects.end());
  Camera closer = camera;
  closer.verticalFov = std::max(3.0, camera.verticalFov / (1 + 0.6 * step));
  for (const std::string& id : subjects) {
    const auto found = std::find_if(seen.begin(), seen.end(),
                                    [&](const PanelEntity& entity) { return entity.id == id; });
    if (id.empty() || found == seen.end()) continue;
    // A little below the head: a closer view keeps the face in its upper half.
    const double x = found->head.x;
    const double y = found->head.y + 0.3 * std::max(0.0, found->box.bottom() - found->head.y);
    const glm::dvec3 aim = directionThroughPixel(camera, width, height, x, y);
    const Camera turned = lookAt(camera.position, camera.position + aim, closer.verticalFov);
    closer.yaw = turned.yaw;
    closer.pitch = turned.pitch;
    break;
  }
  return closer;
}

// How strongly a frame tells the story's peak, for the cover: the fall of the strongest monster
// (one of the strong), then the point of view's death blow, a power-up, the point of view firing
// at the strongest it shoots (big in the picture over its shoulder: a cover shows its hero), a
// crowded exposition, the fall of a weak monster (whose picture may hold no hero), any big frame.
double coverStrength(const director::FrameDirective& frame, const Session& session,
                     const std::string& pov) {
  auto healthOf = [&](const std::string& id) {
    const int entity = session.findEntity(id);
    return entity >= 0 && session.entities[static_cast<size_t>(entity)].entityClass == "monster"
               ? session.entities[static_cast<size_t>(entity)].initial.health
               : -1;
  };
  if (director::isFall(frame, session)) {
    const int health = healthOf(frame.main);
    if (health >= director::kStrongMonsterHealth) return 100 + health / 10.0;
    if (health >= 0) return 35;
  }
  if (director::isDeathBlow(frame)) return 90;
  if (frame.idiom == "shield") return 80;
  if (director::isShot(frame) && frame.main == pov && !frame.secondary.empty() &&
      healthOf(frame.secondary.front()) >= 0)
    return 60 + std::min(19.0, healthOf(frame.secondary.front()) / 100.0);
  if (frame.idiom == "exposition") return 40 + 5 * static_cast<double>(frame.secondary.size());
  return frame.hint == director::LayoutHint::kBig ? 30 : 0;
}

// The scene and frame of the cover's picture: the strongest, the first of equals.
std::optional<std::pair<size_t, size_t>> coverFrame(const director::DirectingScript& script,
                                                    const Session& session) {
  std::optional<std::pair<size_t, size_t>> best;
  double strongest = -1;
  for (size_t s = 0; s < script.scenes.size(); ++s) {
    for (size_t f = 0; f < script.scenes[s].frames.size(); ++f) {
      const double strength = coverStrength(script.scenes[s].frames[f], session, script.pov);
      if (strength > strongest) best = {s, f}, strongest = strength;
    }
  }
  return best;
}

// The monster the cover's frame shows falling, in title case ("Mancubus", "Baron of Hell"), when it
// is one of the strong (director::kStrongMonsterHealth or more: a cacodemon and up); "" else.
std::string coverFoe(const director::FrameDirective& frame, const Session& session) {
  const int victim = session.findEntity(frame.main);
  if (!director::isFall(frame, session) || victim < 0) return "";
  const Entity& entity = session.entities[static_cast<size_t>(victim)];
  if (entity.entityClass != "monster" || entity.initial.health < director::kStrongMonsterHealth ||
      entity.kind.empty())
    return "";
  std::string name = entity.kind;
  for (size_t i = 0; i < name.size(); ++i) {
    const bool starts = i == 0 || name[i - 1] == ' ' || name[i - 1] == '-';
    const bool small = name.compare(i, 3, "of ") == 0 && i > 0;
    if (starts && !small)
      name[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[i])));
  }
  return name;
}

// The cover's view of its moment: from the same eye, wider, the place around it in the picture.
Camera coverView(Camera camera) {
  camera.verticalFov = std::min(100.0, camera.verticalFov * 1.35);
  return camera;
}

constexpr const char* kCoverBase = "cover";

// A frame's picture (named base) rendered; a view the renderer cannot draw is an input error
// naming the picture, its tick and the directing script.
std::shared_ptr<FrameBuffers> renderFrame(ViewRenderer& views,
                                          const director::DirectingScript& script,
                                          const director::FrameDirective& frame,
                                          const std::string& base, const Camera& camera, int hidden,
                                          const FrameRequest& request) {
  try {
    return std::make_shared<FrameBuffers>(views.render(camera, frame.tick, hidden, request));
  } catch (const ViewTooCrowded& crowded) {
    throw InputError({script.source.empty() ? "the directing script" : script.source, 0},
                     "frame " + base + " (tick " + std::to_string(frame.tick) +
                         ") cannot be drawn: " + crowded.what());
  }
}

// Whether a file name is one of the pictures this stage writes: s01-f001.png (s01-f001-1.png
// for words that go on, cover.png for the cover), its .ids.png mask, its prints s01-f001@2x.png
// and s01-f001@2x-1300x980.png.
bool isPictureName(const std::string& name) {
  static const std::regex picture(
      R"((s[0-9]{2,}-f[0-9]{3,}(-[0-9]+)?|cover)(\.ids|@[0-9.]+x(-[0-9]+x[0-9]+)?)?\.png)");
  return std::regex_match(name, picture);
}

// The set's panels.xml written, and the pictures of an earlier run in outputDir that the set
// does not name removed, so the folder holds what panels.xml says and no more. Files of other
// names are left alone.
void finishPanelsFolder(const PanelSet& set, const std::filesystem::path& outputDir) {
  writePanelSet(set, outputDir / "panels.xml");
  std::set<std::string> named;
  auto name = [&](const Panel& panel) {
    named.insert(panel.image);
    named.insert(panel.mask);
    for (const PanelPrint& print : panel.prints) named.insert(print.image);
  };
  for (const Panel& panel : set.panels) name(panel);
  if (set.cover) name(*set.cover);
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(outputDir, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file(error) && isPictureName(name) && !named.count(name))
      std::filesystem::remove(entry.path(), error);
  }
}

std::string encodePng(const cv::Mat& image) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 6})) {
    throw std::runtime_error("cannot encode a panel as PNG");
  }
  return std::string(bytes.begin(), bytes.end());
}

// Stylization and image writing run on worker threads while the GL thread renders the next
// frame; a bounded queue keeps memory flat.
class Workers {
 public:
  explicit Workers(int count) {
    // Each worker is one of the cores: OpenCV's own threads would only compete with them. The
    // setting is the whole process's, and changing it while another thread does is a race
    // inside its thread pool (a crash now and then): it is set once, before any worker starts.
    static std::once_flag sequentialOpenCv;
    std::call_once(sequentialOpenCv, [] { cv::setNumThreads(1); });
    for (int i = 0; i < std::max(1, count); ++i) threads_.emplace_back([this] { loop(); });
  }
  // Unwinding from another error (finish() not reached): the jobs end, their failure is
  // dropped, and nothing is thrown from here.
  ~Workers() { join(); }

  void add(std::function<void()> job) {
    std::unique_lock lock(mutex_);
    roomy_.wait(lock, [this] { return jobs_.size() < threads_.size() * 2; });
    jobs_.push_back(std::move(job));
    ready_.notify_one();
  }
  // Waits for every job; rethrows the first failure.
  void finish() {
    join();
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  }

 private:
  void join() noexcept {
    {
      std::unique_lock lock(mutex_);
      done_ = true;
      ready_.notify_all();
    }
    for (auto& thread : threads_) {
      if (thread.joinable()) thread.join();
    }
  }

  void loop() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [this] { return done_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
        roomy_.notify_one();
      }
      try {
        job();
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
      }
    }
  }

  std::vector<std::thread> threads_;
  std::deque<std::function<void()>> jobs_;
  std::mutex mutex_;
  std::condition_variable ready_, roomy_;
  bool done_ = false;
  std::exception_ptr failure_;
};

// The players' colours as the stylization draws them: their values in the id buffer (the entity's
// index + 1) to the hues of their colours.
std::map<uint32_t, double> characterHuesOf(const Session& session) {
  std::map<uint32_t, double> hues;
  for (size_t i = 0; i < session.entities.size(); ++i) {
    const Entity& entity = session.entities[i];
    if (entity.entityClass != "player") continue;
    const std::optional<PlayerColor> color = playerColorNamed(entity.color);
    if (color && playerColorInfo(*color).hue)
      hues[static_cast<uint32_t>(i + 1)] = *playerColorInfo(*color).hue;
  }
  return hues;
}

// The players and monsters the panels show, in the order they are first seen, with the tick
// each monster is killed.
std::vector<CastMember> castOf(const PanelSet& set, const Session& session) {
  std::map<int, int> killedAt;  // entity index to tick
  for (const Tick& tick : session.ticks) {
    for (const Event& event : tick.events) {
      if (event.kind == "kill" && event.b >= 0) killedAt.try_emplace(event.b, tick.t);
    }
  }
  std::vector<CastMember> cast;
  std::set<std::string> seen;
  for (const Panel& panel : set.panels) {
    for (const PanelEntity& shown : panel.entities) {
      const int index = session.findEntity(shown.id);
      if (index < 0 || !seen.insert(shown.id).second) continue;
      const Entity& entity = session.entities[static_cast<size_t>(index)];
      if (entity.entityClass == "player") {
        cast.push_back({entity.id, "player", entity.name.empty() ? entity.id : entity.name});
      } else if (entity.entityClass == "monster") {
        const auto killed = killedAt.find(index);
        cast.push_back({entity.id, "monster", entity.kind.empty() ? entity.name : entity.kind,
                        killed == killedAt.end() ? -1 : killed->second});
      }
    }
  }
  return cast;
}

std::string sceneTitle(const Session& session, const director::SceneDirective& scene) {
  const int zone = session.findZone(scene.zone);
  if (zone < 0) return fmt::format("Scene {}", scene.number);
  return "In " + director::zoneName(session, scene.zone);
}

}  // namespace

PanelsConfig readPanelsConfig(const StyleSheet& sheet) {
  PanelsConfig config;
  StrictTable render = sheet.section("render");
  config.width = static_cast<int>(render.integer("width", config.width, {64, 8192}));
  config.height = static_cast<int>(render.integer("height", config.height, {64, 8192}));
  config.lettering.text.size = render.number("text-size", config.lettering.text.size, {4, 400});
  render.finish();
  StrictTable stylizeTable = sheet.section("stylize");
  config.stylize = stylize::readStylizeOptions(stylizeTable);
  stylizeTable.finish();
  StrictTable placement = sheet.section("placement");
  lettering::readPlacementOptions(placement, config.lettering);
  placement.finish();
  // The publisher owns [lettering] and [page]; the letterer measures with the same font and
  // places balloons in the same reading direction.
  StrictTable letteringTable = sheet.section("lettering");
  const std::string font = letteringTable.string("font", "Comic Neue");
  const std::string fallback = letteringTable.string("fallback", "DejaVu Sans");
  config.lettering.text.families = font + ", " + fallback;
  config.lettering.text.upperCase = letteringTable.string("case", "upper") == "upper";
  config.lettering.text.bold = letteringTable.string("weight", "bold") == "bold";
  // A caption's padding is a share of its font size, as the publisher draws it; the publisher
  // reports a bad length.
  double size = 8, padding = 4;
  if (parseLength(letteringTable.string("size", "8pt"), size) &&
      parseLength(letteringTable.string("padding", "4pt"), padding) && size > 0)
    config.lettering.captionPadding = std::clamp(padding / size, 0.0, 2.0);
  StrictTable page = sheet.section("page");
  if (page.string("direction", "ltr") == "rtl")
    config.lettering.direction = lettering::ReadingDirection::kRightToLeft;
  return config;
}

struct PanelCache::Data {
  struct Entry {
    std::filesystem::path image;  // where it was first written
    std::filesystem::path mask;
    lettering::PanelForeground foreground;
    int call = 0;  // the makePanels call that writes it; only later calls copy it
  };
  struct Print {
    std::filesystem::path image;  // where it was first written
    int width = 0;
    int height = 0;
    int call = 0;  // the addPrints call that writes it
  };
  std::mutex mutex;
  int calls = 0;
  std::map<uint64_t, Entry> entries;
  std::map<std::string, uint64_t> keyOfImage;  // every picture file written -> its key
  struct Need {
    double scale = 1;  // the most pixels per pixel of the image a book needs
    int reachX = 0;    // the furthest a book's panel reaches past the image, left and right
    int reachY = 0;    // and above and below
  };
  std::map<uint64_t, Need> needs;
  std::map<uint64_t, Print> prints;
  int printCalls = 0;
  int hits = 0;
  int misses = 0;
  int printsRendered = 0;
};

PanelCache::PanelCache() : data_(std::make_unique<Data>()) {}
PanelCache::~PanelCache() = default;
int PanelCache::hits() const { return data_->hits; }
int PanelCache::misses() const { return data_->misses; }
int PanelCache::printsRendered() const { return data_->printsRendered; }

void PanelCache::needPrint(const std::filesystem::path& image, double scale, double reachX,
                           double reachY) {
  std::lock_guard lock(data_->mutex);
  const auto found = data_->keyOfImage.find(image.lexically_normal().string());
  if (found == data_->keyOfImage.end()) return;
  // Within half a percent (299 ppi for 300) and a pixel the picture serves as it is.
  const bool larger = scale > 1.005;
  const int x = static_cast<int>(std::ceil(std::clamp(reachX, 0.0, 8192.0) - 0.5));
  const int y = static_cast<int>(std::ceil(std::clamp(reachY, 0.0, 8192.0) - 0.5));
  if (!larger && x == 0 && y == 0) return;
  Data::Need& need = data_->needs[found->second];
  if (larger) need.scale = std::max(need.scale, std::min(scale, kMaxPrintScale));
  need.reachX = std::max(need.reachX, x);
  need.reachY = std::max(need.reachY, y);
}

namespace {

uint64_t pictureKey(const director::FrameDirective& frame, const Camera& camera,
                    const PanelsConfig& config, int hidden) {
  ContentHash hash;
  hash.add(static_cast<uint64_t>(frame.tick)).add(static_cast<uint64_t>(hidden + 1));
  for (const double value : {camera.position.x, camera.position.y, camera.position.z, camera.yaw,
                             camera.pitch, camera.verticalFov}) {
    hash.add(formatNumber(value));
  }
  hash.add(static_cast<uint64_t>(config.width)).add(static_cast<uint64_t>(config.height));
  hash.add(stylize::styleName(config.stylize.style))
      .add(static_cast<uint64_t>(config.stylize.seed));
  // A shot's lines of fire are drawn into its picture.
  if (const std::optional<ShotOf> shot = shotOf(frame)) {
    hash.add(shot->shooter);
    for (const std::string& id : shot->targets) hash.add(id);
  }
  return hash.value();
}

}  // namespace

PanelSet makePanels(const director::DirectingScript& script, const Session& session,
                    ViewRenderer& views, const PanelsConfig& config,
                    const std::filesystem::path& outputDir, PanelCache* cache,
                    const std::function<void(int, int)>& progress) {
  std::filesystem::create_directories(outputDir);
  PanelSet set;
  set.session = std::filesystem::path(script.logPath).filename().string();
  set.map = session.world.map;
  set.levelName = config.levelName;
  set.pov = script.pov;
  const int pov = session.findEntity(script.pov);
  set.povName = pov >= 0 ? session.entities[static_cast<size_t>(pov)].name : script.pov;
  set.levelOfDetail = script.level;
  set.style = stylize::styleName(config.stylize.style);
  // The title a reader is told: who, and where as the WAD names it ("Green in the Hydroelectric
  // Plant"), or the strongest foe the cover shows falling ("Green and the Mancubus of the
  // Nukage Pool"); the level of detail is the cover's to say.
  const std::string place = placeWords(set.levelName, set.map);
  const auto coverAt = coverFrame(script, session);
  const std::string foe =
      coverAt ? coverFoe(script.scenes[coverAt->first].frames[coverAt->second], session) : "";
  const std::string who = bidiIsolated(set.povName);
  set.title = !config.title.empty() ? config.title
              : !foe.empty()        ? fmt::format("{} and the {}{}", who, foe,
                                           set.levelName.empty() ? "" : " of " + place)
              : place.empty()       ? fmt::format("{}'s story", who)
                                    : fmt::format("{} in {}", who, place);

  std::vector<std::string> entityIds;
  for (const Entity& entity : session.entities) entityIds.push_back(entity.id);

  const Replay replay(session);
  const int call = cache ? ++cache->data_->calls : 0;
  lettering::Letterer letterer(config.lettering);
  stylize::StylizeOptions stylizeOptions = config.stylize;
  stylizeOptions.characterHues = characterHuesOf(session);
  FrameRequest request;
  request.width = config.width;
  request.height = config.height;

  const int total = static_cast<int>(script.frameCount());
  int done = 0;
  Workers workers(config.jobs);
  std::vector<EntityState> state;
  // The picture of a frame from a view (state holding the frame's tick), rendered (or copied
  // from another book's) and written; what the letterer keeps clear of.
  auto takePicture = [&](const director::FrameDirective& frame, const Camera& view, int hidden,
                         const std::string& base) {
    const uint64_t key = pictureKey(frame, view, config, hidden);
    const std::filesystem::path image = outputDir / (base + ".png");
    const std::filesystem::path mask = outputDir / (base + ".ids.png");
    std::optional<PanelCache::Data::Entry> cached;
    if (cache) {
      std::lock_guard lock(cache->data_->mutex);
      const auto found = cache->data_->entries.find(key);
      if (found != cache->data_->entries.end() && found->second.call < call) cached = found->second;
      cache->data_->keyOfImage[image.lexically_normal().string()] = key;
    }
    if (cached) {
      // The same picture another book needed: a copy, written atomically like the rest.
      ++cache->data_->hits;
      writeFileAtomically(image, readWholeFile(cached->image));
      writeFileAtomically(mask, readWholeFile(cached->mask));
      return cached->foreground;
    }
    FrameRequest magnified = request;
    magnified.spriteMagnify = spriteMagnifyFor(view, frame, session, state, request.height);
    auto buffers = renderFrame(views, script, frame, base, view, hidden, magnified);
    lettering::PanelForeground foreground = lettering::findPanelForeground(*buffers, entityIds);
    if (cache) {
      std::lock_guard lock(cache->data_->mutex);
      ++cache->data_->misses;
      cache->data_->entries.try_emplace(key,
                                        PanelCache::Data::Entry{image, mask, foreground, call});
    }
    stylize::StylizeOptions options = stylizeOptions;
    options.actionLines = actionLinesOf(frame, session, state, view, config.width, config.height,
                                        foreground.entities);
    workers.add([buffers, image, mask, options = std::move(options)] {
      const cv::Mat picture = stylize::stylizePanel(*buffers, options);
      writeFileAtomically(image, encodePng(picture));
      cv::Mat ids16;
      stylize::entityIds(*buffers).convertTo(ids16, CV_16U);
      writeFileAtomically(mask, encodePng(ids16));
    });
    return foreground;
  };

  for (size_t s = 0; s < script.scenes.size(); ++s) {
    const director::SceneDirective& sceneDirective = script.scenes[s];
    set.scenes.push_back({sceneTitle(session, sceneDirective), sceneDirective.zone,
                          sceneDirective.start, sceneDirective.end,
                          director::zoneName(session, sceneDirective.zone)});
    letterer.resetSides();
    std::vector<lettering::Utterance> carried;
    for (size_t f = 0; f < sceneDirective.frames.size(); ++f) {
      const director::FrameDirective& frame = sceneDirective.frames[f];
      const auto [camera, hidden] = frameView(frame, session, replay, state);
      std::vector<lettering::Utterance> utterances = std::move(carried);
      carried.clear();
      for (auto& u : utterancesOf(frame)) utterances.push_back(std::move(u));
      // The frame, then as many pictures as its words need, each closer than the one before.
      std::vector<PanelEntity> firstSeen;
      for (int copy = 0;; ++copy) {
        const std::string base = pictureBase(s, f, copy);
        const lettering::PanelForeground foreground = takePicture(
            frame,
            copy ? closerView(camera, frame, firstSeen, config.width, config.height, copy) : camera,
            hidden, base);
        if (copy == 0) firstSeen = foreground.entities;
        Panel panel;
        panel.id = base;
        panel.width = config.width;
        panel.height = config.height;
        panel.type = panelType(frame.hint);
        panel.peak = frame.peak && copy == 0;
        panel.scene = static_cast<int>(s);
        panel.tick = frame.tick;
        // Through someone's eyes the picture shows what they see, not them.
        panel.mainEntity = frame.shot == director::Shot::kFirstPerson ? std::string() : frame.main;
        panel.description = frame.description;
        panel.foreground = foreground.box;
        panel.entities = foreground.entities;
        panel.image = base + ".png";
        panel.mask = base + ".ids.png";
        lettering::LetteredPanel lettered = letterer.letterPanel(
            {config.width, config.height, foreground.mask, foreground.entities}, utterances);
        const bool placedNothing = lettered.balloons.empty();
        panel.balloons = std::move(lettered.balloons);
        for (Balloon& balloon : panel.balloons) {
          const int speaker = session.findEntity(balloon.speaker);
          if (speaker >= 0)
            balloon.speakerName = session.entities[static_cast<size_t>(speaker)].name;
        }
        set.panels.push_back(std::move(panel));
        utterances = std::move(lettered.carriedOver);
        // The next frame of the scene may be the equivalent frame that goes on with the words;
        // else as many equivalent frames as the words need, while each takes some.
        const bool nextContinues =
            f + 1 < sceneDirective.frames.size() && sceneDirective.frames[f + 1].continued;
        if (utterances.empty() || nextContinues || placedNothing) break;
      }
      carried = std::move(utterances);
      if (progress) progress(++done, total);
    }
  }
  // The cover's picture: the story's strongest moment, framed for the cover.
  if (const auto& at = coverAt) {
    const director::FrameDirective& frame = script.scenes[at->first].frames[at->second];
    const auto [camera, hidden] = frameView(frame, session, replay, state);
    const lettering::PanelForeground foreground =
        takePicture(frame, coverView(camera), hidden, kCoverBase);
    Panel cover;
    cover.id = kCoverBase;
    cover.image = std::string(kCoverBase) + ".png";
    cover.mask = std::string(kCoverBase) + ".ids.png";
    cover.width = config.width;
    cover.height = config.height;
    cover.type = PanelType::kBig;
    cover.scene = static_cast<int>(at->first);
    cover.tick = frame.tick;
    cover.mainEntity = frame.shot == director::Shot::kFirstPerson ? std::string() : frame.main;
    cover.description = frame.description;
    cover.foreground = foreground.box;
    cover.entities = foreground.entities;
    set.cover = std::move(cover);
  }
  workers.finish();
  set.cast = castOf(set, session);
  finishPanelsFolder(set, outputDir);
  return set;
}

void addPrints(const director::DirectingScript& script, const Session& session, ViewRenderer& views,
               const PanelsConfig& config, PanelSet& set, const std::filesystem::path& outputDir,
               PanelCache& cache) {
  PanelCache::Data& data = *cache.data_;
  const int call = ++data.printCalls;
  const Replay replay(session);
  std::vector<EntityState> state;
  std::map<std::string, PanelPrint> printOf;  // picture file -> its print
  stylize::StylizeOptions stylizeOptions = config.stylize;
  stylizeOptions.characterHues = characterHuesOf(session);
  Workers workers(config.jobs);
  // The print of the picture base of a frame, as large as a book needs it, if one does; view
  // turns the frame's camera into the picture's. False when makePanels wrote no such picture.
  auto addPrint = [&](const std::string& base, const director::FrameDirective& frame,
                      const std::function<Camera(const Camera&)>& view) {
    uint64_t key = 0;
    PanelCache::Data::Need need;
    {
      std::lock_guard lock(data.mutex);
      const auto found =
          data.keyOfImage.find((outputDir / (base + ".png")).lexically_normal().string());
      if (found == data.keyOfImage.end()) return false;
      key = found->second;
      const auto needed = data.needs.find(key);
      if (needed == data.needs.end()) return true;
      need = needed->second;
    }
    // In eighths, so that the file says its scale plainly.
    const double scale = std::ceil(need.scale * 8 - 1e-9) / 8;
    PanelPrint print;
    print.scale = scale;
    print.width = static_cast<int>(std::ceil((config.width + 2 * need.reachX) * scale));
    print.height = static_cast<int>(std::ceil((config.height + 2 * need.reachY) * scale));
    if (std::max(print.width, print.height) > 8192) return true;  // the renderer's limit
    print.x = (config.width - print.width / scale) / 2;
    print.y = (config.height - print.height / scale) / 2;
    print.image =
        need.reachX || need.reachY
            ? fmt::format("{}@{}x-{}x{}.png", base, formatNumber(scale), print.width, print.height)
            : fmt::format("{}@{}x.png", base, formatNumber(scale));
    const std::filesystem::path image = outputDir / print.image;
    printOf[base + ".png"] = print;
    std::optional<std::filesystem::path> copyFrom;
    {
      std::lock_guard lock(data.mutex);
      const auto found = data.prints.find(key);
      if (found != data.prints.end() && found->second.call < call &&
          found->second.width == print.width && found->second.height == print.height) {
        copyFrom = found->second.image;
      } else if (found == data.prints.end()) {
        data.prints.emplace(key, PanelCache::Data::Print{image, print.width, print.height, call});
      }
    }
    if (copyFrom) {
      writeFileAtomically(image, readWholeFile(*copyFrom));
      return true;
    }
    ++data.printsRendered;
    const FrameView seen = frameView(frame, session, replay, state);
    Camera camera = view(seen.camera);
    // The lines of fire where the panel's picture has them, in the print's shares.
    stylize::StylizeOptions options = stylizeOptions;
    {
      const Panel* panel = base == kCoverBase ? (set.cover ? &*set.cover : nullptr) : nullptr;
      for (const Panel& p : set.panels) panel = p.id == base ? &p : panel;
      options.actionLines =
          actionLinesOf(frame, session, state, camera, config.width, config.height,
                        panel ? panel->entities : std::vector<PanelEntity>{});
      auto toPrint = [&](double& x, double& y) {
        x = (x * config.width - print.x) * scale / print.width;
        y = (y * config.height - print.y) * scale / print.height;
      };
      for (stylize::ActionLine& line : options.actionLines) {
        toPrint(line.fromX, line.fromY);
        toPrint(line.toX, line.toY);
      }
    }
    // The same centre and focal length in pixels, the field of view as far as it reaches.
    const double half = radians(camera.verticalFov) / 2;
    camera.verticalFov =
        2 * degrees(std::atan(std::tan(half) * print.height / scale / config.height));
    FrameRequest request;
    request.width = print.width;
    request.height = print.height;
    // Doom's sprites are pixel art: enlarged, their texels would print as hard blocks.
    request.spriteMagnify =
        spriteMagnifyFor(camera, frame, session, state, static_cast<double>(print.height));
    auto buffers = renderFrame(views, script, frame, base, camera, seen.hidden, request);
    // The colours are clustered and the strokes found at the working size of the panel's own
    // picture: the print is the same drawing, its ink lines and edges drawn finer.
    options.workScale /= scale;
    options.panelWidth = config.width * scale;
    workers.add([buffers, image, options] {
      // Large pictures compress for speed: they are read once per book that prints them.
      std::vector<uint8_t> bytes;
      if (!cv::imencode(".png", stylize::stylizePanel(*buffers, options), bytes,
                        {cv::IMWRITE_PNG_COMPRESSION, 1})) {
        throw std::runtime_error("cannot encode a print picture as PNG");
      }
      writeFileAtomically(image, std::string(bytes.begin(), bytes.end()));
    });
    return true;
  };
  for (size_t s = 0; s < script.scenes.size(); ++s) {
    const auto& frames = script.scenes[s].frames;
    for (size_t f = 0; f < frames.size(); ++f) {
      for (int copy = 0;; ++copy) {
        const bool written =
            addPrint(pictureBase(s, f, copy), frames[f], [&](const Camera& camera) {
              if (!copy) return camera;
              // Closer on whom the frame's first picture shows, as makePanels took it.
              const auto first =
                  std::find_if(set.panels.begin(), set.panels.end(),
                               [&](const Panel& p) { return p.id == pictureBase(s, f); });
              return closerView(
                  camera, frames[f],
                  first == set.panels.end() ? std::vector<PanelEntity>{} : first->entities,
                  config.width, config.height, copy);
            });
        if (!written) break;  // the frame has no more pictures
      }
    }
  }
  if (const auto at = coverFrame(script, session))
    addPrint(kCoverBase, script.scenes[at->first].frames[at->second], coverView);
  workers.finish();
  auto printsOf = [&](Panel& panel) {
    const auto found = printOf.find(panel.image);
    panel.prints.clear();
    if (found != printOf.end()) panel.prints.push_back(found->second);
  };
  for (Panel& panel : set.panels) printsOf(panel);
  if (set.cover) printsOf(*set.cover);
  finishPanelsFolder(set, outputDir);
}

}  // namespace gamecomic::panels
