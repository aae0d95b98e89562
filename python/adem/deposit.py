"""Depositions and packing measures from Python.

A Deposition runs the protocol of doc/model.md §8 (adem/deposit.h): spheres
released one after another above a substrate until the bed is at rest.
It advances in slices of time steps, so that Python can report progress,
stop, or look at the world in between:

    dep = adem.Deposition(adem.WorldDef(threads=1), adem.DepositDef(N=40))
    dep.run(progress_line=True)            # or callback=lambda p: ...
    res = dep.result()                     # numpy arrays, phi, Z, P(Z)

packing() and phi_profile() measure any packing given as arrays (from a
Deposition, or read from an adem-deposit HDF5 file with h5py) with the
library's packing module (adem/packing.h): the slab volume fraction phi,
the coordination number Z and its distribution P(Z) over the default slab
of doc/model.md §9, and phi(z).
"""

import ctypes
import sys
import time as _time

import numpy as np

from . import _lib
from ._lib import lib, check, AdemError
from ._params import WorldDef, DepositDef

__all__ = ["Deposition", "DepositionResult", "Progress", "Packing",
           "packing", "phi_profile", "WALL", "Z_BINS"]

#: The j of a contact with the substrate wall in the contact arrays
#: (ADEM_WORLD_WALL in C).
WALL = -1

#: P(Z) is reported for Z = 0 ... Z_BINS - 2, and Z >= Z_BINS - 1 in the
#: last entry, as adem-deposit does.
Z_BINS = 13


class Progress:
    """The progress of a deposition (adem_deposit_progress, deposit.h).

    Attributes: released, left, rereleased, reflected, z_in_moves,
    redraws, in_flight (counts); z_in, bed_top (m); time,
    last_event_time (s); steps_flight, steps_bed_stepped, steps_bed_asleep
    (particle-steps by phase: in flight, of the bed stepped, of the bed
    asleep); end (its name: "running", "at rest (quiet)",
    ...); running (bool); is_packing (the run came to rest); steps (time
    steps so far); N (spheres to release); n (spheres in the world);
    contacts (contacts in contact, the wall's included).
    """

    def __init__(self, dep):
        p = lib.adem_deposit_get_progress(dep._ptr)
        for f, _ in p._fields_:
            setattr(self, f, getattr(p, f))
        self.end_code = p.end
        self.end = lib.adem_deposit_end_name(p.end).decode()
        self.running = p.end == _lib.DEPOSIT_RUNNING
        self.is_packing = bool(lib.adem_deposit_end_is_packing(p.end))
        w = dep._world
        self.steps = lib.adem_world_steps(w)
        self.N = lib.adem_deposit_get_def(dep._ptr)[0].N
        self.n = lib.adem_world_get_view(w).n
        stats = lib.adem_world_get_stats(w)
        self.contacts = stats.contacts + stats.wall_contacts

    def line(self, elapsed=None):
        """A one-line summary, as adem-deposit's progress line."""
        text = "released %d/%d  t = %.3e s  contacts %d  %s" % (
            self.released, self.N, self.time, self.contacts, self.end)
        if elapsed is not None:
            text += "  wall %.0f s" % elapsed
        return text

    def __repr__(self):
        return "Progress(%s)" % self.line()


class Packing:
    """Packing measures over a slab (adem/packing.h, doc/model.md §9).

    Attributes:
        phi: the slab volume fraction;
        Z: mean particle-particle coordination number in the slab;
        P_Z: P(Z = m) for m = 0 ... len - 2, the last entry Z >= len - 1;
        Z_hist: the same as counts;
        slab: (z_lo, z_hi), m;
        n_in_slab, Z_max, n_pairs, n_wall: as adem_packing_coordination_stats;
        Z_each: Z of every particle (in the slab or not).
    """

    def __init__(self, **fields):
        self.__dict__.update(fields)

    def __repr__(self):
        return ("Packing(phi = %.4f, Z = %.3f, slab %.4g .. %.4g m, %d in "
                "slab)" % (self.phi, self.Z, self.slab[0], self.slab[1],
                           self.n_in_slab))


def _pd(a):
    return a.ctypes.data_as(_lib.PD)


def _ps(a):
    return a.ctypes.data_as(_lib.PS)


def _box(L_x, L_y, z_wall):
    return _lib.adem_packing_box(float(L_x), float(L_y), float(z_wall))


