// Port value types and their canonical encoding.
//
// A port value is a plain type: bool, a fixed-width integer, an enum (as its underlying
// integer), float, double, std::string, std::array<T, N>, std::vector<T>, or a struct that
// names itself and lists its fields:
//
//   struct Vec3 {
//     static constexpr std::string_view type_name = "tactus.Vec3";
//     double x = 0, y = 0, z = 0;
//     template <class V> void visit(V& v) { v("x", x); v("y", y); v("z", z); }
//   };
//
// From that one `visit`, the kernel derives the canonical byte encoding (bytes.h), decoding,
// a flat list of named numbers (CSV export, expectations, diffs), assignment from numbers
// written in a schedule, and a schema string ("{x: f64, y: f64, z: f64}") that makes trace
// files self-describing. TypeInfo bundles these for the type-erased kernel.
#pragma once

#include <array>
#include <concepts>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "components/kernel/bytes.h"

namespace tactus {

template <class T>
concept ValueStruct = requires(T& t) {
  { T::type_name } -> std::convertible_to<std::string_view>;
};

template <class T>
struct is_std_array : std::false_type {};
template <class T, size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};
template <class T>
struct is_std_vector : std::false_type {};
template <class T, class A>
struct is_std_vector<std::vector<T, A>> : std::true_type {};

// One named number of a flattened value: "x", "p[2]", "contacts[1].depth", or "" for a scalar.
struct Field {
  std::string name;
  double value;
};

namespace detail {

template <class T>
constexpr std::string_view scalar_schema() {
  if constexpr (std::is_enum_v<T>)
    return scalar_schema<std::underlying_type_t<T>>();
  else if constexpr (std::is_same_v<T, bool>)
    return "bool";
  else if constexpr (std::is_same_v<T, double>)
    return "f64";
  else if constexpr (std::is_same_v<T, float>)
    return "f32";
  else if constexpr (std::is_same_v<T, int8_t>)
    return "i8";
  else if constexpr (std::is_same_v<T, int16_t>)
    return "i16";
  else if constexpr (std::is_same_v<T, int32_t>)
    return "i32";
  else if constexpr (std::is_same_v<T, int64_t>)
    return "i64";
  else if constexpr (std::is_same_v<T, uint8_t>)
    return "u8";
  else if constexpr (std::is_same_v<T, uint16_t>)
    return "u16";
  else if constexpr (std::is_same_v<T, uint32_t>)
    return "u32";
  else if constexpr (std::is_same_v<T, uint64_t>)
    return "u64";
  else
    return {};
}
template <class T>
constexpr bool is_scalar_v = !scalar_schema<T>().empty();

}  // namespace detail

template <class T>
void encode(ByteWriter& w, const T& x);
template <class T>
void decode(ByteReader& r, T& x);
template <class T>
void flatten(const T& x, std::string& path, std::vector<Field>& out);
template <class T>
bool assign(T& x, std::span<const double>& vals);
template <class T>
std::string schema_of();

namespace detail {
struct EncodeVisitor {
  ByteWriter& w;
  template <class F>
  void operator()(std::string_view, F& f) {
    encode(w, f);
  }
};
struct DecodeVisitor {
  ByteReader& r;
  template <class F>
  void operator()(std::string_view, F& f) {
    decode(r, f);
  }
};
struct FlattenVisitor {
  std::string& path;
  std::vector<Field>& out;
  template <class F>
  void operator()(std::string_view name, F& f) {
    const size_t n = path.size();
    if (!path.empty()) path += '.';
    path += name;
    flatten(f, path, out);
    path.resize(n);
  }
};
struct AssignVisitor {
  std::span<const double>& vals;
  bool ok = true;
  template <class F>
  void operator()(std::string_view, F& f) {
    ok = ok && assign(f, vals);
  }
};
struct SchemaVisitor {
  std::string s;
  template <class F>
  void operator()(std::string_view name, F&) {
    s += s.empty() ? "{" : ", ";
    s += name;
    s += ": ";
    s += schema_of<F>();
  }
};
}  // namespace detail

template <class T>
void encode(ByteWriter& w, const T& x) {
  if constexpr (std::is_enum_v<T>)
    encode(w, static_cast<std::underlying_type_t<T>>(x));
  else if constexpr (std::is_same_v<T, bool>)
    w.u8(x ? 1 : 0);
  else if constexpr (std::is_integral_v<T>)
    w.le(static_cast<std::make_unsigned_t<T>>(x));
  else if constexpr (std::is_same_v<T, double>)
    w.f64(x);
  else if constexpr (std::is_same_v<T, float>)
    w.le(std::bit_cast<uint32_t>(x));
  else if constexpr (std::is_same_v<T, std::string>)
    w.str(x);
  else if constexpr (is_std_array<T>::value) {
    for (const auto& e : x) encode(w, e);
  } else if constexpr (is_std_vector<T>::value) {
    w.u32(static_cast<uint32_t>(x.size()));
    for (const auto& e : x) encode(w, e);
  } else {
    static_assert(ValueStruct<T>, "port values must be scalars, arrays, vectors or ValueStructs");
    detail::EncodeVisitor v{w};
    const_cast<T&>(x).visit(v);  // visit only reads here
  }
}

