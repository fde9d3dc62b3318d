#!/usr/bin/env bash
# The installed package (docs/install.md): `cmake --install` into a scratch prefix under
# $TMPDIR; the README's schedule run from the installed share/tactus/ and from a copy of it
# (with bunny.yaml's mesh and, with --frames, the hand skin) by the installed `tactus`; the
# installed examples/ built on their own with find_package(tactus) (one file) and run; each run
# with the digest of the tree's tactus-bin.
# Usage: install_test.sh TACTUS-BIN SOURCE-DIR BUILD-DIR CXX-COMPILER
bin="$1"
src="$2"
build="$3"
cxx="$4"
source "$src/tests/install/lib.sh"
prefix="$tmp/prefix"
schedule=schedules/paper/throw.yaml

logged "cmake --install succeeds" "$tmp/install.log" cmake --install "$build" --prefix "$prefix"
for f in bin/tactus lib/cmake/tactus/tactusConfig.cmake lib/cmake/tactus/tactusConfigVersion.cmake \
         lib/cmake/tactus/tactusTargets.cmake lib/libtactus_kernel.a lib/libtactus_app.a \
         include/tactus/components/kernel/executor.h include/tactus/tools/app/registry.h \
         include/tactus/models/scene/import.h share/tactus/$schedule \
         share/tactus/models/assets/hand/right.glb share/tactus/examples/embed.cpp; do
  check "installed: $f" test -f "$prefix/$f"
done
check "the golden digests are not installed" test ! -e "$prefix/share/tactus/schedules/golden"
# The one shared object is the Python module (python/, docs/python.md); the libraries are static.
check "no shared library is installed" \
  test -z "$(find "$prefix" -name '*.so*' -not -path '*/dist-packages/tactus/*')"

# The tree's digests, then the installed binary's.
run_tactus "$tmp/tree" run "$src/$schedule" --quiet
run_tactus "$tmp/tree_bunny" run "$src/schedules/paper/bunny.yaml" --quiet
expected="$(digest_of "$tmp/tree")"
check "the tree's run passes" test "$(rc "$tmp/tree")" = 0
check "the tree's run prints a digest" test -n "$expected"

bin="$prefix/bin/tactus"
run_tactus "$tmp/installed" run "$prefix/share/tactus/$schedule" --quiet
check "the installed tactus passes" test "$(rc "$tmp/installed")" = 0
check "the installed tactus gives the tree's digest" test "$(digest_of "$tmp/installed")" = "$expected"
# A copy of share/tactus/ runs: its schedules reach the scenes, the bunny mesh and the hand
# skin (drawn with --frames) by their relative paths.
cp -r "$prefix/share/tactus" "$tmp/copy"
run_tactus "$tmp/copied" run "$tmp/copy/$schedule" --quiet
check "a copy of share/tactus runs with the tree's digest" \
  test "$(digest_of "$tmp/copied")" = "$expected"
run_tactus "$tmp/bunny" run "$tmp/copy/schedules/paper/bunny.yaml" --quiet
check "the copy's bunny.yaml reads its mesh and passes" test "$(rc "$tmp/bunny")" = 0
check "the copy's bunny.yaml gives the tree's digest" \
  test "$(digest_of "$tmp/bunny")" = "$(digest_of "$tmp/tree_bunny")"
run_tactus "$tmp/frames" run "$tmp/copy/$schedule" --quiet --until "0.2 s" --frames "$tmp/frames" \
  --fps 5 --size 64x36
check "the copy draws the skinned hand (--frames)" test "$(rc "$tmp/frames")" = 0
check "one frame written" test -f "$tmp/frames/frame_000000.png"

# The consumer sees only the prefix: the installed examples/ copied away from the tree.
cp -r "$prefix/share/tactus/examples" "$tmp/consumer"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
logged "find_package(tactus) configures" "$tmp/configure.log" \
  cmake -S "$tmp/consumer" -B "$tmp/consumer/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" -DCMAKE_PREFIX_PATH="$prefix"
logged "examples/embed builds against the package" "$tmp/build.log" \
  cmake --build "$tmp/consumer/build"
check "the example was compiled against the installed headers" \
  grep -q -- "-I$prefix/include/tactus\|-isystem $prefix/include/tactus" \
  "$tmp/consumer/build/build.ninja"

bin="$tmp/consumer/build/tactus-embed"
run_tactus "$tmp/embed" "$prefix/share/tactus/$schedule"
check "the out-of-tree example passes the expectations" test "$(rc "$tmp/embed")" = 0
check "the out-of-tree example gives the tree's digest" \
  test "$(sed -n 's/.* digest \([0-9a-f]\{16\}\)$/\1/p' "$tmp/embed.out")" = "$expected"
finish