def _contact_list(i, j):
    ci = np.ascontiguousarray(np.asarray(i, dtype=np.int64).astype(np.uint64))
    cj = np.ascontiguousarray(np.asarray(j, dtype=np.int64).astype(np.uint64))
    if ci.shape != cj.shape or ci.ndim != 1:
        raise ValueError("contact arrays i and j must be 1-d and of one "
                         "length (%s, %s)" % (ci.shape, cj.shape))
    c = _lib.adem_packing_contacts(len(ci), _ps(ci), _ps(cj), None)
    return c, (ci, cj)     # the arrays must outlive c


def _z_each(z, contacts_i, contacts_j):
    """Every particle's number of particle-particle contacts
    (adem_packing_coordination without a slab)."""
    z = np.ascontiguousarray(z, dtype=float).ravel()
    n = len(z)
    contacts, keep = _contact_list(contacts_i, contacts_j)
    Z_each = np.zeros(max(n, 1), dtype=np.uint64)
    err = _lib.adem_error()
    check(lib.adem_packing_coordination(n, _pd(z), None, ctypes.byref(contacts),
                                        _ps(Z_each), None, 0, None,
                                        ctypes.byref(err)), err)
    del keep
    return Z_each[:n].astype(np.int64)


def packing(z, r, contacts_i, contacts_j, L_x, L_y, z_wall=0.0, r_ref=0.0,
            slab=None, n_hist=Z_BINS):
    """phi, Z and P(Z) of a packing (adem_packing_default_slab,
    adem_packing_slab_volume_fraction, adem_packing_coordination).

    Args:
        z: centre heights (m), one per particle.
        r: radii (m).
        contacts_i, contacts_j: the contacts, each once; j = WALL (-1) for
            the substrate.
        L_x, L_y: the box periods (m); z_wall: the substrate's height.
        r_ref: the reference radius of the default slab's bottom
            (z_wall + 4 r_ref); 0 means the mean radius.
        slab: (z_lo, z_hi) in m instead of the default slab (from
            z_wall + 4 r_p to the 0.9 quantile of the heights).
        n_hist: entries of P(Z).

    Returns a Packing.  AdemError with the library's message if the input
    is invalid or the measure undefined (e.g. a bed too thin for the
    default slab: ADEM_EDOM).
    """
    z = np.ascontiguousarray(z, dtype=float).ravel()
    r = np.ascontiguousarray(r, dtype=float).ravel()
    if z.shape != r.shape:
        raise ValueError("z and r must have one length (%d, %d)" % (
            len(z), len(r)))
    n = len(z)
    box = _box(L_x, L_y, z_wall)
    err = _lib.adem_error()
    s = _lib.adem_packing_slab()
    if slab is None:
        check(lib.adem_packing_default_slab(n, _pd(z), _pd(r),
                                            ctypes.byref(box), float(r_ref),
                                            None, ctypes.byref(s),
                                            ctypes.byref(err)), err)
    else:
        s.z_lo, s.z_hi = float(slab[0]), float(slab[1])
    phi = ctypes.c_double()
    check(lib.adem_packing_slab_volume_fraction(
        n, _pd(z), _pd(r), ctypes.byref(box), ctypes.byref(s),
        ctypes.byref(phi), ctypes.byref(err)), err)
    Z_each = _z_each(z, contacts_i, contacts_j)
    contacts, keep = _contact_list(contacts_i, contacts_j)
    hist = np.zeros(max(int(n_hist), 1), dtype=np.uint64)
    stats = _lib.adem_packing_coordination_stats()
    check(lib.adem_packing_coordination(n, _pd(z), ctypes.byref(s),
                                        ctypes.byref(contacts), None,
                                        _ps(hist), int(n_hist),
                                        ctypes.byref(stats),
                                        ctypes.byref(err)), err)
    del keep
    hist = hist[:int(n_hist)].astype(np.int64)
    return Packing(phi=phi.value, Z=stats.Z,
                   P_Z=hist / float(stats.n_in_slab), Z_hist=hist,
                   slab=(s.z_lo, s.z_hi), n_in_slab=stats.n_in_slab,
                   Z_max=stats.Z_max, n_pairs=stats.n_pairs,
                   n_wall=stats.n_wall, Z_each=Z_each)


