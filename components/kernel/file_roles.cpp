#include "components/kernel/file_roles.h"

#include <sys/stat.h>

#include <filesystem>
#include <optional>

#include "components/kernel/error.h"

namespace tactus {
namespace {

struct Identity {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string normal;  // when it does not exist
};

// Nothing for a path that never clashes (a character device, an empty path).
std::optional<Identity> identity(const std::string& path) {
  if (path.empty()) return std::nullopt;
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode)) return std::nullopt;
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return id;
  }
  std::error_code ec;
  id.normal = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();
  if (ec) id.normal = std::filesystem::absolute(path).lexically_normal().string();
  return id;
}

bool same(const Identity& a, const Identity& b) {
  if (a.exists != b.exists) return false;
  return a.exists ? a.dev == b.dev && a.ino == b.ino : a.normal == b.normal;
}

}  // namespace

void refuse_clobbering(const std::vector<FileRole>& inputs, const std::vector<FileRole>& outputs) {
  std::vector<std::pair<const FileRole*, Identity>> in, out;
  for (const auto& f : inputs)
    if (auto id = identity(f.path)) in.emplace_back(&f, *id);
  for (const auto& f : outputs) {
    const auto id = identity(f.path);
    if (!id) continue;
    for (const auto& [r, other] : in)
      if (same(*id, other))
        throw SpecError(SourceLoc{f.path},
                        f.role + " is the same file as " + r->role + "; write it to another path");
    for (const auto& [r, other] : out)
      if (same(*id, other))
        throw SpecError(SourceLoc{f.path},
                        f.role + " and " + r->role + " are the same file; give each its own path");
    out.emplace_back(&f, *id);
  }
}

}  // namespace tactus
