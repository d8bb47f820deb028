#!/usr/bin/python3
"""Bad inputs to the styles through liggghtsBFB, with stdout redirected to a file
(fully buffered: what an abort loses is lost here too), serial and some under mpirun -np 2.

usage: badinputs.py tally --launcher PATH [--workdir DIR]

The styles: fix bfb/exchange, fix nve/sphere/bfb, fix contact/lsd, pair_style gran/lsd and fix
heat/gran/bfb.

Each case is a script that must stop with a non-zero exit and an ERROR line in the output
file that holds the words expected (the fix's name, the keyword or property at fault).
Tally: bad inputs tried, named errors, errors that do not name the keyword, aborts without
a message, silent results (exit 0), hangs (timeout)."""
import collections
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = os.path.join(HERE, "inputs")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
from bfbtest import check, run_check_from_command_line  # noqa: E402

TIMEOUT = 60  # s: a good run of these scripts takes about a second
EXCHANGE_LINE = ("fix             exch all bfb/exchange integrator ${integrator} drag_coefficient ${K} "
                 "gas_velocity 0.1 0.2 -0.05")
EXCHANGE_VARS = dict(K=1e-5, dt=1e-5, steps=3, g=0, integrator="exact")
NOISE_LINE = "fix             exch all bfb/exchange drag_coefficient ${K} noise ${variance} 8675309"
NOISE_VARS = dict(K=1e-5, dt=1e-5, steps=3, variance=1e-4)
CONTACT_LINE = "fix             lsd all contact/lsd kn 1000 en ${e} mu ${mu}"
CONTACT_VARS = dict(e=0.9, mu=0.3, dt=5e-8, vn=0.1, vt=0, x0=7e-5, y0=0, steps=3)
HEAT_VARS = dict(x0=6.24e-5, T1=900, T2=300, steps=3)
HEAT_BASE = "fix heat all heat/gran/bfb initial_temperature 300 "


def text(name):
    with open(os.path.join(INPUTS, name)) as f:
        return f.read()


def replaced(name, old, new):
    t = text(name)
    assert old in t, (name, old)
    return t.replace(old, new)


