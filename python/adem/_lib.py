"""Loading libadem and declaring its C interface to ctypes.

This module is the only place that knows the C side: where the shared
library is, the layout of every public struct the package uses (mirrored
from include/adem/*.h), and the prototype of every function it calls.  The
rest of the package works with these declarations only.

Where the library is found, in this order:

1. ``ADEM_LIB``, if set: the path of ``libadem.so`` itself, or a directory
   holding it -- an install's ``lib`` directory, or a Meson build directory
   (``BUILD`` or ``BUILD/lib``).  Nothing else is tried when it is set, so a
   wrong value is an error, not a silent fall-back to another copy.
2. The dynamic linker's cache (``ctypes.util.find_library``), which knows a
   libadem installed by ``meson install`` once ``ldconfig`` has run.
3. ``pkg-config --variable=libdir adem``, then the usual install
   directories (``/usr/local/lib/<multiarch>``, ``/usr/local/lib``,
   ``/usr/lib/<multiarch>``, ``/usr/lib``).

The struct layouts are checked against the C headers by
``tests/test_layout.py``, which compares every offset and size given here
with those of a small C program compiled against the same headers
(``tests/layout_probe.c``, built by Meson).  A field added to a public
struct in C therefore fails that test until it is added here too.
"""

import ctypes
import ctypes.util
import os
import shutil
import subprocess
import sysconfig
from ctypes import (POINTER, Structure, c_char, c_char_p, c_double, c_int,
                    c_size_t, c_ulong, c_void_p)

__all__ = ["lib", "library_path", "AdemError", "LibraryNotFoundError"]

# ---------------------------------------------------------------------
# Finding the library
# ---------------------------------------------------------------------

_NAMES = ("libadem.so", "libadem.so.0", "libadem.dylib")


class LibraryNotFoundError(ImportError):
    """libadem could not be found or loaded (see ``adem._lib`` for where
    it is looked for)."""


def _in_directory(directory):
    """The library file in a directory, a build directory or its lib/."""
    for base in (directory, os.path.join(directory, "lib")):
        for name in _NAMES:
            path = os.path.join(base, name)
            if os.path.isfile(path):
                return path
    return None


