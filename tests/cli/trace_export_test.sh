#!/usr/bin/env bash
# `tactus trace export` (docs/traces.md): world.contacts of throw.yaml comes out whole in the
# wide CSV (padded), the long CSV (a row per contact) and HDF5 (read back with Debian's h5py).
# Usage: trace_export_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

trace_throw

# Long: one row per contact; the row count is the sum of the list lengths in the wide CSV.
run_tactus "$tmp/long" trace export "$tmp/t.trace" --csv --layout long --ports world.contacts
check "long export exits 0" test "$(rc "$tmp/long")" = 0
check "long header" test "$(head -1 "$tmp/long.out")" = \
  "time_ns,index,body1,body2,region,p_m[0],p_m[1],p_m[2],n[0],n[1],n[2],depth_m"
run_tactus "$tmp/wide" trace export "$tmp/t.trace" --csv --ports world.contacts -o "$tmp/w.csv"
check "wide export exits 0" test "$(rc "$tmp/wide")" = 0
# Wide: a column group per element up to the longest list; count the filled depth cells of the
# rows at the port's own samples (the long table's times).
cut -d, -f1 "$tmp/long.out" | tail -n +2 | sort -u >"$tmp/times"
rows=$(($(wc -l <"$tmp/long.out") - 1))
check "contacts happen" test "$rows" -gt 100
filled=$(awk -F, 'NR == FNR { at[sprintf("%.9g", $1 / 1e9)] = 1; next }
  FNR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /depth_m$/) d[i] = 1; next }
  sprintf("%.9g", $1 + 0) in at { for (i in d) if ($i != "") n++ } END { print n }' \
  "$tmp/times" "$tmp/w.csv")
instants=$(($(wc -l <"$tmp/w.csv") - 1))
check "the wide CSV has a row per instant" test "$instants" -gt 1000
check "long rows = the sum of the list lengths in the wide CSV" test "$rows" = "$filled"
# The same values: the first contact of the first time with a contact.
first_t=$(sed -n 2p "$tmp/long.out" | cut -d, -f1)
long_depth=$(sed -n 2p "$tmp/long.out" | cut -d, -f12)
wide_depth=$(awk -F, -v t="$(awk -v n="$first_t" 'BEGIN { printf "%.9g", n / 1e9 }')" \
  'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "world.contacts.contacts[0].depth_m") c = i; next }
   $1 + 0 == t + 0 { print $c; exit }' "$tmp/w.csv")
check "long and wide hold the same depth ($long_depth)" test "$long_depth" = "$wide_depth"
check "the padded header names element 0" has "$tmp/w.csv" "^t_s,world.contacts.contacts\[0\].body1,"

# HDF5, read back with Debian's Python and h5py.
run_tactus "$tmp/h" trace export "$tmp/t.trace" -o "$tmp/t.h5"
check "hdf5 export exits 0" test "$(rc "$tmp/h")" = 0
/usr/bin/python3 - "$tmp/t.h5" "$tmp/long.out" >"$tmp/py.out" 2>&1 <<'PY'
import csv, sys
import h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
rows = list(csv.reader(open(sys.argv[2])))
head, body = rows[0], rows[1:]
c = f["/world/contacts/contacts"]
assert c["time_ns"].dtype == np.int64, c["time_ns"].dtype
assert c["index"].dtype == np.uint32
assert c["body1"].dtype == np.int32
assert c["p_m"].shape == (len(body), 3), c["p_m"].shape
assert c["depth_m"].dtype == np.float64
assert c["length"].shape == f["/world/contacts/time_ns"].shape
assert int(c["length"][()].sum()) == len(body)
assert [int(x) for x in c["time_ns"][:5]] == [int(r[0]) for r in body[:5]]
assert float(c["depth_m"][0]) == float(body[0][head.index("depth_m")])
assert float(c["p_m"][3, 2]) == float(body[3][head.index("p_m[2]")])
g = f["/world/contacts"]
assert g.attrs["frame"] == "W", g.attrs["frame"]
assert g.attrs["type"] == "physics.ContactList"
a = f["/haptics/amplitude"]
assert a["value"].shape == (a["time_ns"].shape[0], 6), a["value"].shape
assert f["/hand/wrist/p_m"].shape[1] == 3
assert f.attrs["schedule_file"].endswith("throw.yaml")
print("ok", len(body))
PY
check "h5py reads shapes, dtypes, attributes and values ($(tail -1 "$tmp/py.out"))" \
  has "$tmp/py.out" "^ok [0-9]*$"

# Errors: nothing is cut silently, each names the port and what to do.
run_tactus "$tmp/e1" trace export "$tmp/t.trace" --csv --layout long
check "long without one port exits 2" test "$(rc "$tmp/e1")" = 2
check "and lists the list ports" has "$tmp/e1.err" \
  "^tactus: error: --layout long writes the list of one port: name it with --ports PORT (the ports of .* that hold a list: .*world.contacts"
run_tactus "$tmp/e2" trace export "$tmp/t.trace" --csv --layout long --ports haptics.amplitude
check "long of a fixed port exits 2" test "$(rc "$tmp/e2")" = 2
check "and says wide" has "$tmp/e2.err" \
  "^tactus: error: --layout long: port haptics.amplitude (schema f64\[6\]) holds no list; export it with --layout wide$"
run_tactus "$tmp/e3" trace export "$tmp/t.trace" --hdf5
check "hdf5 to standard output exits 2" test "$(rc "$tmp/e3")" = 2
check "and says -o" has "$tmp/e3.err" \
  "^tactus: error: --hdf5 writes a file, not standard output: give -o FILE.h5$"
run_tactus "$tmp/e4" trace export "$tmp/t.trace" -o "$tmp/t.txt"
check "no format exits 2" test "$(rc "$tmp/e4")" = 2
check "and names the choices" has "$tmp/e4.err" "say which format: --csv or --hdf5"
run_tactus "$tmp/e5" trace export "$tmp/t.trace" --hdf5 --layout long -o "$tmp/x.h5"
check "a CSV layout with HDF5 exits 2" test "$(rc "$tmp/e5")" = 2
check "and no file is left" test ! -e "$tmp/x.h5"
finish
