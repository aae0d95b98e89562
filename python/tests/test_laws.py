"""The contact laws through the Python package, against the analytic
values the C tests use (tests/test_jkr.c, test_friction.c,
test_rolling.c, test_params.c; doc/model.md §1-5)."""

import math
import re

import numpy as np
import pytest

import adem

# doc/model.md §1.3: (name, x, d, F_hat), exact.
REFERENCE = [
    ("zero load", 1.0, 2.0 * 6 ** (1 / 3) / 3.0, 0.0),
    ("first touch", (2.0 / 3.0) ** (2.0 / 3.0), 0.0, -8.0 / 9.0),
    ("max tension", 2.0 ** (-2.0 / 3.0), -(3.0 ** (-2.0 / 3.0)), -1.0),
    ("separation", 6.0 ** (-2.0 / 3.0), -1.0, -5.0 / 9.0),
]
REF_TOL = 1e-10


def close(got, want, tol, scale=None):
    """|got - want| <= tol * scale, scale = |want| (1 where want is 0)."""
    got, want = np.asarray(got, float), np.asarray(want, float)
    if scale is None:
        scale = np.where(want != 0, np.abs(want), 1.0)
    return bool(np.all(np.abs(got - want) <= tol * scale))


# ---------------------------------------------------------------- curve

def test_reference_constants():
    assert close(adem.X_SEPARATION, REFERENCE[3][1], 1e-15)
    assert close(adem.X_MAX_TENSION, REFERENCE[2][1], 1e-15)
    assert close(adem.X_FIRST_TOUCH, REFERENCE[1][1], 1e-15)
    assert close(adem.D_MAX_TENSION, REFERENCE[2][2], 1e-15)
    assert close(adem.D_ZERO_LOAD, REFERENCE[0][2], 1e-15)
    for name, x, d, F in REFERENCE:
        assert adem.REFERENCE_POINTS[name] == pytest.approx((x, d, F),
                                                            rel=1e-15)


@pytest.mark.parametrize("name,x,d,F", REFERENCE)
def test_reference_points(name, x, d, F):
    d_got, F_got = adem.jkr_parametric(x)
    assert close(d_got, d, REF_TOL) and close(F_got, F, REF_TOL)
    F_inv, x_inv = adem.jkr_invert(d)
    assert close(x_inv, x, REF_TOL) and close(F_inv, F, REF_TOL)


@pytest.mark.parametrize("name,x,d,F", REFERENCE)
def test_reference_points_table(name, x, d, F):
    table = adem.JKRTable()
    F_t, x_t = table.eval(d)
    assert close(F_t, F, 1e-10, 1.0) and close(x_t, x, 1e-10, 1.0)


def test_vectorised_shapes():
    d = np.linspace(-1, 5, 12).reshape(3, 4)
    F, x = adem.jkr_invert(d)
    assert F.shape == x.shape == (3, 4)
    F0, x0 = adem.jkr_invert(0.7)
    assert np.ndim(F0) == 0 and F0 == adem.jkr_invert([0.7])[0][0]
    # Each element is the scalar call.
    for k, dk in enumerate(d.ravel()):
        assert F.ravel()[k] == adem.jkr_invert(dk)[0]
    # Broadcasting of two arguments: pressed, a pair snaps in whatever its
    # state; at -0.5 delta_C only a contact that exists holds.
    p = adem.pair(1e-6)
    f = adem.jkr_force(p, np.array([[0.5], [-0.5]]) * p.delta_c, [True, False])
    assert f.F_ne.shape == (2, 2)
    assert f.in_contact.tolist() == [[True, True], [True, False]]


def test_invert_round_trip():
    rng = np.random.default_rng(2385)
    d = -1.0 + 10.0 ** rng.uniform(-12, 6, 2000)
    F, x = adem.jkr_invert(d)
    d_back, F_back = adem.jkr_parametric(x)
    assert np.all(x >= adem.X_SEPARATION)
    assert close(d_back, d, 1e-14, np.maximum(1, np.abs(d)))
    assert close(F_back, F, 1e-14, np.maximum(1, np.abs(F)))


def test_closed_form_a_of_F():
    x = np.linspace(adem.X_SEPARATION, 5.0, 401)
    branch = np.where(x >= adem.X_MAX_TENSION, 1, -1)
    _, F = adem.jkr_parametric(x)
    F = np.maximum(F, -1.0)           # round-off at the extremum
    x_back = adem.jkr_x_of_force(F, branch)
    far = np.abs(x - adem.X_MAX_TENSION) > 0.05
    assert close(x_back[far], x[far], 1e-12)
    _, F_back = adem.jkr_parametric(x_back[~far])
    assert close(F_back, F[~far], 1e-14, 1.0)


