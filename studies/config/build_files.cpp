// Loader: the files a case names, flow.wake_file and output.reference_csv (loader.hpp).
#include <memory>

#include "studies/config/loader.hpp"
#include "studies/config/wake_file.hpp"

namespace hf::config_detail {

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

/// output.reference_csv (absolute, normalised), when given.
void Loader::ReadReferenceCsv(OutputConfig& o) const {
  if (Has("output.reference_csv")) {
    const std::filesystem::path ref = RelativeToCase("output.reference_csv");
    // Read by the plot script; checked here so a bad file is refused before anything is written.
    if (const std::string problem = InputFileProblem(ref, kMaxTableFileBytes); !problem.empty())
      throw FailValue("output.reference_csv", -1, "cannot open '" + ref.string() + "': it " + problem);
    o.reference_csv = std::filesystem::absolute(ref).lexically_normal();
  }
}

}  // namespace hf::config_detail
