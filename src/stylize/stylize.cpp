// The cartoon and focus styles of paper §7 (Figure 8) on the renderer's buffers.
#include "stylize/stylize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "stylize/ink.h"
#include "stylize/lift.h"

namespace gamecomic::stylize {

const char* styleName(Style style) {
  switch (style) {
    case Style::kCartoon:
      return "cartoon";
    case Style::kFocus:
      return "focus";
  }
  return "cartoon";
}

namespace {

void checkBuffers(const FrameBuffers& buffers) {
  const size_t count = buffers.pixelCount();
  if (buffers.width <= 0 || buffers.height <= 0 || buffers.color.size() != 4 * count ||
      buffers.depth.size() != count || buffers.ids.size() != count ||
      buffers.material.size() != count || buffers.normals.size() != 3 * count) {
    throw std::invalid_argument("stylize: frame buffers of " + std::to_string(buffers.width) + "x" +
                                std::to_string(buffers.height) + " do not have matching sizes");
  }
}

// The tone curve and saturation boost as one colour transform, applied to flat colours (a
// palette or a small image), never to the full panel.
class ToneCurve {
 public:
  explicit ToneCurve(const StylizeOptions& options) : saturation_(options.saturation) {
    for (int i = 0; i < 256; ++i) {
      const double lifted = std::min(1.0, options.brightness * i / 255.0);
      lut_[i] = std::pow(lifted, options.gamma) * 255.0;
    }
  }

  cv::Vec3f apply(cv::Vec3f bgr) const {
    cv::Vec3f toned;
    for (int c = 0; c < 3; ++c) {
      toned[c] = static_cast<float>(lut_[std::clamp(static_cast<int>(bgr[c] + 0.5f), 0, 255)]);
    }
    const float grey = 0.114f * toned[0] + 0.587f * toned[1] + 0.299f * toned[2];
    for (int c = 0; c < 3; ++c) {
      toned[c] =
          std::clamp(grey + static_cast<float>(saturation_) * (toned[c] - grey), 0.0f, 255.0f);
    }
    return toned;
  }

  void applyTo(cv::Mat& bgr8) const {
    for (int y = 0; y < bgr8.rows; ++y) {
      cv::Vec3b* row = bgr8.ptr<cv::Vec3b>(y);
      for (int x = 0; x < bgr8.cols; ++x) {
        const cv::Vec3f toned = apply(cv::Vec3f(row[x][0], row[x][1], row[x][2]));
        row[x] =
            cv::Vec3b(cv::saturate_cast<uint8_t>(toned[0]), cv::saturate_cast<uint8_t>(toned[1]),
                      cv::saturate_cast<uint8_t>(toned[2]));
      }
    }
  }

  double grey(double value) const {
    return lut_[std::clamp(static_cast<int>(value + 0.5), 0, 255)];
  }

 private:
  std::array<double, 256> lut_{};
  double saturation_;
};

// Snaps lightness to a few bands and chroma to coarse steps, keeping hues: flat, cel-shaded
// fills rather than false colours.
void posterize(cv::Mat& bgr8, int levels) {
  if (levels < 2) return;
  cv::Mat lab;
  cv::cvtColor(bgr8, lab, cv::COLOR_BGR2Lab);
  std::array<uint8_t, 256> lightness{}, chroma{};
  const double step = 255.0 / (levels - 1);
  for (int i = 0; i < 256; ++i) {
    lightness[i] = cv::saturate_cast<uint8_t>(std::round(i / step) * step * 0.92 + 18);
    chroma[i] = cv::saturate_cast<uint8_t>(128 + std::round((i - 128) / 6.0) * 6.0);
  }
  for (int y = 0; y < lab.rows; ++y) {
    cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < lab.cols; ++x) {
      row[x] = cv::Vec3b(lightness[row[x][0]], chroma[row[x][1]], chroma[row[x][2]]);
    }
  }
  cv::cvtColor(lab, bgr8, cv::COLOR_Lab2BGR);
}

// Restores OpenCV's global generator after a seeded k-means, so stylizing a panel leaves no
// trace on anything else that draws from it.
class SeededOpenCvRng {
 public:
  explicit SeededOpenCvRng(uint64_t seed) : saved_(cv::theRNG().state) {
    cv::theRNG().state = seed == 0 ? 0x9e3779b97f4a7c15ULL : seed;
  }
  ~SeededOpenCvRng() { cv::theRNG().state = saved_; }
  SeededOpenCvRng(const SeededOpenCvRng&) = delete;
  SeededOpenCvRng& operator=(const SeededOpenCvRng&) = delete;