def test_closed_form_dimensional(test_pair):
    """The SI's a(F), evaluated literally, against the law's radius."""
    p = test_pair(0.030)
    delta = np.array([2.7, 0.4, 13.1]) * p.delta_c
    F, a, state = adem.jkr_force(p, delta)
    assert state.all()
    piwR = math.pi * p.w * p.R
    a3 = 3 * p.R / (4 * p.E_eff) * (F + 3 * piwR + np.sqrt(
        6 * piwR * F + 9 * piwR * piwR))
    assert close(a ** 3, a3, 1e-12)
    assert np.array_equal(adem.jkr_contact_radius(p, delta), a)


# --------------------------------------------------------------- energy

def test_loop_energies():
    """doc/model.md §1.7: the make-break cycle loses 0.935503 F_C delta_C, and
    breaking from zero load takes 1.542585 F_C delta_C."""
    U_sep = adem.jkr_energy_hat(-1.0)
    U_rest = adem.jkr_energy_hat(adem.D_ZERO_LOAD)
    assert close(U_sep, 0.935503, 1e-6, 1.0)
    assert close(U_sep - U_rest, 1.542585, 1e-6, 1.0)
    assert adem.make_break_loss_hat() == U_sep
    assert adem.make_break_loss_hat("displacement") == U_sep
    # The load rule breaks at maximum tension (adem-collide --help: 0.462014).
    assert close(adem.make_break_loss_hat("load"), 0.462014, 1e-6, 1.0)


def test_loop_energy_by_quadrature(test_pair):
    """The work of the library's own force over the loop, by the
    trapezoidal rule on points spaced evenly in x (which crowd where the
    force has its square-root singularity, at separation)."""
    p = test_pair(0.0243)
    for table in (None, adem.JKRTable()):
        x = np.linspace(adem.X_SEPARATION, adem.X_FIRST_TOUCH, 4001)
        d, _ = adem.jkr_parametric(x)
        d[0], d[-1] = -1.0, 0.0
        F = adem.jkr_force(p, d * p.delta_c, table=table).F_ne
        W = -np.sum(0.5 * (F[1:] + F[:-1]) * np.diff(d * p.delta_c))
        assert close(W / (p.F_c * p.delta_c), 0.935503, 1e-6, 1.0)
    unit = p.F_c * p.delta_c
    assert close(adem.jkr_energy(p, -p.delta_c), adem.jkr_energy_hat(-1) * unit,
                 1e-14)
    assert adem.jkr_energy(p, -p.delta_c, in_contact=False) == 0
    assert adem.make_break_loss(p) == pytest.approx(0.935503 * unit, rel=1e-6)


# ---------------------------------------------------------- Hertz limit

def test_hertz(test_pair):
    p0 = test_pair(0.0)
    assert p0.F_c == 0 and p0.delta_c == 0
    delta = 3.1e-9
    F, a, state = adem.jkr_force(p0, delta, was_in_contact=False)
    assert state
    assert close(F, 4.0 / 3.0 * p0.E_eff * math.sqrt(p0.R) * delta ** 1.5,
                 1e-15)
    assert close(a, math.sqrt(p0.R * delta), 1e-15)
    # In contact exactly while pressed, whatever the history.
    assert not adem.jkr_force(p0, 0.0, True).in_contact
    assert not adem.jkr_force(p0, -1e-12, True).in_contact
    assert adem.jkr_energy(p0, delta) == pytest.approx(
        8.0 / 15.0 * p0.E_eff * math.sqrt(p0.R) * delta ** 2.5, rel=1e-14)


# ----------------------------------------------------------- hysteresis

@pytest.mark.parametrize("rule,script", [
    ("displacement", [(-0.5, 0), (-0.01, 0), (0.0, 1), (2.0, 1), (-0.9, 1),
                      (0.5, 1), (-1.0, 0), (-1.2, 0), (-0.3, 0), (-1e-9, 0),
                      (0.0, 1)]),
    ("load", [(0.0, 1), (-0.48, 1), (-0.9, 0), (-0.2, 0), (0.0, 1),
              (-0.4807499, 0)]),
])
def test_hysteresis(test_pair, rule, script):
    """tests/test_jkr.c's scripted overlaps, exact and through the table."""
    p = test_pair(0.030)
    d = np.array([s[0] for s in script])
    want = np.array([s[1] for s in script], dtype=bool)
    for table in (None, adem.JKRTable()):
        path = adem.jkr_path(p, d * p.delta_c, rule=rule, table=table)
        assert path.in_contact.tolist() == want.tolist()
        F_exact, x_exact = adem.jkr_invert(d[want])
        assert close(path.F_ne[want], p.F_c * F_exact, 1e-9, p.F_c)
        assert close(path.a[want], p.a0 * x_exact, 1e-9, p.a0)
        assert np.all(path.F_ne[~want] == 0) and np.all(path.a[~want] == 0)


