// Validated YAML reading shared by every room's config loader.
//
// A Reader wraps one YAML mapping, remembers which keys were read and reports anything wrong as
// a ConfigError naming file, line and key. YAML is read only at the edges; core code takes the
// plain config structs these loaders fill.
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "spanbench/common/data_error.hpp"
#include "spanbench/common/data_path.hpp"

namespace spanbench::config {

/// Bad input: the one-line message is "file:line: key: what is wrong" (control characters
/// quoted from the input as \xNN).
class ConfigError : public std::runtime_error {
  public:
    ConfigError(const std::string& file, int line, const std::string& key, const std::string& what)
        : std::runtime_error(io::OneLine(file + ":" + std::to_string(line) + ": " +
                                         (key.empty() ? "" : key + ": ") + what)),
          file_(file),
          line_(line),
          key_(key) {}
    const std::string& file() const { return file_; }
    int line() const { return line_; }  ///< 1-based; 0 when unknown
    const std::string& key() const { return key_; }

  private:
    std::string file_;
    int line_;
    std::string key_;
};

class Reader {
  public:
    /// `path` is the dotted key prefix used in messages ("flight.hover").
    Reader(YAML::Node node, std::string file, std::string path = "")
        : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
        if (node_.IsNull()) node_ = YAML::Node(YAML::NodeType::Map);
        if (!node_.IsMap()) Fail("", "expected a mapping");
    }

    /// Reads `given` (shipped data found from any folder: DataPath): a regular file holding one
    /// YAML mapping (an empty one is refused, not read as all defaults), within CheckBounds.
    static Reader FromFile(const std::string& given) {
        const std::string file = DataPath(given);
        std::string text;
        try {
            text = io::ReadFileBytes(file, kMaxFileBytes);
        } catch (const io::DataError& e) {
            throw ConfigError(file, 0, "",
                              e.what() + io::OneLine(file).size() + 2);  // less "file: "
        }
        const YAML::Node root = Parse(text, file);
        if (root.IsNull()) throw ConfigError(file, 1, "", "empty file: no settings in it");
        return Reader(root, file);
    }
    static Reader FromString(const std::string& text, const std::string& name = "<string>") {
        return Reader(Parse(text, name), name);
    }

    /// Limits every document is checked against before it is loaded and walked.
    static constexpr std::uint64_t kMaxNodes = 1000000;  ///< nodes, aliases expanded
    static constexpr int kMaxDepth = 64;                 ///< nested mappings and sequences
    static constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(1) << 28;

    /// Refuses a document whose nodes, every alias expanded (each counts the nodes of its
    /// anchor), exceed kMaxNodes — ten levels of ten aliases each would be 10^10 nodes to walk
    /// — whose mappings and sequences nest deeper than kMaxDepth, or with an alias inside the
    /// node it names (a cycle). One pass over the parser's events, before any node exists; a
    /// ConfigError names file, line and key.
    static void CheckBounds(const std::string& text, const std::string& file) {
        BoundsCheck check(file);
        std::istringstream in(text);
        YAML::Parser parser(in);
        parser.HandleNextDocument(check);  // only the first document is loaded
    }

    /// Parses the first document of `text` after CheckBounds; every key unique.
    static YAML::Node Parse(const std::string& text, const std::string& file) {
        try {
            CheckBounds(text, file);
            const YAML::Node root = YAML::Load(text);
            RejectDuplicateKeys(root, file, "");
            return root;
        } catch (const YAML::ParserException& e) {
            throw ConfigError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
        }
    }

    bool Has(const std::string& key) const { return static_cast<bool>(Get(key)); }

    /// Reads `key` into `*value` when present; leaves the default otherwise.
    template <class T>
    bool Optional(const std::string& key, T* value) {
        used_.insert(key);
        const YAML::Node v = Get(key);
        if (!v) return false;
        // `key:` with nothing after it (a file cut after the colon, a value forgotten): yaml-cpp
        // reads it as the string "null".
        if (v.IsNull()) {
            int line = 0;  // the key's (a null's mark is the next token's)
            for (const auto& kv : node_) {
                if (kv.first.IsScalar() && kv.first.Scalar() == key)
                    line = kv.first.Mark().line + 1;
            }
            throw ConfigError(file_, line, Qualify(key),
                              "no value (write one, or leave the key out for its default)");
        }
        try {
            *value = v.as<T>();
        } catch (const YAML::Exception&) {
            Fail(key, std::string("wrong type, expected ") + TypeName<T>());
        }
        // One validation layer for every number and string: NaN, Inf, invalid UTF-8 and
        // control characters are bad input whatever the key (a key's range check comes on
        // top), and every `name` is an id.
        if (!Finite(*value)) Fail(key, "not a finite number");
        if constexpr (std::is_same_v<T, std::string>) {
            CheckText(key, *value);
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            for (const std::string& s : *value) CheckText(key, s);
        }
        return true;
    }