def exchange_cases():
    """(label, script, variables, expected words) for fix bfb/exchange."""
    def fix(extra, words):
        return (extra, replaced("in.exchangeMomentum", EXCHANGE_LINE, EXCHANGE_LINE + " " + extra), EXCHANGE_VARS,
                ["bfb/exchange"] + words)

    def noise(seed, words, ranks=1):
        return ("noise seed " + seed, replaced("in.exchangeNoise", "8675309", seed), NOISE_VARS,
                ["bfb/exchange", "'noise'", "seed", "prime"] + words, ranks)

    def per_atom(setting, words, name="in.exchangeMomentum", variables=EXCHANGE_VARS, atom=1, ranks=1):
        script = replaced(name, "timestep        ${dt}\n",
                          "timestep        ${dt}\nrun 0\nset atom %d property/atom %s\n" % (atom, setting))
        return ("set atom %d property/atom %s" % (atom, setting), script, variables,
                ["bfb/exchange", "atom %d" % atom] + words, ranks)

    cases = [fix(e, w) for e, w in [
        ("gas_velocity 0.1 0.2", ["'gas_velocity' needs 3 value(s)"]),
        ("pressure_force 1", ["'pressure_force' needs 3 value(s)"]),
        ("noise 1e-4", ["'noise' needs 2 value(s)"]),
        ("hA", ["'hA' needs 1 value(s)"]),
        ("drag_coefficient abc", ["'drag_coefficient'", "abc"]),
        ("hA 1e-3x", ["'hA'"]),
        ("gas_temperature 3K", ["'gas_temperature'"]),
        ("gas_velocity 0.1 a 0", ["'gas_velocity'", "'a'"]),
        ("drag_coefficient nan", ["'drag_coefficient'", "nan"]),
        ("drag_coefficient inf", ["'drag_coefficient'"]),
        ("pressure_force 0 -inf 0", ["'pressure_force'"]),
        ("hA nan", ["'hA'"]),
        ("drag_coefficient -1", ["'drag_coefficient'", "non-negative"]),
        ("gas_velocity 0 0 1e9", ["'gas_velocity'", "299792458"]),
        ("gas_temperature -5", ["'gas_temperature'"]),
        ("gas_temperature 1e7", ["'gas_temperature'"]),
        ("noise -1 15485863", ["'noise'", "non-negative"]),
        ("pressure 1", ["unknown keyword 'pressure'", "pressure_force"]),
        ("drag 1e-5", ["unknown keyword 'drag'"]),
        ("momentum maybe", ["'momentum'", "'yes' or 'no'"]),
        ("particles held", ["'particles'", "'moving' or 'fixed'"]),
        ("momentum no", ["'momentum'", "'heat'", "nothing to exchange"]),
        ("noise 1e-4 15485863 momentum no heat yes", ["'noise' needs 'momentum yes'"]),
        ("particles fixed noise 1e-4 15485863", ["'particles fixed'", "'noise'"]),
        ("heat yes", ["'heat yes' needs a heat fix"]),
        ("gravity 9.81 vector 0 -1", ["'gravity' needs 5 value(s)"]),
        ("gravity 9.81 vector 0 0 0", ["'gravity'", "non-zero length"]),
        ("gravity 9.81 direction 0 -1 0", ["'gravity'", "vector <x>"]),
        ("gravity 9.81 vector 0 -1 0", ["'gravity'", "fix gravity", "use one of them"]),
        ("particles fixed gravity 9.81 vector 0 -1 0", ["'gravity'", "moving particles"]),
    ]]
    explicit = dict(EXCHANGE_VARS, integrator="explicit")
    cases += [
        ("integrator euler", replaced("in.exchangeMomentum", "${integrator}", "euler"), EXCHANGE_VARS,
         ["bfb/exchange", "'integrator'", "'exact' or 'explicit'"]),
        ("noise with integrator explicit", replaced("in.exchangeNoise", NOISE_LINE, NOISE_LINE + " integrator explicit"),
         NOISE_VARS, ["bfb/exchange", "'noise' needs 'integrator exact'"]),
        ("explicit without nve", replaced("in.exchangeMomentum", "fix             integrate all nve/sphere\n", ""),
         explicit, ["bfb/exchange", "'integrator explicit'", "nve/sphere"]),
        ("defined before nve", replaced("in.exchangeMomentum", "fix             integrate all nve/sphere\n", "")
         .replace(EXCHANGE_LINE, EXCHANGE_LINE + "\nfix integrate all nve/sphere"), EXCHANGE_VARS,
         ["bfb/exchange", "define it after the integrator"]),
        ("a second fix bfb/exchange", replaced("in.exchangeMomentum", EXCHANGE_LINE,
                                                EXCHANGE_LINE + "\nfix exch2 all bfb/exchange heat no"),
         EXCHANGE_VARS, ["bfb/exchange", "exch2", "'exch'", "at most one"]),
    ]
    cases += [noise(s, w) for s, w in [("12345", ["12345"]), ("9973", ["9973"]), ("2147483647", ["2147483647"]),
                                      ("-7", ["-7"]), ("1.5e7", ["1.5e7"]), ("abc", ["abc"]), ("15485863x", [])]]
    cases += [per_atom(s, w) for s, w in [
        ("bfbDragCoefficient 1e400", ["bfbDragCoefficient", "inf"]),
        ("bfbDragCoefficient nan", ["bfbDragCoefficient", "nan"]),
        ("bfbDragCoefficient -1", ["bfbDragCoefficient", "-1"]),
        ("bfbDragCoefficient 1e200", ["bfbDragCoefficient", "K dt/m"]),
        ("bfbGasVelocity 1e300 0 0", ["bfbGasVelocity", "u_x"]),
        ("bfbGasVelocity 0 nan 0", ["bfbGasVelocity", "u_y"]),
        ("bfbPressureForce nan 0 0", ["bfbPressureForce", "nan"]),
        ("bfbPressureForce 0 0 1e10", ["bfbPressureForce", "F_p_z"]),
    ]]
    cases.append(per_atom("bfbDragCoefficient nan", ["bfbDragCoefficient"], variables=explicit))
    return cases


