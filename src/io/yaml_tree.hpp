#pragma once
// A YAML document as a small tree with positions, built from yaml-cpp's
// parse events rather than YAML::Node, because the loader must refuse what
// YAML::Node silently accepts or loses: duplicate keys (the last one wins),
// unbounded nesting (recursion in the parser), alias bombs (exponential
// expansion), and positions of keys. Private to src/io.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace viabot::io::detail {

struct YamlNode {
  enum class Kind : std::uint8_t { kNull, kScalar, kSequence, kMap };
  Kind kind = Kind::kNull;
  bool quoted = false;  // kScalar: written in quotes (always a string)
  int line = 1;    // 1-based
  int column = 1;  // 1-based
  std::string scalar;   // kScalar: the text
  // Children are nodes of the same document, which owns them all (an alias
  // is a second pointer to its anchor's node).
  std::vector<const YamlNode*> items;  // kSequence
  // kMap: (key, value) in document order; keys are unique scalars.
  std::vector<std::pair<const YamlNode*, const YamlNode*>> entries;
  // Number of nodes with aliases expanded (saturating).
  std::size_t expanded_size = 1;
};
/// The root of a document; it keeps every node of the document alive (they
/// are allocated together, not one by one: a scenario of 10⁴ robots has
/// some 4·10⁵ nodes).
using YamlNodePtr = std::shared_ptr<const YamlNode>;

struct YamlLimits {
  std::size_t max_bytes = 16u << 20;
  int max_depth = 64;
  std::size_t max_nodes = 1'000'000;
};

/// Checks the raw text (UTF-8, no binary data, no tabs, size) and parses one
/// YAML document. Returns nullptr for an empty document (only comments and
/// blanks, or a bare null). Throws ScenarioError naming `file`.
YamlNodePtr parse_yaml_document(std::string_view text, const std::string& file,
                                const YamlLimits& limits = {});

}  // namespace viabot::io::detail
