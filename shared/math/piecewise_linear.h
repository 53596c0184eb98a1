#pragma once
/// A piecewise-linear function y(x) given by points with strictly increasing x,
/// clamped to the end values outside the range (seed 000 Table 2 gives every
/// engine and steering function in this form).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cox {

class PiecewiseLinear {
 public:
  PiecewiseLinear() = default;
  /// Throws std::invalid_argument if points is empty, not finite, or x is not
  /// strictly increasing.
  explicit PiecewiseLinear(std::vector<std::pair<double, double>> points) : pts_(std::move(points)) {
    if (pts_.empty()) throw std::invalid_argument("curve has no points");
    for (size_t i = 0; i < pts_.size(); ++i) {
      if (!std::isfinite(pts_[i].first) || !std::isfinite(pts_[i].second)) {
        throw std::invalid_argument("curve point " + std::to_string(i) + " is not finite");
      }
    }
    for (size_t i = 1; i < pts_.size(); ++i) {
      if (!(pts_[i].first > pts_[i - 1].first)) {
        throw std::invalid_argument("curve x values must be strictly increasing (point " +
                                    std::to_string(i) + ")");
      }
    }
  }

  /// NaN in, NaN out (a NaN would otherwise send the search past the end).
  double operator()(double x) const {
    if (pts_.empty()) return 0.0;
    if (std::isnan(x)) return x;
    if (x <= pts_.front().first) return pts_.front().second;
    if (x >= pts_.back().first) return pts_.back().second;
    auto it = std::upper_bound(pts_.begin(), pts_.end(), x,
                               [](double v, const auto& p) { return v < p.first; });
    const auto& [x1, y1] = *it;
    const auto& [x0, y0] = *(it - 1);
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
  }

  const std::vector<std::pair<double, double>>& points() const { return pts_; }
  bool empty() const { return pts_.empty(); }
  double min_x() const { return pts_.front().first; }
  double max_x() const { return pts_.back().first; }

 private:
  std::vector<std::pair<double, double>> pts_;
};

}  // namespace cox