 private:
  uint64_t saved_;
};

// A character's shade of its own colour, vivid: saturated and bright enough to be told from
// the others' at a glance; other colours (skin, a gun, shadow) as they are.
// One colour in OpenCV's full-range HSV (hue 0..255 for 0..360 degrees), and back.
cv::Vec3b toHsv(const cv::Vec3b& bgr) {
  cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2])), hsv;
  cv::cvtColor(pixel, hsv, cv::COLOR_BGR2HSV_FULL);
  return hsv.at<cv::Vec3b>(0, 0);
}
cv::Vec3b fromHsv(const cv::Vec3b& hsv) {
  cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(hsv[0], hsv[1], hsv[2])), bgr;
  cv::cvtColor(pixel, bgr, cv::COLOR_HSV2BGR_FULL);
  return bgr.at<cv::Vec3b>(0, 0);
}

// A colour in a character's hue, at least as saturated and bright as given (0..1).
cv::Vec3b shadeInHue(cv::Vec3b hsv, double hue, double saturation, double value) {
  hsv[0] = cv::saturate_cast<uint8_t>(hue * 256.0 / 360.0);
  hsv[1] = std::max<uint8_t>(hsv[1], saturation * 255);
  hsv[2] = std::max<uint8_t>(hsv[2], value * 255);
  return fromHsv(hsv);
}

cv::Vec3b vividInHue(const cv::Vec3b& bgr, double hue) {
  const cv::Vec3b h = toHsv(bgr);
  const double degrees = h[0] * 360.0 / 256.0;
  const double distance = std::min(std::fabs(degrees - hue), 360 - std::fabs(degrees - hue));
  if (distance > 50 || h[1] < 0.12 * 255) return bgr;
  return shadeInHue(h, hue, 0.8, 0.62);
}

// A grey a marine's armour could be: unsaturated, neither black nor white.
bool isArmourGrey(const cv::Vec3b& bgr) {
  const cv::Vec3b h = toHsv(bgr);
  return h[1] < 0.35 * 255 && h[2] > 0.2 * 255 && h[2] < 0.95 * 255;
}

// A grey painted in a character's colour: its hue, clearly saturated, bright enough to see.
cv::Vec3b tintedInHue(const cv::Vec3b& bgr, double hue) {
  return shadeInHue(toHsv(bgr), hue, 0.6, 0.5);
}

