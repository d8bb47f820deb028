#!/bin/bash
# bfbChem command-line tests: the exact command forms of issue 6, -Y input, --json output
# (parsed by Python's json module), transport (against libbfbchem's own
# bfbchem_mixture_props, called through ctypes on LIB) and its --foam and --output forms,
# and the error cases (bad species, negative fraction, sum != 1, T or p out of range, bad
# option): each must fail with a clear message on stderr and a non-zero exit status.
# usage: test_cli.sh BFBCHEM [PYTHON [LIBBFBCHEM.so]]
set -u
BIN="$1"
PY="${2:-/usr/bin/python3}"
LIB="${3:-}"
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
# transport: the mixture properties of libbfbchem's API, as pairs, JSON and an OpenFOAM
# constant-property gas; each printed to 10 digits
for T in 673 700; do
  ok "$BIN" transport -T $T -p 101325 -X $FEED && cp "$tmp/out" "$tmp/tr_plain.txt" && cat "$tmp/out"
  ok "$BIN" transport -T $T -p 101325 -X $FEED --json && cp "$tmp/out" "$tmp/tr.json"
  ok "$BIN" transport -T $T -p 101325 -X $FEED --foam && cp "$tmp/out" "$tmp/tr.foam"
  "$PY" - "$tmp/tr_plain.txt" "$tmp/tr.json" "$tmp/tr.foam" "$LIB" "$T" <<'PYEOF' || { echo "FAIL: transport at $T K"; fail=1; }
import ctypes, json, re, sys
plain = dict((l.split()[0], float(l.split()[1])) for l in open(sys.argv[1]))
js = json.load(open(sys.argv[2]))
keys = ["T_K", "p_Pa", "M_kg_mol", "rho_kg_m3", "cp_J_kgK", "mu_Pa_s", "kappa_W_mK", "Pr"]
assert list(plain) == keys and list(js) == keys and all(plain[k] == js[k] for k in keys), (plain, js)
close = lambda a, b: abs(a - b) <= 1e-9 * abs(b)
assert close(js["Pr"], js["mu_Pa_s"] * js["cp_J_kgK"] / js["kappa_W_mK"]), js
foam = open(sys.argv[3]).read()
num = lambda key: float(re.search(r"\b%s\s+([-+.eE0-9]+);" % key, foam).group(1))
assert re.search(r"^specie\s*\{ molWeight [^;]+; \}", foam, re.M), foam
assert close(num("molWeight"), 1e3 * js["M_kg_mol"]) and close(num("Cp"), js["cp_J_kgK"]), foam
assert close(num("mu"), js["mu_Pa_s"]) and close(num("Pr"), js["Pr"]) and num("Hf") == 0, foam
assert "transport -T %s -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 --foam" % sys.argv[5] in foam, foam
if sys.argv[4]:   # the library's own numbers
    lib = ctypes.CDLL(sys.argv[4])
    class Props(ctypes.Structure):
        _fields_ = [(n, ctypes.c_double) for n in ("M", "rho", "cp", "h", "hs", "s", "g", "mu", "mu_wilke",
                                                    "lam")] + [("D", ctypes.c_double * 6)]
    chem = ctypes.c_void_p()
    assert lib.bfbchem_create(ctypes.byref(chem), None, None, None) == 0
    pr = Props()
    X = (ctypes.c_double * 6)(0.2, 0.6, 0, 0, 0, 0.2)    # CO H2 CH4 H2O CO2 Ar
    assert lib.bfbchem_mixture_props(chem, ctypes.c_double(float(sys.argv[5])), ctypes.c_double(101325.0),
                                     X, ctypes.byref(pr)) == 0
    lib.bfbchem_free(chem)
    ref = {"M_kg_mol": pr.M, "rho_kg_m3": pr.rho, "cp_J_kgK": pr.cp, "mu_Pa_s": pr.mu, "kappa_W_mK": pr.lam}
    assert all(close(js[k], ref[k]) for k in ref), (js, ref)
    print("transport at %s K = bfbchem_mixture_props: %s" % (sys.argv[5], js))
else:
    print("transport: no library given, values not compared with the API")
# the feed at 673 K: 14.8012 g/mol (0.2 x 28.010 + 0.6 x 2.016 + 0.2 x 39.948), mu 3.15e-5 Pa s
# (also an independent Chapman-Enskog evaluation), c_p about 1.9e3 J/(kg K)
if sys.argv[5] == "673":
    assert abs(js["M_kg_mol"] / 14.8012e-3 - 1) < 1e-6 and abs(js["mu_Pa_s"] / 3.15e-5 - 1) < 0.005, js
    assert 1850 < js["cp_J_kgK"] < 1950, js
