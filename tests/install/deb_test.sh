#!/usr/bin/env bash
# The Debian package (docs/install.md): `cpack -G DEB` into $TMPDIR, its control fields and file
# list, its Depends resolved by `apt-get install -s` (a simulation: nothing is installed), and
# the package unpacked with `dpkg-deb -x` into a scratch root, whose /usr/bin/tactus runs the
# README's schedule from its /usr/share/tactus/ with the digest of the tree's tactus-bin.
# Usage: deb_test.sh TACTUS-BIN SOURCE-DIR BUILD-DIR VERSION
bin="$1"
src="$2"
build="$3"
version="$4"
source "$src/tests/install/lib.sh"
schedule=schedules/paper/throw.yaml

logged "cpack -G DEB succeeds" "$tmp/cpack.log" \
  cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/pack"
deb="$tmp/pack/tactus_${version}_$(dpkg --print-architecture).deb"
check "the package is $(basename "$deb")" test -f "$deb"

field() { dpkg-deb -f "$deb" "$1"; }
check "Package: tactus" test "$(field Package)" = tactus
check "Version: $version" test "$(field Version)" = "$version"
check "a Maintainer" test -n "$(field Maintainer)"
check "a Description" test -n "$(field Description)"
# Depends: what dpkg-shlibdeps found in the binary, and what the renderer opens with dlopen.
field Depends | tr ',' '\n' | sed 's/^ *//; s/ .*//' | sort >"$tmp/depends"
for p in libc6 libstdc++6 libyaml-cpp0.7 libxxhash0 libode8 libassimp5 libcoin80c libsimbody3.7 \
         libqhull-r8.0 libpng16-16 libglfw3 libosmesa6 libegl1; do
  check "Depends names $p" grep -qx -- "$p" "$tmp/depends"
done
check "Depends names no -dev package" test -z "$(grep -- '-dev$' "$tmp/depends")"

dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' >"$tmp/files"
for f in /usr/bin/tactus /usr/share/tactus/$schedule /usr/share/tactus/models/assets/hand/right.glb \
         /usr/share/tactus/examples/CMakeLists.txt /usr/include/tactus/components/kernel/executor.h \
         /usr/lib/libtactus_app.a /usr/lib/cmake/tactus/tactusConfig.cmake \
         /usr/lib/cmake/tactus/tactusTargets.cmake; do
  check "the package holds $f" grep -qx -- "$f" "$tmp/files"
done
check "the package holds no golden digests" test -z "$(grep /golden "$tmp/files")"
# With the Python module in it (/usr/lib/python3/dist-packages/tactus), numpy is a Depends.
if grep -q '^/usr/lib/python3/dist-packages/tactus/' "$tmp/files"; then
  check "Depends names python3-numpy (the Python module)" grep -qx -- python3-numpy "$tmp/depends"
  check "Depends names python3 (the Python module)" grep -qx -- python3 "$tmp/depends"
fi
check "the package holds no tests" test -z "$(grep -E 'tactus-tests|/tests/' "$tmp/files")"

if command -v apt-get >/dev/null; then
  logged "apt-get install -s resolves its Depends" "$tmp/apt.log" apt-get install -s "$deb"
  check "apt-get would install tactus" grep -q "^Inst tactus " "$tmp/apt.log"
fi

run_tactus "$tmp/tree" run "$src/$schedule" --quiet
dpkg-deb -x "$deb" "$tmp/root"
bin="$tmp/root/usr/bin/tactus"
run_tactus "$tmp/unpacked" run "$tmp/root/usr/share/tactus/$schedule" --quiet
check "the unpacked tactus passes the README's schedule" test "$(rc "$tmp/unpacked")" = 0
check "the unpacked tactus gives the tree's digest" \
  test "$(digest_of "$tmp/unpacked")" = "$(digest_of "$tmp/tree")"
# The Python module, where Debian's python3 finds it under /usr, gives the same digest.
py="$tmp/root/usr/lib/python3/dist-packages"
if [ -d "$py/tactus" ]; then
  PYTHONPATH="$py" /usr/bin/python3 -c "import tactus; print('digest', tactus.run('$tmp/root/usr/share/tactus/$schedule').digest)" \
    >"$tmp/py.out" 2>"$tmp/py.err"
  check "the unpacked Python module gives the tree's digest" \
    test "$(digest_of "$tmp/py")" = "$(digest_of "$tmp/tree")"
fi
finish
