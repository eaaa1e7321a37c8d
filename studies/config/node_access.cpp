// Loader: typed access to the value of a key, or its schema default, and the store of the keys
// tied to a RunConfig field (loader.hpp).
#include "parametrization/core/error.hpp"
#include "studies/config/loader.hpp"
#include "studies/config/scalar_text.hpp"

namespace hf::config_detail {

std::string Describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "no value";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "?";
}

std::string Loader::Text(const std::string& path) const {
  if (Has(path)) return values_.at(path).Scalar();
  const KeySpec* spec = FindKey(path);
  HF_VERIFY(spec, "no schema key " << path);
  return spec->default_value;
}

double Loader::Double(const std::string& path) const {
  auto v = ParseDoubleText(Text(path));
  HF_VERIFY(v, "bad default of " << path);
  return *v;
}

int Loader::Int(const std::string& path) const {
  auto v = ParseIntText(Text(path));
  HF_VERIFY(v, "bad default of " << path);
  return static_cast<int>(*v);
}

std::vector<double> Loader::DoubleList(const std::string& path) const {
  std::vector<double> out;
  const YAML::Node list = Has(path) ? values_.at(path) : YAML::Load(Text(path));
  for (const auto& item : list) {
    auto v = ParseDoubleText(item.Scalar());
    HF_VERIFY(v, "bad list value of " << path);
    out.push_back(*v);
  }
  return out;
}

bool Loader::Bool(const std::string& path) const {
  auto v = ParseBoolText(Text(path));
  HF_VERIFY(v, "bad default of " << path);
  return *v;
}

void Loader::StoreValues(RunConfig& cfg) const {
  for (const KeySpec& k : Schema())
    if (k.store && Has(k.path)) k.store(cfg, values_.at(k.path));
}

}  // namespace hf::config_detail
