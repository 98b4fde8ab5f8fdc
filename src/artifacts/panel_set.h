// The panels artifact (panels.xml, docs/formats/panels.md): what `gamecomic render` writes and
// layout and publishing read. Pixel coordinates are those of the full, uncropped panel image,
// origin at the top left, y down.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace gamecomic {

inline constexpr int kPanelsFormatVersion = 1;

struct Point {
  double x = 0;
  double y = 0;
};

struct Rect {
  double x = 0;
  double y = 0;
  double width = 0;
  double height = 0;

  bool empty() const { return width <= 0 || height <= 0; }
  double right() const { return x + width; }
  double bottom() const { return y + height; }
};

enum class BalloonKind { kSpeech, kShout, kWhisper, kThought, kCaption, kSound };

// A balloon, caption box or sound effect: vector geometry and text, drawn by the publisher so
// that text stays real text in the PDF.
struct Balloon {
  BalloonKind kind = BalloonKind::kSpeech;
  std::string speaker;        // entity id; empty for captions and sound effects
  std::string text;           // as said; the style sheet decides letter case
  Rect box;                   // the balloon's body
  std::optional<Point> tail;  // tip of the tail, at the speaker's mouth
  double fontSize = 0;        // in image pixels; 0 lets the style sheet decide
  std::string speakerName;    // the speaker's name, for words about the balloon (alt text,
                              // transcript, comic-library metadata); empty: unknown
  bool continues = false;     // its words go on in a later panel's balloon of the same speaker
};

// B, S, F, N of the paper's §8.
enum class PanelType { kBig, kSmall, kFixed, kNeutral };

// An entity seen in the panel.
struct PanelEntity {
  std::string id;
  Point head;  // projected head point
  Rect box;    // bounding box of its pixels
};

// The same picture rendered again, larger and reaching further, for a PDF that places the
// panel larger than its image (a big panel, a stretched row, the cover art) or wider or taller
// than its aspect: the same camera, the same centre, more pixels and a wider field of view.
struct PanelPrint {
  std::string image;  // file name, relative to the panels folder
  int width = 0;      // pixels
  int height = 0;
  double scale = 1;  // its pixels per pixel of the panel's image
  // Where its top left corner lies in the panel image's pixels (0 or less: it reaches past
  // the image by as much on the other side).
  double x = 0;
  double y = 0;

  // The part of the panel's picture plane it shows, in the panel image's pixels.
  Rect area() const { return Rect{x, y, width / scale, height / scale}; }
};

struct Panel {
  std::string id;     // unique in the set, also the image's base name
  std::string image;  // file name, relative to the panels folder
  std::string mask;   // file of entity ids per pixel (16-bit PNG), optional
  int width = 0;      // pixels
  int height = 0;
  PanelType type = PanelType::kNeutral;
  bool peak = false;        // the director's peak: a tall row
  int scene = 0;            // index of the scene it tells
  int tick = 0;             // the moment shown
  std::string mainEntity;   // entity id, empty when a point
  std::string description;  // plain words for alt text: "Green fires the shotgun at the imp"
  Rect foreground;          // bounding box of every foreground entity; empty when none
  std::vector<PanelEntity> entities;
  std::vector<Balloon> balloons;
  std::vector<PanelPrint> prints;  // larger renders of the picture
  FileLoc loc;
};

struct PanelScene {
  std::string title;  // "In the courtyard"
  std::string zone;   // its id
  int startTick = 0;
  int endTick = 0;
  std::string zoneName;  // "the courtyard"; empty: unknown
};

// Someone seen in the panels, for the book's cast page: a player by its name, a monster by
// its kind.
struct CastMember {
  std::string id;    // entity id, as the panels' <entity> elements name it
  std::string role;  // "player" or "monster"
  std::string name;  // "Green"; for a monster its kind: "imp"
  int until = -1;    // a monster: the tick it is killed; -1 when it lives on
};

struct PanelSet {
  std::string title;      // the book's title
  std::string session;    // the session log it came from
  std::string map;        // MAP01
  std::string levelName;  // the map's name in its WAD: "Hydroelectric Plant"; empty: none
  std::string pov;        // point of view entity id
  std::string povName;
  int levelOfDetail = 0;  // 1..4, 0 for a threshold given directly
  std::string style;      // cartoon, focus
  std::string date;       // when the session was played, "YYYY-MM-DD[Thh:mm:ss]"; may be empty
  std::vector<PanelScene> scenes;
  std::vector<CastMember> cast;  // in the order they are first seen
  std::vector<Panel> panels;     // in reading order
  // The cover's picture: the story's strongest moment framed for the cover (not a story
  // panel, never lettered); none where the set has no story.
  std::optional<Panel> cover;
};

// Reads panels.xml; strict, InputError with file:line on anything wrong.
PanelSet readPanelSet(const std::filesystem::path& path);
// Writes panels.xml atomically, canonical.
void writePanelSet(const PanelSet& set, const std::filesystem::path& path);

// Where a story happens, for a reader: the level's name with the article it takes ("the
// Hydroelectric Plant", "Fortress 31", "The Citadel"), in quotes where the name is a title that
// names no place ("“Be Quiet”"), the map's id where the WAD names no level ("MAP11"), or "" with
// neither. A name in a right-to-left script is bidi-isolated.
std::string placeWords(std::string_view levelName, std::string_view map);

// The words panels.xml and book.xml use: "B", "S", "F", "N"; "speech", "shout", "whisper",
// "thought", "caption", "sound".
const char* panelTypeLetter(PanelType type);
const char* balloonKindName(BalloonKind kind);

}  // namespace gamecomic
