#include "scener/series.h"

#include <algorithm>
#include <cmath>

namespace gamecomic::scener {

// Dividing the whole number of steps gives the double nearest to it, which prints short.
double roundToStep(double value) { return std::round(value * 10000.0) / 10000.0 + 0.0; }

std::vector<double> gaussianSmooth(const std::vector<double>& series, double sigmaTicks) {
  const int n = static_cast<int>(series.size());
  const int reach = std::max(1, static_cast<int>(std::ceil(3 * sigmaTicks)));
  std::vector<double> kernel(static_cast<size_t>(reach) + 1);
  for (int k = 0; k <= reach; ++k) kernel[k] = std::exp(-0.5 * (k * k) / (sigmaTicks * sigmaTicks));
  double full = kernel[0];
  for (int k = 1; k <= reach; ++k) full += 2 * kernel[k];
  std::vector<double> out(series.size());
  for (int t = 0; t < n; ++t) {
    const int lo = std::max(0, t - reach), hi = std::min(n - 1, t + reach);
    double sum = 0;
    for (int u = lo; u <= hi; ++u) sum += kernel[std::abs(u - t)] * series[u];
    double norm = full;
    if (lo > t - reach || hi < t + reach) {
      norm = 0;
      for (int u = lo; u <= hi; ++u) norm += kernel[std::abs(u - t)];
    }
    out[t] = sum / norm;
  }
  return out;
}

std::vector<int> cutScenes(const std::vector<double>& h, double granularity) {
  std::vector<int> cuts;
  for (size_t t = 1; t < h.size(); ++t) {
    if ((h[t] >= granularity) != (h[t - 1] >= granularity)) cuts.push_back(static_cast<int>(t));
  }
  return cuts;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t rank = static_cast<size_t>(std::floor(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

}  // namespace gamecomic::scener
