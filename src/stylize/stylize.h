// Stylization (paper §7, Figure 8): turns one rendered frame and its 2½D buffers into a comic
// panel. Two styles, as the paper's:
//   cartoon  the background's colours clustered by mean shift, the foreground's by k-means,
//            stroke-like ink from an anisotropic Laplacian;
//   focus    the background in a few grey tones, the foreground in colour.
// Both add what the paper lacked: ink lines where depth, normals or entity ids break
// (silhouettes, wall edges, floor creases).
//
//   cv::Mat panel = stylize::stylizePanel(buffers, options);   // 8-bit BGR, buffers' size
//
// Same buffers and options give the same pixels (k-means is seeded from options.seed).
#pragma once

#include <cstddef>  // before frame_buffers.h, which uses size_t
#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artifacts/frame_buffers.h"
#include "core/strict_toml.h"
#include "stylize/action_lines.h"

namespace gamecomic::stylize {

enum class Style { kCartoon, kFocus };

// "cartoon", "focus".
const char* styleName(Style style);

// Lengths in pixels are those of a 1024-pixel-wide panel and scale with the panel's width, so
// a 300 dpi render keeps the look of a screen-sized one.
struct StylizeOptions {
  Style style = Style::kCartoon;

  // Background colour clustering (cartoon) and grey tones (focus) run at this fraction of the
  // panel's resolution; the result is smoothly scaled back up. Default: 0.5.
  double workScale = 0.5;
  double spatialRadius = 7;     // mean-shift spatial window, pixels of the working image
  double colorRadius = 28;      // mean-shift colour window, 8-bit colour units
  int meanShiftLevels = 1;      // pyramid levels of the mean shift
  double textureDetail = 0.45;  // share of texture contrast kept within a surface, 1 keeps all
  int backgroundLevels = 6;     // cartoon: lightness bands of the clustered background, 0 = off
  int foregroundClusters = 4;   // k-means colours per entity
  int focusTones = 4;           // focus: grey tones of the background
  uint64_t seed = 1;            // k-means seeding

  double brightness = 1.35;  // multiplies colours before the tone curve: Doom is dark
  double gamma = 0.8;        // tone curve exponent (< 1 lifts the shadows)
  double saturation = 1.35;  // colour saturation of the result, 1 keeps it
  // A picture darker than this mean luminance (0..1, Rec. 601 luma), or with subjects darker,
  // is lifted to it, its subjects to half as much again (stylize/lift.h); 0 leaves every
  // picture as it is. Default: 0.24.
  double liftDarks = 0.24;

  // Ink.
  double strokeSigma = 1.5;      // scale of the anisotropic Laplacian, working pixels
  double strokeThreshold = 6;    // curvature (8-bit units) where a stroke starts
  double strokeWeight = 1.0;     // strength of the Laplacian strokes, 0 turns them off
  double silhouetteWidth = 4.0;  // lines around entities and at depth jumps
  double creaseWidth = 2.5;      // lines at wall edges and other creases
  double depthThreshold = 0.03;  // relative break of 1/depth that makes a line
  double creaseAngle = 30;       // degrees between neighbouring normals that make a line
  bool materialLines = true;     // a line where the material changes (wall to floor, to sky)

  // Not a style key: the panel's width the line widths scale with, when the frame is more
  // than the panel (a print reaching past it); 0: the frame's own width.
  double panelWidth = 0;
  // Not a style key: the characters drawn in a colour of their own (the players), by their
  // value in the id buffer: the hue (degrees) of their colour. Their shades of it are drawn
  // vivid, so that a reader tells Green from Blue at a glance.
  std::map<uint32_t, double> characterHues;
  // Not a style key: the picture's shots, drawn over it as lines of fire (action_lines.h).
  std::vector<ActionLine> actionLines;
};

// Reads a style sheet's [stylize] table; every key optional, unknown keys left for the
// caller's finish(). An out-of-range value is an InputError at its line.
StylizeOptions readStylizeOptions(StrictTable& table);

// The stylized panel, 8-bit BGR of the buffers' size.
// REQUIRES: buffers' vectors have the sizes FrameBuffers documents (checked: a mismatch throws
// std::invalid_argument, a renderer bug).
cv::Mat stylizePanel(const FrameBuffers& buffers, const StylizeOptions& options);

// The frame's colour as 8-bit BGR (what OpenCV's own filters take).
cv::Mat colorImage(const FrameBuffers& buffers);
// Entity ids per pixel (entity index + 1, 0 for the world) as a 32-bit signed image.
cv::Mat entityIds(const FrameBuffers& buffers);
// 255 where an entity is, 0 elsewhere: the foreground mask.
cv::Mat foregroundMask(const FrameBuffers& buffers);

// Mean luminance of an 8-bit BGR picture, 0..1: the Rec. 601 luma of its sRGB values (OpenCV's
// grey), what lift-darks aims at and the book's report measures.
double meanLuminance(const cv::Mat& bgr8);

}  // namespace gamecomic::stylize