def phi_profile(z, r, L_x, L_y, z_wall=0.0, dz=0.0):
    """The profile phi(z) in bins of width dz (m; 0: half the mean radius)
    from the substrate up to the top of the highest sphere
    (adem_packing_profile).  Returns (z_lo, phi): the bins' lower edges
    (m) and their volume fractions."""
    z = np.ascontiguousarray(z, dtype=float).ravel()
    r = np.ascontiguousarray(r, dtype=float).ravel()
    n = len(z)
    box = _box(L_x, L_y, z_wall)
    err = _lib.adem_error()
    m, dz_used = ctypes.c_size_t(), ctypes.c_double()
    check(lib.adem_packing_profile(n, _pd(z), _pd(r), ctypes.byref(box),
                                   float(dz), None, 0, ctypes.byref(m),
                                   ctypes.byref(dz_used), ctypes.byref(err)),
          err)
    phi = np.zeros(max(m.value, 1))
    check(lib.adem_packing_profile(n, _pd(z), _pd(r), ctypes.byref(box),
                                   float(dz), _pd(phi), len(phi),
                                   ctypes.byref(m), ctypes.byref(dz_used),
                                   ctypes.byref(err)), err)
    phi = phi[:m.value]
    return z_wall + dz_used.value * np.arange(m.value), phi


class DepositionResult:
    """A deposition's outcome, as numpy arrays.

    Attributes:
        positions (n, 3), velocities (n, 3), omega (n, 3): m, m/s, rad/s;
        radii (n,): m;
        contacts: dict of arrays i, j (j = WALL for the substrate), delta
            (m, < 0 a neck in tension), F_n (N, > 0 repulsive), one entry
            per contact in contact;
        phi, Z, P_Z, Z_hist, slab, n_in_slab: the measures of packing()
            over the default slab, with r_ref = r_p (NaN / None if the bed
            is too thin for it; packing_note says why);
        Z_each (n,): every particle's Z;
        progress: the final Progress; end, is_packing: why it ended and
            whether it came to rest (a run stopped at its time limit formed
            no packing);
        world_def, deposit_def: the definitions, defaults resolved;
        adhesion_number: Ad = w / (2 rho_p U0^2 r_p).
    """

    def __init__(self, **fields):
        self.__dict__.update(fields)

    def __repr__(self):
        return ("DepositionResult(n = %d, %s, phi = %.4f, Z = %.3f)" % (
            len(self.radii), self.end, self.phi, self.Z))


