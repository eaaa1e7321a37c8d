// Loader: mesh.* (loader.hpp).
#include "parametrization/meshing/mesh_options.hpp"
#include "studies/config/case_keys.hpp"
#include "studies/config/loader.hpp"
#include "studies/config/scalar_text.hpp"

namespace hf::config_detail {

MeshOptions Loader::BuildMesh() const {
  MeshOptions m;
  m.chordwise_panels = Int("mesh.chordwise_panels");
  m.spanwise_panels = Int("mesh.spanwise_panels");
  m.chordwise_spacing = ParseSpacing(Str("mesh.chordwise_spacing"), "mesh.chordwise_spacing");
  m.spanwise_spacing = ParseSpacing(Str("mesh.spanwise_spacing"), "mesh.spanwise_spacing");
  m.root_cap = Bool("mesh.root_cap");
  m.wake.enabled = Bool("mesh.wake.enabled");
  m.wake.revolutions = Double("mesh.wake.revolutions");
  m.wake.panel_angle_deg = Double("mesh.wake.panel_angle_deg");
  m.wake.pitch = Str("mesh.wake.pitch");
  m.wake.pitch_over_D = Double("mesh.wake.pitch_over_D");
  for (auto [key, dest] : {std::pair{"mesh.wake.table_r_over_R", &m.wake.table_r_over_R},
                           std::pair{"mesh.wake.table_pitch_over_D", &m.wake.table_pitch_over_D}})
    if (Has(key))
      for (const auto& item : values_.at(key)) dest->push_back(*ParseDoubleText(item.as<std::string>()));
  m.hub.enabled = Bool("mesh.hub.enabled");
  m.hub.upstream_over_D = Double("mesh.hub.upstream_over_D");
  m.hub.downstream_over_D = Double("mesh.hub.downstream_over_D");
  m.hub.nose_over_D = Double("mesh.hub.nose_over_D");
  m.hub.circumferential_panels = Int("mesh.hub.circumferential_panels");
  m.hub.upstream_panels = Int("mesh.hub.upstream_panels");
  m.hub.downstream_panels = Int("mesh.hub.downstream_panels");
  m.fe_element = ParseFeElement(Str("mesh.fe.element"), "mesh.fe.element");
  m.fe_layers = Int("mesh.fe.layers");
  WithCaseKeys(MeshCaseKeys(), [&] { m.Validate(); });
  return m;
}

}  // namespace hf::config_detail
