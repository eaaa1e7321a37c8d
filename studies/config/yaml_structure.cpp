#include "studies/config/yaml_structure.hpp"

#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "studies/config/load.hpp"

namespace hf::config_detail {
namespace {

/// A first pass over the YAML events of the text, before any node is built: the text must hold one
/// document, no tags and no nesting deeper than kMaxYamlDepth. yaml-cpp builds its nodes
/// recursively and gives up only at depth 2000 with a bare "bad file" (yaml-cpp 0.7), so deep
/// nesting is refused here, at the position where it passes the limit.
class StructureCheck : public YAML::EventHandler {
 public:
  /// Thrown from the event callbacks (yaml-cpp's parser is C++ and lets it through).
  using Problem = YamlStructureProblem;

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ == 2) second_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    if (depth_ > 0) Node(mark, "?");  // a top-level null is an empty document ("---" at the end)
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, "?"); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, const std::string&) override {
    Node(mark, tag);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Open(mark, tag);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Open(mark, tag);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void Node(const YAML::Mark& mark, const std::string& tag) const {
    if (documents_ > 1) {
      throw Problem{second_, "a second YAML document starts here ('---'): a case file holds one document "
                             "(remove this line and what follows, or merge it into the first document)"};
    }
    // "?" marks a plain value and "!" a quoted one; anything else was written as a tag.
    if (tag != "?" && tag != "!") {
      throw Problem{mark, "YAML tag '" + tag + "' is not supported: case files use plain values "
                          "(remove the tag; quote a value to make it a string)"};
    }
  }
  void Open(const YAML::Mark& mark, const std::string& tag) {
    Node(mark, tag);
    if (++depth_ > kMaxYamlDepth) {
      throw Problem{mark, "lists and mappings are nested more than " + std::to_string(kMaxYamlDepth) +
                              " levels deep here (a case file needs at most 5)"};
    }
  }

  int documents_ = 0;
  int depth_ = 0;
  YAML::Mark second_;
};

}  // namespace

void CheckYamlStructure(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  StructureCheck check;
  while (parser.HandleNextDocument(check)) {
  }
}

}  // namespace hf::config_detail