    /// Ids (every value of a key `name`; they name directories and JSON fields): 1 to 64 ASCII
    /// letters, digits, '_' or '-'.
    static bool IsId(const std::string& s) {
        if (s.empty() || s.size() > 64) return false;
        for (const char ch : s) {
            const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                            (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
            if (!ok) return false;
        }
        return true;
    }

    /// Every mapping key of the document once: yaml-cpp would silently keep the first.
    static void RejectDuplicateKeys(const YAML::Node& node, const std::string& file,
                                    const std::string& path) {
        if (node.IsMap()) {
            std::map<std::string, int> seen;
            for (const auto& kv : node) {
                const std::string key = kv.first.Scalar();
                const std::string qualified = path.empty() ? key : path + "." + key;
                const int line = kv.first.Mark().line + 1;
                if (!kv.first.IsScalar()) {  // `? [a, b]`, `~`: no loader has such keys
                    throw ConfigError(file, line, path, "a key must be a plain scalar");
                }
                const auto [it, fresh] = seen.emplace(key, line);
                if (!fresh) {
                    throw ConfigError(
                        file, line, qualified,
                        "duplicate key (first at line " + std::to_string(it->second) + ")");
                }
                RejectDuplicateKeys(kv.second, file, qualified);
            }
        } else if (node.IsSequence()) {
            for (std::size_t i = 0; i < node.size(); ++i) {
                RejectDuplicateKeys(node[i], file, path + "[" + std::to_string(i) + "]");
            }
        }
    }

    template <class T>
    void Required(const std::string& key, T* value) {
        if (!Optional(key, value)) Fail(key, "missing required value");
    }

    /// Fails with "must be ..." unless `ok`; call after reading `key`.
    void Check(bool ok, const std::string& key, const std::string& requirement) const {
        if (!ok) Fail(key, "out of range: must be " + requirement);
    }

    /// A nested mapping; absent keys give an empty mapping (all defaults).
    Reader Child(const std::string& key) {
        used_.insert(key);
        const YAML::Node v = Get(key);
        if (v && !v.IsMap()) Fail(key, "wrong type, expected a mapping");
        return Reader(v ? v : YAML::Node(YAML::NodeType::Map), file_, Qualify(key));
    }

    /// A sequence of mappings.
    std::vector<Reader> ChildList(const std::string& key) {
        used_.insert(key);
        std::vector<Reader> out;
        const YAML::Node v = Get(key);
        if (!v) return out;
        if (!v.IsSequence()) Fail(key, "wrong type, expected a list");
        for (std::size_t i = 0; i < v.size(); ++i) {
            out.emplace_back(v[i], file_, Qualify(key) + "[" + std::to_string(i) + "]");
        }
        return out;
    }

    /// Every key present must have been read: catches typos such as `speed_kmph`.
    void Finish() const {
        for (const auto& kv : node_) {
            const std::string key = kv.first.Scalar();  // scalar: RejectDuplicateKeys
            if (!used_.count(key)) {
                throw ConfigError(file_, kv.first.Mark().line + 1, Qualify(key), "unknown key");
            }
        }
    }

    [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
        int line = node_.Mark().line + 1;
        if (!key.empty() && node_.IsMap() && Get(key)) line = Get(key).Mark().line + 1;
        throw ConfigError(file_, line, key.empty() ? path_ : Qualify(key), what);
    }

    const std::string& file() const { return file_; }
    const YAML::Node& node() const { return node_; }

  private:
    // Const look-up: a non-const operator[] on a yaml-cpp map may insert the key.
    YAML::Node Get(const std::string& key) const {
        const YAML::Node& n = node_;
        return n[key];
    }
    std::string Qualify(const std::string& key) const {
        return path_.empty() ? key : path_ + "." + key;
    }
    template <class T>
    static bool Finite(const T& v) {
        if constexpr (std::is_floating_point_v<T>) {
            return std::isfinite(v);
        } else if constexpr (std::is_same_v<T, std::vector<double>> ||
                             std::is_same_v<T, std::vector<float>>) {
            for (const auto x : v) {
                if (!std::isfinite(x)) return false;
            }
            return true;
        } else {
            return true;
        }
    }
    void CheckText(const std::string& key, const std::string& s) const {
        if (!ValidUtf8(s)) Fail(key, "not valid UTF-8 text");
        for (const char ch : s) {
            if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
                Fail(key, "control character in text");
            }
        }
        if (key == "name" && !IsId(s)) {
            Fail(key, "not an id: 1 to 64 letters, digits, '_' or '-'");
        }
    }
    // Lead bytes C2–F4 with their continuation bytes (overlong 3-/4-byte forms not checked).
    static bool ValidUtf8(const std::string& s) {
        for (std::size_t i = 0; i < s.size();) {
            const auto c = static_cast<unsigned char>(s[i]);
            const int n = c < 0x80                 ? 0
                          : c >= 0xC2 && c <= 0xDF ? 1
                          : c >= 0xE0 && c <= 0xEF ? 2
                          : c >= 0xF0 && c <= 0xF4 ? 3
                                                   : -1;
            if (n < 0 || i + n >= s.size()) return false;
            for (int k = 1; k <= n; ++k) {
                if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
            }
            i += n + 1;
        }
        return true;
    }
    template <class T>
    static const char* TypeName() {
        if constexpr (std::is_same_v<T, bool>) return "true/false";
        if constexpr (std::is_integral_v<T>) return "an integer";
        if constexpr (std::is_floating_point_v<T>) return "a number";
        if constexpr (std::is_same_v<T, std::string>) return "a string";
        return "a list";
    }

