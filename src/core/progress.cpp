#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace gamecomic {

ProgressBar::ProgressBar(std::string label, long total, bool lines)
    : label_(std::move(label)),
      total_(std::max(1L, total)),
      enabled_(::isatty(2) == 1),
      lines_(lines && !enabled_) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(long done) {
  if (!enabled_ || finished_) return;
  const int percent = static_cast<int>(100 * std::clamp(done, 0L, total_) / total_);
  if (percent == lastPercent_) return;
  lastPercent_ = percent;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r%-24s [%.*s%*s] %3d%%", label_.c_str(), filled,
               "##############################", kWidth - filled, "", percent);
  std::fflush(stderr);
}

void ProgressBar::update(long done, const std::string& label) {
  if (finished_) return;
  if (lines_ && label != label_) {
    std::fprintf(stderr, "gamecomic: %s (%d%%)\n", label.c_str(),
                 static_cast<int>(100 * std::clamp(done, 0L, total_) / total_));
    std::fflush(stderr);
  }
  if (enabled_ && label != label_) {
    std::fprintf(stderr, "\r%*s", static_cast<int>(label_.size()) + 40, "");  // the old line
    lastPercent_ = -1;
  }
  label_ = label;
  update(done);
}

void ProgressBar::finish() {
  if (!enabled_ || finished_) return;
  update(total_);
  std::fputc('\n', stderr);
  finished_ = true;
}

}  // namespace gamecomic
