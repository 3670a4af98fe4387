#include "yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <cstdio>
#include <deque>
#include <map>
#include <sstream>
#include <unordered_set>

#include "viabot/io/scenario.hpp"

namespace viabot::io::detail {
namespace {

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& message) {
  throw ScenarioError(SourceLocation{file, line, column}, message);
}

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(c));
  return buf;
}

// Length of the UTF-8 sequence starting at text[i], or 0 if it is invalid
// (overlong forms, surrogates and code points beyond U+10FFFF are invalid).
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if ((c & 0xE0) == 0xC0) {
    n = 2;
    cp = c & 0x1Fu;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3;
    cp = c & 0x0Fu;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  static constexpr std::uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

// The raw-text checks: everything yaml-cpp would either accept silently or
// report badly.
void check_text(std::string_view text, const std::string& file, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes) {
    fail(file, 1, 1,
         "the file is " + std::to_string(text.size()) + " bytes; a scenario may have at most " +
             std::to_string(limits.max_bytes) + " bytes");
  }
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // a UTF-8 byte-order mark is harmless
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
      continue;
    }
    if (c == '\t') {
      fail(file, line, column,
           "tab character; YAML forbids tabs for indentation and viabot refuses them everywhere, "
           "use spaces");
    }
    if ((c < 0x20 && c != '\r') || c == 0x7F) {
      fail(file, line, column,
           "binary data (control byte " + hex_byte(c) +
               "); a scenario must be UTF-8 text");
    }
    const std::size_t n = utf8_length(text, i);
    if (n == 0) {
      fail(file, line, column,
           "invalid UTF-8 (byte " + hex_byte(c) + "); a scenario must be UTF-8 text");
    }
    i += n;
    ++column;
  }
}

