"""ctypes binding of libbfbphysics (physics/): the project's one definition of the formulas
that Python scripts need as well as the C components, so that a script never re-derives
them.  SI units throughout.

The library is $BFB_PHYSICS_LIBRARY if set, else libbfbphysics.so in $BFB_BUILD_DIR/lib,
else in build/lib of this checkout (./Allwmake builds it)."""
import ctypes
import math
import os

_HERE = os.path.dirname(os.path.abspath(__file__))
_lib = None


class _TimeAverage(ctypes.Structure):
    """bfb_ta_result"""
    _fields_ = [("mean", ctypes.c_double), ("std", ctypes.c_double), ("ci95", ctypes.c_double),
                ("n_eff", ctypes.c_double), ("tau_int", ctypes.c_double), ("dof", ctypes.c_double),
                ("window", ctypes.c_long), ("n", ctypes.c_long)]


def library_path():
    explicit = os.environ.get("BFB_PHYSICS_LIBRARY")
    if explicit:
        return explicit
    build = os.environ.get("BFB_BUILD_DIR") or os.path.join(_HERE, "..", "..", "build")
    return os.path.join(build, "lib", "libbfbphysics.so")


def _library():
    global _lib
    if _lib is None:
        path = library_path()
        if not os.path.isfile(path):
            raise SystemExit("bfbphysics: %s not found: build it with ./Allwmake "
                             "(or set BFB_BUILD_DIR or BFB_PHYSICS_LIBRARY)" % path)
        lib = ctypes.CDLL(path)
        d, i, pd = ctypes.c_double, ctypes.c_int, ctypes.POINTER(ctypes.c_double)
        for name, res, args in [
                ("bfb_sphere_mass", d, [d, d]),
                ("bfb_lsd_effective_mass", d, [d, d]),
                ("bfb_lsd_damping", i, [d, d, d, pd]),
                ("bfb_lsd_collision_time", d, [d, d, d]),
                ("bfb_lsd_step_limit", d, [d, d]),
                ("bfb_lsd_substeps", i, [d, d, d]),
                ("bfb_lsd_strerror", ctypes.c_char_p, [i]),
                ("bfb_particle_reynolds", d, [d, d, d, d, d]),
                ("bfb_archimedes", d, [d, d, d, d, d]),
                ("bfb_umf_wenyu", d, [d, d, d, d, d]),
                ("bfb_time_average", i, [pd, ctypes.c_long, ctypes.POINTER(_TimeAverage)]),
                ("bfb_t_quantile", d, [d, d]),
                ("bfb_ta_strerror", ctypes.c_char_p, [i]),
                ("bfb_ta_min_effective_samples", i, [])]:
            f = getattr(lib, name)
            f.restype, f.argtypes = res, args
        _lib = lib
    return _lib


def sphere_mass(radius_m, density_kg_m3):
    """Mass of a sphere, kg."""
    return _library().bfb_sphere_mass(radius_m, density_kg_m3)


def lsd_effective_mass(mass_i_kg, mass_j_kg):
    """m_i m_j/(m_i + m_j), kg; mass_j = math.inf is a wall."""
    return _library().bfb_lsd_effective_mass(mass_i_kg, mass_j_kg)


def lsd_damping(stiffness_N_m, effective_mass_kg, restitution):
    """eta (kg/s) of the LSD contact that gives the restitution; ValueError if invalid."""
    eta = ctypes.c_double()
    status = _library().bfb_lsd_damping(stiffness_N_m, effective_mass_kg, restitution,
                                        ctypes.byref(eta))
    if status:
        raise ValueError("bfb_lsd_damping(k = %g N/m, m_eff = %g kg, e = %g): %s" % (
            stiffness_N_m, effective_mass_kg, restitution,
            _library().bfb_lsd_strerror(status).decode()))
    return eta.value