def integrator_cases():
    """fix nve/sphere/bfb: its arguments, and its gravity with another source of weight."""
    nve = "fix             integrate all nve/sphere\n"

    def fix(args, words, drop=""):
        script = replaced("in.exchangeMomentum", nve, "fix             integrate all nve/sphere/bfb %s\n" % args)
        return (args, script.replace(drop, "") if drop else script, EXCHANGE_VARS, ["nve/sphere/bfb"] + words)
    gravity = "fix             gravity all gravity ${g} vector 0.0 -1.0 0.0\n"
    return [fix(a, w, d) for a, w, d in [
        ("update dipole", ["unknown keyword 'update'", "gravity"], ""),
        ("gravity -9.81 vector 0 -1 0", ["'gravity'", "non-negative"], ""),
        ("gravity 9.81 vector 0 -1 nan", ["'vector'", "nan"], ""),
        ("gravity 9.81", ["'gravity' needs 5 value(s)"], ""),
        ("gravity 9.81 vector 0 -1 0", ["fix gravity", "adds the weight too"], ""),
        ("gravity 9.81 vector 0 -1 0", ["fix exch (bfb/exchange)", "integrates the particles itself"], gravity),
    ]]


def contact_cases():
    def fix(args, words):
        return (args, replaced("in.binaryCollision", CONTACT_LINE, "fix             lsd all contact/lsd " + args),
                CONTACT_VARS, ["contact/lsd"] + words)
    cases = [fix(a, w) for a, w in [
        ("en 0.9 mu 0.3", ["'kn'", "required"]),
        ("kn 1000 mu 0.3", ["'en'", "required"]),
        ("kn 1000 en 0.9", ["'mu'", "required"]),
        ("kn abc en 0.9 mu 0.3", ["'kn'", "abc"]),
        ("kn -5 en 0.9 mu 0.3", ["'kn'", "positive"]),
        ("kn nan en 0.9 mu 0.3", ["'kn'"]),
        ("kn 1000 en 1.5 mu 0.3", ["'en'", "(0, 1]"]),
        ("kn 1000 en 0 mu 0.3", ["'en'"]),
        ("kn 1000 en 0.9 et 2 mu 0.3", ["'et'"]),
        ("kn 1000 en 0.9 mu -0.1", ["'mu'"]),
        ("kn 1000 en 0.9 mu inf", ["'mu'"]),
        ("kn 1000 en 0.9 mu 0.3 dt_fraction 0", ["'dt_fraction'"]),
        ("kn 1000 en 0.9 mu 0.3 kt 300 kt_ratio 0.3", ["'kt'", "'kt_ratio'"]),
        ("kn 1000 en 0.9 mu 0.3 type 2 radius 6.25e-5 density 1680", ["'type'", "1..1"]),
        ("kn 1000 en 0.9 mu 0.3 type 1 radius 6.25e-5", ["'type' needs 5 value(s)"]),
        ("kn 1000 en 0.9 mu 0.3 type 1 diameter 1.25e-4 density 1680", ["type <t> radius <m> density <kg/m3>"]),
        ("kn 1000 en 0.9 mu 0.3 type 1 radius -1 density 1680", ["'radius'"]),
        ("kn 1000 en 0.9 mu 0.3 wall_type 1 type 1 radius 6.25e-5 density 1680", ["wall_type 1", "type 1"]),
        ("kn 1000 en 0.9 mu 0.3 wall_type x", ["'wall_type'", "'x'"]),
        ("kn 1000 en 0.9 mu 0.3 restitution 0.9", ["unknown keyword 'restitution'", "kt_ratio"]),
        ("kn 1000 en 0.9 mu 0.3 kn", ["'kn' needs 1 value(s)"]),
    ]]
    cases.append(("a second fix contact/lsd", replaced("in.binaryCollision", CONTACT_LINE,
                                                       CONTACT_LINE + "\nfix lsd2 all contact/lsd kn 500 en 0.8 mu 0.2"),
                  CONTACT_VARS, ["contact/lsd", "lsd2", "'lsd'", "at most one"]))
    cases.append(("time step above t_col/dt_fraction", text("in.binaryCollision"), dict(CONTACT_VARS, dt=1e-6),
                  ["contact/lsd", "exceeds t_col/dt_fraction", "dt_fraction"]))
    return cases


