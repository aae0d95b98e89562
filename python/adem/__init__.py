"""adem from Python: the contact laws, collisions and depositions of libadem.

A ctypes binding of the C library libadem (no compiler needed to install
it).  Everything computed here is computed by the library itself.

The contact laws, over numpy arrays (adem.laws):
    pair(), pair_wall(), pair_effective()   the pair scales F_C, a0, delta_C
    jkr_force(), jkr_contact_radius(), jkr_energy(), jkr_path(), jkr_loop()
                                            the JKR law with either break rule
    jkr_parametric(), jkr_invert(), jkr_energy_hat(), jkr_x_of_force()
                                            the dimensionless curve (SI S4)
    jkr_normal(), jkr_damping(), jkr_stiffness(), alpha_from_restitution()
                                            Marshall's normal damping
    sliding_limit(), rolling_stiffness(), contact_limits()
                                            sliding, rolling, twisting limits
    JKRTable                                the S5 look-up table

Collisions (adem.collisions): collide() runs adem-collide's two-sphere
experiment and returns arrays; sticking_speed() and restitution_theory()
give v_c and e(v).

Depositions (adem.deposit): Deposition runs doc/model.md §8 with a progress
callback and reads positions, radii, contacts, phi, Z and P(Z) into numpy;
packing() and phi_profile() measure any packing.

Parameters: Material, Model, WorldDef, DepositDef start from the library's
defaults.  A failed library call raises AdemError with the library's
message.

The library is found through ADEM_LIB (the library, its directory or a
Meson build directory), else where it is installed; see adem._lib.
"""

from ._lib import AdemError, LibraryNotFoundError, library_path, lib as _c
from ._lib import OK, EINVAL, EDOM, ENOMEM, EIO, EFORMAT, EUNSTABLE
from ._params import Material, Model, WorldDef, DepositDef
from .laws import *          # noqa: F401,F403
from .collisions import *    # noqa: F401,F403
from .deposit import *       # noqa: F401,F403
from . import laws, collisions, deposit as _deposit_module

__version__ = "0.1.0"


def library_version():
    """The version of the libadem loaded, e.g. "0.1.0" (adem_version())."""
    return _c.adem_version().decode()


def library_commit():
    """The git commit of the source the loaded libadem was built from, e.g.
    "231baee" ("+" appended for uncommitted changes, "unknown" outside a
    checkout; adem_version_commit())."""
    return _c.adem_version_commit().decode()


def strerror(status):
    """The library's short description of a status code (adem_strerror)."""
    return _c.adem_strerror(int(status)).decode()


__all__ = (["AdemError", "LibraryNotFoundError", "library_path",
            "library_version", "library_commit", "strerror", "Material",
            "Model", "WorldDef", "DepositDef", "OK", "EINVAL", "EDOM", "ENOMEM", "EIO", "EFORMAT",
            "EUNSTABLE"]
           + laws.__all__ + collisions.__all__ + _deposit_module.__all__)
