#include "stylize/lift.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace gamecomic::stylize {
namespace {

// The steepest curves allowed: luminance Y (0..1) becomes Y^0.5 on the background (a tenth of
// white a third), Y^0.35 on the subjects, which a reader must find even in a black room.
constexpr double kSteepestGamma = 0.5;
constexpr double kSteepestSubjectGamma = 0.35;
// The subjects' target, relative to the picture's: they stand out of it.
constexpr double kSubjectGain = 1.5;
// About this many pixels, on a grid, are enough to find the curves.
constexpr double kSampleCount = 65536;

double luma(const cv::Vec3b& bgr) { return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2]; }

// A tone curve as the gain it gives a pixel of each luminance (0..255): Y^gamma / Y.
using Gains = std::array<float, 256>;

Gains gammaGains(double gamma) {
  Gains gains;
  gains.fill(1.0f);
  if (gamma == 1) return gains;
  for (int y = 1; y < 256; ++y)
    gains[y] = static_cast<float>(std::pow(y / 255.0, gamma) * 255.0 / y);
  return gains;
}

// A pixel lifted: its colour times the gain of the curves at its luminance, weight/255 of the
// subjects'. Scaling the colour keeps its hue and saturation, as more light on the surface
// would; a channel reaching white stops there.
cv::Vec3b lifted(const Gains& background, const Gains& subjects, const cv::Vec3b& bgr, int weight) {
  const int y = std::clamp(static_cast<int>(std::lround(luma(bgr))), 0, 255);
  const float gain = weight == 0     ? background[y]
                     : weight == 255 ? subjects[y]
                                     : (background[y] * static_cast<float>(255 - weight) +
                                        subjects[y] * static_cast<float>(weight)) /
                                           255.0f;
  if (gain == 1.0f) return bgr;
  return cv::Vec3b(cv::saturate_cast<uint8_t>(bgr[0] * gain),
                   cv::saturate_cast<uint8_t>(bgr[1] * gain),
                   cv::saturate_cast<uint8_t>(bgr[2] * gain));
}

// How much of the subjects' curve each pixel takes: the subjects whole, and half of it in a soft
// halo around them a fortieth of the picture wide, so the darks around a subject are lifted with
// it without a glow.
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
  weights.convertTo(weights, CV_8U, 0.5);
  cv::max(weights, subjects, weights);
  return weights;
}

// The pixels of a grid over the panel, on which the curves are found: their colour, the weight
// of the subjects' curve, the ink over them.
class Samples {
 public:
  Samples(const cv::Mat& panel, const cv::Mat& ink, const cv::Vec3f& inkColor,
          const cv::Mat& subjects, const cv::Mat& weights)
      : inkLuma_(0.114 * inkColor[0] + 0.587 * inkColor[1] + 0.299 * inkColor[2]) {
    const double pixels = static_cast<double>(panel.rows) * panel.cols;
    const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(pixels / kSampleCount))));
    for (int y = step / 2; y < panel.rows; y += step) {
      for (int x = step / 2; x < panel.cols; x += step) {
        samples_.push_back({panel.at<cv::Vec3b>(y, x), weights.at<uint8_t>(y, x),
                            ink.at<uint8_t>(y, x) / 255.0f, subjects.at<uint8_t>(y, x) != 0});
        subjectCount_ += samples_.back().subject;
      }
    }
  }

  int subjectCount() const { return subjectCount_; }

  // The mean luminance, ink included, of all the samples or of the subjects' alone, after the
  // curves.
  double mean(const Gains& background, const Gains& subjects, bool subjectsOnly) const {
    double sum = 0;
    int count = 0;
    for (const Sample& sample : samples_) {
      if (subjectsOnly && !sample.subject) continue;
      sum += (1 - sample.ink) * luma(lifted(background, subjects, sample.color, sample.weight)) +
             sample.ink * inkLuma_;
      ++count;
    }
    return count ? sum / count / 255 : 1;
  }

 private:
  struct Sample {
    cv::Vec3b color;
    uint8_t weight = 0;
    float ink = 0;
    bool subject = false;
  };
  std::vector<Sample> samples_;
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
  return (0.114 * mean[0] + 0.587 * mean[1] + 0.299 * mean[2]) / 255;
}

void liftDarks(cv::Mat& panel, const cv::Mat& ink, const cv::Vec3f& inkColor,
               const cv::Mat& subjects, double target) {
  if (target <= 0 || panel.empty()) return;
  const bool anySubject = cv::countNonZero(subjects) > 0;
  const cv::Mat weights =
      anySubject ? subjectWeights(subjects) : cv::Mat::zeros(panel.size(), CV_8U);
  const Samples samples(panel, ink, inkColor, subjects, weights);
  const Gains same = gammaGains(1);
  const bool measureSubjects = samples.subjectCount() > 0;
  if (samples.mean(same, same, false) >= target &&
      (!measureSubjects || samples.mean(same, same, true) >= target))
    return;

  double subjectGamma = 1;
  if (measureSubjects) {
    subjectGamma = gammaFor(
        [&](double gamma) {
          const Gains gains = gammaGains(gamma);
          return samples.mean(gains, gains, true);
        },
        target * kSubjectGain, kSteepestSubjectGamma);
  }
  const Gains subjectGains = gammaGains(subjectGamma);
  const double backgroundGamma =
      gammaFor([&](double gamma) { return samples.mean(gammaGains(gamma), subjectGains, false); },
               target, kSteepestGamma);
  const Gains background = gammaGains(backgroundGamma);
  const Gains subject = gammaGains(std::min(subjectGamma, backgroundGamma));
  for (int y = 0; y < panel.rows; ++y) {
    cv::Vec3b* pixel = panel.ptr<cv::Vec3b>(y);
    const uint8_t* weight = weights.ptr<uint8_t>(y);
    for (int x = 0; x < panel.cols; ++x)
      pixel[x] = lifted(background, subject, pixel[x], weight[x]);
  }
}

}  // namespace gamecomic::stylize
