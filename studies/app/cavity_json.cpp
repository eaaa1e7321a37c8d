#include "studies/app/cavity_json.hpp"

#include <string>

#include "studies/app/finite_json.hpp"

namespace hf {

void AddCavityIterationJson(const Status& status, const CavitatingFlow& cavity, nlohmann::ordered_json* j) {
  nlohmann::ordered_json& o = *j;
  o["status"] = std::string(StatusName(status.code));
  o["message"] = status.message;
  o["iterations"] = cavity.iterations;
  o["planform_solves"] = cavity.planform_solves;
  o["closure_residual"] = FiniteOrNull(cavity.residual);
  o["edge_held"] = cavity.edge_held;
  o["detachment_passes"] = cavity.detachment_passes;
  int super = 0;
  for (const CavityStripResult& r : cavity.strips) super += r.active && r.supercavitating;
  o["supercavitating_strips"] = super;
  o["warnings"] = cavity.warnings;
}

}  // namespace hf
