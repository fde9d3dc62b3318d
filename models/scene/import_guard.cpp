// The scans behind import_guard.h. Both formats are read as a stream of tokens with their
// line and column; an open bracket (VRML) or element (X3D) is a Frame that sums the size its
// content has once every USE, PROTO instance and Inline is written out, so that an expansion
// is measured without being made.
#include "models/scene/import_guard.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "components/kernel/error.h"
#include "components/kernel/input_file.h"

namespace tactus::models::detail {
namespace {

namespace fs = std::filesystem;

struct Frame {
  std::string type;   // VRML: the word before the bracket; X3D: the element's name
  std::string def;    // the DEF name it defines, or ""
  std::string proto;  // the PROTO (ProtoDeclare) whose body it is, or ""
  uint64_t size = 0;  // expanded bytes so far
};

// What all files of one import share: the chain of files being scanned (an Inline cycle),
// the bytes read, the expanded size of each file already scanned.
struct Imports {
  std::vector<std::string> chain;
  uint64_t bytes_read = 0;
  std::unordered_map<std::string, uint64_t> expanded;
};

uint64_t scan_file(Imports& imports, const std::string& path);

class Scanner {
 public:
  Scanner(Imports& imports, std::string path, const std::string& text)
      : imports_(imports), path_(std::move(path)), text_(text) {
    frames_.push_back({});
  }

  // At the start of the token being read.
  [[noreturn]] void refuse(const std::string& what) const {
    throw SpecError(SourceLoc{path_, token_line_, token_column_}, what);
  }

  // Expanded bytes of the whole file.
  uint64_t total() const { return frames_.front().size; }

 protected:
  void add(uint64_t bytes) {
    uint64_t& size = frames_.back().size;
    size = std::min(size + bytes, kMaxModelBytes + 1);
    if (size > kMaxModelBytes)
      refuse(
          "written out (every USE, PROTO instance and Inline expanded), the model is larger "
          "than " +
          std::to_string(kMaxModelBytes >> 20) + " MiB (a USE bomb?)");
  }
  void open(Frame f) {
    if (static_cast<int>(frames_.size()) > kMaxModelNesting)
      refuse("the model nests deeper than " + std::to_string(kMaxModelNesting) + " levels");
    frames_.push_back(std::move(f));
  }
  // Closes the innermost frame; false if none is open.
  bool close() {
    if (frames_.size() == 1) return false;
    const Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (!f.def.empty()) defs_[f.def] = f.size;
    if (!f.proto.empty()) protos_[f.proto] = f.size;
    add(f.size);
    return true;
  }
  void use(const std::string& name) {
    for (const Frame& f : frames_)
      if (f.def == name)
        refuse("USE " + name + " inside the DEF " + name +
               " it names: the node would contain itself");
    const auto it = defs_.find(name);
    add(it == defs_.end() ? name.size() : it->second);
  }
  // An instance of a prototype, if `type` names one.
  void instance(const std::string& type) {
    for (const Frame& f : frames_)
      if (f.proto == type)
        refuse("PROTO " + type + " instantiates itself: its expansion never ends");
    const auto it = protos_.find(type);
    if (it != protos_.end()) add(it->second);
  }
  bool is_proto(const std::string& type) const { return protos_.count(type) > 0; }
  void declare_proto(const std::string& name, uint64_t size) { protos_[name] = size; }
  // A file this one pulls in: checked, scanned, its expanded size added.
  void include(std::string url, const char* kind) {
    if (url.rfind("file://", 0) == 0)
      url.erase(0, 7);
    else if (url.rfind("file:", 0) == 0)
      url.erase(0, 5);
    url = url.substr(0, url.find('#'));
    if (url.empty()) return;
    fs::path p(url);
    if (p.is_relative()) p = fs::path(path_).parent_path() / p;
    const std::string target = p.lexically_normal().string();
    std::error_code ec;
    const std::string canonical = fs::weakly_canonical(p, ec).string();
    if (std::find(imports_.chain.begin(), imports_.chain.end(), canonical) != imports_.chain.end())
      refuse(std::string(kind) + " \"" + url +
             "\" is this file or one that includes it: the inclusion never ends");
    try {
      check_input_file(target, std::string(kind) + " target", kMaxModelBytes);
      add(scan_file(imports_, target));
    } catch (const SpecError& e) {
      refuse(std::string(kind) + " \"" + url + "\": " + e.what());
    }
  }

  Imports& imports_;
  const std::string path_;
  const std::string& text_;
  size_t pos_ = 0;
  int line_ = 1, column_ = 1;
  int token_line_ = 1, token_column_ = 1;
  std::vector<Frame> frames_;

  void mark() { token_line_ = line_, token_column_ = column_; }

  void advance(size_t n) {
    for (size_t i = 0; i < n && pos_ < text_.size(); ++i, ++pos_) {
      if (text_[pos_] == '\n')
        ++line_, column_ = 1;
      else
        ++column_;
    }
  }