// k-means of each entity's colours (paper: k-means of the foreground); every pixel of the
// entity takes its cluster's colour, toned like the background; a character's shades of its
// colour vivid.
void clusterForeground(const FrameBuffers& buffers, const cv::Mat& color, const ToneCurve& tone,
                       const StylizeOptions& options, cv::Mat& out) {
  std::map<uint32_t, std::vector<int>> pixelsById;
  for (size_t i = 0; i < buffers.pixelCount(); ++i) {
    if (buffers.ids[i] != 0) pixelsById[buffers.ids[i]].push_back(static_cast<int>(i));
  }
  const int width = buffers.width;
  // Enough samples to find the clusters; every pixel is then given its nearest centre.
  constexpr size_t kMaxSamples = 6000;
  for (const auto& [id, pixels] : pixelsById) {
    SeededOpenCvRng seeded(options.seed * 0x100000001b3ULL + id);
    const size_t stride = std::max<size_t>(1, pixels.size() / kMaxSamples);
    cv::Mat samples(static_cast<int>((pixels.size() + stride - 1) / stride), 3, CV_32F);
    for (int s = 0; s < samples.rows; ++s) {
      const int pixel = pixels[static_cast<size_t>(s) * stride];
      const cv::Vec3b c = color.at<cv::Vec3b>(pixel / width, pixel % width);
      samples.at<float>(s, 0) = c[0];
      samples.at<float>(s, 1) = c[1];
      samples.at<float>(s, 2) = c[2];
    }
    const int k = std::min(options.foregroundClusters, samples.rows);
    std::vector<cv::Vec3f> palette;
    if (k <= 1) {
      cv::Scalar mean = cv::mean(samples.reshape(3));
      palette.emplace_back(static_cast<float>(mean[0]), static_cast<float>(mean[1]),
                           static_cast<float>(mean[2]));
    } else {
      cv::Mat labels, centers;
      cv::kmeans(samples, k, labels,
                 cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 20, 0.5), 2,
                 cv::KMEANS_PP_CENTERS, centers);
      for (int c = 0; c < centers.rows; ++c) {
        palette.emplace_back(centers.at<float>(c, 0), centers.at<float>(c, 1),
                             centers.at<float>(c, 2));
      }
    }
    std::vector<cv::Vec3b> toned;
    std::vector<bool> inHue;
    const auto hue = options.characterHues.find(id);
    for (const cv::Vec3f& centre : palette) {
      const cv::Vec3f t = tone.apply(centre);
      toned.emplace_back(cv::saturate_cast<uint8_t>(t[0]), cv::saturate_cast<uint8_t>(t[1]),
                         cv::saturate_cast<uint8_t>(t[2]));
      const cv::Vec3b plain = toned.back();
      if (hue != options.characterHues.end()) toned.back() = vividInHue(plain, hue->second);
      inHue.push_back(toned.back() != plain);
    }
    std::vector<uint8_t> nearest(pixels.size());
    std::vector<size_t> counts(palette.size(), 0);
    for (size_t i = 0; i < pixels.size(); ++i) {
      const cv::Vec3b c = color.at<cv::Vec3b>(pixels[i] / width, pixels[i] % width);
      size_t best = 0;
      float bestDistance = 1e30f;
      for (size_t p = 0; p < palette.size(); ++p) {
        const cv::Vec3f d = cv::Vec3f(c[0], c[1], c[2]) - palette[p];
        const float distance = d.dot(d);
        if (distance < bestDistance) {
          bestDistance = distance;
          best = p;
        }
      }
      nearest[i] = static_cast<uint8_t>(best);
      ++counts[best];
    }
    // A character drawn with little of its colour (a marine's death frames are mostly grey
    // armour and red) has its armour, its largest grey, painted in its colour, so that the one
    // who falls is still the one a reader knows.
    if (hue != options.characterHues.end()) {
      size_t coloured = 0;
      std::optional<size_t> armour;
      for (size_t p = 0; p < palette.size(); ++p) {
        if (inHue[p]) coloured += counts[p];
        if (!inHue[p] && isArmourGrey(toned[p]) && (!armour || counts[p] > counts[*armour]))
          armour = p;
      }
      if (armour && coloured * 10 < pixels.size() * 3)
        toned[*armour] = tintedInHue(toned[*armour], hue->second);
    }
    for (size_t i = 0; i < pixels.size(); ++i)
      out.at<cv::Vec3b>(pixels[i] / width, pixels[i] % width) = toned[nearest[i]];
  }
}

