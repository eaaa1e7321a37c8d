#include "parametrization/geometry/radial_distribution.hpp"

#include "parametrization/core/error.hpp"

namespace hf {

namespace {
// Linear interpolant (used for kLinear).
class Linear final : public Interpolant1D {
 public:
  Linear(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {}
  double Value(double v) const override {
    if (x_.size() == 1) return y_[0];
    std::size_t i = FindInterval(x_, v);
    double t = (v - x_[i]) / (x_[i + 1] - x_[i]);
    return (1 - t) * y_[i] + t * y_[i + 1];
  }
  double Derivative(double v) const override {
    if (x_.size() == 1) return 0.0;
    std::size_t i = FindInterval(x_, v);
    return (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  }

 private:
  std::vector<double> x_, y_;
};
}  // namespace

DistributionKind ParseDistributionKind(const std::string& n, const std::string& key) {
  return ParseName<DistributionKind>(n, key, "interpolation");
}

std::string ToString(DistributionKind k) { return ToName(k); }

RadialDistribution::RadialDistribution(DistributionKind kind, std::vector<double> s,
                                       std::vector<double> v)
    : kind_(kind), s_(std::move(s)), v_(std::move(v)) {
  Build();
}

void RadialDistribution::set_values(std::vector<double> v) {
  HF_VERIFY(v.size() == v_.size(), "set_values: " << v.size() << " values for " << v_.size()
                                                  << " control points");
  v_ = std::move(v);
  Build();
}

RadialDistribution RadialDistribution::Constant(double value, double a, double b) {
  return RadialDistribution(DistributionKind::kLinear, {a, b}, {value, value});
}

void RadialDistribution::Build() {
  HF_VERIFY(!v_.empty(), "radial distribution without values");
  switch (kind_) {
    case DistributionKind::kCubicSpline:
      f_ = std::make_shared<CubicSpline>(s_, v_);
      break;
    case DistributionKind::kMonotone:
      f_ = std::make_shared<MonotoneCubic>(s_, v_);
      break;
    case DistributionKind::kLinear:
      f_ = std::make_shared<Linear>(s_, v_);
      break;
    case DistributionKind::kBSpline: {
      HF_VERIFY(s_.size() >= 2, "B-spline distribution needs its interval");
      int degree = std::min<int>(3, static_cast<int>(v_.size()) - 1);
      f_ = std::make_shared<BSpline>(s_.front(), s_.back(), v_, std::max(degree, 1));
      break;
    }
  }
}

}  // namespace hf
