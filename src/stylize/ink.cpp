// Ink lines: the paper's anisotropic Laplacian, and lines from depth, normal, id and material
// discontinuities.
#include "stylize/ink.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/math.h"

namespace gamecomic::stylize {

cv::Mat anisotropicStrokes(const cv::Mat& grey, double sigma, double threshold) {
  cv::Mat smooth;
  grey.convertTo(smooth, CV_32F);
  cv::GaussianBlur(smooth, smooth, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  cv::Mat dxx, dyy, dxy;
  cv::Sobel(smooth, dxx, CV_32F, 2, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, dyy, CV_32F, 0, 2, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, dxy, CV_32F, 1, 1, 3, 1, 0, cv::BORDER_REPLICATE);

  // Sobel's second-derivative kernels carry a factor 4; sigma^2 makes the response
  // independent of the scale.
  const float norm = static_cast<float>(sigma * sigma / 4.0);
  const float start = static_cast<float>(threshold);
  const float full = static_cast<float>(threshold * 2.5);
  cv::Mat ink(grey.size(), CV_8U);
  for (int y = 0; y < grey.rows; ++y) {
    const float* xx = dxx.ptr<float>(y);
    const float* yy = dyy.ptr<float>(y);
    const float* xy = dxy.ptr<float>(y);
    uint8_t* out = ink.ptr<uint8_t>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const float half = 0.5f * (xx[x] + yy[x]);
      const float diff = 0.5f * (xx[x] - yy[x]);
      const float root = std::sqrt(diff * diff + xy[x] * xy[x]);
      // Positive curvature is the dark side of an edge or a dark line: where ink goes.
      const float across = (half + root) * norm;
      const float along = std::fabs(half - root) * norm;
      if (across <= start) {
        out[x] = 0;
        continue;
      }
      const float anisotropy = (across - along) / (across + along + 1e-6f);
      const float strength = std::min(1.0f, (across - start) / (full - start));
      out[x] = static_cast<uint8_t>(255.0f * strength * std::clamp(anisotropy * 1.5f, 0.0f, 1.0f) +
                                    0.5f);
    }
  }
  return ink;
}

namespace {}  // namespace

Breaks findBreaks(const FrameBuffers& buffers, const StylizeOptions& options) {
  const int width = buffers.width;
  const int height = buffers.height;
  Breaks breaks{cv::Mat::zeros(height, width, CV_8U), cv::Mat::zeros(height, width, CV_8U)};

  // 1/depth is affine in screen space across a plane, so its second difference is zero on
  // every flat surface however far or slanted, and large at creases and jumps.
  std::vector<float> inverse(buffers.pixelCount());
  for (size_t i = 0; i < inverse.size(); ++i) {
    inverse[i] = buffers.depth[i] > 0 ? 1.0f / buffers.depth[i] : 0.0f;
  }
  const float jumpThreshold = static_cast<float>(std::max(0.1, options.depthThreshold * 4));
  const float bendThreshold = static_cast<float>(options.depthThreshold);
  const float creaseCos = static_cast<float>(std::cos(radians(options.creaseAngle)));

  auto relative = [](float difference, float a, float b) {
    const float scale = std::max(a, b);
    return scale > 0 ? std::fabs(difference) / scale : 0.0f;
  };
  auto compare = [&](size_t a, size_t b, size_t before, size_t after, bool hasOuter) {
    // Returns 2 for a silhouette, 1 for a crease, 0 for none.
    if (buffers.ids[a] != buffers.ids[b]) return 2;
    const float wa = inverse[a];
    const float wb = inverse[b];
    if ((wa == 0) != (wb == 0)) return 2;
    if (relative(wa - wb, wa, wb) > jumpThreshold) return 2;
    if (options.materialLines && buffers.material[a] != buffers.material[b]) return 1;
    const float* na = &buffers.normals[3 * a];
    const float* nb = &buffers.normals[3 * b];
    if (na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2] < creaseCos) return 1;
    if (hasOuter && wa > 0 && wb > 0) {
      // Second differences on both sides of the pair: a bend between a and b shows in one.
      const float wBefore = inverse[before];
      const float wAfter = inverse[after];
      if (wBefore > 0 && relative(wBefore + wb - 2 * wa, wa, wBefore) > bendThreshold) return 1;
      if (wAfter > 0 && relative(wa + wAfter - 2 * wb, wb, wAfter) > bendThreshold) return 1;
    }
    return 0;
  };
  auto mark = [&](int kind, int y, int x, int y2, int x2) {
    if (kind == 0) return;
    cv::Mat& target = kind == 2 ? breaks.silhouette : breaks.crease;
    // The nearer pixel of the pair carries the line, so silhouettes hug their entity.
    const size_t a = static_cast<size_t>(y) * width + x;
    const size_t b = static_cast<size_t>(y2) * width + x2;
    const bool aNearer = inverse[a] >= inverse[b];
    if (aNearer) {
      target.at<uint8_t>(y, x) = 255;
    } else {
      target.at<uint8_t>(y2, x2) = 255;
    }
  };

  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t a = static_cast<size_t>(y) * width + x;
      if (x + 1 < width) {
        const bool outer = x >= 1 && x + 2 < width;
        const size_t b = a + 1;
        mark(compare(a, b, outer ? a - 1 : a, outer ? b + 1 : b, outer), y, x, y, x + 1);
      }
      if (y + 1 < height) {
        const bool outer = y >= 1 && y + 2 < height;
        const size_t b = a + width;
        mark(compare(a, b, outer ? a - width : a, outer ? b + width : b, outer), y, x, y + 1, x);
      }
    }
  }
  return breaks;
}

namespace {

// Widens a one-pixel line mask to a round pen of the given width, anti-aliased.
cv::Mat penLines(const cv::Mat& mask, double width) {
  if (width <= 0) return cv::Mat::zeros(mask.size(), CV_8U);
  cv::Mat wide;
  const int radius = std::max(0, static_cast<int>(std::lround((width - 1.0) / 2.0)));
  if (radius > 0) {
    const cv::Mat pen =
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
    cv::dilate(mask, wide, pen);
  } else {
    wide = mask;
  }
  cv::Mat ink;
  cv::GaussianBlur(wide, ink, cv::Size(3, 3), 0.7, 0.7, cv::BORDER_REPLICATE);
  return ink;
}

}  // namespace

cv::Mat bufferLines(const Breaks& breaks, const StylizeOptions& options, double widthScale) {
  cv::Mat silhouette = penLines(breaks.silhouette, options.silhouetteWidth * widthScale);
  cv::Mat crease = penLines(breaks.crease, options.creaseWidth * widthScale);
  cv::Mat ink;
  crease.convertTo(crease, CV_8U, 0.85);
  cv::max(silhouette, crease, ink);
  return ink;
}

}  // namespace gamecomic::stylize