PYEOF
done
# -Y: the same gas by mass fractions; --output FILE: written through a temporary file
ok "$BIN" transport -T 673 -p 101325 -X $FEED --json && cp "$tmp/out" "$tmp/short.json"
ok "$BIN" transport -T 673 -p 101325 -Y CO=0.3784828257,H2=0.0817231035,Ar=0.5397940708 --json && {
  "$PY" -c "import json,sys; a=json.load(open('$tmp/short.json')); b=json.load(open('$tmp/out'))
assert all(abs(a[k] - b[k]) <= 1e-8 * abs(a[k]) for k in a if k != 'T_K'), (a, b)" || { echo "FAIL: transport -Y"; fail=1; }
}
mkdir "$tmp/case"
ok "$BIN" transport -T 700 -p 101325 -X $FEED --foam --output "$tmp/case/gasProperties" && {
  cmp -s <(grep -v '^//' "$tmp/case/gasProperties") <(grep -v '^//' "$tmp/tr.foam") && [ ! -s "$tmp/out" ] && [ "$(ls "$tmp/case")" = gasProperties ] \
    || { echo "FAIL: --output"; ls -la "$tmp/case"; fail=1; }
}
bad "--output $tmp/none/gasProperties: cannot open" "$BIN" transport -T 673 -p 101325 -X $FEED --output "$tmp/none/gasProperties"
# a composition of any length (here 1.5 kB of zeros after the decimal point) is read whole
long="CO=0.2$(printf '0%.0s' $(seq 1500)),H2=0.6,Ar=0.2"
ok "$BIN" transport -T 673 -p 101325 -X "$long" --json && {
  cmp -s "$tmp/out" "$tmp/short.json" || { echo "FAIL: long -X"; cat "$tmp/out"; fail=1; }
}
ok "$BIN" rates -T 673 -p 101325 -X "$long" && [ "$(val r_METH)" = 0.6678818239 ] || { echo "FAIL: long -X (rates)"; fail=1; }
bad "^bfbChem: error: -X: species 'H2' given twice" "$BIN" transport -T 673 -p 101325 -X "$long,H2=0"
bad "^bfbChem: error: -T: temperature 200 K outside the thermo data range \[300, 3500\] K" \
    "$BIN" transport -T 200 -p 101325 -X $FEED
bad "^bfbChem: error: -p: pressure 1e+09 Pa outside the accepted range \[100, 1e+07\] Pa" \
    "$BIN" transport -T 673 -p 1e9 -X $FEED
bad "^bfbChem: error: -T: not a number: 'nan'" "$BIN" transport -T nan -p 101325 -X $FEED
bad "^bfbChem: error: -X: unknown species 'N2'" "$BIN" transport -T 673 -p 101325 -X CO=0.2,H2=0.6,N2=0.2
bad "^bfbChem: error: -X: fractions sum to 0.9, not 1" "$BIN" transport -T 673 -p 101325 -X CO=0.2,H2=0.5,Ar=0.2
bad "^bfbChem: error: -Y: fraction of CO is negative" "$BIN" transport -T 673 -p 101325 -Y CO=-0.2,H2=1.0,Ar=0.2
bad "^bfbChem: error: -X: composition entry 'CO' is not SPECIES=VALUE" "$BIN" transport -T 673 -p 101325 -X CO
bad "missing -X or -Y" "$BIN" transport -T 673 -p 101325
bad "at most one of --json and --foam" "$BIN" transport -T 673 -p 101325 -X $FEED --json --foam
bad "--foam is for transport only" "$BIN" rates -T 673 -p 101325 -X $FEED --foam
bad "--W-over-F is for pfr only" "$BIN" transport -T 673 -p 101325 -X $FEED --W-over-F 1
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
# a W/F so small that nothing reacts (subnormal, found by the fuzz target): the feed, not a
# "singular iteration matrix"
for wf in 5e-324 1e-310 1e-300; do
  ok "$BIN" pfr -T 675 -p 115 -X $FEED --W-over-F $wf && [ "$(val CO)" = 0.2 ] && [ "$(val H2)" = 0.6 ] && [ "$(val Ar)" = 0.2 ] \
    || { echo "FAIL: pfr --W-over-F $wf"; cat "$tmp/out"; fail=1; }
done
# sutherland takes the data options of the other modes (and --output): the same fit from
# the shipped files named by --data or one by one
DATA="$(cd "$(dirname "$0")/../data" && pwd)"
fit() { grep -v '^//   bfbChem' "$1"; }  # without the comment line echoing the command
ok "$BIN" sutherland && cp "$tmp/out" "$tmp/suth.txt"
ok "$BIN" sutherland --data "$DATA" && { cmp -s <(fit "$tmp/out") <(fit "$tmp/suth.txt") || { echo "FAIL: sutherland --data"; fail=1; }; }
ok "$BIN" sutherland --therm "$DATA/therm.dat" --tran "$DATA/tran.dat" --mech "$DATA/methanation.mech" --output "$tmp/case/transportProperties" && {
  cmp -s <(fit "$tmp/case/transportProperties") <(fit "$tmp/suth.txt") && [ ! -s "$tmp/out" ] || { echo "FAIL: sutherland --therm/--tran/--mech/--output"; fail=1; }
}
ok "$BIN" sutherland --Tmin 400 --Tmax 900 && grep -q '^// over 400-900 K' "$tmp/out" || { echo "FAIL: sutherland range"; fail=1; }
bad "^bfbChem: error: --tran: /nonexistent/tran.dat: cannot open transport file" "$BIN" sutherland --tran /nonexistent/tran.dat
bad "^bfbChem: error: --Tmin 300 K and --Tmax 300.000000000001 K: the fit range must be at least 10 K wide" \
    "$BIN" sutherland --Tmin 300 --Tmax 300.000000000001
bad "^bfbChem: error: -T is for equilibrium, rates, pfr and transport only" "$BIN" sutherland -T 673
bad "^bfbChem: error: -T given twice" "$BIN" rates -T 673 -p 101325 -X $FEED -T 700
[ $fail -eq 0 ] && echo "test_cli: all passed" || echo "test_cli: FAILED"
exit $fail