def lsd_collision_time(stiffness_N_m, effective_mass_kg, restitution):
    """Normal t_col (s) of the LSD contact with that restitution: what fix contact/lsd
    computes for the pair."""
    eta = lsd_damping(stiffness_N_m, effective_mass_kg, restitution)
    return _library().bfb_lsd_collision_time(stiffness_N_m, effective_mass_kg, eta)


def lsd_step_limit(collision_time_s, dt_fraction):
    """t_col/dt_fraction (s), the largest DEM step fix contact/lsd accepts."""
    limit = _library().bfb_lsd_step_limit(collision_time_s, dt_fraction)
    if math.isnan(limit):
        raise ValueError("bfb_lsd_step_limit: t_col = %g s and dt_fraction = %g must be > 0"
                         % (collision_time_s, dt_fraction))
    return limit


def lsd_substeps(dt_outer_s, collision_time_s, dt_fraction):
    """The fewest equal sub-steps of dt_outer at or below the step limit."""
    n = _library().bfb_lsd_substeps(dt_outer_s, collision_time_s, dt_fraction)
    if n < 1:
        raise ValueError("bfb_lsd_substeps: dt_outer = %g s, t_col = %g s, dt_fraction = %g"
                         % (dt_outer_s, collision_time_s, dt_fraction))
    return n


def particle_reynolds(eps_g, rho_g_kg_m3, d_p_m, slip_m_s, mu_g_Pa_s):
    """Re_p = eps_g rho_g d_p |u_g - v_p| / mu_g (NaN outside the domain)."""
    return _library().bfb_particle_reynolds(eps_g, rho_g_kg_m3, d_p_m, slip_m_s, mu_g_Pa_s)


def archimedes(d_p_m, rho_g_kg_m3, rho_p_kg_m3, mu_g_Pa_s, g_m_s2):
    """Ar = d^3 rho_g (rho_p - rho_g) g / mu^2 (NaN outside the domain)."""
    return _library().bfb_archimedes(d_p_m, rho_g_kg_m3, rho_p_kg_m3, mu_g_Pa_s, g_m_s2)


def umf_wenyu(d_p_m, rho_g_kg_m3, rho_p_kg_m3, mu_g_Pa_s, g_m_s2):
    """Wen & Yu (1966) minimum fluidisation velocity, m/s (NaN outside the domain)."""
    return _library().bfb_umf_wenyu(d_p_m, rho_g_kg_m3, rho_p_kg_m3, mu_g_Pa_s, g_m_s2)


def time_average(samples):
    """The statistics of equally spaced samples (a sequence of floats, or a numpy array, all
    finite, >= 2) by libbfbphysics' estimator (bfbTimeAverage.h): dict(mean, std, ci95,
    n_eff, tau_int, dof, window, n); ValueError naming the problem otherwise."""
    if hasattr(samples, "ctypes") and hasattr(samples, "dtype"):
        if samples.dtype.str != "<f8" or not samples.flags["C_CONTIGUOUS"] or samples.ndim != 1:
            raise ValueError("time_average: a numpy array must be 1-D, contiguous float64 (got %s, %s)"
                             % (samples.dtype, samples.shape))
        pointer, n = samples.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), samples.shape[0]
    else:
        n = len(samples)
        pointer = (ctypes.c_double * n)(*samples)
    r = _TimeAverage()
    status = _library().bfb_time_average(pointer, n, ctypes.byref(r))
    if status:
        raise ValueError("bfb_time_average (%d samples): %s" % (n, _library().bfb_ta_strerror(status).decode()))
    return {name: getattr(r, name) for name, _ in _TimeAverage._fields_}


def time_average_min_effective_samples():
    """No 95% interval below this many effective samples (bfbTimeAverage.h)."""
    return _library().bfb_ta_min_effective_samples()


def t_quantile(dof, confidence):
    """t with P(|T| <= t) = confidence for Student's T on dof >= 1 (real); ValueError outside."""
    t = _library().bfb_t_quantile(dof, confidence)
    if math.isnan(t):
        raise ValueError("t_quantile: dof must be finite and >= 1 and confidence in (0, 1), got %r, %r"
                         % (dof, confidence))
    return t
