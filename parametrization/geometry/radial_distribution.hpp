/// \file radial_distribution.hpp
/// \brief A blade quantity as a function of the spanwise coordinate (r/R for propellers, y/span for foils).
///
/// Defined by control values at abscissae: a table interpolated by a not-a-knot cubic spline or a
/// monotone cubic, or the control points of a clamped cubic B-spline (abscissae = its Greville
/// points, first and last give the interval). Design variables act on the control values
/// (blade_variable.hpp), so the interpolant is rebuilt whenever they change.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "parametrization/core/enum_table.hpp"
#include "parametrization/geometry/interpolation.hpp"

namespace hf {

enum class DistributionKind { kCubicSpline, kMonotone, kBSpline, kLinear };

/// The names of the interpolants in a case file (enum_table.hpp).
inline constexpr std::array<EnumName<DistributionKind>, 4> kDistributionKindNames = {{
    {DistributionKind::kCubicSpline, "cubic"},
    {DistributionKind::kMonotone, "monotone"},
    {DistributionKind::kLinear, "linear"},
    {DistributionKind::kBSpline, "bspline"},
}};
constexpr const auto& NameTable(DistributionKind) { return kDistributionKindNames; }

DistributionKind ParseDistributionKind(const std::string& name, const std::string& key);
std::string ToString(DistributionKind k);

class RadialDistribution {
 public:
  RadialDistribution() = default;
  /// \param abscissae  strictly increasing; for kBSpline only the first and last are used (interval)
  ///                   unless it has the same size as `values` (then it is kept for reporting).
  /// \param values     control values (table values or B-spline control points), same units as the quantity.
  RadialDistribution(DistributionKind kind, std::vector<double> abscissae, std::vector<double> values);

  double operator()(double s) const { return f_->Value(s); }
  double Derivative(double s) const { return f_->Derivative(s); }

  DistributionKind kind() const { return kind_; }
  const std::vector<double>& abscissae() const { return s_; }
  const std::vector<double>& values() const { return v_; }
  /// Replaces the control values (same count) and rebuilds the interpolant.
  void set_values(std::vector<double> v);
  /// A constant distribution on [a, b].
  static RadialDistribution Constant(double value, double a = 0.0, double b = 1.0);

 private:
  void Build();
  DistributionKind kind_ = DistributionKind::kLinear;
  std::vector<double> s_, v_;
  std::shared_ptr<const Interpolant1D> f_;
};

}  // namespace hf
