// A colourist's lift of a dark picture: Doom's dark rooms come out of the renderer too dark to
// read on paper. The shadows are raised with a tone curve on the luminance, given to each pixel
// as a gain on its colour (its hue and saturation kept, as under more light), more on the
// subjects and around them than on the background, so the picture reaches a mean luminance a
// reader can see and the subjects stand out of it; black stays black, white stays white, and
// the curve is never steep enough to turn night into day. A picture bright enough, subjects
// included, is left as it is.
#pragma once

#include <opencv2/core.hpp>

#include "stylize/stylize.h"

namespace gamecomic::stylize {

// Lifts panel (8-bit BGR, before its ink) so that the panel with its ink laid over it (ink:
// 8-bit amounts, 255 = full ink of inkColor, BGR) has a mean luminance of at least target, and
// the subjects (8-bit, 255 where an entity is) half as much again, as far as the steepest curve
// allowed goes. Unchanged, bit for bit, when the picture and its subjects reach target already,
// or target is 0.
void liftDarks(cv::Mat& panel, const cv::Mat& ink, const cv::Vec3f& inkColor,
               const cv::Mat& subjects, double target);

}  // namespace gamecomic::stylize