// The working-scale copy of the picture with the entities painted out (filled from the
// background around them), so their colours do not bleed into the clustered background.
cv::Mat backgroundOnly(const cv::Mat& color, const cv::Mat& foreground,
                       const StylizeOptions& options) {
  cv::Mat small, mask;
  cv::resize(color, small, cv::Size(), options.workScale, options.workScale, cv::INTER_AREA);
  cv::resize(foreground, mask, small.size(), 0, 0, cv::INTER_AREA);
  if (cv::countNonZero(mask) == 0) return small;
  cv::threshold(mask, mask, 0, 255, cv::THRESH_BINARY);
  cv::dilate(mask, mask, cv::Mat(), cv::Point(-1, -1), 2);

  cv::Mat keep, weights, sums;
  cv::bitwise_not(mask, keep);
  keep.convertTo(weights, CV_32F, 1.0 / 255.0);
  small.convertTo(sums, CV_32FC3);
  cv::Mat weights3;
  cv::merge(std::vector<cv::Mat>{weights, weights, weights}, weights3);
  sums = sums.mul(weights3);
  const int window = std::max(9, small.cols / 24) | 1;
  cv::boxFilter(sums, sums, -1, cv::Size(window, window), cv::Point(-1, -1), false);
  cv::boxFilter(weights, weights, -1, cv::Size(window, window), cv::Point(-1, -1), false);
  for (int y = 0; y < small.rows; ++y) {
    const uint8_t* m = mask.ptr<uint8_t>(y);
    const cv::Vec3f* sum = sums.ptr<cv::Vec3f>(y);
    const float* weight = weights.ptr<float>(y);
    cv::Vec3b* out = small.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      if (m[x] == 0 || weight[x] < 1e-3f) continue;
      const cv::Vec3f mean = sum[x] / weight[x];
      out[x] = cv::Vec3b(cv::saturate_cast<uint8_t>(mean[0]), cv::saturate_cast<uint8_t>(mean[1]),
                         cv::saturate_cast<uint8_t>(mean[2]));
    }
  }
  return small;
}

// Pulls each surface's colours toward the surface's mean: the surfaces are the regions the
// buffers' breaks enclose (a wall, a floor, a step), so texture detail fades but light and
// colour changes between surfaces stay.
void flattenSurfaces(cv::Mat& small, const Breaks& breaks, double detail) {
  if (detail >= 1) return;
  cv::Mat lines, both;
  cv::bitwise_or(breaks.silhouette, breaks.crease, both);
  cv::resize(both, lines, small.size(), 0, 0, cv::INTER_AREA);
  cv::threshold(lines, lines, 0, 255, cv::THRESH_BINARY);
  cv::Mat open;
  cv::bitwise_not(lines, open);
  cv::Mat labels;
  const int count = cv::connectedComponents(open, labels, 4, CV_32S);
  std::vector<cv::Vec4d> sums(static_cast<size_t>(count), cv::Vec4d(0, 0, 0, 0));
  for (int y = 0; y < small.rows; ++y) {
    const int* label = labels.ptr<int>(y);
    const cv::Vec3b* c = small.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      cv::Vec4d& sum = sums[static_cast<size_t>(label[x])];
      sum[0] += c[x][0], sum[1] += c[x][1], sum[2] += c[x][2], sum[3] += 1;
    }
  }
  const float keep = static_cast<float>(detail);
  for (int y = 0; y < small.rows; ++y) {
    const int* label = labels.ptr<int>(y);
    cv::Vec3b* c = small.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      // Label 0 is the lines themselves: left as they are.
      if (label[x] == 0) continue;
      const cv::Vec4d& sum = sums[static_cast<size_t>(label[x])];
      for (int k = 0; k < 3; ++k) {
        const double mean = sum[k] / sum[3];
        c[x][k] = cv::saturate_cast<uint8_t>(mean + keep * (c[x][k] - mean));
      }
    }
  }
}

// Background of the cartoon style: mean-shift colour clustering at the working scale.
cv::Mat cartoonBackground(const cv::Mat& small, const Breaks& breaks, const ToneCurve& tone,
                          const StylizeOptions& options) {
  cv::Mat clustered;
  cv::pyrMeanShiftFiltering(small, clustered, options.spatialRadius, options.colorRadius,
                            options.meanShiftLevels);
  flattenSurfaces(clustered, breaks, options.textureDetail);
  tone.applyTo(clustered);
  posterize(clustered, options.backgroundLevels);
  // Banding leaves one-pixel specks where a colour sits on a band's edge.
  cv::medianBlur(clustered, clustered, 3);
  return clustered;
}

