// The loader's entry points and the order of its checks (load.hpp; the class is in loader.hpp).
#include "studies/config/load.hpp"


#include "studies/config/loader.hpp"
#include "studies/config/yaml_structure.hpp"

namespace hf {
namespace config_detail {

Loader::Loader(const std::string& text, std::filesystem::path source) : file_(std::move(source)) {
  try {
    CheckYamlStructure(text);
    root_ = YAML::Load(text);  // the first (and only) document
  } catch (const YamlStructureProblem& p) {
    throw ConfigError(file_, Line(p.mark), Col(p.mark), "", p.message);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file_, Line(e.mark), Col(e.mark), "", "YAML syntax error: " + e.msg);
  }
}

RunConfig Loader::Load() {
  if (root_.IsNull()) {
    throw ConfigError(file_, 0, 0, "", "the case file is empty (at least geometry.kind is required)");
  }
  if (!root_.IsMap()) {
    throw Fail(root_, "", "expected a mapping of keys at the top level, got " + Describe(root_));
  }
  Walk(root_, "");

  // Every key tied to a RunConfig field (the schema's Field) is stored first: phase 1 checked its
  // value, so storing cannot fail. Then the checks that can, in this order: the case name and
  // geometry.kind, the blade and mesh, what the analysis needs, the unsteady steps, the wake file,
  // what optimize needs, its variables and force harmonic, the output files.
  RunConfig cfg;
  StoreValues(cfg);
  ReadCase(cfg);
  ReadGeometryAndMesh(cfg);
  CheckAnalysisNeeds(cfg);
  cfg.evaluation.unsteady.bem = cfg.evaluation.bem;  // the unsteady BEM solves with the steady options
  CheckUnsteadySteps(cfg);
  ReadWake(cfg.flow);
  CheckOptimizeNeeds(cfg);
  CheckOptimize(cfg);
  CheckForceHarmonicSteps(cfg);
  ReadReferenceCsv(cfg.output);
  cfg.resolved = Resolve(cfg);
  return cfg;
}

std::filesystem::path Loader::RelativeToCase(const std::string& key) const {
  const std::filesystem::path rel = Str(key);
  return rel.is_absolute() ? rel : file_.parent_path() / rel;
}

}  // namespace config_detail

RunConfig LoadRunConfig(const std::filesystem::path& path) {
  std::string text;
  if (std::string problem = ReadInputFile(path, kMaxCaseFileBytes, &text); !problem.empty()) {
    throw ConfigError(path, 0, 0, "", "cannot open the case file: it " + problem);
  }
  return LoadRunConfigFromString(text, path);
}

RunConfig LoadRunConfigFromString(const std::string& yaml, const std::filesystem::path& source) {
  return config_detail::Loader(yaml, source).Load();
}

}  // namespace hf
