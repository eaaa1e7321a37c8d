#include "parametrization/flow/wake_field.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {

const char* const kComponent[3] = {"v_x", "v_t", "v_r"};

}  // namespace

WakeField WakeField::Uniform() {
  WakeHarmonics one{{1.0}, {0.0}}, zero{{0.0}, {0.0}};
  return FromHarmonics({0.0}, {std::vector<WakeHarmonics>{one}, {zero}, {zero}});
}

WakeField WakeField::FromHarmonics(std::vector<double> r, std::array<std::vector<WakeHarmonics>, 3> h) {
  if (r.empty()) throw InputError("r_over_R", "at least one radius is needed");
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r[i])) throw InputError("r_over_R", "radius " + std::to_string(i) + " is not finite");
    if (i > 0 && !(r[i] > r[i - 1]))
      throw InputError("r_over_R", "radii must increase strictly (station " + std::to_string(i) + ")");
  }
  WakeField w;
  for (int c = 0; c < 3; ++c) {
    if (h[c].size() != r.size())
      throw InputError(std::string(kComponent[c]), "needs one set of harmonics per radius (" +
                                                      std::to_string(r.size()) + ")");
    for (std::size_t i = 0; i < r.size(); ++i) {
      auto& hk = h[c][i];
      if (hk.a.empty()) hk.a = {0.0};
      hk.b.resize(hk.a.size(), 0.0);
      if (hk.b.size() != hk.a.size())
        throw InputError(std::string(kComponent[c]), "cosine and sine lists differ in length");
      for (std::size_t k = 0; k < hk.a.size(); ++k)
        if (!std::isfinite(hk.a[k]) || !std::isfinite(hk.b[k])) {
          std::ostringstream os;
          os << "harmonic " << k << " at r/R = " << r[i] << " is not finite";
          throw InputError(std::string(kComponent[c]), os.str());
        }
      w.max_k_ = std::max(w.max_k_, static_cast<int>(hk.a.size()) - 1);
    }
  }
  for (int c = 0; c < 3; ++c)
    for (auto& hk : h[c]) {
      hk.a.resize(w.max_k_ + 1, 0.0);
      hk.b.resize(w.max_k_ + 1, 0.0);
    }
  w.r_ = std::move(r);
  w.h_ = std::move(h);
  w.BuildRadial();
  return w;
}

void WakeField::BuildRadial() {
  if (r_.size() < 3) return;
  for (int c = 0; c < 3; ++c) {
    radial_[c].clear();
    for (int k = 0; k <= max_k_; ++k)
      for (bool sine : {false, true}) {
        std::vector<double> y(r_.size());
        for (std::size_t i = 0; i < y.size(); ++i) y[i] = sine ? h_[c][i].b[k] : h_[c][i].a[k];
        radial_[c].emplace_back(r_, y);
      }
  }
}

