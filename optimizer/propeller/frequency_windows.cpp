#include "optimizer/propeller/frequency_windows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "parametrization/core/error.hpp"

namespace hf {

std::vector<int> FrequencyWindowSetup::Orders() const {
  std::vector<int> e;
  for (int k : shaft_orders) e.push_back(k);
  for (int k : blade_orders) e.push_back(k * blades);
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

void FrequencyWindowSetup::Validate() const {
  HF_INPUT_CHECK(!shaft_orders.empty() || !blade_orders.empty(), "shaft_orders",
                 "give at least one excitation order (shaft_orders or blade_orders)");
  for (int k : shaft_orders) HF_INPUT_CHECK(k >= 1 && k <= 200, "shaft_orders", "order " << k << " is outside [1, 200]");
  for (int k : blade_orders) HF_INPUT_CHECK(k >= 1 && k <= 50, "blade_orders", "order " << k << " is outside [1, 50]");
  HF_INPUT_CHECK(margin >= 0 && margin < 0.5, "margin", "margin " << margin << " is outside [0, 0.5)");
  // One message for both ends of the range, keyed by the end that is wrong.
  HF_INPUT_CHECK(rpm_min > 0 && rpm_min <= rpm, "rpm_min",
                 "the rpm range [" << rpm_min << ", " << rpm_max << "] must contain the design rpm " << rpm
                                   << " and be positive");
  HF_INPUT_CHECK(rpm <= rpm_max, "rpm_max",
                 "the rpm range [" << rpm_min << ", " << rpm_max << "] must contain the design rpm " << rpm
                                   << " and be positive");
  HF_INPUT_CHECK(!tracked_modes.empty(), "tracked_modes", "track at least one mode");
  for (int m : tracked_modes) HF_INPUT_CHECK(m >= 1 && m <= 50, "tracked_modes", "mode number " << m << " is outside [1, 50]");
}

std::vector<FrequencyWindow> ChooseWindows(const FrequencyWindowSetup& s, const Eigen::VectorXd& f) {
  s.Validate();
  const std::vector<int> orders = s.Orders();
  const double n = s.rpm / 60.0, n_min = s.rpm_min / 60.0, n_max = s.rpm_max / 60.0;
  std::vector<FrequencyWindow> out;
  for (int mode : s.tracked_modes) {
    HF_INPUT_CHECK(mode <= f.size(), "tracked_modes",
                   "mode " << mode << " is tracked but only " << f.size() << " modes are computed");
    FrequencyWindow w;
    w.mode = mode;
    w.start_hz = f[mode - 1];
    for (int e : orders) {
      if (e * n <= w.start_hz) w.order_below = e;
      if (e * n > w.start_hz && w.order_above == 0) w.order_above = e;
    }
    if (w.order_below) w.lower_hz = (1 + s.margin) * w.order_below * n_max;
    if (w.order_above) w.upper_hz = (1 - s.margin) * w.order_above * n_min;
    if (w.order_below && w.order_above && w.lower_hz >= w.upper_hz) {
      throw InputError("margin",
                       "mode " + std::to_string(mode) + " (" + std::to_string(w.start_hz) + " Hz at the start) lies between orders " +
                           std::to_string(w.order_below) + " and " + std::to_string(w.order_above) +
                           " whose margin bands overlap over the rpm range: no window exists (lower the margin, drop an"
                           " order or narrow the rpm range)");
    }
    w.start_inside = (!w.order_below || w.start_hz >= w.lower_hz) && (!w.order_above || w.start_hz <= w.upper_hz);
    out.push_back(w);
  }
  return out;
}

Separation WorstSeparation(const FrequencyWindowSetup& s, double f_hz) {
  Separation out{std::numeric_limits<double>::infinity(), 0};
  const double n_min = s.rpm_min / 60.0, n_max = s.rpm_max / 60.0;
  for (int e : s.Orders()) {
    double sep = 0;
    if (f_hz < e * n_min) sep = (e * n_min - f_hz) / (e * n_min);
    else if (f_hz > e * n_max) sep = (f_hz - e * n_max) / (e * n_max);
    if (sep < out.relative) out = {sep, e};
  }
  return out;
}

}  // namespace hf
