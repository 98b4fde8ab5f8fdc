// A progress bar for long stages, drawn on stderr only when stderr is a terminal; with
// `lines`, a plain line for each new stage when it is not (a log file, a batch job).
#pragma once

#include <string>

namespace gamecomic {

class ProgressBar {
 public:
  // total: the number of steps. The bar is silent unless stderr is a terminal or `lines`.
  ProgressBar(std::string label, long total, bool lines = false);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(long done);
  // The same, now at the stage `label` ("rendering green-lod2").
  void update(long done, const std::string& label);
  void finish();

 private:
  std::string label_;
  long total_;
  int lastPercent_ = -1;
  bool enabled_;
  bool lines_;
  bool finished_ = false;
};

}  // namespace gamecomic