WakeField WakeField::FromGrid(std::vector<double> r, std::vector<double> angles, std::array<Eigen::MatrixXd, 3> v) {
  if (angles.size() < 3) throw InputError("angles_deg", "at least 3 angles are needed (missing angles)");
  for (std::size_t j = 0; j < angles.size(); ++j)
    if (!std::isfinite(angles[j])) throw InputError("angles_deg", "angle " + std::to_string(j) + " is not finite");
  if (std::abs(angles.front()) > 1e-9) throw InputError("angles_deg", "the angles must start at 0 deg");
  bool closed = std::abs(angles.back() - 360.0) < 1e-9;
  const int m = static_cast<int>(angles.size()) - (closed ? 1 : 0);
  if (m < 3) throw InputError("angles_deg", "at least 3 distinct angles are needed (missing angles)");
  const double step = 360.0 / m;
  for (int j = 0; j < m; ++j)
    if (std::abs(angles[j] - j * step) > 1e-6 * step) {
      std::ostringstream os;
      os << "angles must be equally spaced over the full circle (expected " << j * step << " deg at position " << j
         << ", found " << angles[j] << "): missing or uneven angles";
      throw InputError("angles_deg", os.str());
    }
  for (int c = 0; c < 3; ++c) {
    if (v[c].rows() != static_cast<Eigen::Index>(r.size()) || v[c].cols() != static_cast<Eigen::Index>(angles.size()))
      throw InputError(std::string(kComponent[c]), "grid size differs from radii x angles");
    for (Eigen::Index i = 0; i < v[c].rows(); ++i)
      for (Eigen::Index j = 0; j < v[c].cols(); ++j)
        if (!std::isfinite(v[c](i, j))) {
          std::ostringstream os;
          os << "velocity at r/R = " << r[i] << ", angle " << angles[j] << " deg is not finite";
          throw InputError(std::string(kComponent[c]), os.str());
        }
    if (closed)
      for (Eigen::Index i = 0; i < v[c].rows(); ++i)
        if (std::abs(v[c](i, m) - v[c](i, 0)) > 1e-9 * std::max(1.0, std::abs(v[c](i, 0)))) {
          std::ostringstream os;
          os << "non-periodic: the value at 360 deg (" << v[c](i, m) << ") differs from the value at 0 deg ("
             << v[c](i, 0) << ") at r/R = " << r[i];
          throw InputError(std::string(kComponent[c]), os.str());
        }
  }
  // Trigonometric interpolation of the M samples (discrete Fourier transform).
  const int kmax = m / 2;
  std::array<std::vector<WakeHarmonics>, 3> h;
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < r.size(); ++i) {
      WakeHarmonics hk;
      hk.a.assign(kmax + 1, 0.0);
      hk.b.assign(kmax + 1, 0.0);
      for (int k = 0; k <= kmax; ++k) {
        double sa = 0, sb = 0;
        for (int j = 0; j < m; ++j) {
          const double t = 2 * kPi * j / m;
          sa += v[c](i, j) * std::cos(k * t);
          sb += v[c](i, j) * std::sin(k * t);
        }
        const bool half = k == 0 || (m % 2 == 0 && k == kmax);
        hk.a[k] = (half ? 1.0 : 2.0) * sa / m;
        hk.b[k] = (half ? 0.0 : 2.0 * sb / m);
      }
      h[c].push_back(std::move(hk));
    }
  return FromHarmonics(std::move(r), std::move(h));
}

double WakeField::Coefficient(int c, bool sine, int k, double r) const {
  const auto& hs = h_[c];
  auto value = [&](std::size_t i) { return sine ? hs[i].b[k] : hs[i].a[k]; };
  if (r_.size() == 1 || r <= r_.front()) return value(0);
  if (r >= r_.back()) return value(r_.size() - 1);
  if (r_.size() == 2) {
    const double t = (r - r_[0]) / (r_[1] - r_[0]);
    return (1 - t) * value(0) + t * value(1);
  }
  return radial_[c][2 * k + (sine ? 1 : 0)].Value(r);
}

Eigen::Vector3d WakeField::At(double r, double theta) const {
  Eigen::Vector3d v;
  for (int c = 0; c < 3; ++c) {
    double s = Coefficient(c, false, 0, r);
    for (int k = 1; k <= max_k_; ++k)
      s += Coefficient(c, false, k, r) * std::cos(k * theta) + Coefficient(c, true, k, r) * std::sin(k * theta);
    v[c] = s;
  }
  return v;
}

Vec3 WakeField::BladeFrameVelocity(const Vec3& x, double psi, double radius, double v_ref) const {
  const double rr = std::hypot(x.y(), x.z());
  const double th = std::atan2(x.z(), x.y());
  const Eigen::Vector3d f = At(rr / radius, psi - th);
  const Vec3 er(0, std::cos(th), std::sin(th)), et(0, -std::sin(th), std::cos(th));
  return v_ref * (f[0] * Vec3::UnitX() + f[2] * er - f[1] * et);
}

double WakeField::MeanAxial(double r) const { return Coefficient(0, false, 0, r); }

double WakeField::DiscMeanAxial(double hub, int points) const {
  double num = 0, den = 0;
  for (int i = 0; i <= points; ++i) {
    const double r = hub + (1 - hub) * i / points, w = (i == 0 || i == points) ? 0.5 : 1.0;
    num += w * r * MeanAxial(r);
    den += w * r;
  }
  return num / den;
}

}  // namespace hf
