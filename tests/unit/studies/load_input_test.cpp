// Hardening of studies/config/load against bad input: case names, physical ranges, input files
// that are not regular files or are too large, and YAML the loader does not accept (a second
// document, tags, deep nesting, numbers beyond every range). Every refusal is a ConfigError
// (exit code 2) located at file:line:column with its key (docs/conventions.md 6, 8).
#include "studies/config/load.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "studies/config/schema.hpp"
#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::ColumnOf;
using test::LineOf;
using test::LoadError;
using test::Replace;
using test::TempDir;


/// The ConfigError of loading the file at `path`.
ConfigError ErrorOfFile(const std::filesystem::path& path) {
  try {
    LoadRunConfig(path);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << path;
  return ConfigError(path, 0, 0, "", "no error");
}

/// e has this key and line (and column when > 0), and what() holds every fragment.
void Expect(const ConfigError& e, const std::string& key, int line, int column, const std::vector<std::string>& fragments) {
  const std::string what = e.what();
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_EQ(e.line(), line) << what;
  if (column > 0) {
    EXPECT_EQ(e.column(), column) << what;
  }
  if (!key.empty()) {
    EXPECT_NE(what.find("key '" + key + "': "), std::string::npos) << what;
  }
  for (const std::string& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' not in: " << what;
}

std::string WithName(const std::string& name) {
  return Replace(test::kPropellerCase, "  name: small_prop", "  name: " + name);
}

const std::string kAllowedSet = "ASCII letters, digits, '-', '_', '+', '.' and spaces";

// --- 1. case names ---------------------------------------------------------------------------------

TEST(CaseName, ShellQuotesAreRefusedWithTheAllowedSet) {
  // Reference: CaseNameProblem (load.hpp): the name becomes a folder and a plot title passed to a
  // shell; a quote is outside the allowed set.
  TempDir dir;
  const std::string text = WithName("\"x';touch INJECTED;'\"");
  Expect(LoadError(dir, text), "case.name", LineOf(text, "name:"), ColumnOf(text, "\"x'"),
         {"character ''' at byte 2 is not allowed", kAllowedSet, "at most 100 bytes"});
  EXPECT_FALSE(std::filesystem::exists("INJECTED"));
}

TEST(CaseName, Latin1ByteIsNotValidUtf8) {
  // Reference: a lone 0xE9 (latin-1 e-acute) is not a UTF-8 sequence (RFC 3629).
  TempDir dir;
  const std::string text = WithName(std::string("caf\xE9"));
  Expect(LoadError(dir, text), "case.name", LineOf(text, "name:"), 0, {"not valid UTF-8 (byte 0xE9 at byte 4)"});
}

TEST(CaseName, NonAsciiLetterIsRefusedByName) {
  // Reference: the allowed set is ASCII only (documented choice in load.hpp); U+00E9 in UTF-8.
  TempDir dir;
  const std::string text = WithName("caf\xC3\xA9");
  Expect(LoadError(dir, text), "case.name", LineOf(text, "name:"), 0, {"non-ASCII character U+00E9 at byte 4"});
}

TEST(CaseName, NulByteFromAYamlEscapeIsAControlCharacter) {
  // Reference: YAML "\0" is U+0000, a control character.
  TempDir dir;
  const std::string text = WithName("\"ab\\0cd\"");
  Expect(LoadError(dir, text), "case.name", LineOf(text, "name:"), 0, {"control character 0x00 at byte 3"});
}

TEST(CaseName, LongerThanTheLimitIsRefused) {
  // Reference: kMaxCaseNameBytes = 100; 5000 characters, and 101 refused while 100 loads.
  TempDir dir;
  const std::string text = WithName(std::string(5000, 'a'));
  Expect(LoadError(dir, text), "case.name", LineOf(text, "name:"), 0, {"has 5000 bytes, more than 100"});
  Expect(LoadError(dir, WithName(std::string(101, 'a'))), "case.name", LineOf(text, "name:"), 0, {"has 101 bytes"});
  EXPECT_EQ(LoadRunConfig(dir.Write("ok.yaml", WithName(std::string(100, 'a')))).name, std::string(100, 'a'));
}

TEST(CaseName, EmptyDotsSpacesAndSeparatorsAreRefused) {
  // Reference: CaseNameProblem: not empty, first character a letter, a digit or '_', no trailing
  // space, no '/' or '\'.
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"\"\"", "empty"},
      {"\"...\"", "starts with '.'"},
      {"\". .\"", "starts with '.'"},
      {"\"  \"", "starts with ' '"},
      {"\" x\"", "starts with ' '"},
      {"\"x \"", "ends with a space"},
      {"-x", "starts with '-'"},
      {".hidden", "starts with '.'"},
      {"a/b", "character '/' at byte 2"},
      {"\"a\\\\b\"", "character '\\' at byte 2"},
      {"\"a\\tb\"", "control character 0x09"},
  };
  for (const auto& [name, fragment] : bad) {
    SCOPED_TRACE(name);
    const std::string text = WithName(name);
    Expect(LoadError(dir, text), "case.name", LineOf(text, "name:"), 0, {fragment});
  }
}