PAIR_LINE = ('if "${lsd} == 1" then "pair_style gran/lsd" else "pair_style gran model hooke/stiffness tangential '
             'history absolute_damping on"')


def pair_cases():
    """pair_style gran/lsd: its own arguments, a script without fix contact/lsd, LIGGGHTS's
    time-step check that knows only 'gran', and fix contact/lsd's bad parameters under it
    (the same named errors as with hooke/stiffness)."""
    def pair(line, words, old=PAIR_LINE):
        return (line, replaced("in.binaryCollision", old, line), CONTACT_VARS, words)
    cases = [pair("pair_style gran/lsd foo", ["gran/lsd", "unknown keyword 'foo'", "simd"]),
             pair("pair_style gran/lsd simd maybe", ["gran/lsd", "'simd'", "yes or no"]),
             pair("pair_style gran/lsd simd", ["gran/lsd", "'simd'", "yes or no"]),
             pair("pair_style gran/lsd history_reset always", ["gran/lsd", "'history_reset'", "contact or neighbor"]),
             ("gran/lsd without fix contact/lsd",
              replaced("in.binaryCollision", CONTACT_LINE, "").replace(PAIR_LINE, "pair_style gran/lsd"),
              CONTACT_VARS, ["gran/lsd", "needs fix contact/lsd"]),
             ("a particle of a wall_type under gran/lsd",
              replaced("in.binaryCollision", "create_box      1 domain", "create_box      2 domain")
              .replace("create_atoms    1 single  ${x0}", "create_atoms    2 single  ${x0}")
              .replace(CONTACT_LINE, CONTACT_LINE + " type 1 radius 6.25e-5 density 1680 wall_type 2"),
              dict(CONTACT_VARS, lsd=1), ["gran/lsd", "atom 2", "wall_type"]),
             pair("pair_style gran/lsd\nfix ts all check/timestep/gran 1 0.1 0.1",
                  ["check/timestep/gran", "gran/lsd", "contact/lsd"])]
    cases += [(label + " (gran/lsd)", script, dict(variables, lsd=1), words)
              for label, script, variables, words in contact_cases()]
    return cases


def heat_cases():
    def fix(line, words):
        return (line, text("in.heatPair"), dict(HEAT_VARS, heatFix=line), ["heat/gran/bfb"] + words)
    cases = [fix(HEAT_BASE + a, w) for a, w in [
        ("conduction maybe", ["'conduction'", "'yes' or 'no'"]),
        ("initial_temperature -1", ["'initial_temperature'"]),
        ("initial_temperature nan", ["'initial_temperature'"]),
        ("conduction yes every 0", ["'every'"]),
        ("conduction yes every 1.5", ["'every'"]),
        ("conduction yes every 99999999999", ["'every'"]),
        ("conduction yes every", ["'every' needs 1 value(s)"]),
        ("conduction yes lens 0.1", ["'lens'", "pgp yes"]),
        ("pgp yes", ["'gas_conductivity'"]),
        ("pgp yes gas_conductivity inf", ["'gas_conductivity'"]),
        ("pgp yes gas_conductivity atom", ["'gas_conductivity' needs 2 value(s)"]),
        ("pgp yes gas_conductivity 0.1 lens 20", ["'lens'", "(0, 10]"]),
        ("pgp yes gas_conductivity 0.1 min_gap 2", ["'min_gap'"]),
        ("radiation yes emissivity 2 tenv 600", ["'emissivity'", "[0, 1]"]),
        ("radiation yes tenv -5", ["'tenv'"]),
        ("radiation yes tenv atom noSuchProperty", ["tenv", "noSuchProperty"]),
        ("radiation yes", ["'tenv'"]),
        ("emissivity 0.5", ["'emissivity'", "radiation yes"]),
        ("conduction yes integration implicit", ["'integration'", "'exact' or 'euler'"]),
        ("contact_radius paper", ["'contact_radius'", "conduction yes"]),
        ("conduction yes simd avx2", ["'simd'", "'yes' or 'no'"]),
        ("conduction yes restitution 0.9", ["unknown keyword 'restitution'"]),
    ]]
    cases.append(fix("fix heat all heat/gran/bfb conduction yes", ["'initial_temperature'", "required"]))
    second = "${heatFix}\nfix heat2 all heat/gran/bfb initial_temperature 300 radiation yes tenv 600\n"
    cases.append(("a second fix heat/gran/bfb", replaced("in.heatPair", "${heatFix}\n", second),
                  dict(HEAT_VARS, heatFix=HEAT_BASE + "conduction yes"), ["heat/gran/bfb", "heat2", "'heat'", "at most one"]))
    return cases


