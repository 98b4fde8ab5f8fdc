// The signal processing of the scener: Gaussian smoothing, rounding, scene cuts, quantiles.
#pragma once

#include <vector>

namespace gamecomic::scener {

// Series are stored and written rounded to this step, so a story read back from its file is
// the same story.
inline constexpr double kSeriesStep = 1e-4;  // roundToStep uses its inverse, 10000, exactly
double roundToStep(double value);

// G * x with a Gaussian of standard deviation sigmaTicks, cut off at 3 sigma (local support),
// renormalized where the support runs past either end so the ends do not sag.
// REQUIRES: sigmaTicks > 0.
std::vector<double> gaussianSmooth(const std::vector<double>& series, double sigmaTicks);

// The scene cuts of h: for every maximal run of ticks where h < granularity that touches
// neither end of the series, the tick of its lowest value (the middle of the first run of
// equal lowest values). Each cut is the first tick of a new scene; strictly increasing.
std::vector<int> cutScenes(const std::vector<double>& h, double granularity);

// The q-quantile of the values (the element at rank floor(q * (n - 1)) in sorted order);
// 0 when there are none. REQUIRES: 0 <= q <= 1.
double quantile(std::vector<double> values, double q);

}  // namespace gamecomic::scener