def test_jumps(test_pair):
    p = test_pair(0.030)
    F = adem.jkr_force(p, 0.0, was_in_contact=False).F_ne
    assert close(F, -8.0 / 9.0 * p.F_c, 1e-12)
    F = adem.jkr_force(p, -(1.0 - 1e-15) * p.delta_c).F_ne
    assert close(F, -5.0 / 9.0 * p.F_c, 1e-6)
    F = adem.jkr_force(p, (adem.D_MAX_TENSION + 1e-12) * p.delta_c,
                       rule="load").F_ne
    assert close(F, -p.F_c, 1e-9)


def test_loop(test_pair):
    p = test_pair(0.030)
    for rule, d_break in (("displacement", -1.0),
                          ("load", adem.D_MAX_TENSION)):
        loop = adem.jkr_loop(p, d_max=2.0, n=300, rule=rule)
        d = loop.delta / p.delta_c
        n = len(d) // 2
        # In on the way in from d = 0, out on the way back past the break.
        assert not loop.in_contact[:n][d[:n] < 0].any()
        assert loop.in_contact[:n][d[:n] >= 0].all()
        back = d[n:]
        assert loop.in_contact[n:][back > d_break].all()
        assert not loop.in_contact[n:][back <= d_break].any()
        assert adem.break_overlap_hat(rule) == d_break


# --------------------------------------------------------------- damping

def test_damping(test_pair):
    p = test_pair(0.030)
    model = adem.Model(alpha_n=0.385)
    v_n = 0.237
    out = adem.jkr_normal(p, 1.7 * p.delta_c, v_n, model=model)
    assert out.in_contact
    k_N = 4.0 / 3.0 * p.E_eff * out.a
    assert close(adem.jkr_stiffness(p, out.a), k_N, 1e-15)
    assert close(out.eta_n, 0.385 * math.sqrt(p.m_eff * k_N), 1e-15)
    assert close(adem.jkr_damping(p, 0.385, out.a), out.eta_n, 1e-15)
    assert close(out.F_nd, out.eta_n * v_n, 1e-15)
    assert close(out.F_n, out.F_ne + out.F_nd, 1e-15)
    assert out.F_nd > 0
    assert adem.jkr_normal(p, 1.7 * p.delta_c, -v_n, model=model).F_nd < 0
    off = adem.jkr_normal(p, -0.2 * p.delta_c, v_n, False, model)
    assert not off.in_contact and off.F_n == 0 and off.eta_n == 0 and off.a == 0
    # Vectorised over the speed.
    many = adem.jkr_normal(p, 1.7 * p.delta_c, [v_n, -v_n, 0.0], model=model)
    assert close(many.F_nd, out.eta_n * np.array([v_n, -v_n, 0.0]), 1e-15,
                 abs(out.F_nd))


def test_alpha_from_restitution():
    e = 0.2385
    want = (1.2728 - 4.2783 * e + 11.087 * e ** 2 - 22.348 * e ** 3
            + 27.467 * e ** 4 - 18.022 * e ** 5 + 4.8218 * e ** 6)
    assert close(adem.alpha_from_restitution(e), want, 1e-14)
    assert close(adem.alpha_from_restitution(1.0), 3e-4, 1e-12, 1.0)
    with pytest.raises(adem.AdemError) as info:
        adem.alpha_from_restitution([0.5, 0.0])
    assert str(info.value) == ("e_n = 0 is out of range: the restitution "
                               "coefficient must be in (0, 1]")
    assert info.value.status == adem.EINVAL


# ---------------------------------------------------------------- limits

def test_sliding_limit(test_pair):
    """S9: F_crit = mu_f |F_ne + 2 F_C|: 2 mu_f F_C at zero load, mu_f F_C
    at F_ne = -F_C."""
    p = test_pair(0.030)
    F = np.array([0.0, -p.F_c, 3.1 * p.F_c])
    assert close(adem.sliding_limit(p, 0.385, F),
                 0.385 * np.array([2.0, 1.0, 5.1]) * p.F_c, 1e-15)


