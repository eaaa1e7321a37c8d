// Loader: material.*, flow.* with the wake file, loads.*, fem.*, campbell.*, output.* (loader.hpp).
#include <memory>

#include "studies/config/loader.hpp"
#include "studies/config/wake_file.hpp"

namespace hf::config_detail {

MaterialConfig Loader::BuildMaterial() const {
  MaterialConfig m;
  m.youngs_modulus = Double("material.youngs_modulus");
  m.poisson_ratio = Double("material.poisson_ratio");
  m.density = Double("material.density");
  return m;
}

/// flow.* without the wake (ReadWake adds it).
FlowConfig Loader::BuildFlow() const {
  FlowConfig f;
  f.rpm = Double("flow.rpm");
  f.advance_ratios = DoubleList("flow.advance_ratios");
  f.density = Double("flow.density");
  f.advance_ratio = Double("flow.advance_ratio");
  return f;
}

/// flow.wake_file (absolute, normalised) and its content, or the uniform inflow.
void Loader::ReadWake(FlowConfig& flow) const {
  if (Has("flow.wake_file")) {
    const std::filesystem::path wf = RelativeToCase("flow.wake_file");
    if (const std::string problem = InputFileProblem(wf, kMaxTableFileBytes); !problem.empty())
      throw FailValue("flow.wake_file", -1, "cannot open the wake file '" + wf.string() + "': it " + problem);
    flow.wake_file = std::filesystem::absolute(wf).lexically_normal();
    flow.wake = std::make_shared<const WakeField>(ReadWakeFile(flow.wake_file));
  } else {
    flow.wake = std::make_shared<const WakeField>(WakeField::Uniform());
  }
}

LoadsConfig Loader::BuildLoads() const {
  LoadsConfig l;
  l.face_pressure = Double("loads.face_pressure");
  return l;
}

FemConfig Loader::BuildFem() const {
  FemConfig f;
  f.modes = Int("fem.modes");
  f.spin_softening = Bool("fem.spin_softening");
  f.stress_stiffening = Bool("fem.stress_stiffening");
  return f;
}

CampbellConfig Loader::BuildCampbell() const {
  CampbellConfig c;
  c.rpm_max = Double("campbell.rpm_max");
  c.points = Int("campbell.points");
  c.orders = Int("campbell.orders");
  c.margin = Double("campbell.margin");
  return c;
}

OutputConfig Loader::BuildOutput() const {
  OutputConfig o;
  o.vtu = Bool("output.vtu");
  o.cp_radii = DoubleList("output.cp_radii");
  if (Has("output.reference_csv")) {
    const std::filesystem::path ref = RelativeToCase("output.reference_csv");
    // Read by the plot script; checked here so a bad file is refused before anything is written.
    if (const std::string problem = InputFileProblem(ref, kMaxTableFileBytes); !problem.empty())
      throw FailValue("output.reference_csv", -1, "cannot open '" + ref.string() + "': it " + problem);
    o.reference_csv = std::filesystem::absolute(ref).lexically_normal();
  }
  return o;
}

}  // namespace hf::config_detail
