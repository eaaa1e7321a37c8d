/// \file cavity_host.hpp
/// \brief What the sheet-cavity solution (cavity_solver.hpp) needs from the wetted panel method it
/// runs on: the panel grid as chordwise rings, the factored operator's responses, and the host's
/// Kutta condition. The 2-D foil (foil2d.hpp) and the 3-D key blade (steady_cavity.hpp) implement
/// it, so that one cavity unit serves both.
///
/// Integral equation of the host (docs/theory.md 2.1; paper eq. 20): A phi = -S sigma + W Delta phi,
/// A = c I - D (c = 2 pi in 3-D, pi in 2-D), factored once. The cavity unit never forms a new
/// matrix: with G = A^-1 S (the potential per unit source [m], columns of the cavitating panels
/// only), C = A^-1 W and phi^0 = A^-1(-S sigma_wet), every potential is
/// phi = phi^0 + C Delta phi - G delta, delta = extra source on the cavity (docs/theory.md 4.2).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/core/types.hpp"

namespace hf {

/// One chordwise strip of panels, in ring order k = 0..K-1: face TE -> LE -> back TE.
struct CavityRing {
  std::vector<int> unknown;    ///< unknown of ring panel k
  std::vector<double> edge;    ///< K + 1 ring arclengths of the panel edges (edge[0] = face TE) [m]
  std::vector<double> centre;  ///< K ring arclengths of the control points [m]
  int le_edge = 0;             ///< index of the leading-edge edge: panels le_edge.. are the back
};

/// The host's panel grid, as the cavity unit sees it.
struct CavitySurface {
  std::vector<CavityRing> rings;      ///< spanwise strips, root to tip
  std::vector<Vec3> chord_tangent;    ///< per unknown: unit tangent of increasing ring index k
  std::vector<Vec3> span_tangent;     ///< per unknown: unit spanwise tangent (2-D: zero vector)
  std::vector<Vec3> point;            ///< per unknown: control point [m]
  std::vector<double> area;           ///< per unknown: panel area [m^2] (2-D: length x unit span)
};

/// The wake panels a supercavity may cover (docs/theory.md 4.6): per strip, the first wake panels
/// behind the trailing edge in flow order, called cells (index c = 0..cells-1 over all strips).
/// Linearised placement: the cavity over the wake lies on the wake sheet.
struct CavityWake {
  std::vector<std::vector<int>> cells;    ///< per ring: its cells, from the TE downstream
  std::vector<std::vector<double>> edge;  ///< per ring: arclengths of the cell edges from the TE (cells + 1) [m]
  std::vector<std::vector<double>> centre;///< per ring: arclengths of the cell control points from the TE [m]
  std::vector<Vec3> tangent;              ///< per cell: unit downstream tangent of the wake sheet
  std::vector<Vec3> span_tangent;         ///< per cell: unit spanwise tangent (2-D: zero vector)
  std::vector<Vec3> point;                ///< per cell: control point [m]
  std::vector<double> area;               ///< per cell: area [m^2] (2-D: length x unit span)
  int size() const { return static_cast<int>(point.size()); }
};

/// Influences of the cells, for the Green's formula on a cell's back side (docs/theory.md 4.6):
/// with q the cell sources (the jump of dphi/dn across the sheet), phi+ the potential on the side
/// the wake normal points to (the back: Delta phi = phi+ - phi-) and m the strip of the cell,
/// [ F\phi^+_c - 	frac{F}{2}\Delta\phi_m - \sum_n W_{cn}\Delta\phi_n - \sum_j D_{cj}\phi_j
///     + \sum_j S_{cj}\sigma_j + \sum_d S^w_{cd} q_d = 0, ]
/// F = 4 pi in 3-D (2 pi in 2-D), D, S, W the host's body dipole, body source and wake dipole
/// influences at the cell's control point (W by its principal value on the cell's own panel; for
/// a propeller summed over the blades like the host's own matrices), S^w the cell sources', every
/// blade's copy of a cell carrying the same source. On the face side phi- = phi+ - Delta phi.
struct CavityWakeMatrices {
  Eigen::MatrixXd response;    ///< N x cells: A^-1 S^w e_c [m] (the body potential is -response q, like G delta)
  Eigen::MatrixXd dipole;      ///< cells x N: D_cj [-]
  Eigen::MatrixXd source;      ///< cells x N: S_cj [m]
  Eigen::MatrixXd wake;        ///< cells x Ns: W_cn [-]
  Eigen::MatrixXd wake_source; ///< cells x cells: S^w_cd [m]
  double field = 0;            ///< F [-]
};

/// A solution of the host's Kutta condition for an affine potential phi = phi0 + C Delta phi.
struct CavityKuttaSolution {
  Status status;
  Eigen::VectorXd phi;          ///< [m^2/s]
  Eigen::VectorXd delta_phi;    ///< potential jump per wake strip [m^2/s]
  std::vector<Vec3> velocity;   ///< total surface velocity per unknown [m/s]
  int iterations = 0;           ///< Kutta Newton iterations (0 for Morino)
  double residual = 0.0;        ///< max |Delta C_p| at the TE
};

class CavityHost {
 public:
  virtual ~CavityHost() = default;
  virtual int size() const = 0;
  virtual const CavitySurface& cavity_surface() const = 0;
  /// C = A^-1 W (N x Ns).
  virtual const Eigen::MatrixXd& wake_response() const = 0;
  /// Columns A^-1 S e_u for the listed unknowns (N x unknowns.size()).
  virtual Eigen::MatrixXd SourceResponse(const std::vector<int>& unknowns) const = 0;
  /// The host's Kutta condition (Morino or pressure) for phi = phi0 + c Delta phi, with the
  /// velocity of the result; the inflow and reference speed are the host's.
  virtual CavityKuttaSolution SolveKutta(const Eigen::VectorXd& phi0, const Eigen::MatrixXd& c) const = 0;
  /// The wake cells a supercavity may cover; nullptr when the host has none (no supercavities).
  virtual const CavityWake* cavity_wake() const { return nullptr; }
  /// Their influences (built on the first call; nullptr without cells or when the build failed).
  virtual const CavityWakeMatrices* wake_matrices() const { return nullptr; }
  /// The inflow at the cell control points (the host's, for the present flow) [m/s].
  virtual std::vector<Vec3> WakeInflow() const { return {}; }
};

}  // namespace hf