TEST(CaseName, TheAllowedSetLoads) {
  // Reference: the allowed set of CaseNameProblem, every kind of character once.
  TempDir dir;
  for (const std::string name : {"DTMB 4119 run-2+v1.0_b", "_x", "7", "a.b"}) {
    EXPECT_EQ(LoadRunConfig(dir.Write("ok.yaml", WithName("\"" + name + "\""))).name, name);
  }
}

TEST(CaseName, BadFileStemAsksForCaseName) {
  // Reference: case.name defaults to the file stem, which passes the same rule; the message tells
  // the user to set case.name.
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "case:\n  name: small_prop\n", "");
  const ConfigError e = LoadError(dir, text, "x';touch INJECTED;'.yaml");
  Expect(e, "case.name", 0, 0, {"the file name 'x';touch INJECTED;'' cannot be the default case name",
                                "character '''", "set case.name"});
  // A valid stem is the default name.
  EXPECT_EQ(LoadRunConfig(dir.Write("good stem.yaml", text)).name, "good stem");
}

// --- 2. physical ranges ------------------------------------------------------------------------------

TEST(PhysicalRanges, HugeDiameterIsOutOfRange) {
  // Reference: schema geometry.propeller.diameter [0.01, 30] m (schema.cpp rationale table).
  TempDir dir;
  for (const std::string v : {"1e200", "1e308", "1e400", "0.001"}) {
    SCOPED_TRACE(v);
    const std::string text = Replace(test::kPropellerCase, "diameter: 0.3", "diameter: " + v);
    Expect(LoadError(dir, text), "geometry.propeller.diameter", LineOf(text, "diameter:"), ColumnOf(text, v),
           {"value " + v + " is outside the allowed range [0.01, 30]"});
  }
}

TEST(PhysicalRanges, HugeRakeEntryIsOutOfRange) {
  // Reference: schema distributions.rake_over_D [-1, 1]; located at the list element.
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "      thickness:",
                                   "      rake_over_D:  [0, 0, 1e308, 0, 0]\n      thickness:");
  Expect(LoadError(dir, text), "geometry.propeller.distributions.rake_over_D[2]", LineOf(text, "rake_over_D"),
         ColumnOf(text, "1e308"), {"value 1e308 is outside the allowed range [-1, 1]"});
}

TEST(PhysicalRanges, HugeYoungsModulusOnTheShippedFoilIsOutOfRange) {
  // Reference: schema material.youngs_modulus [1e5, 1e12] Pa; studies/cases/elliptic_hydrofoil.yaml
  // with its modulus replaced in place.
  const std::string base = test::Slurp(test::CaseFile("elliptic_hydrofoil.yaml"));
  const auto pos = base.find("youngs_modulus:");
  ASSERT_NE(pos, std::string::npos);
  std::string text = base;
  text.replace(pos, base.find('\n', pos) - pos, "youngs_modulus: 1.0e300");
  TempDir dir;
  Expect(LoadError(dir, text, "elliptic_hydrofoil.yaml"), "material.youngs_modulus", LineOf(text, "1.0e300"),
         ColumnOf(text, "1.0e300"), {"value 1.0e300 is outside the allowed range [1e+05, 1e+12]"});
}

