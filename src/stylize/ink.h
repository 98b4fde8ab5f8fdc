// Ink for a panel: stroke-like lines from an anisotropic Laplacian of the picture, and lines
// where the 3D buffers break (depth jumps, creases between normals, entity and material
// borders). Each map is 8-bit, 255 = full ink.
#pragma once

#include <opencv2/core.hpp>

#include "artifacts/frame_buffers.h"
#include "stylize/stylize.h"

namespace gamecomic::stylize {

// Strokes from the largest eigenvalue of the Hessian of the grey image (a Laplacian steered
// across the local edge), kept where the curvature is elongated rather than a blob, so they
// follow region borders the way a pen would. grey is 8-bit; sigma and threshold as in options.
cv::Mat anisotropicStrokes(const cv::Mat& grey, double sigma, double threshold);

// Where the 3D buffers break, one pixel wide, 8-bit (255 on a break), full resolution.
struct Breaks {
  cv::Mat silhouette;  // entity borders and depth jumps
  cv::Mat crease;      // bends between surfaces, material borders
};
Breaks findBreaks(const FrameBuffers& buffers, const StylizeOptions& options);

// The breaks drawn with a round pen; widthScale multiplies the options' line widths.
cv::Mat bufferLines(const Breaks& breaks, const StylizeOptions& options, double widthScale);

}  // namespace gamecomic::stylize
