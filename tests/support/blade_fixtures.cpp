#include "tests/support/blade_fixtures.hpp"

#include "tests/support/test_util.hpp"

namespace hf::test {

PropellerParams Dtmb4119(double tip_cut, DistributionKind kind) {
  const CsvTable t = ReadCsv(StudiesData("dtmb4119/geometry_10stations.csv"));
  const auto r = t.Numbers("r_R");
  PropellerParams p;
  p.name = "dtmb4119";
  p.blades = 3;
  p.diameter = 0.3048;
  p.hub_ratio = 0.2;
  p.tip_cut = tip_cut;
  p.chord = RadialDistribution(kind, r, t.Numbers("c_D"));
  p.pitch = RadialDistribution(kind, r, t.Numbers("P_D"));
  p.skew_deg = RadialDistribution(kind, r, t.Numbers("skew_deg"));
  p.rake = RadialDistribution(kind, r, t.Numbers("rake_D"));
  p.camber = RadialDistribution(kind, r, t.Numbers("fmax_c"));
  p.thickness = RadialDistribution(kind, r, t.Numbers("tmax_c"));
  p.section = SectionShape(ThicknessForm::kNaca66TmbModified, MeanlineForm::kNacaA08, true);
  return p;
}

}  // namespace hf::test