def test_contact_limits():
    """At zero load (a = a0): F_crit = 2 mu_f F_C, the rolling plateau
    4 F_C theta_crit R (test_rolling.c), the twisting limit
    (3 pi/16) a F_crit (S10), the stiffnesses 8 G* a, k_t a^2/2, 4 F_C."""
    m = adem.Material()
    p = adem.pair(2.385e-6, 1.17e-6, m, m, 0.030)
    model = adem.Model(mu_f=0.385, theta_crit=0.0137)
    lim = adem.contact_limits(p, adem.D_ZERO_LOAD * p.delta_c, model)
    assert lim.in_contact
    assert close(lim.a, p.a0, 1e-12)
    assert close(lim.F_ne, 0.0, 1e-12, p.F_c)
    assert close(lim.F_crit, 2 * 0.385 * p.F_c, 1e-11)
    assert close(lim.k_t, 8 * p.G_eff * lim.a, 1e-15)
    assert close(lim.M_t_crit, 3 * math.pi / 16 * lim.a * lim.F_crit, 1e-14)
    assert close(lim.k_Q, lim.k_t * lim.a ** 2 / 2, 1e-15)
    assert close(lim.k_r, 4 * p.F_c, 1e-11)
    assert close(lim.xi_crit, 0.0137 * p.R, 1e-15)
    assert close(lim.M_r_crit, 4 * p.F_c * 0.0137 * p.R, 1e-11)
    # Anywhere on the branch: k_r = 4 F_C (a/a0)^(3/2) (S8).
    d = np.array([-0.7, 0.3, 2.9, 11.0])
    lim = adem.contact_limits(p, d * p.delta_c, model)
    assert close(lim.k_r, 4 * p.F_c * (lim.a / p.a0) ** 1.5, 1e-14)
    assert close(adem.rolling_stiffness(p, lim.a), lim.k_r, 1e-15)
    assert close(lim.F_crit, adem.sliding_limit(p, 0.385, lim.F_ne), 1e-15)
    # Past the break nothing holds.
    out = adem.contact_limits(p, -1.5 * p.delta_c, model)
    assert not out.in_contact and out.F_crit == 0 and out.M_r_crit == 0


def test_no_adhesion_no_rolling_resistance():
    p = adem.pair(2.385e-6, 1.17e-6, w=0.0)
    lim = adem.contact_limits(p, 1e-9)
    assert lim.in_contact and lim.k_r == 0 and lim.M_r_crit == 0
    assert lim.F_crit > 0


# ----------------------------------------------------------------- pairs

def test_pair_properties():
    a = adem.Material()
    b = adem.Material(E=3.3e9, nu=-0.15, rho=7850)
    r_i, r_j = 2.385e-6, 0.917e-6
    p = adem.pair(r_i, r_j, a, b, 0.0173)
    m_i = a.rho * 4 / 3 * math.pi * r_i ** 3
    m_j = b.rho * 4 / 3 * math.pi * r_j ** 3
    G_a, G_b = a.E / (2 * (1 + a.nu)), b.E / (2 * (1 + b.nu))
    assert close(1 / p.R, 1 / r_i + 1 / r_j, 1e-15)
    assert close(1 / p.m_eff, 1 / m_i + 1 / m_j, 1e-14)
    assert close(1 / p.E_eff, (1 - a.nu ** 2) / a.E + (1 - b.nu ** 2) / b.E,
                 1e-15)
    assert close(1 / p.G_eff, (2 - a.nu) / G_a + (2 - b.nu) / G_b, 1e-15)
    assert close(p.F_c, 1.5 * math.pi * 0.0173 * p.R, 1e-15)
    assert close(p.a0 ** 3, 9 * math.pi * 0.0173 * p.R ** 2 / (2 * p.E_eff),
                 1e-14)
    assert close(p.delta_c, p.a0 ** 2 / (2 * 6 ** (1 / 3) * p.R), 1e-15)
    pw = adem.pair_wall(r_i, a, b, 0.0173)
    assert pw.R == r_i and close(pw.m_eff, m_i, 1e-15)
    # The Table S2 pair.
    assert close(adem.pair(1e-6).F_c, 7.0685834705770345e-08, 1e-15)
    pe = adem.pair_effective(p.R, p.m_eff, p.E_eff, p.G_eff, p.w)
    assert pe.as_dict() == pytest.approx(p.as_dict(), rel=1e-15)


# ---------------------------------------------------------------- errors

