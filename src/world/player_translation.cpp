#include "world/player_translation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gamecomic::world {
namespace {

struct Shade {
  double hue = 0;         // degrees
  double saturation = 0;  // HSV, 0..1
  double lightness = 0;   // CIE L*, 0..100
};

double linear(uint8_t value) {
  const double c = value / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Shade shadeOf(const uint8_t* rgb) {
  const int r = rgb[0], g = rgb[1], b = rgb[2];
  const int high = std::max({r, g, b}), low = std::min({r, g, b});
  Shade shade;
  shade.saturation = high > 0 ? static_cast<double>(high - low) / high : 0;
  if (high > low) {
    const double range = high - low;
    if (high == r)
      shade.hue = 60 * std::fmod((g - b) / range + 6, 6.0);
    else if (high == g)
      shade.hue = 60 * ((b - r) / range + 2);
    else
      shade.hue = 60 * ((r - g) / range + 4);
  }
  const double y = 0.2126 * linear(rgb[0]) + 0.7152 * linear(rgb[1]) + 0.0722 * linear(rgb[2]);
  shade.lightness = y > 216.0 / 24389 ? 116 * std::cbrt(y) - 16 : y * 24389.0 / 27;
  return shade;
}

double hueDistance(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360 - d);
}

bool isGreenRamp(int index) {
  return index >= kGreenRampFirst && index < kGreenRampFirst + kGreenRampSize;
}

}  // namespace

std::array<uint8_t, 256> playerTranslation(std::span<const uint8_t, 768> palette,
                                           PlayerColor color) {
  std::array<uint8_t, 256> table;
  for (int i = 0; i < 256; ++i) table[i] = static_cast<uint8_t>(i);
  if (color == PlayerColor::kGreen) return table;
  if (color == PlayerColor::kIndigo) {
    for (int i = 0; i < kGreenRampSize; ++i)
      table[kGreenRampFirst + i] = static_cast<uint8_t>(0x60 + i);
    return table;
  }

  std::array<Shade, 256> shades;
  for (int i = 0; i < 256; ++i) shades[i] = shadeOf(&palette[static_cast<size_t>(i) * 3]);
  const PlayerColorInfo& info = playerColorInfo(color);
  auto ofColor = [&](int i) {
    const Shade& s = shades[i];
    return !isGreenRamp(i) && s.saturation >= info.minSaturation &&
           s.saturation <= info.maxSaturation &&
           (!info.hue || hueDistance(s.hue, *info.hue) <= info.hueTolerance);
  };
  std::array<double, kGreenRampSize> green;
  for (int i = 0; i < kGreenRampSize; ++i) green[i] = shades[kGreenRampFirst + i].lightness;

  // The ramps: runs of two or more consecutive entries of the colour.
  int bestFirst = -1, bestEnd = -1;
  double bestFit = std::numeric_limits<double>::infinity();
  for (int first = 0; first < 256;) {
    if (!ofColor(first)) {
      ++first;
      continue;
    }
    int end = first;
    while (end < 256 && ofColor(end)) ++end;
    if (end - first >= 2) {
      double fit = 0;
      for (double lightness : green) {
        double nearest = std::numeric_limits<double>::infinity();
        for (int i = first; i < end; ++i)
          nearest = std::min(nearest, std::fabs(shades[i].lightness - lightness));
        fit += nearest;
      }
      if (fit < bestFit) {
        bestFit = fit;
        bestFirst = first;
        bestEnd = end;
      }
    }
    first = end;
  }
  if (bestFirst < 0) return table;

  const auto [greenLow, greenHigh] = std::minmax_element(green.begin(), green.end());
  double low = 100, high = 0;
  for (int i = bestFirst; i < bestEnd; ++i) {
    low = std::min(low, shades[i].lightness);
    high = std::max(high, shades[i].lightness);
  }
  for (int g = 0; g < kGreenRampSize; ++g) {
    double t = *greenHigh > *greenLow ? (green[g] - *greenLow) / (*greenHigh - *greenLow) : 1;
    t += (1 - t) * info.lift;
    const double target = low + t * (high - low);
    int nearest = bestFirst;
    for (int i = bestFirst; i < bestEnd; ++i) {
      if (std::fabs(shades[i].lightness - target) < std::fabs(shades[nearest].lightness - target))
        nearest = i;
    }
    table[kGreenRampFirst + g] = static_cast<uint8_t>(nearest);
  }
  return table;
}

}  // namespace gamecomic::world
