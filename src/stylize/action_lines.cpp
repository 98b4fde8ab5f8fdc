// Lines of fire drawn over a stylized picture (see action_lines.h).
#include "stylize/action_lines.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/math.h"

namespace gamecomic::stylize {
namespace {

constexpr int kShift = 4;  // fixed-point bits of the polygons' corners
constexpr double kOne = 1 << kShift;

cv::Point fixedPoint(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kOne)), static_cast<int>(std::lround(p.y * kOne))};
}

void fill(cv::Mat& panel, const std::vector<cv::Point2d>& corners, const cv::Scalar& colour) {
  std::vector<cv::Point> points;
  for (const cv::Point2d& corner : corners) points.push_back(fixedPoint(corner));
  cv::fillPoly(panel, std::vector<std::vector<cv::Point>>{points}, colour, cv::LINE_AA, kShift);
}

// A streak from a to b, half as wide as halfA at a and halfB at b, grown by grow on every side.
std::vector<cv::Point2d> wedge(cv::Point2d a, cv::Point2d b, double halfA, double halfB,
                               double grow) {
  const cv::Point2d along = (b - a) / std::max(1e-9, cv::norm(b - a));
  const cv::Point2d across(-along.y, along.x);
  a -= along * grow;
  b += along * grow;
  halfA += grow;
  halfB += grow;
  return {a + across * halfA, b + across * halfB, b - across * halfB, a - across * halfA};
}

// A burst of ten points around centre, radius long, its points a little uneven.
std::vector<cv::Point2d> star(cv::Point2d centre, double radius) {
  constexpr int kPoints = 10;
  constexpr double kUneven[] = {1.0, 0.82, 0.94, 0.76, 1.0, 0.88, 0.8, 0.97, 0.85, 0.9};
  std::vector<cv::Point2d> corners;
  for (int i = 0; i < 2 * kPoints; ++i) {
    const double angle = kPi * i / kPoints + 0.3;
    const double r = i % 2 == 0 ? radius * kUneven[i / 2] : radius * 0.45;
    corners.push_back(centre + cv::Point2d(std::cos(angle), std::sin(angle)) * r);
  }
  return corners;
}

// Whether a point, in shares of the picture, lies within a picture's size of it: the most a line
// is drawn from, so that its corners stay far inside the fixed-point range of the polygons.
bool nearThePicture(double x, double y) { return x >= -1 && x <= 2 && y >= -1 && y <= 2; }

}  // namespace

void drawActionLines(cv::Mat& panel, const std::vector<ActionLine>& lines, double unit,
                     const cv::Scalar& ink) {
  const cv::Scalar tracer(170, 245, 255), flash(40, 200, 255), core(225, 252, 255);  // BGR
  const double outline = 3 * unit;
  const cv::Point2d size(panel.cols, panel.rows);
  // Every outline before any fill, so that streaks crossing read as one spray.
  for (const bool inked : {true, false}) {
    for (const ActionLine& drawn : lines) {
      ActionLine line = drawn;
      if (!nearThePicture(line.toX, line.toY) || !std::isfinite(line.fromX) ||
          !std::isfinite(line.fromY))
        continue;
      // A gun far outside the picture (a shooter beside the camera, seen through a narrow
      // field of view): the line from where it comes into reach.
      for (int step = 0; step < 64 && !nearThePicture(line.fromX, line.fromY); ++step) {
        line.fromX = (line.fromX + line.toX) / 2;
        line.fromY = (line.fromY + line.toY) / 2;
      }
      if (!nearThePicture(line.fromX, line.fromY)) continue;
      const cv::Point2d from(line.fromX * size.x, line.fromY * size.y);
      const cv::Point2d to(line.toX * size.x, line.toY * size.y);
      const double length = cv::norm(to - from);
      const double burst = line.burst * unit;
      const double grow = inked ? outline : 0;
      if (length > burst * 2) {
        const cv::Point2d along = (to - from) / length, across(-along.y, along.x);
        // A gap at the gun, where its flash is, and at the hit, where the burst is.
        const cv::Point2d start = from + along * std::min(0.15 * length, 16 * unit);
        const cv::Point2d end = to - along * (0.7 * burst);
        const int streaks = std::max(1, line.streaks);
        const double spacing = std::min(14 * unit, 0.08 * length);
        for (int k = 0; k < streaks; ++k) {
          const double offset = (k - (streaks - 1) / 2.0) * spacing;
          const double wide = streaks == 1 ? 5.5 : 2.4;
          fill(panel, wedge(start, end + across * offset, 1.2 * unit, wide * unit, grow),
               inked ? ink : tracer);
        }
      }
      if (inked) {
        fill(panel, star(to, burst + outline * 1.4), ink);
      } else {
        fill(panel, star(to, burst), flash);
        fill(panel, star(to, burst * 0.5), core);
      }
    }
  }
}

void glowAroundTargets(cv::Mat& panel, const cv::Mat& ids, const std::vector<ActionLine>& lines,
                       double unit) {
  const int reach = std::max(2, static_cast<int>(std::lround(22 * unit)));
  for (const ActionLine& line : lines) {
    if (line.target == 0) continue;
    cv::Mat figure = ids == static_cast<int>(line.target);
    if (cv::countNonZero(figure) == 0) continue;
    // How far each pixel is from the figure, up to reach: the glow is strongest at its outline.
    cv::Mat outside, distance;
    cv::bitwise_not(figure, outside);
    cv::distanceTransform(outside, distance, cv::DIST_L2, 3);
    const cv::Vec3f flash(120, 235, 255);  // BGR: the muzzle flash's pale yellow
    for (int y = 0; y < panel.rows; ++y) {
      const float* d = distance.ptr<float>(y);
      cv::Vec3b* row = panel.ptr<cv::Vec3b>(y);
      for (int x = 0; x < panel.cols; ++x) {
        if (d[x] <= 0 || d[x] > reach) continue;
        const float a = 0.9f * std::sqrt(1 - d[x] / static_cast<float>(reach));
        for (int c = 0; c < 3; ++c)
          row[x][c] = cv::saturate_cast<uint8_t>(row[x][c] * (1 - a) + flash[c] * a);
      }
    }
  }
}

}  // namespace gamecomic::stylize
