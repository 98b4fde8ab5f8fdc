#include "stylize/lift.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace gamecomic::stylize {
namespace {

// The steepest curves allowed: lightness L (0..1) becomes L^0.5 on the background (a tenth of
// white a third), L^0.35 on the subjects, which a reader must find even in a black room.
constexpr double kSteepestGamma = 0.5;
constexpr double kSteepestSubjectGamma = 0.35;
// The subjects' target, relative to the picture's: they stand out of it.
constexpr double kSubjectGain = 1.5;
// About this many pixels, on a grid, are enough to find the curves.
constexpr double kSampleCount = 65536;

using Curve = std::array<uint8_t, 256>;

Curve gammaCurve(double gamma) {
  Curve curve;
  for (int i = 0; i < 256; ++i)
    curve[i] = cv::saturate_cast<uint8_t>(std::round(255.0 * std::pow(i / 255.0, gamma)));
  return curve;
}

// The lightness of a pixel that takes weight/255 of the subjects' curve.
uint8_t lifted(const Curve& background, const Curve& subjects, uint8_t lightness, int weight) {
  return static_cast<uint8_t>(
      (background[lightness] * (255 - weight) + subjects[lightness] * weight + 127) / 255);
}

double luma(const cv::Vec3f& bgr) { return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2]; }

// How much of the subjects' curve each pixel takes: the subjects whole, and a soft halo around
// them a fortieth of the picture wide, so the darks around a subject are lifted with it.
cv::Mat subjectWeights(const cv::Mat& subjects) {
  constexpr double kScale = 0.25;  // the halo is smooth: a quarter of the resolution is enough
  cv::Mat small, weights;
  cv::resize(subjects, small, cv::Size(), kScale, kScale, cv::INTER_AREA);
  cv::threshold(small, small, 0, 255, cv::THRESH_BINARY);
  const int radius = std::max(1, static_cast<int>(std::lround(small.cols / 40.0)));
  cv::dilate(
      small, small,
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)));
  cv::GaussianBlur(small, small, cv::Size(0, 0), radius);
  cv::resize(small, weights, subjects.size(), 0, 0, cv::INTER_LINEAR);
  cv::max(weights, subjects, weights);
  return weights;
}

// The pixels of a grid over the panel, on which the curves are found: their Lab colour, the
// weight of the subjects' curve, the ink over them.
class Samples {
 public:
  Samples(const cv::Mat& panel, const cv::Mat& ink, const cv::Vec3f& inkColor,
          const cv::Mat& subjects, const cv::Mat& weights)
      : inkLuma_(luma(inkColor)) {
    const double pixels = static_cast<double>(panel.rows) * panel.cols;
    const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(pixels / kSampleCount))));
    std::vector<cv::Vec3b> colors;
    for (int y = step / 2; y < panel.rows; y += step) {
      for (int x = step / 2; x < panel.cols; x += step) {
        colors.push_back(panel.at<cv::Vec3b>(y, x));
        weight_.push_back(weights.at<uint8_t>(y, x));
        ink_.push_back(ink.at<uint8_t>(y, x) / 255.0f);
        subject_.push_back(subjects.at<uint8_t>(y, x) != 0);
        subjectCount_ += subject_.back();
      }
    }
    cv::cvtColor(cv::Mat(1, static_cast<int>(colors.size()), CV_8UC3, colors.data()), lab_,
                 cv::COLOR_BGR2Lab);
  }

  int subjectCount() const { return subjectCount_; }

  // The mean luminance, ink included, of all the samples or of the subjects' alone, after the
  // curves.
  double mean(const Curve& background, const Curve& subjects, bool subjectsOnly) const {
    cv::Mat lab = lab_.clone(), bgr;
    cv::Vec3b* pixel = lab.ptr<cv::Vec3b>(0);
    for (int i = 0; i < lab.cols; ++i)
      pixel[i][0] = lifted(background, subjects, pixel[i][0], weight_[static_cast<size_t>(i)]);
    cv::cvtColor(lab, bgr, cv::COLOR_Lab2BGR);
    const cv::Vec3b* color = bgr.ptr<cv::Vec3b>(0);
    double sum = 0;
    int count = 0;
    for (int i = 0; i < bgr.cols; ++i) {
      const size_t k = static_cast<size_t>(i);
      if (subjectsOnly && !subject_[k]) continue;
      sum += (1 - ink_[k]) * luma(cv::Vec3f(color[i][0], color[i][1], color[i][2])) +
             ink_[k] * inkLuma_;
      ++count;
    }
    return count ? sum / count / 255 : 1;
  }

 private:
  cv::Mat lab_;  // 1 x n
  std::vector<uint8_t> weight_;
  std::vector<float> ink_;
  std::vector<bool> subject_;
  int subjectCount_ = 0;
  double inkLuma_;
};

