#include "io/xml_scan.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

#include "core/error.hpp"

namespace foldkit {

const std::string* XmlNode::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

const std::string& XmlNode::required(std::string_view key) const {
  const std::string* v = attribute(key);
  if (!v)
    throw Error("element <" + name + "> (line " + std::to_string(line) + ") lacks attribute '" +
                std::string(key) + "'");
  return *v;
}

const XmlNode* XmlNode::child(std::string_view n) const {
  for (const auto& c : children)
    if (c->name == n) return c.get();
  return nullptr;
}

std::vector<const XmlNode*> XmlNode::children_named(std::string_view n) const {
  std::vector<const XmlNode*> out;
  for (const auto& c : children)
    if (c->name == n) out.push_back(c.get());
  return out;
}

namespace {

class Scanner {
 public:
  Scanner(std::string_view s, std::string_view stop) : s_(s), stop_(stop) {}

  XmlDocument run() {
    XmlDocument doc;
    std::vector<XmlNode*> stack;
    while (pos_ < s_.size()) {
      std::size_t lt = s_.find('<', pos_);
      if (lt == std::string_view::npos) {
        if (!stack.empty()) append_text(stack.back(), s_.substr(pos_));
        pos_ = s_.size();
        break;
      }
      if (!stack.empty() && lt > pos_) append_text(stack.back(), s_.substr(pos_, lt - pos_));
      pos_ = lt;
      if (starts("<?")) {
        skip_past("?>");
      } else if (starts("<!--")) {
        skip_past("-->");
      } else if (starts("<![CDATA[")) {
        std::size_t b = pos_ + 9;
        skip_past("]]>");
        if (!stack.empty()) append_text(stack.back(), s_.substr(b, pos_ - 3 - b));
      } else if (starts("<!")) {
        skip_doctype();
      } else if (starts("</")) {
        pos_ += 2;
        std::string name = read_name();
        skip_space();
        expect('>');
        if (stack.empty() || stack.back()->name != name)
          fail("closing tag </" + name + "> does not match " +
               (stack.empty() ? std::string("anything") : "<" + stack.back()->name + ">"));
        stack.pop_back();
        if (stack.empty()) return finish(std::move(doc));
      } else {
        std::size_t tag_line = line_at(pos_);
        ++pos_;
        auto node = std::make_unique<XmlNode>();
        node->name = read_name();
        node->line = tag_line;
        bool empty = read_attributes(*node);
        XmlNode* raw = node.get();
        if (stack.empty()) {
          if (doc.root) fail("more than one root element");
          doc.root = std::move(node);
        } else {
          stack.back()->children.push_back(std::move(node));
        }
        if (!stop_.empty() && raw->name == stop_) {
          doc.stop_offset = pos_;
          doc.stopped = raw;
          return doc;
        }
        if (!empty) {
          // The tree is freed recursively (each node owns its children), so
          // a hostile file nested a million deep would overflow the stack
          // on destruction; no format we read nests more than a few levels.
          if (stack.size() >= kMaxDepth)
            fail("elements nested deeper than " + std::to_string(kMaxDepth) + " (<" + raw->name +
                 ">)");
          stack.push_back(raw);
        } else if (stack.empty())
          return finish(std::move(doc));
      }
    }
    if (!stack.empty()) fail("file ends inside element <" + stack.back()->name + ">");
    if (!doc.root) fail("no XML element found");
    return doc;
  }

