// Loader: bem.*, coupling.*, unsteady.* (loader.hpp).
#include "studies/config/loader.hpp"

namespace hf::config_detail {

BemConfig Loader::BuildBem() const {
  BemConfig b;
  b.kutta = *FromName<KuttaKind>(Str("bem.kutta"));
  b.friction_coefficient = Double("bem.friction_coefficient");
  b.kutta_tolerance = Double("bem.kutta_tolerance");
  b.kutta_max_iterations = Int("bem.kutta_max_iterations");
  b.repanel_wake = Bool("bem.repanel_wake");
  return b;
}

CouplingConfig Loader::BuildCoupling() const {
  CouplingConfig c;
  c.wet_modes = Bool("coupling.wet_modes");
  c.consistent_basis = Int("coupling.consistent_basis");
  c.root_wall = Bool("coupling.root_wall");
  c.elastic_wake = Str("coupling.elastic_wake");
  c.damping = Bool("coupling.damping");
  c.damping_velocity = Str("coupling.damping_velocity");
  c.deformed_iteration = Bool("coupling.deformed_iteration");
  c.kt_tolerance = Double("coupling.kt_tolerance");
  c.relaxation = Double("coupling.relaxation");
  c.max_iterations = Int("coupling.max_iterations");
  c.load_transfer = Str("coupling.load_transfer");
  c.time_domain = Bool("coupling.time_domain");
  c.hht_alpha = Double("coupling.hht_alpha");
  c.time_max_revolutions = Int("coupling.time_max_revolutions");
  c.time_periodic_tolerance = Double("coupling.time_periodic_tolerance");
  return c;
}

UnsteadyConfig Loader::BuildUnsteady() const {
  UnsteadyConfig u;
  u.step_deg = Double("unsteady.step_deg");
  u.min_revolutions = Int("unsteady.min_revolutions");
  u.max_revolutions = Int("unsteady.max_revolutions");
  u.periodic_tolerance = Double("unsteady.periodic_tolerance");
  u.harmonics = Int("unsteady.harmonics");
  u.vtu_every = Int("unsteady.vtu_every");
  return u;
}

}  // namespace hf::config_detail