TEST(PhysicalRanges, DistributionsFileValuesHaveTheRangesOfTheInlineLists) {
  // Reference: ReadCsv checks each value against the schema range of its list (rake_over_D [-1, 1]).
  TempDir dir;
  dir.Write("table.csv",
            "# test table\nr_R,c_D,P_D,rake_D,tmax_c\n0.2,0.3,1.0,0,0.2\n0.6,0.4,1.0,1e308,0.1\n1.0,0.2,1.0,0,0.04\n");
  const std::string text = Replace(test::kPropellerCase,
                                   "    distributions:\n"
                                   "      r_over_R:     [0.2, 0.4, 0.6, 0.8, 1.0]\n"
                                   "      chord_over_D: [0.30, 0.40, 0.45, 0.40, 0.20]\n"
                                   "      pitch_over_D: [1.0, 1.0, 1.0, 1.0, 1.0]\n"
                                   "      thickness:    [0.20, 0.12, 0.08, 0.05, 0.04]\n",
                                   "    distributions_file: table.csv\n");
  const ConfigError e = LoadError(dir, text);
  EXPECT_EQ(e.file().filename(), "table.csv") << e.what();
  EXPECT_EQ(e.line(), 4) << e.what();  // the row of 1e308
  EXPECT_EQ(e.column(), 13) << e.what();  // "0.6,0.4,1.0," is 12 characters
  EXPECT_NE(std::string(e.what()).find("column 'rake_D', station 1: value 1e308 is outside the allowed range [-1, 1]"),
            std::string::npos)
      << e.what();
}

TEST(PhysicalRanges, WakeFileVelocitiesAreBounded) {
  // Reference: wake_file.hpp, |v| <= kMaxWakeVelocity = 10 (fractions of J n D), r/R in [0, 2].
  TempDir dir;
  const std::string base = test::Slurp(test::CaseFile("dtmb4119_unsteady.yaml"));
  const auto pos = base.find("wake_file:");
  ASSERT_NE(pos, std::string::npos);
  for (const auto& [row, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"0.7,v_x,0,1e308,0", "column 'cos': 1e308 is outside the allowed range [-10, 10]"},
           {"0.7,v_x,0,1e400,0", "column 'cos': 1e400 is outside the allowed range [-10, 10]"},
           {"7,v_x,0,1,0", "column 'r_over_R': 7 is outside the allowed range [0, 2]"}}) {
    SCOPED_TRACE(row);
    dir.Write("wake.csv", "r_over_R,component,order,cos,sin\n0.3,v_x,0,1,0\n" + row + "\n");
    std::string text = base;
    text.replace(pos, base.find('\n', pos) - pos, "wake_file: " + (dir.path() / "wake.csv").string());
    const ConfigError e = LoadError(dir, text, "dtmb4119_unsteady.yaml");
    EXPECT_EQ(e.file().filename(), "wake.csv") << e.what();
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(PhysicalRanges, OptimiserBoundsStayInTheRangesOfTheirQuantities) {
  // Reference: load.cpp CheckVariableLimits: an offset of rake_over_D [-1, 1] lies in [-2, 2]; a
  // blade scale in [0, 10]; E (75 GPa in the study) times its scale in [1e5, 1e12] Pa.
  const std::string study = test::Slurp(std::filesystem::path(HF_CASES_DIR).parent_path() / "frequency_avoidance.yaml");
  const std::string pitch = "    - {name: pitch, quantity: pitch, mode: offset, lower: -0.05, upper: 0.05}";
  struct Bad {
    std::string variable, key, fragment;
  };
  const std::vector<Bad> cases = {
      {"    - {name: r, quantity: rake, mode: offset, lower: -0.05, upper: 1e308}", "optimize.variables[2].upper",
       "upper bound 1e308 of 'r' is outside [-2, 2]: an offset of rake_over_D cannot exceed the width of its range [-1, 1]"},
      {"    - {name: s, quantity: skew, mode: linear, lower: -200, upper: 10}", "optimize.variables[2].lower",
       "lower bound -200 of 's' is outside [-180, 180]"},
      {"    - {name: t, quantity: thickness, mode: scale, lower: 0.5, upper: 11}", "optimize.variables[2].upper",
       "upper bound 11 of 't' is outside [0, 10]: a scale factor of a blade quantity lies in [0, 10]"},
      {"    - {name: E, quantity: youngs_modulus, lower: 0.5, upper: 1e300}", "optimize.variables[2].upper",
       "upper bound 1e300 of 'E' is outside"},
  };
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.variable);
    const std::string text = Replace(study, pitch, b.variable);
    try {
      LoadRunConfigFromString(text, "study.yaml");
      ADD_FAILURE() << "no error";
    } catch (const ConfigError& e) {
      Expect(e, b.key, LineOf(text, b.variable.substr(0, 20)), 0, {b.fragment});
    }
  }
  // The bounds of the shipped study itself load (boundary of the rule: offsets of +-0.05 P/D).
  EXPECT_NO_THROW(LoadRunConfigFromString(study, "study.yaml"));
}

