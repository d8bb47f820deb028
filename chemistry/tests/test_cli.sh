#!/bin/bash
# bfbChem command-line tests: the exact command forms of issue 6, -Y input, --json output
# (parsed by Python's json module), and the error cases (bad species, negative fraction,
# sum != 1, T or p out of range, bad option): each must fail with a clear message on
# stderr and a non-zero exit status.
set -u
BIN="$1"
PY="${2:-/usr/bin/python3}"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

ok() { # command... : must succeed
  if ! "$@" >"$tmp/out" 2>"$tmp/err"; then echo "FAIL (exit $?): $*"; cat "$tmp/err"; fail=1; return 1; fi
  return 0
}
bad() { # pattern command... : must fail with pattern in stderr
  local pat="$1"; shift
  "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  if [ $rc -eq 0 ]; then echo "FAIL (exit 0, expected an error): $*"; fail=1; return; fi
  if ! grep -q -- "$pat" "$tmp/err"; then echo "FAIL (message lacks '$pat'): $*"; cat "$tmp/err"; fail=1; return; fi
  echo "ok (exit $rc): $* -> $(head -1 "$tmp/err")"
}
val() { awk -v k="$1" '$1 == k {print $2}' "$tmp/out"; }

FEED="CO=0.2,H2=0.6,Ar=0.2"
ok "$BIN" equilibrium -T 673 -p 101325 -X $FEED && {
  cat "$tmp/out"
  [ "$(wc -l <"$tmp/out")" -eq 8 ] || { echo "FAIL: expected 8 lines"; fail=1; }
  "$PY" - "$tmp/out" <<'PYEOF' || fail=1
import sys
d = dict((l.split()[0], float(l.split()[1])) for l in open(sys.argv[1]))
assert abs(sum(d[k] for k in ("CO", "H2", "CH4", "H2O", "CO2", "Ar")) - 1) < 1e-9, d
assert 0.25 < d["CH4"] < 0.30 and d["CO"] < 0.01, d
# independent element-potential solution of the same therm.dat data (review, scipy)
ref = {"CO": 0.00154366, "H2": 0.13758153, "CH4": 0.27536451, "H2O": 0.24212687, "CO2": 0.03323764, "Ar": 0.31014580}
assert all(abs(d[k] - ref[k]) < 2e-8 for k in ref), (d, ref)
PYEOF
}
ok "$BIN" rates -T 673 -p 101325 -X $FEED && {
  cat "$tmp/out"
  r=$(val r_METH); w=$(val omega_H2)
  "$PY" -c "import sys; r=float('$r'); w=float('$w'); assert r > 0.1 and abs(w + 3*r) < 1e-9*r and abs(r/0.66788190 - 1) < 1e-6" || { echo "FAIL: rates"; fail=1; }
}
ok "$BIN" pfr -T 673 -p 101325 -X $FEED --W-over-F 50 && {
  cat "$tmp/out"
  "$PY" -c "c=float('$(val conversion_CO)'); assert 0.99 < c < 1.0, c" || { echo "FAIL: pfr conversion"; fail=1; }
}
# -Y: the mass fractions of the feed give the same equilibrium
ok "$BIN" equilibrium -T 673 -p 101325 -X $FEED && cp "$tmp/out" "$tmp/x.txt"
ok "$BIN" equilibrium -T 673 -p 101325 -Y CO=0.3784828257,H2=0.0817231035,Ar=0.5397940708 && {
  "$PY" - "$tmp/x.txt" "$tmp/out" <<'PYEOF' || { echo "FAIL: -Y differs from -X"; fail=1; }
import sys
a = dict((l.split()[0], float(l.split()[1])) for l in open(sys.argv[1]))
b = dict((l.split()[0], float(l.split()[1])) for l in open(sys.argv[2]))
assert all(abs(a[k] - b[k]) < 1e-8 for k in a), (a, b)
PYEOF
}
# --json: the same pairs as a JSON object
for cmd in "equilibrium" "rates" "pfr --W-over-F 0.1"; do
  ok "$BIN" $cmd -T 673 -p 101325 -X $FEED && cp "$tmp/out" "$tmp/plain.txt"
  ok "$BIN" $cmd -T 673 -p 101325 -X $FEED --json && {
    "$PY" - "$tmp/plain.txt" "$tmp/out" <<'PYEOF' || { echo "FAIL: --json ($cmd)"; fail=1; }
import json, sys
a = dict((l.split()[0], float(l.split()[1])) for l in open(sys.argv[1]))
b = json.load(open(sys.argv[2]))
assert list(a) == list(b) and all(abs(a[k] - b[k]) <= 1e-12 * abs(a[k]) for k in a), (a, b)
PYEOF
  }
done
ok "$BIN" equilibrium -T 673 -p 101325 -X $FEED --adiabatic && grep -q '^T_K 9' "$tmp/out" || { echo "FAIL: adiabatic"; fail=1; }
# errors
bad "unknown species 'Xe'" "$BIN" equilibrium -T 673 -p 101325 -X CO=0.2,H2=0.6,Xe=0.2
bad "negative" "$BIN" rates -T 673 -p 101325 -X CO=-0.2,H2=1.0,Ar=0.2
bad "sum to 0.9" "$BIN" equilibrium -T 673 -p 101325 -X CO=0.2,H2=0.5,Ar=0.2
bad "sum to 1.00001" "$BIN" equilibrium -T 673 -p 101325 -X CO=0.2,H2=0.60001,Ar=0.2
ok "$BIN" equilibrium -T 673 -p 101325 -X CO=0.2,H2=0.6000005,Ar=0.2   # within 1e-6
bad "temperature 200 K outside" "$BIN" equilibrium -T 200 -p 101325 -X $FEED
bad "temperature 4000 K outside" "$BIN" rates -T 4000 -p 101325 -X $FEED
bad "pressure 1e+09 Pa outside" "$BIN" pfr -T 673 -p 1e9 -X $FEED --W-over-F 1
bad "pressure -5 Pa outside" "$BIN" equilibrium -T 673 -p -5 -X $FEED
bad "needs --W-over-F" "$BIN" pfr -T 673 -p 101325 -X $FEED
bad "unknown command" "$BIN" equilibrate -T 673 -p 101325 -X $FEED
bad "unknown option" "$BIN" rates -T 673 -p 101325 -X $FEED --fast
bad "missing -T" "$BIN" rates -p 101325 -X $FEED
bad "not a number" "$BIN" rates -T hot -p 101325 -X $FEED
bad "exactly one of -X and -Y" "$BIN" rates -T 673 -p 101325 -X $FEED -Y $FEED
bad "cannot open" "$BIN" rates -T 673 -p 101325 -X $FEED --mech /nonexistent.mech
[ $fail -eq 0 ] && echo "test_cli: all passed" || echo "test_cli: FAILED"
exit $fail