class Deposition:
    """A deposition (adem_deposit, deposit.h) driven from Python.

    Args:
        world: a WorldDef (default WorldDef(): Table S1); its r_min =
            r_max must be the deposit's r_p.
        deposit: a DepositDef (default DepositDef(): N = 1000, Table S2).
        **changes: fields of the DepositDef to change, e.g. N=40, seed=3.

    Raises AdemError with the library's message if a definition is
    invalid.  The C object is freed by close() (or ``with``, or when the
    Deposition is garbage-collected).
    """

    def __init__(self, world=None, deposit=None, **changes):
        world = WorldDef() if world is None else world
        deposit = DepositDef() if deposit is None else deposit.copy()
        for name, value in changes.items():
            setattr(deposit, name, value)
        err = _lib.adem_error()
        self._ptr = lib.adem_deposit_alloc(ctypes.byref(world._c),
                                           ctypes.byref(deposit._c),
                                           ctypes.byref(err))
        if not self._ptr:
            check(err.status or _lib.EINVAL, err)
        self._world = lib.adem_deposit_world_const(self._ptr)

    # -- state ----------------------------------------------------------

    def _live(self):
        if not getattr(self, "_ptr", None):
            raise ValueError("the Deposition is closed")

    @property
    def progress(self):
        """The current Progress."""
        self._live()
        return Progress(self)

    @property
    def world_def(self):
        """The world's definition, dt resolved (a WorldDef copy)."""
        self._live()
        return WorldDef._view(lib.adem_deposit_get_world_def(self._ptr)[0]
                              ).copy()

    @property
    def deposit_def(self):
        """The protocol's definition, defaults resolved (a DepositDef
        copy)."""
        self._live()
        return DepositDef._view(lib.adem_deposit_get_def(self._ptr)[0]).copy()

    @property
    def adhesion_number(self):
        """Ad = w / (2 rho_p U0^2 r_p) (adem_deposit_adhesion_number)."""
        self._live()
        return lib.adem_deposit_adhesion_number(
            lib.adem_deposit_get_world_def(self._ptr),
            lib.adem_deposit_get_def(self._ptr))

    # -- running --------------------------------------------------------

    def advance(self, max_steps=2000):
        """Run at most max_steps time steps, or until the run ends; return
        the Progress.  AdemError if a step fails (e.g. ADEM_EUNSTABLE)."""
        self._live()
        err = _lib.adem_error()
        check(lib.adem_deposit_advance(self._ptr, int(max_steps),
                                       ctypes.byref(err)), err)
        return Progress(self)

    def run(self, callback=None, progress_line=False, slice_steps=2000,
            stream=None):
        """Run to the end (rest or the time limit).

        Args:
            callback: called with the Progress after every slice of
                slice_steps steps; if it returns False the run stops there
                (call run() again to go on).
            progress_line: print a progress line like adem-deposit's,
                rewritten in place at most twice a second, on stream
                (default sys.stderr), ending with the final state.
            slice_steps: time steps per slice.

        Returns the last Progress.
        """
        stream = sys.stderr if stream is None else stream
        t0 = last = _time.monotonic()
        p = self.progress
        while p.running:
            p = self.advance(slice_steps)
            now = _time.monotonic()
            # At most two lines a second, and always the last one.
            if progress_line and (now - last >= 0.5 or not p.running):
                stream.write("\r  " + p.line(now - t0) + "   ")
                stream.flush()
                last = now
            if callback is not None and callback(p) is False:
                break
        if progress_line:
            stream.write("\n")
            stream.flush()
        return p

    # -- reading the world ----------------------------------------------

    def _view(self):
        self._live()
        return lib.adem_world_get_view(self._world)

    @staticmethod
    def _columns(ptrs, n):
        if n == 0:
            return np.zeros((0, 3))
        return np.stack([np.ctypeslib.as_array(ptrs[c], shape=(n,))
                         for c in range(3)], axis=1).copy()

    def positions(self):
        """Centres, (n, 3) array, m (x and y wrapped into the box)."""
        v = self._view()
        return self._columns(v.x, v.n)

    def velocities(self):
        """Velocities, (n, 3) array, m/s."""
        v = self._view()
        return self._columns(v.v, v.n)

    def omega(self):
        """Angular velocities, (n, 3) array, rad/s."""
        v = self._view()
        return self._columns(v.omega, v.n)

    def radii(self):
        """Radii, (n,) array, m."""
        v = self._view()
        if v.n == 0:
            return np.zeros(0)
        return np.ctypeslib.as_array(v.r, shape=(v.n,)).copy()

    def contacts(self):
        """The contacts in contact (adem_world_get_contacts): a dict of
        arrays i, j (j = WALL for the substrate), delta (m), F_n (N)."""
        self._live()
        n = lib.adem_world_get_contacts(self._world, None, 0)
        buf = (_lib.adem_world_contact * max(n, 1))()
        lib.adem_world_get_contacts(self._world, buf, n)
        rows = buf[:n]
        return {
            "i": np.array([c.i for c in rows], dtype=np.int64),
            "j": np.array([c.j for c in rows], dtype=np.uint64).astype(
                np.int64),
            "delta": np.array([c.delta for c in rows], dtype=float),
            "F_n": np.array([c.F_n for c in rows], dtype=float)}

    def energy(self):
        """The energy bookkeeping (adem_world_energy), a dict, J."""
        self._live()
        e = lib.adem_world_get_energy(self._world)
        return {f: getattr(e, f) for f in _lib.ENERGY_FIELDS}

    def packing(self, slab=None, n_hist=Z_BINS):
        """packing() of the current bed, with r_ref = r_p."""
        wd, dd = self.world_def, self.deposit_def
        c = self.contacts()
        return packing(self.positions()[:, 2], self.radii(), c["i"], c["j"],
                       wd.L_x, wd.L_y, wd.z_wall, dd.r_p, slab, n_hist)

    def result(self):
        """Everything as numpy arrays: a DepositionResult."""
        p = self.progress
        x = self.positions()
        r = self.radii()
        c = self.contacts()
        wd, dd = self.world_def, self.deposit_def
        fields = dict(positions=x, velocities=self.velocities(),
                      omega=self.omega(), radii=r, contacts=c, progress=p,
                      end=p.end, is_packing=p.is_packing, world_def=wd,
                      deposit_def=dd, adhesion_number=self.adhesion_number,
                      packing_note=None)
        try:
            m = packing(x[:, 2], r, c["i"], c["j"], wd.L_x, wd.L_y, wd.z_wall,
                        dd.r_p)
            fields.update(phi=m.phi, Z=m.Z, P_Z=m.P_Z, Z_hist=m.Z_hist,
                          slab=m.slab, n_in_slab=m.n_in_slab,
                          Z_each=m.Z_each)
        except AdemError as e:
            if e.status != _lib.EDOM:
                raise
            fields.update(phi=np.nan, Z=np.nan, P_Z=None, Z_hist=None,
                          slab=None, n_in_slab=0,
                          Z_each=_z_each(x[:, 2], c["i"], c["j"]),
                          packing_note=str(e))
        return DepositionResult(**fields)

    # -- lifetime -------------------------------------------------------

    def close(self):
        """Free the deposition and its world."""
        if getattr(self, "_ptr", None):
            lib.adem_deposit_free(self._ptr)
            self._ptr = None
            self._world = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        self.close()