bool is_null_plain(const std::string& s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

// Builds the tree from parse events. Throwing from a callback stops the
// parser before it recurses further, which is what bounds the depth.
class TreeBuilder final : public YAML::EventHandler {
 public:
  TreeBuilder(std::string file, const YamlLimits& limits)
      : file_(std::move(file)), limits_(limits), nodes_(std::make_shared<std::deque<YamlNode>>()) {}

  /// The root, sharing ownership of every node; nullptr before a document.
  YamlNodePtr root() const { return root_ ? YamlNodePtr(nodes_, root_) : nullptr; }
  int documents() const { return documents_; }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      fail(file_, mark.line + 1, mark.column + 1,
           "a second YAML document; a scenario file holds exactly one document (remove the '---' "
           "separator)");
    }
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto node = make(YamlNode::Kind::kNull, mark);
    // yaml-cpp marks an omitted value ("dt:") at the next token, often on the
    // next line; the place the user must look at is right after the key.
    if (!stack_.empty() && stack_.back().pending_key) {
      const YamlNode& key = *stack_.back().pending_key;
      if (node->line != key.line) {
        node->line = key.line;
        node->column = key.column + static_cast<int>(key.scalar.size()) + 1;
      }
    }
    finish(node, anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {
      fail(file_, mark.line + 1, mark.column + 1,
           "alias to an anchor that is not complete here; an alias may only refer to a node "
           "defined before it and outside of it");
    }
    attach(it->second.node, mark, it->second.expanded_size);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    check_tag(mark, tag);
    const bool quoted = tag == "!";
    if (!quoted && is_null_plain(value)) {
      finish(make(YamlNode::Kind::kNull, mark), anchor);
      return;
    }
    YamlNode* node = make(YamlNode::Kind::kScalar, mark);
    node->scalar = value;
    node->quoted = quoted;
    finish(node, anchor);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(YamlNode::Kind::kSequence, mark, tag, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(YamlNode::Kind::kMap, mark, tag, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YamlNode* node = nullptr;
    YAML::anchor_t anchor = 0;
    const YamlNode* pending_key = nullptr;  // maps: key waiting for its value
    std::unordered_set<std::string> keys;  // maps: keys seen so far
    std::size_t expanded_size = 1;         // with aliases expanded, saturating
  };

  YamlNode* make(YamlNode::Kind kind, const YAML::Mark& mark) {
    YamlNode* node = &nodes_->emplace_back();
    node->kind = kind;
    node->line = mark.line + 1;
    node->column = mark.column + 1;
    return node;
  }

  void check_tag(const YAML::Mark& mark, const std::string& tag) const {
    if (tag.empty() || tag == "?" || tag == "!") return;
    fail(file_, mark.line + 1, mark.column + 1,
         "YAML tag '" + tag + "'; scenario files use no tags (write plain values)");
  }

  void open(YamlNode::Kind kind, const YAML::Mark& mark, const std::string& tag,
            YAML::anchor_t anchor) {
    check_tag(mark, tag);
    if (static_cast<int>(stack_.size()) >= limits_.max_depth) {
      fail(file_, mark.line + 1, mark.column + 1,
           "nesting deeper than " + std::to_string(limits_.max_depth) +
               " levels; scenario files need only a few levels");
    }
    Open o;
    o.node = make(kind, mark);
    o.anchor = anchor;
    stack_.push_back(std::move(o));
  }

  void close() {
    VIABOT_ASSERT(!stack_.empty(), "unbalanced YAML events");
    Open o = std::move(stack_.back());
    stack_.pop_back();
    if (o.pending_key) {
      // yaml-cpp emits a null value for a key without one; a dangling key here
      // means the event stream ended early.
      fail(file_, o.pending_key->line, o.pending_key->column, "key without a value");
    }
    finish(o.node, o.anchor, o.expanded_size);
  }

  // `expanded_size`: the node's count with aliases expanded (1 for a
  // scalar or null).
  void finish(const YamlNode* node, YAML::anchor_t anchor, std::size_t expanded_size = 1) {
    if (anchor != 0) anchors_[anchor] = Anchored{node, expanded_size};
    YAML::Mark mark;
    mark.line = node->line - 1;
    mark.column = node->column - 1;
    attach(node, mark, expanded_size);
  }

  static std::size_t saturating_add(std::size_t a, std::size_t b, std::size_t cap) {
    return (a > cap || b > cap - std::min(cap, a)) ? cap + 1 : a + b;
  }

  void attach(const YamlNode* node, const YAML::Mark& mark, std::size_t expanded_size) {
    if (stack_.empty()) {
      root_ = node;
      return;
    }
    Open& parent = stack_.back();
    parent.expanded_size = saturating_add(parent.expanded_size, expanded_size, limits_.max_nodes);
    if (parent.expanded_size > limits_.max_nodes) {
      fail(file_, mark.line + 1, mark.column + 1,
           "the document expands to more than " + std::to_string(limits_.max_nodes) +
               " nodes (through aliases); a scenario may have at most that many");
    }
    if (parent.node->kind == YamlNode::Kind::kSequence) {
      parent.node->children.push_back(node);
      return;
    }
    if (!parent.pending_key) {
      if (node->kind != YamlNode::Kind::kScalar) {
        fail(file_, node->line, node->column,
             node->kind == YamlNode::Kind::kNull
                 ? std::string("empty key; keys must be plain names")
                 : std::string("a list or mapping used as a key; keys must be plain names"));
      }
      if (!parent.keys.insert(node->scalar).second) {
        fail(file_, node->line, node->column,
             "duplicate key '" + node->scalar + "'; each key may appear once in a mapping");
      }
      parent.pending_key = node;
      return;
    }
    parent.node->children.push_back(parent.pending_key);
    parent.node->children.push_back(node);
    parent.pending_key = nullptr;
  }

  std::string file_;
  YamlLimits limits_;
  std::vector<Open> stack_;
  struct Anchored {
    const YamlNode* node = nullptr;
    std::size_t expanded_size = 1;
  };
  std::map<YAML::anchor_t, Anchored> anchors_;
  // Every node, in one deque: its elements never move, so the pointers
  // between them stay valid as it grows.
  std::shared_ptr<std::deque<YamlNode>> nodes_;
  const YamlNode* root_ = nullptr;
  int documents_ = 0;
};

}  // namespace

YamlNodePtr parse_yaml_document(std::string_view text, const std::string& file,
                                const YamlLimits& limits) {
  check_text(text, file, limits);
  std::istringstream in{std::string(text)};
  TreeBuilder builder(file, limits);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 1 : e.mark.column + 1;
    fail(file, line, column, "YAML syntax error: " + e.msg + "; see docs/scenarios.md for the format");
  }
  YamlNodePtr root = builder.root();
  if (root && root->kind == YamlNode::Kind::kNull) return nullptr;
  return root;
}

}  // namespace viabot::io::detail
