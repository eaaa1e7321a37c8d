#include "solver/bem/closed_body.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "parametrization/core/error.hpp"

namespace hf {

ClosedBodySolver::ClosedBodySolver(const PanelMesh& mesh, KernelMethod method,
                                   std::optional<SymmetryPlane> wall)
    : method_(method), wall_(std::move(wall)) {
  for (const auto& x : mesh.nodes)
    if (!x.allFinite()) {
      status_ = Status::Make(StatusCode::kInvalidInput, "closed body: non-finite node coordinate");
      return;
    }
  for (size_t i = 0; i < mesh.panels.size(); ++i) {
    const auto& p = mesh.panels[i];
    const Vec3 a = mesh.nodes[p.nodes[2]] - mesh.nodes[p.nodes[0]];
    const Vec3 b = mesh.nodes[p.nodes[3]] - mesh.nodes[p.nodes[1]];
    const double d = std::max(a.norm(), b.norm());
    if (!(a.cross(b).norm() > 1e-14 * d * d)) {
      std::ostringstream os;
      os << "closed body: panel " << i << " has zero area";
      status_ = Status::Make(StatusCode::kInvalidInput, os.str());
      return;
    }
  }
  if (mesh.panels.empty()) {
    status_ = Status::Make(StatusCode::kInvalidInput, "closed body: mesh has no panels");
    return;
  }
  if (wall_) {
    const double len = wall_->normal.norm();
    if (!(len > 0.0 && std::isfinite(len)) || !wall_->point.allFinite()) {
      status_ = Status::Make(StatusCode::kInvalidInput,
                             "closed body: symmetry plane needs a finite point and a non-zero, "
                             "finite normal");
      return;
    }
  }
  panels_ = MakePanelGeometries(mesh);
  if (wall_) {
    Vec3 lo = mesh.nodes.front(), hi = mesh.nodes.front();
    for (const auto& x : mesh.nodes) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    const double tol = 1e-12 * (hi - lo).norm();
    for (size_t i = 0; i < panels_.size(); ++i) {
      const double dist = wall_->SignedDistance(panels_[i].center);
      if (dist < -tol) {
        std::ostringstream os;
        os << "closed body: panel " << i << " has its control point behind the symmetry plane "
           << "(signed distance " << dist << " m)";
        status_ = Status::Make(StatusCode::kInvalidInput, os.str());
        panels_.clear();
        return;
      }
    }
  }
  influence_ = AssembleInfluence(panels_, method_);
  if (wall_) {
    // Image panels: D_j(R P_i), S_j(R P_i) (influence.hpp SymmetryPlane).
    const InfluenceMatrices img =
        AssembleImageInfluence(ControlPoints(panels_), panels_, *wall_, method_);
    influence_.dipole += img.dipole;
    influence_.source += img.source;
  }
  const int n = size();
  Eigen::MatrixXd a = -influence_.dipole;
  a.diagonal().array() += kTwoPi;
  if (!a.allFinite() || !influence_.source.allFinite()) {
    status_ = Status::Make(StatusCode::kNumericalError, "closed body: non-finite influence");
    return;
  }
  lu_.compute(a);
  rcond_ = lu_.rcond();
  if (!(rcond_ > 1e-13)) {
    std::ostringstream os;
    os << "closed body: Morino matrix singular (rcond = " << rcond_ << ", N = " << n << ")";
    status_ = Status::Make(StatusCode::kSingular, os.str());
  }
}

Status ClosedBodySolver::Solve(const Eigen::MatrixXd& sigma, Eigen::MatrixXd* phi) const {
  HF_VERIFY(phi != nullptr, "phi must not be null");
  if (!status_.ok()) return status_;
  HF_VERIFY(sigma.rows() == size(), "sigma has " << sigma.rows() << " rows for " << size()
                                                 << " panels");
  if (!sigma.allFinite())
    return Status::Make(StatusCode::kInvalidInput, "closed body: non-finite sigma");
  *phi = lu_.solve(-(influence_.source * sigma));
  if (!phi->allFinite())
    return Status::Make(StatusCode::kNumericalError, "closed body: non-finite potential");
  return Status::Ok();
}

Eigen::VectorXd ClosedBodySolver::PotentialAt(const std::vector<Vec3>& points,
                                              const Eigen::VectorXd& phi,
                                              const Eigen::VectorXd& sigma) const {
  HF_VERIFY(phi.size() == size() && sigma.size() == size(), "phi/sigma size mismatch");
  const InfluenceMatrices m = AssembleInfluence(points, panels_, {}, method_);
  Eigen::VectorXd four_pi_phi = m.dipole * phi - m.source * sigma;
  if (wall_) {
    const InfluenceMatrices img = AssembleImageInfluence(points, panels_, *wall_, method_);
    four_pi_phi += img.dipole * phi - img.source * sigma;
  }
  return four_pi_phi / (4.0 * kPi);
}

Eigen::MatrixXd RigidBodyNormals(const std::vector<PanelGeometry>& panels, const Vec3& ref) {
  Eigen::MatrixXd nn(static_cast<Eigen::Index>(panels.size()), 6);
  for (size_t k = 0; k < panels.size(); ++k) {
    const Vec3& n = panels[k].normal;
    const Vec3 m = (panels[k].center - ref).cross(n);
    nn.row(static_cast<Eigen::Index>(k)) << n.x(), n.y(), n.z(), m.x(), m.y(), m.z();
  }
  return nn;
}

Status AddedMassMatrix(const ClosedBodySolver& solver, double rho, const Vec3& ref,
                       Eigen::Matrix<double, 6, 6>* added_mass) {
  HF_VERIFY(added_mass != nullptr, "added_mass must not be null");
  HF_INPUT_CHECK(rho > 0.0 && std::isfinite(rho), "rho",
                 "density must be > 0, got " << rho);
  const Eigen::MatrixXd nn = RigidBodyNormals(solver.panels(), ref);
  Eigen::MatrixXd phi;
  const Status st = solver.Solve(nn, &phi);
  if (!st.ok()) return st;
  Eigen::VectorXd area(solver.size());
  for (int k = 0; k < solver.size(); ++k) area[k] = solver.panels()[k].area;
  // m_ij = -rho sum_k N_ik S_k phi^(j)_k
  *added_mass = -rho * (nn.transpose() * area.asDiagonal() * phi);
  if (!added_mass->allFinite())
    return Status::Make(StatusCode::kNumericalError, "added mass: non-finite result");
  return Status::Ok();
}

std::vector<Vec3> SurfaceGradient(const PanelMesh& mesh, const Eigen::VectorXd& phi) {
  const int np = static_cast<int>(mesh.panels.size());
  HF_VERIFY(phi.size() == np, "phi has " << phi.size() << " entries for " << np << " panels");
  std::vector<std::vector<int>> node_panels(mesh.nodes.size());
  for (int i = 0; i < np; ++i) {
    auto nodes = mesh.panels[i].nodes;
    std::sort(nodes.begin(), nodes.end());
    const auto end = std::unique(nodes.begin(), nodes.end());
    for (auto it = nodes.begin(); it != end; ++it) node_panels[*it].push_back(i);
  }
  std::vector<Vec3> grad(np, Vec3::Zero());
  std::vector<int> nb;
  for (int i = 0; i < np; ++i) {
    const Panel& p = mesh.panels[i];
    nb.clear();
    for (int v : p.nodes)
      for (int j : node_panels[v])
        if (j != i) nb.push_back(j);
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    // Tangent frame of panel i.
    const Vec3& n = p.normal;
    Vec3 e1 = p.tangent_chord;
    if (e1.squaredNorm() < 0.5) e1 = n.unitOrthogonal();
    const Vec3 e2 = n.cross(e1);
    const bool quadratic = nb.size() >= 6;
    const int nu = quadratic ? 5 : 2;
    Eigen::MatrixXd a(static_cast<Eigen::Index>(nb.size()), nu);
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(nb.size()));
    for (size_t r = 0; r < nb.size(); ++r) {
      const Vec3 d = mesh.panels[nb[r]].centroid - p.centroid;
      const double u = d.dot(e1), v = d.dot(e2);
      const double w = 1.0 / std::max(std::hypot(u, v), 1e-300);
      const auto row = static_cast<Eigen::Index>(r);
      a(row, 0) = w * u;
      a(row, 1) = w * v;
      if (quadratic) {
        a(row, 2) = w * 0.5 * u * u;
        a(row, 3) = w * u * v;
        a(row, 4) = w * 0.5 * v * v;
      }
      rhs[row] = w * (phi[nb[r]] - phi[i]);
    }
    if (nb.size() < 2) continue;  // isolated panel: gradient unknown, left zero
    const Eigen::VectorXd x = a.colPivHouseholderQr().solve(rhs);
    grad[i] = x[0] * e1 + x[1] * e2;
  }
  return grad;
}

}  // namespace hf