@pytest.mark.parametrize("args,fragment", [
    (dict(r_i=0.0), "r_i = 0"),
    (dict(r_i=-1e-6), "r_i = -1e-06"),
    (dict(r_j=float("nan")), "r_j = nan"),
    (dict(w=-0.01), "w = -0.01"),
])
def test_pair_errors(args, fragment):
    kw = dict(r_i=1e-6, r_j=1e-6, w=0.03)
    kw.update(args)
    with pytest.raises(adem.AdemError) as info:
        adem.pair(**kw)
    assert fragment in str(info.value)
    assert info.value.status == adem.EINVAL
    assert info.value.status_name == "ADEM_EINVAL"
    assert info.value.reason == "invalid parameter"


def test_parameter_errors():
    with pytest.raises(adem.AdemError) as info:
        adem.Material(nu=0.5)
    assert "material.nu = 0.5 is out of range" in str(info.value)
    with pytest.raises(adem.AdemError) as info:
        adem.Model(theta_crit=1.5)
    assert "model.theta_crit = 1.5" in str(info.value)
    bad = adem.Material()
    bad.E = 0.0                  # not validated until used
    with pytest.raises(adem.AdemError) as info:
        adem.pair(1e-6, 1e-6, adem.Material(), bad)
    assert "material_j.E = 0" in str(info.value)
    with pytest.raises(ValueError):
        adem.Model(break_rule="sideways")
    with pytest.raises(AttributeError):
        adem.Model(mu=0.3)


def test_domain_errors():
    with pytest.raises(adem.AdemError) as info:
        adem.jkr_invert([0.0, -1.0000001])
    assert info.value.status == adem.EDOM and "d = -1.0000001" in str(
        info.value)
    with pytest.raises(adem.AdemError):
        adem.jkr_energy_hat(-1.5)
    with pytest.raises(adem.AdemError):
        adem.jkr_x_of_force(-1.01, 1)
    with pytest.raises(adem.AdemError):
        adem.jkr_x_of_force(-0.5, -1)


def test_table():
    table = adem.JKRTable()
    assert table.n == 1024 and table.d_min == -1.0 and table.d_max == 64.0
    assert table.max_error_F <= 1e-8 and table.max_error_x <= 1e-8
    rng = np.random.default_rng(1385)
    d = np.concatenate([rng.uniform(-1, 65, 2000),
                        -1 + 10.0 ** rng.uniform(-14, 0, 2000)])
    F_t, x_t = table.eval(d)
    F_e, x_e = adem.jkr_invert(d)
    assert np.max(np.abs(F_t - F_e) / np.maximum(1, np.abs(F_e))) <= 1e-8
    assert np.max(np.abs(x_t - x_e) / np.maximum(1, x_e)) <= 1e-8
    d_k, F_k, x_k = adem.JKRTable(100, 11.3).knots()
    assert len(d_k) == 100 and d_k[0] == -1.0 and d_k[-1] == 11.3
    with pytest.raises(adem.AdemError) as info:
        adem.JKRTable(15, 10.0)
    assert "n = 15" in str(info.value)
    with pytest.raises(adem.AdemError) as info:
        adem.JKRTable(100, 0.0)
    assert "d_max = 0" in str(info.value)


def test_version_and_strerror():
    assert adem.library_version() == adem.__version__
    assert re.fullmatch(r"[0-9a-f]{7,}\+?|unknown", adem.library_commit())
    assert adem.strerror(adem.EINVAL) == "invalid parameter"
    assert adem.strerror(99) == "unknown status"


def test_rolling_radius_choice():
    """rolling_radius = "sphere" doubles R between spheres (so xi_crit and
    the largest rolling torque at the same theta_crit), and keeps R* = r_i
    against the wall (test_rolling.c)."""
    p = adem.pair(2.385e-6, 1.17e-6)
    d = adem.D_ZERO_LOAD * p.delta_c
    eff = adem.contact_limits(p, d, adem.Model(theta_crit=0.0137))
    sph = adem.contact_limits(p, d, adem.Model(theta_crit=0.0137,
                                               rolling_radius="sphere"))
    assert adem.Model().rolling_radius == "effective"
    assert close(sph.xi_crit, 2 * eff.xi_crit, 1e-15)
    assert close(sph.M_r_crit, 2 * eff.M_r_crit, 1e-15)
    assert close(sph.M_r_crit, 4 * p.F_c * 0.0137 * 2 * p.R, 1e-11)
    assert sph.F_crit == eff.F_crit and sph.k_r == eff.k_r
    pw = adem.pair_wall(2.385e-6)
    on_wall = adem.contact_limits(pw, adem.D_ZERO_LOAD * pw.delta_c,
                                  adem.Model(theta_crit=0.0137,
                                             rolling_radius="sphere"),
                                  wall=True)
    assert close(on_wall.xi_crit, 0.0137 * pw.R, 1e-15)