def _pkg_config_libdir():
    if shutil.which("pkg-config") is None:
        return None
    try:
        out = subprocess.run(["pkg-config", "--variable=libdir", "adem"],
                             capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    libdir = out.stdout.strip()
    return libdir if out.returncode == 0 and libdir else None


def _find():
    env = os.environ.get("ADEM_LIB")
    if env:
        path = _in_directory(env) if os.path.isdir(env) else env
        if path is None or not os.path.isfile(path):
            raise LibraryNotFoundError(
                "ADEM_LIB = %r names neither libadem.so nor a directory "
                "holding it (an install's lib directory or a Meson build "
                "directory)" % env)
        return [os.path.abspath(path)]
    found = []
    name = ctypes.util.find_library("adem")
    if name:
        found.append(name)
    multiarch = sysconfig.get_config_var("MULTIARCH") or ""
    dirs = [_pkg_config_libdir(),
            os.path.join("/usr/local/lib", multiarch), "/usr/local/lib",
            os.path.join("/usr/lib", multiarch), "/usr/lib"]
    for d in dirs:
        if d and os.path.isdir(d):
            path = _in_directory(d)
            if path:
                found.append(path)
    if not found:
        raise LibraryNotFoundError(
            "cannot find libadem: install it (meson install -C BUILD, then "
            "ldconfig) or set ADEM_LIB to the library or to a Meson build "
            "directory, e.g. ADEM_LIB=/path/to/adem/build")
    return found


def _load():
    errors = []
    for path in _find():
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            errors.append("%s: %s" % (path, e))
    raise LibraryNotFoundError("cannot load libadem: " + "; ".join(errors))


lib, _loaded_name = _load()


def library_path():
    """The file the package loaded libadem from (a path, or the soname the
    dynamic linker resolved)."""
    return _loaded_name


# ---------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------

# adem_status (error.h)
OK, EINVAL, EDOM, ENOMEM, EIO, EFORMAT, EUNSTABLE = range(7)
ERROR_MESSAGE_SIZE = 256

STATUS_NAMES = {OK: "ADEM_OK", EINVAL: "ADEM_EINVAL", EDOM: "ADEM_EDOM",
                ENOMEM: "ADEM_ENOMEM", EIO: "ADEM_EIO",
                EFORMAT: "ADEM_EFORMAT", EUNSTABLE: "ADEM_EUNSTABLE"}


class adem_error(Structure):
    # field, rule, allowed: ADEM_ERROR_FIELD_SIZE, adem_rule,
    # ADEM_ERROR_ALLOWED_SIZE (error.h)
    _fields_ = [("status", c_int),
                ("message", c_char * ERROR_MESSAGE_SIZE),
                ("field", c_char * 64),
                ("rule", c_int),
                ("allowed", c_char * 192)]


class AdemError(Exception):
    """A libadem call failed.

    ``str(error)`` is the library's own message (for a parameter: its name,
    its value and the allowed range), or for the few functions that give a
    status only, a sentence naming the function and the argument.

    Attributes:
        status: the ``adem_status`` code (``adem.EINVAL``, ...).
        status_name: its C name, e.g. ``"ADEM_EINVAL"``.
        reason: ``adem_strerror(status)``, e.g. ``"invalid parameter"``.
        message: the message, as ``str(error)``.
    """

    def __init__(self, status, message):
        self.status = int(status)
        self.status_name = STATUS_NAMES.get(self.status, "unknown status")
        self.reason = lib.adem_strerror(self.status).decode()
        self.message = message or self.reason
        super().__init__(self.message)


def check(status, err=None, what=None):
    """Raise AdemError for a nonzero status, with err's message, or, if the
    function writes none, with ``what`` and adem_strerror()."""
    if status == OK:
        return
    message = None
    if err is not None and err.message:
        message = err.message.decode(errors="replace")
    elif what is not None:
        message = "%s: %s" % (what, lib.adem_strerror(status).decode())
    raise AdemError(status, message)


# ---------------------------------------------------------------------
# Structs (field for field as in include/adem/*.h)
# ---------------------------------------------------------------------

D3 = c_double * 3
SIZE_MAX = ctypes.c_size_t(-1).value          # ADEM_WORLD_WALL, ADEM_PACKING_WALL

# params.h
BREAK_DISPLACEMENT, BREAK_LOAD = 0, 1
ROLLING_R_EFFECTIVE, ROLLING_R_SPHERE = 0, 1


class adem_material(Structure):
    _fields_ = [("E", c_double), ("nu", c_double), ("rho", c_double)]


class adem_model(Structure):
    _fields_ = [("w", c_double), ("mu_f", c_double), ("theta_crit", c_double),
                ("alpha_n", c_double), ("break_rule", c_int),
                ("rolling_radius", c_int)]


# jkr.h
class adem_pair(Structure):
    _fields_ = [("R", c_double), ("m_eff", c_double), ("E_eff", c_double),
                ("G_eff", c_double), ("w", c_double), ("F_c", c_double),
                ("a0", c_double), ("delta_c", c_double)]


class adem_jkr_table_info(Structure):
    _fields_ = [("n", c_size_t), ("d_min", c_double), ("d_max", c_double),
                ("max_error_F", c_double), ("max_error_x", c_double)]


class adem_normal(Structure):
    _fields_ = [("in_contact", c_int), ("a", c_double), ("F_ne", c_double),
                ("eta_n", c_double), ("F_nd", c_double), ("F_n", c_double)]


# contact.h, friction.h, rolling.h
class adem_contact_geom(Structure):
    _fields_ = [("n", D3), ("delta", c_double), ("r_i", c_double),
                ("r_j", c_double), ("v_rel", D3), ("omega_rel", D3)]


class adem_contact_history(Structure):
    _fields_ = [("in_contact", c_int), ("delta_t", D3), ("xi", D3),
                ("phi_t", c_double)]


class adem_slide(Structure):
    _fields_ = [("F", D3), ("T_i", D3), ("T_j", D3), ("F_crit", c_double),
                ("k_t", c_double), ("slipped", c_int), ("E_spring", c_double),
                ("E_slip", c_double)]


class adem_twist(Structure):
    _fields_ = [("M", c_double), ("T_i", D3), ("T_j", D3),
                ("M_crit", c_double), ("k_Q", c_double), ("slipped", c_int),
                ("E_spring", c_double), ("E_slip", c_double)]


class adem_roll(Structure):
    _fields_ = [("T_i", D3), ("T_j", D3), ("k_r", c_double),
                ("xi_crit", c_double), ("slipped", c_int),
                ("E_spring", c_double), ("E_slip", c_double)]


class adem_contact_force(Structure):
    _fields_ = [("F_i", D3), ("T_i", D3), ("T_j", D3), ("normal", adem_normal),
                ("slide", adem_slide), ("roll", adem_roll),
                ("twist", adem_twist)]


# world.h
class adem_world_def(Structure):
    _fields_ = [("L_x", c_double), ("L_y", c_double), ("wall", c_int),
                ("z_wall", c_double), ("gravity", c_double),
                ("material", adem_material), ("wall_material", adem_material),
                ("wall_w", c_double), ("model", adem_model),
                ("r_min", c_double), ("r_max", c_double), ("U0", c_double),
                ("dt", c_double), ("skin", c_double), ("unchecked_dt", c_int),
                ("threads", c_int), ("sleep", c_int),
                ("sleep_speed", c_double), ("sleep_force", c_double),
                ("sleep_window", c_double)]


P3 = POINTER(c_double) * 3


class adem_world_view(Structure):
    _fields_ = [("n", c_size_t), ("x", P3), ("v", P3), ("omega", P3),
                ("force", P3), ("torque", P3), ("r", POINTER(c_double)),
                ("m", POINTER(c_double))]


class adem_world_contact(Structure):
    _fields_ = [("i", c_size_t), ("j", c_size_t), ("delta", c_double),
                ("F_n", c_double), ("history", adem_contact_history)]


class adem_world_stats(Structure):
    _fields_ = [(name, c_size_t) for name in
                ("contacts", "wall_contacts", "made", "broken", "slips",
                 "rebuilds", "pairs")]


ENERGY_FIELDS = ("kinetic_trans", "kinetic_rot", "potential", "elastic_normal",
                 "elastic_tangential", "dissipated_damping",
                 "dissipated_sliding", "dissipated_rolling",
                 "dissipated_twisting", "dissipated_make_break", "frozen",
                 "removed", "total")


class adem_world_energy(Structure):
    _fields_ = [(name, c_double) for name in ENERGY_FIELDS]


# deposit.h
REBOUND_REMOVE, REBOUND_RERELEASE, REBOUND_LID = 0, 1, 2
RESTRUCTURE_DYNAMICS, RESTRUCTURE_NONE = 0, 1
(DEPOSIT_RUNNING, DEPOSIT_AT_REST_QUIET, DEPOSIT_AT_REST_ENERGY,
 DEPOSIT_TIME_LIMIT, DEPOSIT_PLACED) = range(5)


class adem_deposit_def(Structure):
    _fields_ = [("N", c_size_t), ("r_p", c_double), ("U0", c_double),
                ("H", c_double), ("release_interval", c_double),
                ("top_gap", c_double), ("rest_window", c_double),
                ("rest_energy_fraction", c_double),
                ("rest_in_flight", c_double), ("time_limit", c_double),
                ("rebound", c_int), ("seed", c_ulong),
                ("restructure", c_int)]


class adem_deposit_progress(Structure):
    _fields_ = [("released", c_size_t), ("left", c_size_t),
                ("rereleased", c_size_t), ("reflected", c_size_t),
                ("z_in_moves", c_size_t), ("redraws", c_size_t),
                ("in_flight", c_size_t), ("z_in", c_double),
                ("bed_top", c_double), ("time", c_double),
                ("last_event_time", c_double), ("steps_flight", c_double),
                ("steps_bed_stepped", c_double), ("steps_bed_asleep", c_double),
                ("end", c_int)]


# packing.h
PACKING_SLAB_BOTTOM_RADII = 4.0
PACKING_SLAB_TOP_QUANTILE = 0.9
PACKING_SLAB_MIN_PARTICLES = 10


class adem_packing_box(Structure):
    _fields_ = [("L_x", c_double), ("L_y", c_double), ("z_wall", c_double)]


class adem_packing_slab(Structure):
    _fields_ = [("z_lo", c_double), ("z_hi", c_double)]


class adem_packing_contacts(Structure):
    _fields_ = [("n_contacts", c_size_t), ("i", POINTER(c_size_t)),
                ("j", POINTER(c_size_t)), ("F_n", POINTER(c_double))]


class adem_packing_coordination_stats(Structure):
    _fields_ = [("Z", c_double), ("n_in_slab", c_size_t),
                ("Z_max", c_size_t), ("n_pairs", c_size_t),
                ("n_wall", c_size_t)]


# Every struct above, by its C name (for the layout test).
STRUCTS = {cls.__name__: cls for cls in (
    adem_error, adem_material, adem_model, adem_pair, adem_jkr_table_info,
    adem_normal, adem_contact_geom, adem_contact_history, adem_slide,
    adem_twist, adem_roll, adem_contact_force, adem_world_def,
    adem_world_view, adem_world_contact, adem_world_stats, adem_world_energy,
    adem_deposit_def, adem_deposit_progress, adem_packing_box,
    adem_packing_slab, adem_packing_contacts,
    adem_packing_coordination_stats)}

# ---------------------------------------------------------------------
# Constants of jkr.h and integrate.h (checked against the header's macros
# by the layout test)
# ---------------------------------------------------------------------

JKR_X_SEPARATION = 0.30285343213868994    # 6^(-2/3), d = -1
JKR_X_MAX_TENSION = 0.62996052494743658   # 2^(-2/3), F_hat = -1
JKR_X_FIRST_TOUCH = 0.76314282836888791   # (2/3)^(2/3), d = 0
JKR_D_MAX_TENSION = -0.48074985676913613  # -3^(-2/3)
JKR_D_ZERO_LOAD = 1.2114137285547598      # 2 6^(1/3) / 3, x = 1
JKR_TABLE_DEFAULT_N = 1024
JKR_TABLE_DEFAULT_D_MAX = 64.0
INTEGRATE_STEPS_PER_CONTACT = 50
INTEGRATE_MIN_STEPS_PER_CONTACT = 10

# ---------------------------------------------------------------------
# Prototypes
# ---------------------------------------------------------------------

E = POINTER(adem_error)
PD = POINTER(c_double)
PS = POINTER(c_size_t)


def _proto(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)


_PROTOTYPES = [
    # error.h, version.h
    ("adem_strerror", c_char_p, c_int),
    ("adem_version", c_char_p),
    ("adem_version_commit", c_char_p),
    # params.h
    ("adem_material_default", adem_material),
    ("adem_model_default", adem_model),
    ("adem_material_validate", c_int, POINTER(adem_material), c_char_p, E),
    ("adem_model_validate", c_int, POINTER(adem_model), c_char_p, E),
    ("adem_model_alpha_from_restitution", c_int, c_double, PD, E),
    # jkr.h
    ("adem_jkr_pair_effective", c_int, c_double, c_double, c_double, c_double,
     c_double, POINTER(adem_pair), E),
    ("adem_jkr_pair", c_int, c_double, POINTER(adem_material), c_double,
     POINTER(adem_material), c_double, POINTER(adem_pair), E),
    ("adem_jkr_pair_wall", c_int, c_double, POINTER(adem_material),
     POINTER(adem_material), c_double, POINTER(adem_pair), E),
    ("adem_jkr_parametric", None, c_double, PD, PD),
    ("adem_jkr_invert", c_int, c_double, PD, PD),
    ("adem_jkr_x_of_force", c_int, c_double, c_int, PD),
    ("adem_jkr_energy_hat", c_int, c_double, PD),
    ("adem_jkr_table_alloc", c_void_p, c_size_t, c_double, E),
    ("adem_jkr_table_free", None, c_void_p),
    ("adem_jkr_table_get_info", adem_jkr_table_info, c_void_p),
    ("adem_jkr_table_knots", None, c_void_p, POINTER(PD), POINTER(PD),
     POINTER(PD)),
    ("adem_jkr_table_eval", c_int, c_void_p, c_double, PD, PD),
    ("adem_jkr_force", c_int, c_void_p, POINTER(adem_pair), c_int, c_double,
     c_int, PD, PD),
    ("adem_jkr_energy", c_double, POINTER(adem_pair), c_double, c_int),
    ("adem_jkr_stiffness", c_double, POINTER(adem_pair), c_double),
    ("adem_jkr_damping", c_double, POINTER(adem_pair), c_double, c_double),
    ("adem_jkr_normal", None, c_void_p, POINTER(adem_pair),
     POINTER(adem_model), c_double, c_double, c_int, POINTER(adem_normal)),
    # friction.h, rolling.h
    ("adem_friction_limit", c_double, POINTER(adem_pair), c_double, c_double),
    ("adem_friction_slide", None, POINTER(adem_pair), c_double,
     POINTER(adem_normal), POINTER(adem_contact_geom), c_double, PD,
     POINTER(adem_slide)),
    ("adem_friction_twist", None, POINTER(adem_pair), c_double,
     POINTER(adem_normal), POINTER(adem_contact_geom), c_double, PD,
     POINTER(adem_twist)),
    ("adem_rolling_stiffness", c_double, POINTER(adem_pair), c_double),
    ("adem_rolling_resist", None, POINTER(adem_pair), c_double,
     POINTER(adem_normal), POINTER(adem_contact_geom), c_double, PD,
     POINTER(adem_roll)),
    ("adem_rolling_resist_radius", None, POINTER(adem_pair), c_double,
     c_double, POINTER(adem_normal), POINTER(adem_contact_geom), c_double,
     PD, POINTER(adem_roll)),
    ("adem_rolling_radius_of", c_double, POINTER(adem_pair), c_int,
     POINTER(adem_contact_geom)),
    # world.h, integrate.h
    ("adem_world_def_default", adem_world_def),
    ("adem_world_def_validate", c_int, POINTER(adem_world_def), E),
    ("adem_world_alloc", c_void_p, POINTER(adem_world_def), E),
    ("adem_world_free", None, c_void_p),
    ("adem_world_get_def", POINTER(adem_world_def), c_void_p),
    ("adem_world_add", c_int, c_void_p, PD, PD, PD, c_double, E),
    ("adem_world_get_view", adem_world_view, c_void_p),
    ("adem_world_time", c_double, c_void_p),
    ("adem_world_steps", c_size_t, c_void_p),
    ("adem_world_dt", c_double, c_void_p),
    ("adem_world_get_contacts", c_size_t, c_void_p,
     POINTER(adem_world_contact), c_size_t),
    ("adem_world_get_coordination", None, c_void_p, PS, PS),
    ("adem_world_get_stats", adem_world_stats, c_void_p),
    ("adem_world_get_energy", adem_world_energy, c_void_p),
    ("adem_integrate_contact_time", c_int, POINTER(adem_world_def), PD, PD, E),
    ("adem_integrate_run", c_int, c_void_p, c_size_t, E),
    # deposit.h
    ("adem_rebound_name", c_char_p, c_int),
    ("adem_restructure_name", c_char_p, c_int),
    ("adem_deposit_def_default", adem_deposit_def),
    ("adem_deposit_def_validate", c_int, POINTER(adem_deposit_def),
     POINTER(adem_world_def), E),
    ("adem_deposit_def_resolve", c_int, POINTER(adem_deposit_def),
     POINTER(adem_world_def), E),
    ("adem_deposit_end_name", c_char_p, c_int),
    ("adem_deposit_end_is_packing", c_int, c_int),
    ("adem_deposit_alloc", c_void_p, POINTER(adem_world_def),
     POINTER(adem_deposit_def), E),
    ("adem_deposit_free", None, c_void_p),
    ("adem_deposit_advance", c_int, c_void_p, c_size_t, E),
    ("adem_deposit_get_progress", adem_deposit_progress, c_void_p),
    ("adem_deposit_get_def", POINTER(adem_deposit_def), c_void_p),
    ("adem_deposit_get_world_def", POINTER(adem_world_def), c_void_p),
    ("adem_deposit_world_const", c_void_p, c_void_p),
    ("adem_deposit_adhesion_number", c_double, POINTER(adem_world_def),
     POINTER(adem_deposit_def)),
    # packing.h
    ("adem_packing_slab_volume_fraction", c_int, c_size_t, PD, PD,
     POINTER(adem_packing_box), POINTER(adem_packing_slab), PD, E),
    ("adem_packing_default_slab", c_int, c_size_t, PD, PD,
     POINTER(adem_packing_box), c_double, PD, POINTER(adem_packing_slab), E),
    ("adem_packing_profile", c_int, c_size_t, PD, PD,
     POINTER(adem_packing_box), c_double, PD, c_size_t, PS, PD, E),
    ("adem_packing_coordination", c_int, c_size_t, PD,
     POINTER(adem_packing_slab), POINTER(adem_packing_contacts), PS, PS,
     c_size_t, POINTER(adem_packing_coordination_stats), E),
]

for _p in _PROTOTYPES:
    _proto(*_p)
del _p
