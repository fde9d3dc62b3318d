// A minimal JSON writer for the run summary (keys in the order written).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace tactus::cli {

class Json {
 public:
  Json& begin_object() { return open('{'); }
  Json& end_object() { return close('}'); }
  Json& begin_array() { return open('['); }
  Json& end_array() { return close(']'); }
  Json& key(std::string_view k) {
    comma();
    quote(k);
    out_ += ": ";
    fresh_ = true;
    return *this;
  }
  Json& value(std::string_view s) {
    comma();
    quote(s);
    return *this;
  }
  Json& value(const char* s) { return value(std::string_view(s)); }
  Json& value(double v);
  Json& value(int64_t v) {
    comma();
    out_ += std::to_string(v);
    return *this;
  }
  Json& value(uint64_t v) {
    comma();
    out_ += std::to_string(v);
    return *this;
  }
  Json& value(bool b) {
    comma();
    out_ += b ? "true" : "false";
    return *this;
  }
  const std::string& str() const { return out_; }

 private:
  Json& open(char c) {
    comma();
    out_ += c;
    fresh_ = true;
    return *this;
  }
  Json& close(char c) {
    out_ += c;
    fresh_ = false;
    return *this;
  }
  void comma() {
    if (!fresh_) out_ += ", ";
    fresh_ = false;
  }
  void quote(std::string_view s);
  std::string out_;
  bool fresh_ = true;
};

}  // namespace tactus::cli
