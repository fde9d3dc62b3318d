#include "tools/tactus/json_check.h"

#include <cstdio>
#include <map>

#include "components/kernel/error.h"

namespace tactus::cli {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_word(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '+' || c == '-' ||
         c == '.' || c == '_';
}
int hex_value(char c) {
  if (is_digit(c)) return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The JSON number grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
bool is_number(std::string_view s) {
  size_t i = 0;
  const auto digits = [&] {
    const size_t from = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    return i > from;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (i < s.size() && s[i] == '0') {
    ++i;
  } else if (!digits()) {
    return false;
  }
  if (i < s.size() && s[i] == '.' && (++i, !digits())) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

class Checker {
 public:
  Checker(const std::string& file, std::string_view text) : file_(file), s_(text) {}

  void document() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF")
      fail("a byte-order mark (U+FEFF) before the value; save the file as UTF-8 without one");
    value(0);
    space();
    if (i_ < s_.size())
      fail("unexpected " + here() + " after the value; a JSON file holds one value");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { fail_at(i_, what); }
  [[noreturn]] void fail_at(size_t at, const std::string& what) const {
    throw SpecError(place(at), "not valid JSON: " + what);
  }
  SourceLoc place(size_t at) const {
    SourceLoc loc{file_, 1, 1};
    for (size_t k = 0; k < at && k < s_.size(); ++k) {
      if (s_[k] == '\n') {
        ++loc.line;
        loc.column = 1;
      } else {
        ++loc.column;
      }
    }
    return loc;
  }

  // The byte at i_ for a message: 'x', byte 0x01, or the end of the file.
  std::string here() const {
    if (i_ >= s_.size()) return "end of the file";
    const unsigned char c = static_cast<unsigned char>(s_[i_]);
    if (c >= 0x20 && c < 0x7f) return std::string("'") + s_[i_] + "'";
    char buf[16];
    std::snprintf(buf, sizeof buf, "byte 0x%02x", c);
    return buf;
  }

  void space() {
    while (i_ < s_.size() && is_space(s_[i_])) ++i_;
  }

  void value(int depth) {
    space();
    if (i_ >= s_.size()) fail("the file ends where a value was expected");
    const char c = s_[i_];
    if (c == '{' || c == '[') {
      if (depth >= kMaxJsonDepth)
        fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " objects and lists");
      c == '{' ? object(depth + 1) : list(depth + 1);
    } else if (c == '"') {
      string();
    } else if (c == '\'') {
      fail("a single-quoted string; JSON strings are in double quotes");
    } else if (c == '/') {
      fail("a comment; JSON has no comments, remove it");
    } else if (is_word(c)) {
      word();
    } else {
      fail("unexpected " + here() +
           "; expected a value: an object, a list, a string, a number, true, false or null");
    }
  }

  void word() {
    const size_t from = i_;
    while (i_ < s_.size() && is_word(s_[i_])) ++i_;
    const std::string_view w = s_.substr(from, i_ - from);
    if (w == "true" || w == "false" || w == "null" || is_number(w)) return;
    std::string lower(w);
    for (char& ch : lower) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    const std::string quoted = "'" + std::string(w) + "'";
    if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
      fail_at(from, quoted + "; JSON has no NaN or infinity, give a finite number");
    if (is_digit(w[0]) || w[0] == '-' || w[0] == '+' || w[0] == '.')
      fail_at(from, "the number " + quoted + " is not in JSON's form; write e.g. 0.5, -2 or 1e-3");
    fail_at(from, "the bare word " + quoted +
                      "; expected a value: an object, a list, a string (in double quotes), a "
                      "number, true, false or null");
  }

  // A comma-separated sequence up to `close`; `item` reads one element.
  template <class Item>
  void sequence(char close, const char* inside, Item item) {
    ++i_;  // the opening bracket
    space();
    if (i_ < s_.size() && s_[i_] == close) {
      ++i_;
      return;
    }
    for (;;) {
      item();
      space();
      if (i_ >= s_.size()) fail(std::string("the file ends inside ") + inside);
      if (s_[i_] == close) {
        ++i_;
        return;
      }
      if (s_[i_] != ',')
        fail("expected ',' or '" + std::string(1, close) + "' after the " +
             (close == '}' ? "member" : "element") + " of " + inside + ", got " + here());
      const size_t comma = i_++;
      space();
      if (i_ < s_.size() && s_[i_] == close)
        fail_at(comma, std::string("a trailing comma before '") + close + "'; remove it");
    }
  }

  void object(int depth) {
    std::map<std::string, size_t> seen;  // key -> its offset
    sequence('}', "an object", [&] {
      space();
      const size_t at = i_;
      if (i_ >= s_.size() || s_[i_] != '"') {
        if (i_ < s_.size() && s_[i_] == '\'')
          fail("a single-quoted key; JSON keys are strings in double quotes");
        if (i_ < s_.size() && s_[i_] == '/') fail("a comment; JSON has no comments, remove it");
        fail("expected a key (a string in double quotes), got " + here());
      }
      const std::string key = string();
      if (const auto [first, fresh] = seen.emplace(key, at); !fresh)
        fail_at(at, "the key '" + key + "' appears twice in this object (first at " +
                        std::to_string(place(first->second).line) + ":" +
                        std::to_string(place(first->second).column) + "); keep one");
      space();
      if (i_ >= s_.size() || s_[i_] != ':')
        fail("expected ':' after the key '" + key + "', got " + here());
      ++i_;
      value(depth);
    });
  }

  void list(int depth) {
    sequence(']', "a list", [&] { value(depth); });
  }

  // A string at i_ (on its opening quote); its unescaped UTF-8 content.
  std::string string() {
    std::string out;
    ++i_;
    for (;;) {
      if (i_ >= s_.size()) fail("the file ends inside a string");
      const unsigned char c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        ++i_;
        return out;
      }
      if (c < 0x20)
        fail(here() + " (a control character) in a string; write it as an escape, e.g. \\n");
      if (c == '\\') {
        escape(out);
      } else if (c < 0x80) {
        out += static_cast<char>(c);
        ++i_;
      } else {
        utf8(out);
      }
    }
  }

  void escape(std::string& out) {
    const size_t at = i_++;
    if (i_ >= s_.size()) fail("the file ends inside a string");
    const char e = s_[i_++];
    const std::string simple = "\"\\/bfnrt", meaning = "\"\\/\b\f\n\r\t";
    if (const size_t k = simple.find(e); k != std::string::npos) {
      out += meaning[k];
      return;
    }
    if (e != 'u')
      fail_at(at, std::string("the escape '\\") + e +
                      "' in a string; JSON has \\\" \\\\ \\/ \\b \\f \\n \\r \\t and \\uXXXX");
    unsigned code = hex4(at);
    if (code >= 0xDC00 && code <= 0xDFFF) fail_at(at, "an unpaired UTF-16 surrogate \\u escape");
    if (code >= 0xD800 && code <= 0xDBFF) {
      if (s_.substr(i_, 2) != "\\u") fail_at(at, "an unpaired UTF-16 surrogate \\u escape");
      i_ += 2;
      const unsigned low = hex4(at);
      if (low < 0xDC00 || low > 0xDFFF) fail_at(at, "an unpaired UTF-16 surrogate \\u escape");
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(out, code);
  }

  unsigned hex4(size_t at) {
    unsigned v = 0;
    for (int k = 0; k < 4; ++k, ++i_) {
      const int h = i_ < s_.size() ? hex_value(s_[i_]) : -1;
      if (h < 0) fail_at(at, "a \\u escape without four hexadecimal digits");
      v = v * 16 + static_cast<unsigned>(h);
    }
    return v;
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  // One UTF-8 sequence of 2 to 4 bytes at i_: no overlong forms, no surrogates, ≤ U+10FFFF.
  void utf8(std::string& out) {
    const unsigned char c = static_cast<unsigned char>(s_[i_]);
    const int extra = c >= 0xC2 && c <= 0xDF   ? 1
                      : c >= 0xE0 && c <= 0xEF ? 2
                      : c >= 0xF0 && c <= 0xF4 ? 3
                                               : -1;
    unsigned code = extra == 1 ? c & 0x1F : extra == 2 ? c & 0x0F : c & 0x07;
    bool ok = extra > 0 && i_ + static_cast<size_t>(extra) < s_.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const unsigned char b = static_cast<unsigned char>(s_[i_ + static_cast<size_t>(k)]);
      ok = (b & 0xC0) == 0x80;
      code = (code << 6) | (b & 0x3F);
    }
    ok = ok && !(extra == 2 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) &&
         !(extra == 3 && (code < 0x10000 || code > 0x10FFFF));
    if (!ok) fail("invalid UTF-8 at " + here() + " in a string; save the file as UTF-8");
    out.append(s_.substr(i_, static_cast<size_t>(extra) + 1));
    i_ += static_cast<size_t>(extra) + 1;
  }

  const std::string& file_;
  std::string_view s_;
  size_t i_ = 0;
};

}  // namespace

void check_strict_json(const std::string& file, std::string_view text) {
  Checker(file, text).document();
}

}  // namespace tactus::cli
