#!/bin/bash
# The shipped CHEMKIN files work with OpenFOAM's chemkinToFoam (issue 6: the OpenFOAM side
# must read the same gas thermo): bfbChem writes the Sutherland transport dictionary,
# chemkinToFoam converts chem.inp + therm.dat, and the resulting OpenFOAM thermo holds the
# NASA coefficients of therm.dat for all six species.
set -u
BFBCHEM="$1"; C2F="$2"; DATA="$3"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
# chemkinToFoam needs the OpenFOAM etc/ folder; Debian's openfoam package keeps it here
if [ -z "${FOAM_ETC:-}" ]; then
  for d in /usr/share/openfoam/etc /usr/lib/openfoam/openfoam*/etc; do
    [ -f "$d/controlDict" ] && { export FOAM_ETC="$d" WM_PROJECT_DIR="${d%/etc}"; break; }
  done
fi
"$BFBCHEM" sutherland --data "$DATA" > transportProperties || { echo "FAIL: bfbChem sutherland"; exit 1; }
"$C2F" "$DATA/chem.inp" "$DATA/therm.dat" transportProperties reactions thermo > c2f.log 2>&1 \
  || { echo "FAIL: chemkinToFoam"; tail -20 c2f.log; exit 1; }
fail=0
for sp in CO H2 CH4 H2O CO2 AR; do
  grep -q "^$sp\$" thermo || { echo "FAIL: species $sp missing in thermo"; fail=1; }
done
# first high-range coefficient of CO and CH4 as in therm.dat
grep -A12 '^CO$' thermo | grep -q 'highCpCoeffs *( 2.71518561 ' || { echo "FAIL: CO coefficients"; fail=1; }
grep -A12 '^CH4$' thermo | grep -q 'highCpCoeffs *( 0.074851495 ' || { echo "FAIL: CH4 coefficients"; fail=1; }
grep -A20 '^H2$' thermo | grep -q 'As *6.7' || { echo "FAIL: H2 Sutherland As"; fail=1; }
[ $fail -eq 0 ] && echo "test_chemkinToFoam: chemkinToFoam accepted chem.inp + therm.dat; thermo has all six species"
exit $fail