TEST(PhysicalRanges, EveryNumericKeyHasAFiniteRange) {
  // Reference: the rationale table beside the schema (schema.cpp): every numeric key is bounded on both
  // sides, so no value such as 1e308 passes the schema (tip_cut's lower bound is hub_ratio).
  for (const KeySpec& k : Schema()) {
    if (k.type != KeyType::kInt && k.type != KeyType::kDouble && k.type != KeyType::kDoubleList) continue;
    SCOPED_TRACE(k.path);
    EXPECT_TRUE(k.min.has_value() || !k.min_key.empty()) << "no lower bound";
    if (k.min) {
      EXPECT_TRUE(std::isfinite(k.min->value));
    }
    ASSERT_TRUE(k.max.has_value()) << "no upper bound";
    EXPECT_TRUE(std::isfinite(k.max->value));
  }
}

/// Every case the repository ships: studies/cases, studies/*.yaml, tests/data (the valid fixtures)
/// and the published results (their best designs and resolved configurations).
std::vector<std::filesystem::path> ShippedCaseFiles() {
  const std::filesystem::path root = HF_SOURCE_DIR;
  std::vector<std::filesystem::path> files;
  for (const auto& folder : {root / "studies" / "cases", root / "studies", root / "tests" / "data"}) {
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      if (e.path().extension() != ".yaml") continue;
      if (e.path().filename().string().rfind("bad_", 0) == 0) continue;  // fixtures of errors
      files.push_back(e.path());
    }
  }
  for (const auto& e : std::filesystem::directory_iterator(root / "results" / "published")) {
    for (const char* f : {"best_design.yaml", "config.resolved.yaml"}) {
      if (std::filesystem::exists(e.path() / f)) files.push_back(e.path() / f);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(PhysicalRanges, EveryShippedCaseStudyFixtureAndPublishedResultLoads) {
  // Reference: the ranges admit every real case the repository holds (schema.cpp rationale).
  const auto files = ShippedCaseFiles();
  ASSERT_GE(files.size(), 20u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      LoadRunConfig(f);
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(PhysicalRanges, ErrorFixturesStillFailAsTheyDocument) {
  // Reference: tests/data/bad_*.yaml: bad_blades_typo (unknown key 'blads'), bad_distributions
  // (the CSV value '0.4x5').
  const ConfigError typo = ErrorOfFile(test::TestData("bad_blades_typo.yaml"));
  EXPECT_NE(std::string(typo.what()).find("did you mean 'blades'?"), std::string::npos) << typo.what();
  const ConfigError csv = ErrorOfFile(test::TestData("bad_distributions.yaml"));
  EXPECT_NE(std::string(csv.what()).find("expected a number, got '0.4x5'"), std::string::npos) << csv.what();
}

// --- 4. input files ----------------------------------------------------------------------------------

TEST(InputFiles, DirectoryAsTheCaseIsNamedADirectory) {
  // Reference: InputFileProblem: a directory is not a case file (it was reported as empty before).
  TempDir dir;
  const ConfigError e = ErrorOfFile(dir.path());
  Expect(e, "", 0, 0, {dir.path().string(), "cannot open the case file: it is a directory, not a file"});
  EXPECT_EQ(std::string(e.what()).find("empty"), std::string::npos) << e.what();
}

TEST(InputFiles, DeviceAndFifoAreRefusedWithoutReading) {
  // Reference: InputFileProblem reads only the status: /dev/zero (endless) and a FIFO (blocks on
  // open) are refused at once.
  const auto start = std::chrono::steady_clock::now();
  Expect(ErrorOfFile("/dev/zero"), "", 0, 0, {"/dev/zero", "is a character device, not a regular file"});
  TempDir dir;
  const auto fifo = dir.path() / "case.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Expect(ErrorOfFile(fifo), "", 0, 0, {"is a FIFO (named pipe), not a regular file"});
  // Reference: both answers need no reading; 5 s is far above the microseconds they take.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(InputFiles, CaseFileOverTheLimitIsRefused) {
  // Reference: kMaxCaseFileBytes = 4 MiB (a sparse file: nothing is written to disk).
  TempDir dir;
  const auto big = dir.Write("big.yaml", "geometry: {kind: propeller}\n");
  std::filesystem::resize_file(big, kMaxCaseFileBytes + 1);
  Expect(ErrorOfFile(big), "", 0, 0, {"is 4194305 bytes, more than the limit of 4 MiB"});
  // The limit itself is accepted by the size check (the loader then reads the YAML).
  std::string text;
  std::filesystem::resize_file(big, kMaxCaseFileBytes);
  EXPECT_EQ(ReadInputFile(big, kMaxCaseFileBytes, &text), "");
  EXPECT_EQ(text.size(), kMaxCaseFileBytes);
}

TEST(InputFiles, TablesThatAreNotRegularFilesOrTooLargeAreRefusedAtTheirKey) {
  // Reference: InputFileProblem for distributions_file, flow.wake_file and output.reference_csv,
  // located at the value of the key; tables up to kMaxTableFileBytes = 64 MiB.
  TempDir dir;
  const auto huge = dir.Write("huge.csv", "r_R\n");
  std::filesystem::resize_file(huge, kMaxTableFileBytes + 1);
  const auto fifo = dir.path() / "fifo.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  struct File {
    std::string path, fragment;
  };
  const std::vector<File> files = {{"/dev/zero", "it is a character device"},
                                   {dir.path().string(), "it is a directory, not a file"},
                                   {fifo.string(), "it is a FIFO"},
                                   {huge.string(), "it is 67108865 bytes, more than the limit of 64 MiB"},
                                   {(dir.path() / "missing.csv").string(), "it does not exist"}};
  const std::string inline_table = "    distributions:\n"
                                   "      r_over_R:     [0.2, 0.4, 0.6, 0.8, 1.0]\n"
                                   "      chord_over_D: [0.30, 0.40, 0.45, 0.40, 0.20]\n"
                                   "      pitch_over_D: [1.0, 1.0, 1.0, 1.0, 1.0]\n"
                                   "      thickness:    [0.20, 0.12, 0.08, 0.05, 0.04]\n";
  for (const File& f : files) {
    SCOPED_TRACE(f.path);
    const std::string table = Replace(test::kPropellerCase, inline_table, "    distributions_file: " + f.path + "\n");
    Expect(LoadError(dir, table), "geometry.propeller.distributions_file", LineOf(table, "distributions_file"),
           ColumnOf(table, f.path), {"cannot open '" + f.path + "': " + f.fragment});
    const std::string wake = test::kPropellerCase + "flow:\n  wake_file: " + f.path + "\n";
    Expect(LoadError(dir, wake), "flow.wake_file", LineOf(wake, "wake_file"), ColumnOf(wake, f.path),
           {"cannot open the wake file '" + f.path + "': " + f.fragment});
    const std::string ref = test::kPropellerCase + "output:\n  reference_csv: " + f.path + "\n";
    Expect(LoadError(dir, ref), "output.reference_csv", LineOf(ref, "reference_csv"), ColumnOf(ref, f.path),
           {"cannot open '" + f.path + "': " + f.fragment});
  }
}

TEST(InputFiles, CheckOfDevZeroReturnsExitCode2AtOnce) {
  // Reference: docs/conventions.md 8 (exit code 2 for invalid input); `hydroflex check /dev/zero`
  // used to read without end.
  TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(test::Hydroflex(dir, "check /dev/zero"), 2);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  const std::string err = test::Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("hydroflex: error: /dev/zero: cannot open the case file: it is a character device"),
            std::string::npos)
      << err;
}

// --- 5. YAML ------------------------------------------------------------------------------------------

TEST(YamlInput, SecondDocumentIsRefusedAtItsMarker) {
  // Reference: StructureCheck: a case file holds one YAML document; the error names the '---'.
  TempDir dir;
  const std::string text = test::kPropellerCase + "---\ngeometry: {kind: foil}\n";
  Expect(LoadError(dir, text), "", LineOf(text, "---"), 1, {"a second YAML document starts here ('---')"});
  // A leading '---' and a trailing empty document are not a second document.
  EXPECT_NO_THROW(LoadRunConfig(dir.Write("ok.yaml", "---\n" + test::kPropellerCase + "---\n")));
}

TEST(YamlInput, TagsAreRefused) {
  // Reference: StructureCheck: only plain and quoted values ('!foo', and '!!str' too).
  TempDir dir;
  for (const std::string tag : {"!foo", "!!str"}) {
    SCOPED_TRACE(tag);
    const std::string text = Replace(test::kPropellerCase, "blades: 3", "blades: " + tag + " 3");
    Expect(LoadError(dir, text), "", LineOf(text, tag), ColumnOf(text, tag), {"YAML tag '", "is not supported"});
  }
  const std::string map_tag = Replace(test::kPropellerCase, "mesh:\n", "mesh: !foo\n");
  Expect(LoadError(dir, map_tag), "", LineOf(map_tag, "!foo"), ColumnOf(map_tag, "!foo"),
         {"YAML tag '!foo' is not supported"});
}

TEST(YamlInput, MissingValueIsLocatedOnItsOwnLine) {
  // Reference: Fail reports a missing value at its key (yaml-cpp marks it at the next token).
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "diameter: 0.3", "diameter:");
  Expect(LoadError(dir, text), "geometry.propeller.diameter", LineOf(text, "diameter:"), ColumnOf(text, "diameter:"),
         {"expected a number, got no value"});
}

TEST(YamlInput, DeepNestingIsRefusedWithItsPosition) {
  // Reference: kMaxYamlDepth = 64; 20000 nested '[' (and 20000 nested block lists) neither crash
  // nor reach yaml-cpp's bare "bad file" at depth 2000.
  TempDir dir;
  const std::string flow = "case:\n  name: " + std::string(20000, '[') + std::string(20000, ']') + "\n";
  // The root mapping and 'case' are levels 1 and 2, so the 63rd '[' (column 9 + 62) is level 65.
  Expect(LoadError(dir, flow), "", 2, 9 + 62, {"nested more than 64 levels deep here"});
  std::string block;
  for (int i = 0; i < 20000; ++i) block += "- ";
  block += "x\n";
  Expect(LoadError(dir, block), "", 1, 1 + 2 * 64, {"nested more than 64 levels deep here"});
  // 64 levels pass the structure check (and then fail on the schema).
  const std::string ok = "geometry: {kind: propeller, propeller: {blades: " + std::string(61, '[') + std::string(61, ']') + "}}\n";
  Expect(LoadError(dir, ok), "geometry.propeller.blades", 1, 0, {"expected an integer, got a list"});
}

TEST(YamlInput, HugeIntegerIsOutOfRangeNotAFraction) {
  // Reference: schema geometry.propeller.blades [1, 12]; a 20-digit integer is out of range.
  TempDir dir;
  for (const std::string v : {"99999999999999999999", "-99999999999999999999", "9999999999"}) {
    SCOPED_TRACE(v);
    const std::string text = Replace(test::kPropellerCase, "blades: 3", "blades: " + v);
    const ConfigError e = LoadError(dir, text);
    Expect(e, "geometry.propeller.blades", LineOf(text, "blades:"), ColumnOf(text, v),
           {"value " + v + " is outside the allowed range [1, 12]"});
    EXPECT_EQ(std::string(e.what()).find("whole number"), std::string::npos) << e.what();
  }
  // A fraction is still called one.
  const std::string frac = Replace(test::kPropellerCase, "blades: 3", "blades: 3.5");
  Expect(LoadError(dir, frac), "geometry.propeller.blades", LineOf(frac, "blades:"), 0, {"(not a whole number)"});
}

TEST(YamlInput, CompareDriverNoneIsTheDocumentedDefault) {
  // Reference: schema optimize.compare_driver, default "none" (no second run).
  const std::string study = test::Slurp(std::filesystem::path(HF_CASES_DIR).parent_path() / "frequency_avoidance.yaml");
  const RunConfig c = LoadRunConfigFromString(Replace(study, "compare_driver: ipopt", "compare_driver: none"), "s.yaml");
  EXPECT_EQ(c.optimize.compare_driver, "");
  EXPECT_FALSE(c.resolved["optimize"]["compare_driver"].IsDefined());
  EXPECT_EQ(FindKey("optimize.compare_driver")->DefaultText(), "none");
}

}  // namespace
}  // namespace hf
