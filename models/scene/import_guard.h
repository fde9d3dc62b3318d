// What a VRML or X3D file must not hold before Coin3D or assimp sees it (not a public
// interface). Both readers crash (deep recursion) on a USE inside its own DEF, a PROTO that
// instantiates itself, a file that inlines itself or very deep nesting, and spend unbounded
// time and memory on a "USE bomb" (each DEF using the previous one twice) or an Inline of
// /dev/zero. A scan of the text finds these first: docs/import.md, "Guards".
#pragma once

#include <cstdint>
#include <string>

namespace tactus::models::detail {

// Deepest nesting of brackets (VRML) or elements (X3D) a model may have.
inline constexpr int kMaxModelNesting = 256;

// For a VRML (.wrl, .iv) or X3D (.x3d) file: throws SpecError naming the file and the line if
// it, or a file it pulls in (VRML Inline, WWWInline, File, EXTERNPROTO; X3D Inline,
// ExternProtoDeclare), is compressed, nests deeper than kMaxModelNesting, has a USE inside its
// own DEF or a PROTO that instantiates itself, includes itself, names an include that is not
// a regular file, or expands (every USE, PROTO instance and Inline written out) to more than
// kMaxModelBytes; and, in X3D, at the `<Group USE=...>` sequences that make assimp 5.2's X3D
// reader leave its scene tree and abort. Other formats pass unscanned.
void guard_model(const std::string& path);

}  // namespace tactus::models::detail
