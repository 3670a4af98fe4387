#pragma once
// A YAML document as a small tree with positions, built from yaml-cpp's
// parse events rather than YAML::Node, because the loader must refuse what
// YAML::Node silently accepts or loses: duplicate keys (the last one wins),
// unbounded nesting (recursion in the parser), alias bombs (exponential
// expansion), and positions of keys. Private to src/io.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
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
  // kSequence: the items; kMap: key, value, key, value, … in document
  // order, the keys unique scalars. Nodes of the same document, which owns
  // them all (an alias is a second pointer to its anchor's node). One
  // vector for both kinds: a node is 72 bytes, and a scenario of 10⁴
  // robots has some 4·10⁵ of them.
  std::vector<const YamlNode*> children;

  /// kSequence: its items.
  std::span<const YamlNode* const> items() const { return children; }

  /// kMap: its (key, value) pairs, in document order.
  class Entries {
   public:
    using Entry = std::pair<const YamlNode*, const YamlNode*>;
    class Iterator {
     public:
      explicit Iterator(const YamlNode* const* at) : at_(at) {}
      Entry operator*() const { return {at_[0], at_[1]}; }
      Iterator& operator++() {
        at_ += 2;
        return *this;
      }
      bool operator==(const Iterator&) const = default;

     private:
      const YamlNode* const* at_;
    };
    explicit Entries(std::span<const YamlNode* const> children) : children_(children) {}
    std::size_t size() const { return children_.size() / 2; }
    Entry operator[](std::size_t i) const { return {children_[2 * i], children_[2 * i + 1]}; }
    Iterator begin() const { return Iterator(children_.data()); }
    Iterator end() const { return Iterator(children_.data() + children_.size()); }

   private:
    std::span<const YamlNode* const> children_;
  };
  Entries entries() const { return Entries(children); }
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