 private:
  std::unordered_map<std::string, uint64_t> defs_, protos_;
};

bool vrml_space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) || c == ',';
}
bool vrml_punct(char c) {
  return c == '{' || c == '}' || c == '[' || c == ']' || c == '"' || c == '#';
}

// VRML97, VRML 1.0 and Open Inventor text: words, strings, brackets, comments.
class VrmlScanner : public Scanner {
 public:
  using Scanner::Scanner;

  void run() {
    std::string prev, keyword;  // the last word; DEF, USE, PROTO or EXTERNPROTO awaiting a name
    std::string pending_def, pending_proto;
    int proto_stage = 0;  // 1: PROTO's interface next, 2: in it, 3: its body next
    size_t interface_depth = 0;
    bool extern_urls = false;  // after an EXTERNPROTO's interface: its URLs
    std::string extern_name;
    while (skip_space(), pos_ < text_.size()) {
      mark();
      const char c = text_[pos_];
      if (c == '"') {
        const std::string s = string_token();
        const Frame& f = frames_.back();
        const Frame* parent = frames_.size() > 1 ? &frames_[frames_.size() - 2] : nullptr;
        const bool url_field = prev == "url" || prev == "name";
        if ((inlines(f.type) && url_field) ||
            ((f.type == "url" || f.type == "name") && parent && inlines(parent->type)))
          include(s, "Inline");
        else if (extern_urls)
          include_extern(extern_name, s);
        add(s.size() + 2);
        continue;
      }
      if (c == '{' || c == '[') {
        Frame f;
        f.type = prev;
        if (proto_stage == 1 && c == '[') {
          proto_stage = 2;
          interface_depth = frames_.size() + 1;
        } else if (proto_stage == 3 && c == '{') {
          f.proto = pending_proto;
          proto_stage = 0;
        } else if (c == '{') {
          f.def = pending_def;
          pending_def.clear();
          instance(prev);
        }
        prev.clear();
        advance(1);
        open(std::move(f));
        add(1);
        continue;
      }
      if (c == '}' || c == ']') {
        if (proto_stage == 2 && frames_.size() == interface_depth)
          proto_stage = pending_proto.empty() ? 0 : 3;
        if (extern_stage_ && frames_.size() == interface_depth) {
          extern_stage_ = false;
          extern_urls = true;
        }
        if (!close()) refuse(std::string("unmatched '") + c + "'");
        advance(1);
        prev.clear();
        continue;
      }
      const std::string w = word();
      if (!keyword.empty()) {
        if (keyword == "DEF") pending_def = w;
        if (keyword == "USE") use(w);
        if (keyword == "PROTO") pending_proto = w, proto_stage = 1;
        if (keyword == "EXTERNPROTO") {
          extern_name = w;
          extern_stage_ = true;
          interface_depth = frames_.size() + 1;
          declare_proto(w, 0);
        }
        keyword.clear();
        prev.clear();
      } else if (w == "DEF" || w == "USE" || w == "PROTO" || w == "EXTERNPROTO") {
        keyword = w;
        extern_urls = false;
      } else {
        extern_urls = false;
        prev = w;
      }
      add(w.size() + 1);
    }
  }

 private:
  bool extern_stage_ = false;

  static bool inlines(const std::string& type) {
    return type == "Inline" || type == "WWWInline" || type == "File";
  }
  void include_extern(const std::string& name, const std::string& url) {
    const uint64_t before = frames_.back().size;
    include(url, "EXTERNPROTO");
    declare_proto(name, frames_.back().size - before);
  }
  void skip_space() {
    while (pos_ < text_.size()) {
      if (text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
      } else if (vrml_space(text_[pos_])) {
        advance(1);
      } else {
        return;
      }
    }
  }
  std::string string_token() {
    std::string s;
    advance(1);
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) advance(1);
      s += text_[pos_];
      advance(1);
    }
    advance(1);
    return s;
  }
  std::string word() {
    const size_t start = pos_;
    while (pos_ < text_.size() && !vrml_space(text_[pos_]) && !vrml_punct(text_[pos_])) advance(1);
    return text_.substr(start, pos_ - start);
  }
};

// X3D's XML encoding: elements and their attributes; comments, declarations and CDATA skipped.
class X3dScanner : public Scanner {
 public:
  using Scanner::Scanner;

  void run() {
    while (pos_ < text_.size()) {
      const size_t lt = text_.find('<', pos_);
      if (lt == std::string::npos) break;
      advance(lt - pos_);
      mark();
      if (skip("<!--", "-->") || skip("<![CDATA[", "]]>") || skip("<?", "?>") || skip("<!", ">"))
        continue;
      const size_t start = pos_;
      if (text_.compare(pos_, 2, "</") == 0) {
        const size_t gt = std::min(text_.find('>', pos_), text_.size());
        if (text_.compare(pos_ + 2, gt - pos_ - 2, "Scene") == 0) in_scene_ = false;
        if (!close()) refuse("unmatched closing tag");
        if (in_scene_) --level_;
        advance(std::min(gt + 1, text_.size()) - pos_);
        continue;
      }
      element(start);
    }
  }

