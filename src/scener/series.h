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

// The scene cuts of h (paper §5): every tick where h rises to the granularity or falls below
// it. The stretches between cuts alternate: a scene, where h is at or above the granularity
// (it begins where h rises and ends where it falls), and a stretch between scenes, which is no
// scene of the story. Each cut is the first tick of the next stretch; strictly increasing.
std::vector<int> cutScenes(const std::vector<double>& h, double granularity);

// The q-quantile of the values (the element at rank floor(q * (n - 1)) in sorted order);
// 0 when there are none. REQUIRES: 0 <= q <= 1.
double quantile(std::vector<double> values, double q);

}  // namespace gamecomic::scener
