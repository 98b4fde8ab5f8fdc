// A progress bar for long stages, drawn on stderr only when stderr is a terminal.
#pragma once

#include <string>

namespace gamecomic {

class ProgressBar {
 public:
  // total: the number of steps. The bar is silent unless stderr is a terminal.
  ProgressBar(std::string label, long total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  int lastPercent_ = -1;
  bool enabled_;
  bool finished_ = false;
};

}  // namespace gamecomic
