// Small helpers for reading YAML with exact locations and clear messages.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "kernel/error.h"

namespace tactus {

inline SourceLoc loc_of(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return SourceLoc{file, 0, 0};
  return SourceLoc{file, m.line + 1, m.column + 1};
}

// "a number", "a map", ... for messages.
inline std::string yaml_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "an undefined value";
  }
}

// Parses a YAML scalar as a finite double; throws SpecError naming `what`.
double yaml_number(const std::string& file, const YAML::Node& n, const std::string& what);
int64_t yaml_integer(const std::string& file, const YAML::Node& n, const std::string& what);
bool yaml_bool(const std::string& file, const YAML::Node& n, const std::string& what);
std::string yaml_text(const std::string& file, const YAML::Node& n, const std::string& what);

}  // namespace tactus
