// Lines of fire, as a comic artist draws a shot that the picture alone cannot carry: a bullet is
// too fast to see, so a reader cannot tell whom a gun in a panel is aimed at. Each shot is drawn
// as streaks from the gun to the one it hits (a fan of them for a shotgun's spread) and a burst
// where it hits, in the ink and the bright yellow of the muzzle flash, over the stylized picture.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace gamecomic::stylize {

struct ActionLine {
  // In shares of the picture's width and height from its top-left corner; the gun may lie
  // outside the picture (a shooter behind its edge), the hit inside it.
  double fromX = 0, fromY = 0;
  double toX = 0, toY = 0;
  int streaks = 1;  // 1 for a bullet, more for a spread of pellets
  // The burst's radius, in pixels of a 1024-pixel-wide panel, at most (a small target takes a
  // smaller one).
  double burst = 18;
  // The one hit, by its value in the id buffer (entity index + 1; 0 for none): lit around its
  // outline by the shot's flash, so that a small figure at the end of the line is found.
  uint32_t target = 0;
};

// Draws lines into panel (8-bit BGR). unit: pixels of the panel per pixel of a 1024-pixel-wide
// one, so the strokes keep their weight at any print size. ink: the stylization's ink colour.
void drawActionLines(cv::Mat& panel, const std::vector<ActionLine>& lines, double unit,
                     const cv::Scalar& ink);

// Paints a glow of the flash's light around each line's target (ids: the picture's id buffer,
// 32-bit signed, of panel's size), before the ink: outside the figure, fading outward.
void glowAroundTargets(cv::Mat& panel, const cv::Mat& ids, const std::vector<ActionLine>& lines,
                       double unit);

}  // namespace gamecomic::stylize