    // The event handler of CheckBounds: one frame per open mapping or sequence.
    class BoundsCheck : public YAML::EventHandler {
      public:
        explicit BoundsCheck(std::string file) : file_(std::move(file)) {}
        void OnDocumentStart(const YAML::Mark&) override {}
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
            Leaf(mark, anchor, 1, "");
        }
        void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                      const std::string& value) override {
            Leaf(mark, anchor, 1, value);
        }
        void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
            const auto it = size_.find(anchor);
            if (it == size_.end()) {
                throw ConfigError(file_, mark.line + 1, Where(),
                                  "an alias inside the node it names (a cycle)");
            }
            Leaf(mark, 0, it->second, "");
        }
        void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                             YAML::EmitterStyle::value) override {
            Open(mark, anchor, false);
        }
        void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                        YAML::EmitterStyle::value) override {
            Open(mark, anchor, true);
        }
        void OnSequenceEnd() override { Close(); }
        void OnMapEnd() override { Close(); }

      private:
        struct Frame {
            bool map = false;
            std::string path;
            YAML::anchor_t anchor = 0;
            std::uint64_t nodes = 1;  // itself
            bool at_key = true;       // maps: the next node is a key
            std::string key;          // maps: the last key
            std::size_t index = 0;    // sequences: the next item
        };
        // The dotted key of the node the next event starts.
        std::string Where() const {
            if (stack_.empty()) return "";
            const Frame& f = stack_.back();
            if (!f.map) return f.path + "[" + std::to_string(f.index) + "]";
            const std::string& k = f.at_key ? std::string() : f.key;
            if (k.empty()) return f.path;
            return f.path.empty() ? k : f.path + "." + k;
        }
        void Count(const YAML::Mark& mark, std::uint64_t nodes) {
            total_ = nodes > kMaxNodes ? kMaxNodes + 1 : total_ + nodes;
            if (total_ > kMaxNodes) {
                throw ConfigError(file_, mark.line + 1, Where(),
                                  "more than " + std::to_string(kMaxNodes) +
                                      " YAML nodes with every alias expanded (an alias bomb?)");
            }
        }
        // A node complete in one event (scalar, null, alias) of `nodes` nodes.
        void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor, std::uint64_t nodes,
                  const std::string& value) {
            Count(mark, nodes);
            if (anchor) size_[anchor] = nodes;
            Advance(nodes, &value);
        }
        // The node just finished (`nodes` of them) becomes part of the enclosing frame.
        void Advance(std::uint64_t nodes, const std::string* key) {
            if (stack_.empty()) return;
            Frame& f = stack_.back();
            f.nodes = std::min<std::uint64_t>(f.nodes + nodes, kMaxNodes + 1);
            if (!f.map) {
                ++f.index;
            } else {
                if (f.at_key) f.key = key ? *key : std::string();
                f.at_key = !f.at_key;
            }
        }
        void Open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
            Count(mark, 1);
            if (static_cast<int>(stack_.size()) >= kMaxDepth) {
                throw ConfigError(file_, mark.line + 1, Where(),
                                  "nested " + std::to_string(stack_.size() + 1) +
                                      " levels deep; at most " + std::to_string(kMaxDepth) +
                                      " mappings and sequences may nest");
            }
            Frame f;
            f.map = map;
            f.path = Where();
            f.anchor = anchor;
            stack_.push_back(std::move(f));
        }
        void Close() {
            const Frame f = std::move(stack_.back());
            stack_.pop_back();
            if (f.anchor) size_[f.anchor] = f.nodes;
            Advance(f.nodes, nullptr);
        }

        std::string file_;
        std::vector<Frame> stack_;
        std::map<YAML::anchor_t, std::uint64_t> size_;
        std::uint64_t total_ = 0;
    };

    YAML::Node node_;
    std::string file_;
    std::string path_;
    std::set<std::string> used_;
};

}  // namespace spanbench::config
