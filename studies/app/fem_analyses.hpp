/// \file fem_analyses.hpp
/// \brief The structural analyses of `hydroflex run`: static, modal and campbell.
///
/// - static: (K - Omega^2 M_P) u = f_c(Omega) + f_p, with the centrifugal load of flow.rpm and the
///   uniform face pressure loads.face_pressure; nodal stresses (extrapolated from the 2x2x2 Gauss
///   points and averaged), von Mises and principal stresses, their maxima and locations.
/// - modal: the fem.modes lowest modes of [K + K_sigma - Omega^2 M_P] psi = omega^2 M psi at
///   flow.rpm (dry: no added mass; Coriolis neglected), with residuals and mode-type labels.
/// - campbell: the same at campbell.points speeds from 0 to campbell.rpm_max, modes tracked by MAC;
///   campbell.csv and campbell.png (shaft-order lines k n and blade-rate lines k Z n).
#pragma once

#include "parametrization/core/status.hpp"
#include "studies/app/commands.hpp"

namespace hf {

Status StaticAnalysis(AnalysisContext& ctx);
Status ModalAnalysis(AnalysisContext& ctx);
Status CampbellAnalysis(AnalysisContext& ctx);

}  // namespace hf