 private:
  // assimp 5.2 steps one level up its tree after a grouping element written as a USE (it
  // closes a group it never opened); another one met once it has stepped above the Scene
  // aborts it (tried: a <Transform USE> there does not).
  // level_ is the depth below <Scene> that assimp believes it is at.
  bool in_scene_ = false;
  int level_ = 0;

  bool skip(const char* open_text, const char* close_text) {
    if (text_.compare(pos_, std::strlen(open_text), open_text) != 0) return false;
    const size_t end = text_.find(close_text, pos_);
    advance((end == std::string::npos ? text_.size() : end + std::strlen(close_text)) - pos_);
    return true;
  }

  void element(size_t start) {
    advance(1);
    std::string name;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
           text_[pos_] != '>' && text_[pos_] != '/')
      name += text_[pos_], advance(1);
    std::unordered_map<std::string, std::string> attrs;
    bool empty = false;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '>') {
        advance(1);
        break;
      }
      if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '>') {
        empty = true;
        advance(2);
        break;
      }
      if (std::isspace(static_cast<unsigned char>(c))) {
        advance(1);
        continue;
      }
      std::string key;
      while (pos_ < text_.size() && text_[pos_] != '=' && text_[pos_] != '>' &&
             !std::isspace(static_cast<unsigned char>(text_[pos_])))
        key += text_[pos_], advance(1);
      while (pos_ < text_.size() &&
             (std::isspace(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '='))
        advance(1);
      std::string value;
      if (pos_ < text_.size() && (text_[pos_] == '"' || text_[pos_] == '\'')) {
        const char q = text_[pos_];
        advance(1);
        while (pos_ < text_.size() && text_[pos_] != q) value += text_[pos_], advance(1);
        advance(1);
      }
      attrs[key] = value;
    }
    add(pos_ - start);
    const auto attr = [&](const char* k) {
      const auto it = attrs.find(k);
      return it == attrs.end() ? std::string() : it->second;
    };
    if (const std::string u = attr("USE"); !u.empty()) {
      const bool group = name == "Group" || name == "StaticGroup" || name == "Switch";
      if (in_scene_ && group && level_ < 0)
        refuse("<" + name + " USE='" + u +
               "'>: after the <Group USE=...> before it, assimp 5.2's X3D reader has left its "
               "scene tree and would abort here; write those instances as <Transform USE=...>");
      use(u);
      if (in_scene_ && group && empty) --level_;
    }
    if (name == "ProtoInstance") instance(attr("name"));
    if (name == "Inline" || name == "ExternProtoDeclare")
      for (const std::string& url : mfstring(attr("url"))) include(url, "Inline");
    if (empty) return;
    Frame f{name, attr("DEF"), name == "ProtoDeclare" ? attr("name") : "", 0};
    open(std::move(f));
    if (in_scene_) ++level_;
    if (name == "Scene") in_scene_ = true, level_ = 0;
  }

  // An MFString attribute: quoted strings, or the whole value if it has no quotes.
  static std::vector<std::string> mfstring(const std::string& v) {
    std::vector<std::string> out;
    size_t i = v.find('"');
    if (i == std::string::npos) {
      if (!v.empty()) out.push_back(v);
      return out;
    }
    while (i != std::string::npos) {
      const size_t j = v.find('"', i + 1);
      if (j == std::string::npos) break;
      out.push_back(v.substr(i + 1, j - i - 1));
      i = v.find('"', j + 1);
    }
    return out;
  }
};

uint64_t scan_file(Imports& imports, const std::string& path) {
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(path, ec).string();
  if (const auto it = imports.expanded.find(canonical); it != imports.expanded.end())
    return it->second;
  const std::string text = read_input_file(path, "model", kMaxModelBytes);
  imports.bytes_read += text.size();
  if (imports.bytes_read > kMaxModelBytes)
    throw SpecError(SourceLoc{path}, "the model and the files it includes are larger than " +
                                         std::to_string(kMaxModelBytes >> 20) + " MiB together");
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  uint64_t size = text.size();
  imports.chain.push_back(canonical);
  if (ext == ".x3d") {
    X3dScanner s(imports, path, text);
    s.run();
    size = s.total();
  } else if (ext == ".wrl" || ext == ".iv") {
    if (text.rfind("\x1f\x8b", 0) == 0 || text.rfind("BZh", 0) == 0)
      throw SpecError(SourceLoc{path},
                      "a compressed VRML file is not read (its expanded size cannot be checked "
                      "before Coin3D expands it); decompress it first");
    VrmlScanner s(imports, path, text);
    s.run();
    size = s.total();
  }
  imports.chain.pop_back();
  imports.expanded[canonical] = size;
  return size;
}

}  // namespace

void guard_model(const std::string& path) {
  Imports imports;
  scan_file(imports, path);
}

}  // namespace tactus::models::detail
