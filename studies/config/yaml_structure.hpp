/// \file yaml_structure.hpp
/// \brief The first pass over a case file's YAML events, before any node is built: one document,
/// no tags, nesting no deeper than kMaxYamlDepth (load.hpp). Internal to the loader.
#pragma once

#include <string>

#include <yaml-cpp/mark.h>

namespace hf::config_detail {

/// The first problem found, and where.
struct YamlStructureProblem {
  YAML::Mark mark;
  std::string message;
};

/// Walks the events of every document of `text`; throws YamlStructureProblem at a second document,
/// a tag or nesting deeper than kMaxYamlDepth, and YAML::ParserException at a syntax error.
void CheckYamlStructure(const std::string& text);

}  // namespace hf::config_detail