// The gentlest gamma, down to the steepest, whose curve brings a mean to the target.
template <typename MeanOf>
double gammaFor(const MeanOf& meanOf, double target, double steepest) {
  if (meanOf(1.0) >= target) return 1;
  if (meanOf(steepest) <= target) return steepest;
  double steep = steepest, gentle = 1;  // meanOf(steep) > target > meanOf(gentle)
  for (int i = 0; i < 12; ++i) {
    const double middle = (steep + gentle) / 2;
    (meanOf(middle) >= target ? steep : gentle) = middle;
  }
  return steep;
}

}  // namespace

double meanLuminance(const cv::Mat& bgr8) {
  if (bgr8.empty()) return 0;
  const cv::Scalar mean = cv::mean(bgr8);
  return luma(cv::Vec3f(static_cast<float>(mean[0]), static_cast<float>(mean[1]),
                        static_cast<float>(mean[2]))) /
         255;
}

void liftDarks(cv::Mat& panel, const cv::Mat& ink, const cv::Vec3f& inkColor,
               const cv::Mat& subjects, double target) {
  if (target <= 0 || panel.empty()) return;
  const bool anySubject = cv::countNonZero(subjects) > 0;
  const cv::Mat weights =
      anySubject ? subjectWeights(subjects) : cv::Mat::zeros(panel.size(), CV_8U);
  const Samples samples(panel, ink, inkColor, subjects, weights);
  const Curve same = gammaCurve(1);
  const bool measureSubjects = samples.subjectCount() > 0;
  if (samples.mean(same, same, false) >= target &&
      (!measureSubjects || samples.mean(same, same, true) >= target))
    return;

  double subjectGamma = 1;
  if (measureSubjects) {
    subjectGamma = gammaFor(
        [&](double gamma) {
          const Curve curve = gammaCurve(gamma);
          return samples.mean(curve, curve, true);
        },
        target * kSubjectGain, kSteepestSubjectGamma);
  }
  const Curve subjectCurve = gammaCurve(subjectGamma);
  const double backgroundGamma =
      gammaFor([&](double gamma) { return samples.mean(gammaCurve(gamma), subjectCurve, false); },
               target, kSteepestGamma);
  const Curve background = gammaCurve(backgroundGamma);
  const Curve subject = gammaCurve(std::min(subjectGamma, backgroundGamma));

  // Only the pixels whose lightness changes go through Lab and back, which is not exact.
  cv::Mat lab, changed(panel.size(), CV_8U);
  cv::cvtColor(panel, lab, cv::COLOR_BGR2Lab);
  for (int y = 0; y < lab.rows; ++y) {
    cv::Vec3b* pixel = lab.ptr<cv::Vec3b>(y);
    const uint8_t* weight = weights.ptr<uint8_t>(y);
    uint8_t* mark = changed.ptr<uint8_t>(y);
    for (int x = 0; x < lab.cols; ++x) {
      const uint8_t lightness = lifted(background, subject, pixel[x][0], weight[x]);
      mark[x] = lightness != pixel[x][0] ? 255 : 0;
      pixel[x][0] = lightness;
    }
  }
  cv::Mat bgr;
  cv::cvtColor(lab, bgr, cv::COLOR_Lab2BGR);
  bgr.copyTo(panel, changed);
}

}  // namespace gamecomic::stylize