def mpi_cases():
    """Some of the above under mpirun -np 2, and an atom of rank 1 out of range."""
    noise_seed = ("noise seed 12345", replaced("in.exchangeNoise", "8675309", "12345"), NOISE_VARS,
                  ["bfb/exchange", "'noise'", "prime number in 10007..2147483645"])
    # in.exchangeNoise's 1000 atoms fill a cube: atom 1000 is in the far corner, on rank 1
    far = ("set atom 1000 property/atom bfbGasVelocity 1e300 0 0",
           replaced("in.exchangeNoise", "timestep        ${dt}\n",
                    "timestep        ${dt}\nrun 0\nset atom 1000 property/atom bfbGasVelocity 1e300 0 0\n"),
           NOISE_VARS, ["bfb/exchange", "atom 1000", "bfbGasVelocity"])
    picked = [noise_seed, far]
    picked += [c for c in contact_cases() if c[0] in ("kn 1000 en 0.9 mu 0.3 restitution 0.9",
                                                       "a second fix contact/lsd")]
    picked += [c for c in exchange_cases() if c[0] in ("a second fix bfb/exchange", "gas_velocity 0 0 1e9")]
    picked += [c for c in heat_cases() if c[0].endswith("tenv atom noSuchProperty")]
    return picked


def run_case(a, label, script, variables, ranks):
    """'named', 'unnamed' (an ERROR, not naming it), 'no message', 'silent' or 'hang';
    and the first ERROR line."""
    wd = tempfile.mkdtemp(dir=a.workdir, prefix="bad_")
    path = os.path.join(wd, "in.bad")
    with open(path, "w") as f:
        f.write(script)
    cmd = [a.launcher, "-in", path, "-log", "log.liggghts"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    out = os.path.join(wd, "output.txt")
    with open(out, "w") as f:
        try:
            rc = subprocess.run(cmd, cwd=wd, stdout=f, stderr=subprocess.STDOUT, env=env, timeout=TIMEOUT).returncode
        except subprocess.TimeoutExpired:
            return "hang", ""
    with open(out, errors="replace") as f:
        errors = [l.strip() for l in f if "ERROR" in l]
    if rc == 0:
        return "silent", ""
    if not errors:
        return "no message", ""
    return "error", errors


def tally(a):
    cases = [c + (1,) if len(c) == 4 else c for c in exchange_cases() + integrator_cases() + contact_cases() + pair_cases() +
                                                       heat_cases()]
    cases += [c[:4] + (2,) for c in mpi_cases()]
    counts = collections.Counter()
    for label, script, variables, words, ranks in cases:
        kind, errors = run_case(a, label, script, variables, ranks)
        if kind == "error":
            line = next((l for l in errors if all(w in l for w in words)), None)
            kind = "named" if line else "unnamed"
            shown = (line or errors[0])[:220]
        else:
            shown = "(%s)" % kind
        counts[kind] += 1
        check(kind == "named", "%s, %d rank(s): %s" % (label, ranks, shown))
    print("TALLY bad inputs tried %d: named errors %d, errors not naming the keyword %d, aborts without message "
          "%d, silent results %d, hangs %d (serial %d, mpirun -np 2 %d)"
          % (len(cases), counts["named"], counts["unnamed"], counts["no message"], counts["silent"], counts["hang"],
             sum(1 for c in cases if c[4] == 1), sum(1 for c in cases if c[4] == 2)))


def main():
    run_check_from_command_line({"tally": tally}, "bfb_badinputs_")


if __name__ == "__main__":
    main()