// Background of the focus style: a few grey tones of a coarser clustering, from paper white
// to a middle grey, so the coloured foreground stands out.
cv::Mat focusBackground(const cv::Mat& small, const Breaks& breaks, const ToneCurve& tone,
                        const StylizeOptions& options) {
  cv::Mat clustered;
  cv::pyrMeanShiftFiltering(small, clustered, options.spatialRadius, options.colorRadius,
                            options.meanShiftLevels + 1);
  flattenSurfaces(clustered, breaks, options.textureDetail);
  cv::Mat grey;
  cv::cvtColor(clustered, grey, cv::COLOR_BGR2GRAY);
  const int tones = std::max(2, options.focusTones);
  std::array<uint8_t, 256> lut{};
  for (int i = 0; i < 256; ++i) {
    const double lifted = tone.grey(i) / 255.0;
    const int level = std::min(tones - 1, static_cast<int>(lifted * tones));
    lut[i] = cv::saturate_cast<uint8_t>(105 + 140.0 * level / (tones - 1));
  }
  cv::Mat table(1, 256, CV_8U, lut.data());
  cv::LUT(grey, table, grey);
  cv::medianBlur(grey, grey, 5);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace

cv::Mat colorImage(const FrameBuffers& buffers) {
  checkBuffers(buffers);
  cv::Mat rgba(buffers.height, buffers.width, CV_8UC4, const_cast<uint8_t*>(buffers.color.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

cv::Mat entityIds(const FrameBuffers& buffers) {
  checkBuffers(buffers);
  cv::Mat ids(buffers.height, buffers.width, CV_32S);
  for (size_t i = 0; i < buffers.pixelCount(); ++i) {
    ids.at<int32_t>(static_cast<int>(i)) = static_cast<int32_t>(buffers.ids[i]);
  }
  return ids;
}

cv::Mat foregroundMask(const FrameBuffers& buffers) {
  checkBuffers(buffers);
  cv::Mat mask(buffers.height, buffers.width, CV_8U);
  for (size_t i = 0; i < buffers.pixelCount(); ++i) {
    mask.at<uint8_t>(static_cast<int>(i)) = buffers.ids[i] != 0 ? 255 : 0;
  }
  return mask;
}

cv::Mat stylizePanel(const FrameBuffers& buffers, const StylizeOptions& options) {
  checkBuffers(buffers);
  const cv::Mat color = colorImage(buffers);
  const cv::Size size = color.size();
  const ToneCurve tone(options);
  const double scale = (options.panelWidth > 0 ? options.panelWidth : buffers.width) / 1024.0;

  const Breaks breaks = findBreaks(buffers, options);
  const cv::Mat foreground = foregroundMask(buffers);
  const cv::Mat small = backgroundOnly(color, foreground, options);
  cv::Mat smallBackground = options.style == Style::kCartoon
                                ? cartoonBackground(small, breaks, tone, options)
                                : focusBackground(small, breaks, tone, options);
  cv::Mat panel;
  cv::resize(smallBackground, panel, size, 0, 0, cv::INTER_LINEAR);
  clusterForeground(buffers, color, tone, options, panel);

  // Strokes at the working scale, from the picture before its surfaces were flattened (the
  // seams, panels and cracks of the textures, as a pen would hint them) and from the flat
  // panel with its entities (their folds and features).
  cv::Mat ink = bufferLines(breaks, options, scale);
  if (options.strokeWeight > 0) {
    cv::Mat smallPanel, grey, textureGrey;
    cv::resize(panel, smallPanel, smallBackground.size(), 0, 0, cv::INTER_AREA);
    cv::cvtColor(smallPanel, grey, cv::COLOR_BGR2GRAY);
    cv::Mat strokes = anisotropicStrokes(grey, options.strokeSigma, options.strokeThreshold);
    cv::cvtColor(small, textureGrey, cv::COLOR_BGR2GRAY);
    std::array<uint8_t, 256> lift{};
    for (int i = 0; i < 256; ++i) lift[i] = cv::saturate_cast<uint8_t>(tone.grey(i));
    cv::LUT(textureGrey, cv::Mat(1, 256, CV_8U, lift.data()), textureGrey);
    cv::medianBlur(textureGrey, textureGrey, 3);
    cv::Mat textureStrokes =
        anisotropicStrokes(textureGrey, options.strokeSigma, options.strokeThreshold);
    textureStrokes.convertTo(textureStrokes, CV_8U, 0.8);
    cv::max(strokes, textureStrokes, strokes);
    cv::resize(strokes, strokes, size, 0, 0, cv::INTER_LINEAR);
    strokes.convertTo(strokes, CV_8U, options.strokeWeight);
    cv::max(ink, strokes, ink);
  }

  // Ink is a warm near-black, laid over the colours once a dark picture is lifted.
  const cv::Vec3f inkColor(24, 20, 22);
  liftDarks(panel, ink, inkColor, foreground, options.liftDarks);
  if (!options.actionLines.empty())
    glowAroundTargets(panel, entityIds(buffers), options.actionLines, scale);
  for (int y = 0; y < size.height; ++y) {
    cv::Vec3b* row = panel.ptr<cv::Vec3b>(y);
    const uint8_t* amount = ink.ptr<uint8_t>(y);
    for (int x = 0; x < size.width; ++x) {
      if (amount[x] == 0) continue;
      const float a = amount[x] / 255.0f;
      for (int c = 0; c < 3; ++c) {
        row[x][c] = cv::saturate_cast<uint8_t>(row[x][c] * (1 - a) + inkColor[c] * a);
      }
    }
  }
  drawActionLines(panel, options.actionLines, scale,
                  cv::Scalar(inkColor[0], inkColor[1], inkColor[2]));
  return panel;
}

StylizeOptions readStylizeOptions(StrictTable& table) {
  StylizeOptions o;
  const std::string style = table.choice("style", styleName(o.style), {"cartoon", "focus"});
  o.style = style == "focus" ? Style::kFocus : Style::kCartoon;
  o.workScale = table.number("work-scale", o.workScale, {0.1, 1.0});
  o.spatialRadius = table.number("spatial-radius", o.spatialRadius, {1, 64});
  o.colorRadius = table.number("color-radius", o.colorRadius, {1, 255});
  o.meanShiftLevels =
      static_cast<int>(table.integer("mean-shift-levels", o.meanShiftLevels, {0, 4}));
  o.textureDetail = table.number("texture-detail", o.textureDetail, {0, 1});
  o.backgroundLevels =
      static_cast<int>(table.integer("background-levels", o.backgroundLevels, {0, 256}));
  o.foregroundClusters =
      static_cast<int>(table.integer("foreground-clusters", o.foregroundClusters, {1, 64}));
  o.focusTones = static_cast<int>(table.integer("focus-tones", o.focusTones, {2, 16}));
  o.seed =
      static_cast<uint64_t>(table.integer("seed", static_cast<long long>(o.seed), {0, 9.2e18}));
  o.brightness = table.number("brightness", o.brightness, {0.1, 4});
  o.gamma = table.number("gamma", o.gamma, {0.1, 4});
  o.saturation = table.number("saturation", o.saturation, {0, 4});
  o.liftDarks = table.number("lift-darks", o.liftDarks, {0, 0.6});
  o.strokeSigma = table.number("stroke-sigma", o.strokeSigma, {0.3, 10});
  o.strokeThreshold = table.number("stroke-threshold", o.strokeThreshold, {0.1, 255});
  o.strokeWeight = table.number("stroke-weight", o.strokeWeight, {0, 4});
  o.silhouetteWidth = table.number("silhouette-width", o.silhouetteWidth, {0, 32});
  o.creaseWidth = table.number("crease-width", o.creaseWidth, {0, 32});
  o.depthThreshold = table.number("depth-threshold", o.depthThreshold, {0.001, 10});
  o.creaseAngle = table.number("crease-angle", o.creaseAngle, {1, 179});
  o.materialLines = table.boolean("material-lines", o.materialLines);
  return o;
}

}  // namespace gamecomic::stylize
