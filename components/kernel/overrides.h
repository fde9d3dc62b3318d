// `--set PATH=VALUE`: changes to a schedule's YAML, and to the YAML files it names, made before
// they are parsed, so that the normal checks apply to the new values (docs/schedules.md,
// "Overrides").
//
// PATH is keys joined by '.', each followed by any number of list selectors: `[2]` (0-based
// index) or `[skin]` (the item whose `name:` is skin). It starts at a schedule key (run,
// instances, trace, ...) or at an instance's name, which stands for that instance's `params`:
// `filter.cutoff_Hz` is `instances[filter].params.cutoff_Hz`. Where a path reaches a text value
// naming a YAML file (a solver's `scene`) and goes on, the rest addresses that file:
// `world.scene.materials[skin].mu`. VALUE is parsed as YAML. Every step but the last must
// exist; the last may add a key (the parser then rejects a key it does not know). A node that
// an override supplied reports its location as "--set PATH=VALUE" (yaml_util.h: loc_of).
//
// The overrides in effect live in one process-wide table, replaced by each
// apply_schedule_overrides; a YAML loader that reads a file a path reaches into calls
// apply_file_overrides on its document.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "components/kernel/error.h"

namespace tactus {

struct Override {
  std::string text;  // "PATH=VALUE" as given
  std::string path;
  YAML::Node value;
};

// "PATH=VALUE"; SpecError "--set: expected PATH=VALUE ..." if malformed or VALUE is not YAML.
Override parse_override(const std::string& arg);

// Applies `overrides` in order to a schedule document (`base_dir` resolves the files a path
// reaches into). SpecError naming "--set PATH" if a path does not exist, with the closest name.
void apply_schedule_overrides(YAML::Node& root, const std::vector<Override>& overrides,
                              const std::string& base_dir);
// Applies the overrides that reach into `file` to its document.
void apply_file_overrides(YAML::Node& root, const std::string& file);
// SpecError if a path reached into a file that no loader applied it to (not a scene file).
void check_file_overrides_applied();

// "--set PATH=VALUE" if an override supplied `n` (or a node inside its value).
std::optional<SourceLoc> override_loc(const YAML::Node& n);

}  // namespace tactus