 private:
  static constexpr std::size_t kMaxDepth = 256;
  XmlDocument finish(XmlDocument doc) { return doc; }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error("XML line " + std::to_string(line_at(std::min(pos_, s_.size()))) + ": " + what);
  }
  std::size_t line_at(std::size_t p) {
    // Lines are counted incrementally: positions only grow.
    for (; line_pos_ < p && line_pos_ < s_.size(); ++line_pos_)
      if (s_[line_pos_] == '\n') ++line_;
    return line_;
  }
  std::size_t line_at(std::size_t p) const {
    return 1 + static_cast<std::size_t>(std::count(s_.begin(), s_.begin() + p, '\n'));
  }
  bool starts(std::string_view t) const { return s_.compare(pos_, t.size(), t) == 0; }
  void skip_past(std::string_view t) {
    std::size_t e = s_.find(t, pos_);
    if (e == std::string_view::npos) fail("unterminated '" + std::string(s_.substr(pos_, 4)) + "'");
    pos_ = e + t.size();
  }
  void skip_doctype() {
    int depth = 0;
    for (; pos_ < s_.size(); ++pos_) {
      char c = s_[pos_];
      if (c == '[')
        ++depth;
      else if (c == ']')
        --depth;
      else if (c == '>' && depth <= 0) {
        ++pos_;
        return;
      }
    }
    fail("unterminated <!DOCTYPE");
  }
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  }
  void expect(char c) {
    if (pos_ >= s_.size() || s_[pos_] != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string read_name() {
    std::size_t b = pos_;
    while (pos_ < s_.size() && !is_space(s_[pos_]) && s_[pos_] != '>' && s_[pos_] != '/' &&
           s_[pos_] != '=')
      ++pos_;
    if (b == pos_) fail("expected a name");
    return std::string(s_.substr(b, pos_ - b));
  }
  std::string decode_entities(std::string_view v) const {
    std::string out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] != '&') {
        out += v[i];
        continue;
      }
      std::size_t semi = v.find(';', i);
      if (semi == std::string_view::npos) {
        out += v[i];
        continue;
      }
      std::string_view ent = v.substr(i + 1, semi - i - 1);
      if (ent == "amp")
        out += '&';
      else if (ent == "lt")
        out += '<';
      else if (ent == "gt")
        out += '>';
      else if (ent == "quot")
        out += '"';
      else if (ent == "apos")
        out += '\'';
      else if (!ent.empty() && ent[0] == '#') {
        // Digits only, of any length (std::stoul threw its own exceptions
        // for "&#x;" or a code beyond unsigned long: a fuzz finding).
        const bool hex = ent.size() > 1 && (ent[1] == 'x' || ent[1] == 'X');
        const std::string_view digits = ent.substr(hex ? 2 : 1);
        unsigned long code = 0;
        const auto [end, ec] =
            std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
        if (digits.empty() || end != digits.data() + digits.size() || ec != std::errc() ||
            code > 0x10FFFF)
          fail("bad character reference (&#" + std::string(hex ? "x" : "") + "...;)");
        if (code < 128)
          out += static_cast<char>(code);
        else
          out += '?';
      } else {
        out += v.substr(i, semi - i + 1);
      }
      i = semi;
    }
    return out;
  }
  // Returns true for an empty-element tag (<x/>).
  bool read_attributes(XmlNode& n) {
    for (;;) {
      skip_space();
      if (pos_ >= s_.size()) fail("file ends inside the tag <" + n.name + ">");
      if (s_[pos_] == '>') {
        ++pos_;
        return false;
      }
      if (starts("/>")) {
        pos_ += 2;
        return true;
      }
      std::string key = read_name();
      skip_space();
      expect('=');
      skip_space();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\''))
        fail("attribute '" + key + "' of <" + n.name + "> lacks a quoted value");
      char q = s_[pos_++];
      std::size_t e = s_.find(q, pos_);
      if (e == std::string_view::npos) fail("unterminated value of attribute '" + key + "'");
      n.attributes.emplace_back(std::move(key), decode_entities(s_.substr(pos_, e - pos_)));
      pos_ = e + 1;
    }
  }
  static void append_text(XmlNode* n, std::string_view t) {
    if (n->text.empty() && n->text_storage.empty()) {
      n->text = t;
      return;
    }
    // Split text: whitespace-only pieces between children are dropped, unless
    // the text so far is real content.
    bool blank = std::all_of(t.begin(), t.end(), is_space);
    if (blank) return;
    bool prev_blank = std::all_of(n->text.begin(), n->text.end(), is_space);
    if (n->text_storage.empty())
      n->text_storage = prev_blank ? std::string() : std::string(n->text);
    n->text_storage += t;
    n->text = n->text_storage;
  }

  std::string_view s_, stop_;
  std::size_t pos_ = 0;
  std::size_t line_pos_ = 0, line_ = 1;
};

}  // namespace

XmlDocument xml_parse(std::string_view src, std::string_view stop_at) {
  return Scanner(src, stop_at).run();
}

std::string xml_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

}  // namespace foldkit