template <class T>
void decode(ByteReader& r, T& x) {
  if constexpr (std::is_enum_v<T>) {
    std::underlying_type_t<T> u;
    decode(r, u);
    x = static_cast<T>(u);
  } else if constexpr (std::is_same_v<T, bool>) {
    const uint8_t b = r.u8();
    if (b > 1) throw DecodeError("bool byte must be 0 or 1, got " + std::to_string(b));
    x = b == 1;
  } else if constexpr (std::is_integral_v<T>) {
    x = static_cast<T>(r.le<std::make_unsigned_t<T>>());
  } else if constexpr (std::is_same_v<T, double>) {
    x = r.f64();
  } else if constexpr (std::is_same_v<T, float>) {
    x = std::bit_cast<float>(r.le<uint32_t>());
  } else if constexpr (std::is_same_v<T, std::string>) {
    x = r.str();
  } else if constexpr (is_std_array<T>::value) {
    for (auto& e : x) decode(r, e);
  } else if constexpr (is_std_vector<T>::value) {
    const uint32_t n = r.u32();
    if (n > r.remaining()) throw DecodeError("list length " + std::to_string(n) + " too large");
    x.resize(n);
    for (auto& e : x) decode(r, e);
  } else {
    detail::DecodeVisitor v{r};
    x.visit(v);
  }
}

template <class T>
void flatten(const T& x, std::string& path, std::vector<Field>& out) {
  if constexpr (std::is_enum_v<T>) {
    out.push_back({path, static_cast<double>(static_cast<std::underlying_type_t<T>>(x))});
  } else if constexpr (detail::is_scalar_v<T>) {
    out.push_back({path, static_cast<double>(x)});
  } else if constexpr (std::is_same_v<T, std::string>) {
    // Text carries no number; it appears in diffs through the encoded bytes only.
  } else if constexpr (is_std_array<T>::value || is_std_vector<T>::value) {
    const size_t n = path.size();
    for (size_t i = 0; i < x.size(); ++i) {
      path += '[' + std::to_string(i) + ']';
      flatten(x[i], path, out);
      path.resize(n);
    }
  } else {
    detail::FlattenVisitor v{path, out};
    const_cast<T&>(x).visit(v);
  }
}

// Assigns numbers in field order; false if the type holds text or a variable-length list, or
// if the numbers run out.
template <class T>
bool assign(T& x, std::span<const double>& vals) {
  if constexpr (std::is_enum_v<T>) {
    std::underlying_type_t<T> u{};
    if (!assign(u, vals)) return false;
    x = static_cast<T>(u);
    return true;
  } else if constexpr (detail::is_scalar_v<T>) {
    if (vals.empty()) return false;
    x = static_cast<T>(vals.front());
    vals = vals.subspan(1);
    return true;
  } else if constexpr (is_std_array<T>::value) {
    for (auto& e : x)
      if (!assign(e, vals)) return false;
    return true;
  } else if constexpr (std::is_same_v<T, std::string> || is_std_vector<T>::value) {
    return false;
  } else {
    detail::AssignVisitor v{vals};
    x.visit(v);
    return v.ok;
  }
}

template <class T>
std::string schema_of() {
  if constexpr (detail::is_scalar_v<T>)
    return std::string(detail::scalar_schema<T>());
  else if constexpr (std::is_same_v<T, std::string>)
    return "str";
  else if constexpr (is_std_array<T>::value)
    return schema_of<typename T::value_type>() + "[" + std::to_string(std::tuple_size_v<T>) + "]";
  else if constexpr (is_std_vector<T>::value)
    return "[" + schema_of<typename T::value_type>() + "]";
  else {
    T t{};
    detail::SchemaVisitor v;
    t.visit(v);
    return v.s.empty() ? "{}" : v.s + "}";
  }
}

// The type-erased description of a port value type.
struct TypeInfo {
  std::string name;    // stable, e.g. "f64" or "tactus.Vec3"; never typeid().name()
  std::string schema;  // the field layout, e.g. "{x: f64, y: f64, z: f64}"
  size_t size, align;
  void (*construct)(void*);
  void (*destroy)(void*);
  void (*copy)(void* dst, const void* src);
  void (*encode)(const void*, ByteWriter&);
  void (*decode)(ByteReader&, void*);
  void (*flatten)(const void*, std::vector<Field>&);
  bool (*assign)(void*, std::span<const double>);  // true if exactly all numbers were used
};

template <class T>
std::string type_name_of() {
  if constexpr (ValueStruct<T>)
    return std::string(T::type_name);
  else
    return schema_of<T>();
}

template <class T>
const TypeInfo& type_of() {
  static const TypeInfo info{
      type_name_of<T>(),
      schema_of<T>(),
      sizeof(T),
      alignof(T),
      [](void* p) { new (p) T{}; },
      [](void* p) { static_cast<T*>(p)->~T(); },
      [](void* d, const void* s) { *static_cast<T*>(d) = *static_cast<const T*>(s); },
      [](const void* p, ByteWriter& w) { encode(w, *static_cast<const T*>(p)); },
      [](ByteReader& r, void* p) { decode(r, *static_cast<T*>(p)); },
      [](const void* p, std::vector<Field>& out) {
        std::string path;
        flatten(*static_cast<const T*>(p), path, out);
      },
      [](void* p, std::span<const double> vals) {
        T tmp{};
        if (!assign(tmp, vals) || !vals.empty()) return false;
        *static_cast<T*>(p) = std::move(tmp);
        return true;
      },
  };
  return info;
}

// Decodes bytes laid out by `schema` (a TypeInfo::schema string) into named numbers, without
// the C++ type: trace tools read any trace this way. Throws DecodeError on malformed input.
std::vector<Field> flatten_by_schema(std::string_view schema, ByteReader& r);

// "1.5", "{x: 1, y: 2}", "[0.1, 0.2]": a readable form of flattened fields.
std::string format_fields(const std::vector<Field>& fields);
// Shortest decimal that reads back to the same double.
std::string format_number(double v);

}  // namespace tactus
