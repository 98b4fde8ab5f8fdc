#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace gamecomic {

ProgressBar::ProgressBar(std::string label, long total)
    : label_(std::move(label)), total_(std::max(1L, total)), enabled_(::isatty(2) == 1) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(long done) {
  if (!enabled_ || finished_) return;
  const int percent = static_cast<int>(100 * std::clamp(done, 0L, total_) / total_);
  if (percent == lastPercent_) return;
  lastPercent_ = percent;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r%-10s [%.*s%*s] %3d%%", label_.c_str(), filled,
               "##############################", kWidth - filled, "", percent);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!enabled_ || finished_) return;
  update(total_);
  std::fputc('\n', stderr);
  finished_ = true;
}

}  // namespace gamecomic
