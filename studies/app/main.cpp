/// \file main.cpp
/// \brief The hydroflex command line (docs/conventions.md 7 for what a run leaves behind, 8 for
/// the exit codes).
///
/// Sample runs:
///   hydroflex run studies/cases/dtmb4119.yaml --out /tmp/dtmb4119
///   hydroflex run studies/frequency_avoidance.yaml --out results/frequency_avoidance [--resume]
///   hydroflex check studies/cases/elliptic_hydrofoil.yaml
///   hydroflex schema --markdown > docs/config.md   (the key reference shipped in docs/)
///   hydroflex --version
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>

#include "hf/config.hpp"
#include "studies/app/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hydroflex: hydroelastic analysis and design optimisation of marine propellers"};
  app.set_version_flag("--version", std::string("hydroflex ") + HF_VERSION);
  app.require_subcommand(1);

  std::string run_case, run_out, check_case;
  bool markdown = false, resume = false;
  CLI::App* run = app.add_subcommand("run", "run the analysis a case file asks for");
  run->add_option("case", run_case, "case file (YAML)")->required();
  run->add_option("--out,-o", run_out, "output folder (default: results/<case name>/)");
  run->add_flag("--resume", resume, "continue the optimisation recorded in the output folder (evaluations.jsonl)");
  CLI::App* check = app.add_subcommand("check", "validate a case and build its meshes; writes nothing");
  check->add_option("case", check_case, "case file (YAML)")->required();
  CLI::App* schema = app.add_subcommand("schema", "print every key of a case file: type, default, units, range");
  schema->add_flag("--markdown", markdown, "print a Markdown table");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? hf::kExitOk : hf::kExitInputError;  // a usage error is an input error
  }
  if (*run) {
    std::optional<std::filesystem::path> out;
    if (!run_out.empty()) out = run_out;
    return hf::RunCommand(run_case, out, std::cout, std::cerr, resume);
  }
  if (*check) return hf::CheckCommand(check_case, std::cout, std::cerr);
  if (*schema) return hf::SchemaCommand(markdown, std::cout);
  return hf::kExitOther;
}
