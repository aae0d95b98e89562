#!/usr/bin/env python3
"""check_numbers.py -- every number the book states, recomputed.

Two kinds of number are checked, both against adem's tools (run here) or
against a formula of the book evaluated on the scales the tools print:

  * the answers of appendix A (doc/A-solutions.md).  An answer is marked
    in the text as a pandoc span, [0.185 m/s]{.answer #c1-vc-w10}: the
    reader sees "0.185 m/s", and this script finds the span, reads the
    first number in it, and compares it with what check 'c1-vc-w10'
    below computes.  Every span must have a check and every check a span.

  * the worked numbers of the chapters and of appendix M (doc/model.md,
    among them its table of defaults, checked against what adem-deposit
    --print-config resolves), listed in WORKED below as the exact text
    the page prints and the check that recomputes it.  If
    the text is edited, the entry no longer matches and the test fails
    until both agree again.

A stated number passes if it is the computed value rounded to the digits
it shows (half a unit of its last digit, with a relative slack of 1e-9),
or within the tolerance a check gives explicitly (for measured values
whose last digit the text rounds differently, e.g. "about 3.4").

    check_numbers.py --root SRC --tools BUILD/tools --work DIR [-v]

Prints one line per number and "N passed, M failed"; exits 1 on any
failure.  Needs python3 only; the deposition checks run small beds (150
spheres, about 1.5 s each).
"""

import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

ROOT = TOOLS = WORK = None
CHECKS = {}


def check(name, tol=None):
    """Registers a check: a function returning the value (or a
    (value, tolerance) pair) that the stated number must match."""
    def register(f):
        CHECKS[name] = (f, tol)
        return f
    return register


# -- running the tools, each command once --------------------------------

_cache = {}


def run(tool, *args, expect=0):
    key = (tool,) + args
    if key not in _cache:
        # Threads wait passively: the test shares its cores with others,
        # and spinning threads that wait for a core a partner holds crawl
        # (results do not depend on it).
        env = dict(os.environ, OMP_WAIT_POLICY="passive")
        r = subprocess.run([os.path.join(TOOLS, tool)] + list(args),
                           cwd=WORK, capture_output=True, text=True, env=env)
        if r.returncode != expect:
            raise RuntimeError("%s %s: exit %d (expected %d): %s"
                               % (tool, " ".join(args), r.returncode, expect,
                                  r.stderr.strip()[:400]))
        _cache[key] = r
    return _cache[key]


HEADER = re.compile(r"^#\s+([A-Za-z_*][A-Za-z0-9_*]*)\s+=\s+([-+0-9.eE]+)")


def collide(*args):
    """adem-collide's header scales and its CSV rows, as a dict."""
    name = "collide_%d.csv" % (abs(hash(args)) % 10**10)
    r = run("adem-collide", *args, "--csv", name)
    head = {}
    for line in r.stdout.split("\n"):
        m = HEADER.match(line)
        if m:
            head[m.group(1)] = float(m.group(2))
        m = re.search(r"alpha_n = ([-+0-9.eE]+)", line)
        if line.startswith("# model:") and m:
            head["alpha_n"] = float(m.group(1))
    with open(os.path.join(WORK, name), newline="") as f:
        rows = list(csv.DictReader(f))
    return head, rows


def table_header(*args):
    r = run("adem-table", "--curve", "--points", "2", *args)
    head = {}
    for line in r.stdout.split("\n"):
        m = HEADER.match(line)
        if m:
            head[m.group(1)] = float(m.group(2))
    return head


def table_error(knots):
    r = run("adem-table", "-n", str(knots))
    m = re.search(r"max\. error, F_ne/F_C\s+([-+0-9.eE]+)", r.stdout)
    return float(m.group(1))


def deposit(*args):
    """A small deposition's JSON summary (150 spheres, L = 10 r_p)."""
    name = "dep_%d.h5" % (abs(hash(args)) % 10**10)
    r = run("adem-deposit", "N=150", "L=1e-5", "threads=1", *args,
            "-q", "--json", "-o", name)
    out = json.loads(r.stdout)
    out["file"] = name
    return out


def analyze(path, *args):
    return json.loads(run("adem-analyze", "--json", *args, path).stdout)


def f(row, key):
    return float(row[key])


# -- formulas of the book -------------------------------------------------

RHO, E, NU, W, MU_F, THETA = 2500.0, 1e8, 0.33, 0.03, 0.3, 0.01
G = 9.81


def mass(r):
    return 4.0 / 3.0 * math.pi * r**3 * RHO


def pair(r1=1e-6, r2=1e-6, w=W, wall=False):
    """The pair scales of chapter 2 (S5), from the formulas."""
    R = r1 if wall else r1 * r2 / (r1 + r2)
    m = mass(r1) if wall else mass(r1) * mass(r2) / (mass(r1) + mass(r2))
    Es = E / (2.0 * (1.0 - NU**2))
    F_C = 1.5 * math.pi * w * R
    a0 = (9.0 * math.pi * w * R**2 / (2.0 * Es)) ** (1.0 / 3.0)
    d_C = a0**2 / (2.0 * 6.0 ** (1.0 / 3.0) * R)
    dW = jkr_energy_loss() * F_C * d_C
    return dict(R=R, m=m, Es=Es, F_C=F_C, a0=a0, d_C=d_C, dW=dW,
                v_c=math.sqrt(2.0 * dW / m))


def P(x):
    return 6.0 ** (1.0 / 3.0) * (16.0 / 5.0 * x**5 - 16.0 / 3.0 * x**3.5
                                 + 4.0 / 3.0 * x**2)


def jkr_energy_loss(x_break=6.0 ** (-2.0 / 3.0)):
    """U at the break point, U(d) = P(x(d)) - P(x at first touch): the loss
    of one make-break cycle, in F_C delta_C."""
    return P(x_break) - P((2.0 / 3.0) ** (2.0 / 3.0))


def alpha_fit(e):
    c = [1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218]
    return sum(ck * e**k for k, ck in enumerate(c))


def t_osc(p):
    return 2.0 * math.pi * math.sqrt(p["m"] / (4.0 / 3.0 * p["Es"] * p["a0"]))


def t_hertz(p, U0):
    return 2.87 * (p["m"]**2 / (p["R"] * p["Es"]**2 * U0)) ** 0.2


def agree(a, b, rel=1e-6, what=""):
    """A formula and a tool must agree before either is used."""
    if abs(a - b) > rel * max(abs(a), abs(b)):
        raise RuntimeError("%s: formula %.9g against the tool's %.9g"
                           % (what, a, b))
    return a


def tool_pair(*args):
    head, rows = collide("--speed", "0.5", *args)
    return head


# == chapter 0 ============================================================

@check("c0-seed2-n")
def _():
    return deposit("seed=2")["n_in_slab"]


@check("c0-seed2-phi")
def _():
    return deposit("seed=2")["phi"]


@check("c0-seed2-Z")
def _():
    return deposit("seed=2")["Z"]


@check("c0-seed1-phi")
def _():
    return deposit("seed=1")["phi"]


@check("c0-seed1-Z")
def _():
    return deposit("seed=1")["Z"]


@check("c0-default-ratio")
def _():
    head, rows = collide()
    return f(rows[0], "v_over_vc")


@check("c0-default-alpha")
def _():
    return collide()[0]["alpha_n"]


@check("c0-slab-phi")
def _():
    return analyze(deposit("seed=1")["file"], "--z-lo-radii", "2",
                   "--z-hi", "1e-5")["phi"]


@check("c0-slab-Z")
def _():
    return analyze(deposit("seed=1")["file"], "--z-lo-radii", "2",
                   "--z-hi", "1e-5")["Z"]


@check("c0-slab-n")
def _():
    return analyze(deposit("seed=1")["file"], "--z-lo-radii", "2",
                   "--z-hi", "1e-5")["n_in_slab"]


# == chapter 1 ============================================================

@check("c1-vc")
def _():
    return agree(pair()["v_c"], tool_pair()["v_c"], 1e-6, "v_c")


def v_c_w10():
    return agree(pair(w=0.01)["v_c"], tool_pair("--w", "0.01")["v_c"],
                 1e-6, "v_c at w = 10 mJ/m^2")


@check("c1-vc-w10")
def _():
    return v_c_w10()


@check("c1-vc-w10-ratio")
def _():
    return (1.0 / 3.0) ** (5.0 / 6.0)


@check("c1-vc-w10-bracket")
def _():
    """Measured: stuck at 0.95 v_c, rebound at 1.05 v_c (undamped)."""
    base = ("--w", "0.01", "--alpha-n", "0", "--mu-f", "0",
            "--dt-per-T", "0.001")
    lo = collide("--speed-vc", "0.95", *base)[1][0]["outcome"]
    hi = collide("--speed-vc", "1.05", *base)[1][0]["outcome"]
    if (lo, hi) != ("stuck", "rebound"):
        raise RuntimeError("at 0.95 / 1.05 v_c: %s / %s" % (lo, hi))
    return 1.05


@check("c1-vc-r2")
def _():
    return agree(pair(2e-6, 2e-6)["v_c"],
                 tool_pair("--radius", "2e-6")["v_c"], 1e-6, "v_c at 2 um")


@check("c1-vc-r2-ratio")
def _():
    return 2.0 ** (-5.0 / 6.0)


@check("c1-vc-wall")
def _():
    return agree(pair(wall=True)["v_c"], tool_pair("--wall")["v_c"], 1e-6,
                 "v_c on the wall")


@check("c1-vc-wall-ratio")
def _():
    return 2.0 ** (1.0 / 6.0)


@check("c1-e3-theory")
def _():
    return math.sqrt(8.0 / 9.0)


@check("c1-e3-measured")
def _():
    rows = collide("--speed-vc", "3", "--alpha-n", "0", "--mu-f", "0",
                   "--dt-per-T", "0.001")[1]
    return f(rows[0], "e_n")


# == chapter 2 ============================================================

@check("c2-load")
def _():
    x = jkr_energy_loss(2.0 ** (-2.0 / 3.0))
    head = tool_pair("--break-rule", "load")
    agree(x, head["dW"] / (head["F_C"] * head["delta_C"]), 1e-5,
          "the load rule's loss")
    return x


@check("c2-P-touch")
def _():
    return P((2.0 / 3.0) ** (2.0 / 3.0))


@check("c2-P-tension")
def _():
    return P(2.0 ** (-2.0 / 3.0))


@check("c2-zero-load")
def _():
    d = table_header()["delta_C"]
    return 2.0 * 6.0 ** (1.0 / 3.0) / 3.0 * d * 1e9      # nm


@check("c2-wall5-FC")
def _():
    return agree(pair(5e-6, wall=True)["F_C"],
                 table_header("--radius", "5e-6", "--wall")["F_C"], 1e-6,
                 "F_C")


@check("c2-wall5-a0")
def _():
    return agree(pair(5e-6, wall=True)["a0"],
                 table_header("--radius", "5e-6", "--wall")["a0"], 1e-6,
                 "a0") * 1e6                                # um


@check("c2-wall5-dC")
def _():
    return agree(pair(5e-6, wall=True)["d_C"],
                 table_header("--radius", "5e-6", "--wall")["delta_C"],
                 1e-6, "delta_C") * 1e9                     # nm


@check("c2-knots-predicted")
def _():
    return 1024 * (table_error(1024) / 1e-8) ** 0.25


@check("c2-knots-err168")
def _():
    return table_error(168)


@check("c2-knots-err160")
def _():
    return table_error(160)


# == chapter 3 ============================================================

@check("c3-alpha09")
def _():
    return agree(alpha_fit(0.9), collide("--e-n", "0.9")[0]["alpha_n"], 1e-4,
                 "alpha_n(0.9)")


@check("c3-alpha09-e")
def _():
    rows = collide("--w", "0", "--alpha-n", "%.6f" % alpha_fit(0.9),
                   "--speed", "1", "--dt-per-T", "0.001")[1]
    return f(rows[0], "e_n")


@check("c3-en04")
def _():
    rows = collide("--w", "0", "--alpha-n", "0.4", "--speed", "1",
                   "--dt-per-T", "0.001")[1]
    return f(rows[0], "e_n")


def damped_sweep():
    return collide("--speeds-vc", "3:4:21", "--spacing", "lin")[1]


@check("c3-stick-last")
def _():
    return max(f(r, "v_over_vc") for r in damped_sweep()
               if r["outcome"] == "stuck")


@check("c3-stick-first")
def _():
    return min(f(r, "v_over_vc") for r in damped_sweep()
               if r["outcome"] == "rebound")


def e_error(dt_per_T):
    row = collide("--speed-vc", "1.25", "--alpha-n", "0", "--mu-f", "0",
                  "--dt-per-T", dt_per_T)[1][0]
    return 100.0 * (f(row, "e_n") / f(row, "e_n_jkr_undamped") - 1.0)


@check("c3-err-0.02")
def _():
    return e_error("0.02")


@check("c3-err-0.005")
def _():
    return e_error("0.005")


@check("c3-err-0.001")
def _():
    return e_error("0.001")


@check("c3-e125-theory")
def _():
    return math.sqrt(1.0 - 1.0 / 1.25**2)


# == chapter 4 ============================================================

@check("c4-fcrit0")
def _():
    return 2.0 * MU_F * agree(pair()["F_C"], tool_pair()["F_C"], 1e-6, "F_C")


@check("c4-fcrit-tension")
def _():
    return MU_F * tool_pair()["F_C"]


@check("c4-twist")
def _():
    p = pair()
    a0 = agree(p["a0"], table_header()["a0"], 1e-6, "a0")
    return 3.0 * math.pi / 16.0 * a0 * 2.0 * MU_F * p["F_C"]


@check("c4-fcrit-5um-ratio")
def _():
    return tool_pair("--radius", "5e-6")["F_C"] / tool_pair()["F_C"]


# == chapter 5 ============================================================

def rolling_limit(r=1e-6):
    p = pair(r, r)
    F_C = agree(p["F_C"], tool_pair("--radius", repr(r))["F_C"], 1e-6, "F_C")
    return 4.0 * F_C * THETA * p["R"]


@check("c5-torque")
def _():
    return rolling_limit()


@check("c5-weight")
def _():
    return mass(1e-6) * G


@check("c5-lever-cm")
def _():
    return rolling_limit() / (mass(1e-6) * G) * 100.0


@check("c5-weight-torque")
def _():
    return mass(1e-6) * G * 1e-6


@check("c5-ratio")
def _():
    return rolling_limit() / (mass(1e-6) * G * 1e-6)


@check("c5-r-equal")
def _():
    r = math.sqrt(9.0 * W * THETA / (8.0 * RHO * G))
    agree(rolling_limit(r), mass(r) * G * r, 1e-6, "torque = weight x r")
    return r * 1e6                                           # um


@check("c5-spring")
def _():
    p = pair()
    return 2.0 * tool_pair()["F_C"] * THETA**2 * p["R"]


@check("c5-spring-share")
def _():
    head = tool_pair()
    return 100.0 * 2.0 * head["F_C"] * THETA**2 * head["R"] / head["dW"]


# == chapter 6 ============================================================

@check("c6-cutoff")
def _():
    return (2e-6 + table_header()["delta_C"] + 0.1e-6) * 1e6   # um


@check("c6-box")
def _():
    r = run("adem-deposit", "N=1", "L=4.2e-6", "-q", "-o", "small_box.h5",
            expect=2)
    m = re.search(r"must be at least [^=]*= ([0-9.e+-]+) m", r.stderr)
    value = float(m.group(1))
    agree(2 * (2e-6 + table_header()["delta_C"] + 0.1e-6), value, 1e-5,
          "the smallest box")
    run("adem-deposit", "N=1", "L=4.3e-6", "-q", "-o", "box_ok.h5")
    return value * 1e6


@check("c6-reuse")
def _():
    dt = deposit("seed=1")["dt"]
    return 0.5 * 0.1e-6 / (0.5 * dt)


# == chapter 7 ============================================================

@check("c7-tosc")
def _():
    return t_osc(pair()) * 1e9


@check("c7-th")
def _():
    p = pair()
    return agree(t_hertz(p, 0.5), f(collide()[1][0], "T_s"), 1e-4,
                 "t_H") * 1e9


@check("c7-dt")
def _():
    return f(collide()[1][0], "dt_s") * 1e9


@check("c7-th10")
def _():
    p = pair()
    return agree(t_hertz(p, 10.0), f(collide("--speed", "10")[1][0], "T_s"),
                 1e-4, "t_H at 10 m/s") * 1e9


@check("c7-dt10")
def _():
    return f(collide("--speed", "10")[1][0], "dt_s") * 1e9


@check("c7-dtmax")
def _():
    T = f(collide()[1][0], "T_s")
    run("adem-collide", "--dt", "%.4e" % (T / 10 * 1.005), "-q", expect=2)
    run("adem-collide", "--dt", "%.4e" % (T / 10 * 0.995), "-q")
    return T / 10 * 1e9


@check("c7-threads")
def _():
    one = deposit("seed=1")
    r = run("adem-deposit", "N=150", "L=1e-5", "threads=2", "-q", "--json",
            "-o", "two_threads.h5")
    two = json.loads(r.stdout)
    for key in ("phi", "Z", "steps", "contacts"):
        if one[key] != two[key]:
            raise RuntimeError("%s: %r on one thread, %r on two"
                               % (key, one[key], two[key]))
    return two["phi"]


# == chapter 8 ============================================================

@check("c8-Ad50")
def _():
    r = run("adem-deposit", "N=1", "r_p=5e-5", "time_limit=1e-6", "-q",
            "--json", "-o", "ad50.h5")
    Ad = json.loads(r.stdout)["Ad"]
    return agree(W / (2 * RHO * 0.5**2 * 5e-5), Ad, 1e-6, "Ad")


@check("c8-Ad-u10")
def _():
    return W / (2 * RHO * 10.0**2 * 1e-6)


def ballistic(*args):
    """A ballistic-limit deposition's JSON summary (restructure=none)."""
    name = "ball_%d.h5" % (abs(hash(args)) % 10**10)
    r = run("adem-deposit", "restructure=none", "threads=1", *args,
            "-q", "--json", "-o", name)
    return json.loads(r.stdout)


@check("c10-ball-contacts")
def _():
    b = ballistic()
    return b["contacts"] + b["wall_contacts"]


@check("c10-ball-Zbed")
def _():
    b = ballistic()
    return agree(2.0 * b["contacts"] / b["N"], b["Z_bed"], 1e-6, "Z_bed")


@check("c10-ball-U10")
def _():
    fast, slow = ballistic("U0=10"), ballistic()
    if fast["phi"] != slow["phi"]:
        raise RuntimeError("phi at U0 = 10 m/s (%r) differs from 0.5 m/s (%r)"
                           % (fast["phi"], slow["phi"]))
    return fast["phi"]


@check("c10-ball-L40")
def _():
    return sum(ballistic("L=4e-5", "N=4000", "seed=%d" % s)["phi"]
               for s in (1, 2, 3)) / 3


@check("c10-ball-L20")
def _():
    return sum(ballistic("seed=%d" % s)["phi"] for s in (1, 2, 3)) / 3


@check("c8-theta-phi")
def _():
    return deposit("seed=1", "theta_crit=0.05")["phi"]


@check("c8-theta-Z")
def _():
    return deposit("seed=1", "theta_crit=0.05")["Z"]


@check("c8-rest-window")
def _():
    return 100 * t_osc(pair()) * 1e6


@check("c8-interval")
def _():
    return (4 * 20e-6 / 0.5) / 50 * 1e6


# == chapter 9 ============================================================

@check("c9-vc-unequal")
def _():
    return agree(pair(1e-6, 1.5e-6)["v_c"],
                 tool_pair("--radius2", "1.5e-6")["v_c"], 1e-6,
                 "v_c of 1 and 1.5 um")


@check("c9-share")
def _():
    return mass(1e-6) / (mass(1e-6) + mass(1.5e-6))


@check("c9-R")
def _():
    return agree(pair(1e-6, 1.5e-6)["R"],
                 tool_pair("--radius2", "1.5e-6")["R"], 1e-6, "R") * 1e6


# == worked numbers of the chapters =======================================

@check("w-FC")
def _():
    return tool_pair()["F_C"]


@check("w-a0")
def _():
    return table_header()["a0"] * 1e6


@check("w-dC")
def _():
    return table_header()["delta_C"] * 1e9


@check("w-dW-break-zero")
def _():
    """U(-1) - U(1.2114): from the resting neck (x = 1) to separation."""
    return P(6.0 ** (-2.0 / 3.0)) - P(1.0)


@check("w-dW")
def _():
    return jkr_energy_loss()


@check("w-table-err")
def _():
    return table_error(1024)


@check("w-alpha-e1")
def _():
    return alpha_fit(1.0)


@check("w-en-default")
def _():
    """e_n = 0.44 for alpha_n = 0.4: the inverse of the fit, by bisection."""
    lo, hi = 0.01, 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if alpha_fit(mid) > 0.4:
            lo = mid
        else:
            hi = mid
    return lo


@check("w-vc")
def _():
    return tool_pair()["v_c"]


@check("w-stick-damped-ms")
def _():
    vc = tool_pair()["v_c"]
    return vc * max(f(r, "v_over_vc") for r in damped_sweep()
                    if r["outcome"] == "stuck")


@check("w-e2")
def _():
    return f(collide("--speed-vc", "2", "--alpha-n", "0", "--mu-f", "0")[1][0],
             "e_n")


@check("w-first-phi")
def _():
    return deposit("seed=1")["phi"]


@check("w-first-Z")
def _():
    return deposit("seed=1")["Z"]


@check("w-first-n")
def _():
    return deposit("seed=1")["n_in_slab"]


@check("w-sleep-FC-weight")
def _():
    """F_C against the weight of one sphere."""
    return tool_pair()["F_C"] / (mass(1e-6) * G)


@check("w-rebound-damped-ms")
def _():
    vc = tool_pair()["v_c"]
    return vc * min(f(r, "v_over_vc") for r in damped_sweep()
                    if r["outcome"] == "rebound")


def high_speed(k):
    rows = collide("--speeds-vc", "10:100:3", "--mu-f", "0",
                   "--dt-per-T", "0.001")[1]
    return f(rows[k], "e_n")


@check("w-e10")
def _():
    return f(collide("--speed-vc", "10")[1][0], "e_n")


@check("w-e32")
def _():
    return high_speed(1)


@check("w-e100")
def _():
    return high_speed(2)


@check("w-share")
def _():
    return mass(1e-6) / (mass(1e-6) + mass(1.5e-6))


# == appendix M (doc/model.md) ============================================

def print_config(*args):
    """adem-deposit's resolved configuration: key -> value (text)."""
    out = {}
    text = run("adem-deposit", "--print-config", *args).stdout
    for line in text.split("\n"):
        m = re.match(r"^([A-Za-z_0-9]+)\s+=\s+(\S+)", line)
        if m:
            out[m.group(1)] = m.group(2)
    return out


@check("m-time-limit")
def _():
    """2 (N interval + H/U0) + 10 rest windows + 4 (2 H/g)^(1/2), in ms,
    against the value adem-deposit resolves."""
    cfg = print_config()
    H, U0 = 4 * 20e-6, 0.5
    interval = agree((H / U0) / 50, float(cfg["release_interval"]), 1e-9,
                     "release_interval")
    window = agree(100 * t_osc(pair()), float(cfg["rest_window"]), 1e-9,
                   "rest_window")
    limit = 2 * (1000 * interval + H / U0) + 10 * window \
        + 4 * math.sqrt(2 * H / G)
    return agree(limit, float(cfg["time_limit"]), 1e-9, "time_limit") * 1e3


@check("m-check-interval")
def _():
    """The protocol's decisions, every 100 steps, in us."""
    return 100 * float(print_config()["dt"]) * 1e6


@check("m-Ad-s2")
def _():
    return W / (2 * RHO * 0.5**2 * 1e-6)


# The reference points of the JKR curve (model §1.3), from their exact forms.
for _name, _value in [("m-d-zero-load", 2 * 6 ** (1 / 3) / 3),
                      ("m-x-touch", (2 / 3) ** (2 / 3)),
                      ("m-x-tension", 2 ** (-2 / 3)),
                      ("m-d-tension", -(3 ** (-2 / 3))),
                      ("m-x-separation", 6 ** (-2 / 3))]:
    check(_name)(lambda v=_value: v)

# The defaults of model §11, written there as `key = value`, against what
# adem-deposit --print-config resolves: exactly (tolerance 0), since a
# default is a value, not a rounded result.
MODEL_DEFAULTS = ["`rho = 2500`", "`r_p = 1e-6`", "`w = 0.030`",
                  "`U0 = 0.5`", "`N = 1000`", "`g = 9.81`", "`E = 1e8`",
                  "`nu = 0.33`", "`mu_f = 0.3`", "`theta_crit = 0.01`",
                  "`alpha_n = 0.4`", "`wall_w = -1`",
                  "`rest_energy_fraction = 1e-6`", "`rest_in_flight = 0.01`",
                  "`seed = 1`", "`sleep = 0`", "`sleep_speed = 0.05`",
                  "`sleep_force = 0.05`", "`sleep_window = 20`"]


def _default_key(text):
    return text.strip("`").split(" = ")[0]


for _text in MODEL_DEFAULTS:
    check("m-default-" + _default_key(_text), tol=0)(
        lambda key=_default_key(_text): float(print_config()[key]))


# The chapters' worked numbers: (file, the exact text, check).  The text
# must occur in the file; its first number is the stated value.
WORKED = [
    ("doc/01-two-spheres.md", "sticking speed is 0.46 m/s", "w-vc"),
    ("doc/01-two-spheres.md", "simulation\ngives 0.864", "w-e2"),
    ("doc/01-two-spheres.md", "$$\\Delta W = 0.935503\\, F_C", "w-dW"),
    ("doc/02-jkr-contact.md", "$F_C = 7.07\\times10^{-8}$ N", "w-FC"),
    ("doc/02-jkr-contact.md", "$a_0 = 0.124$ µm", "w-a0"),
    ("doc/02-jkr-contact.md", "$\\delta_C = 8.4$ nm", "w-dC"),
    ("doc/02-jkr-contact.md", "$U(-1) = 0.935503$", "w-dW"),
    ("doc/02-jkr-contact.md", "costs more, $1.542585\\,F_C\\delta_C$",
     "w-dW-break-zero"),
    ("doc/02-jkr-contact.md", "loses $0.462014\\,F_C\\delta_C$", "c2-load"),
    ("doc/02-jkr-contact.md", "maximum error of $7.0\\times10^{-12}$",
     "w-table-err"),
    ("doc/03-damping.md", "(it gives $3\\times10^{-4}$)", "w-alpha-e1"),
    ("doc/03-damping.md", "corresponds to $e_n = 0.44$", "w-en-default"),
    ("doc/03-damping.md", "rebounds with\n$e_n = 0.565$", "c3-en04"),
    ("doc/03-damping.md", "collision, 0.565 for", "c3-en04"),
    ("doc/03-damping.md", "green curve is at 0.43", "w-e10"),
    ("doc/03-damping.md", "the same collision gives 0.515", "w-e32"),
    ("doc/03-damping.md", "and 0.542", "w-e100"),
    ("doc/03-damping.md", "between $3.60\\,v_c$", "c3-stick-last"),
    ("doc/03-damping.md", "$3.65\\,v_c$", "c3-stick-first"),
    ("doc/03-damping.md", "1.66–1.68 m/s", "w-stick-damped-ms"),
    ("doc/03-damping.md", "–1.68 m/s", "w-rebound-damped-ms"),
    ("doc/03-damping.md", "$v_c = 0.461$ m/s", "w-vc"),
    ("doc/05-rolling.md", "that is $1.4\\times10^{-15}$ N m", "c5-torque"),
    ("doc/05-rolling.md", "$mg = 1.0\\times10^{-13}$ N", "c5-weight"),
    ("doc/05-rolling.md", "lever arm of 1.4 cm", "c5-lever-cm"),
    ("doc/05-rolling.md", "exerts $1.0\\times10^{-19}$ N m",
     "c5-weight-torque"),
    ("doc/05-rolling.md", "$1.4\\times10^{4}$ times", "c5-ratio"),
    ("doc/07-time-integration.md", "$T_\\text{osc} =\n149$ ns", "c7-tosc"),
    ("doc/07-time-integration.md", "$t_H = 93$ ns", "c7-th"),
    ("doc/07-time-integration.md", "$\\mathrm{d}t = 1.85$ ns", "c7-dt"),
    ("doc/07-time-integration.md", "about $7\\times10^5$ times the weight",
     "w-sleep-FC-weight"),
    ("doc/08-deposition-packing.md", "(15 µs for the defaults)",
     "c8-rest-window"),
    ("doc/09-using-adem.md", "$m_1/(m_1 + m_2) = 0.23$", "w-share"),
    ("doc/00-first-ten-minutes.md", "$F_C = 7.07\\times10^{-8}$ N", "w-FC"),
    ("doc/00-first-ten-minutes.md", "$\\delta_C = 8.4$ nm", "w-dC"),
    ("doc/00-first-ten-minutes.md", "$v_c = 0.461$ m/s", "w-vc"),
    ("doc/00-first-ten-minutes.md", "`e_n` of 0.864", "w-e2"),
    ("doc/00-first-ten-minutes.md", "error of $7.0\\times10^{-12}$",
     "w-table-err"),
    ("doc/00-first-ten-minutes.md", "$\\varphi = 0.276$", "w-first-phi"),
    ("doc/00-first-ten-minutes.md", "$Z = 2.81$", "w-first-Z"),
    ("doc/00-first-ten-minutes.md", "over the 104", "w-first-n"),
    ("doc/model.md", "$2\\cdot6^{1/3}/3 = 1.2114137$", "m-d-zero-load"),
    ("doc/model.md", "$(2/3)^{2/3} = 0.7631428$", "m-x-touch"),
    ("doc/model.md", "$2^{-2/3} = 0.6299605$", "m-x-tension"),
    ("doc/model.md", "$-3^{-2/3} = -0.4807499$", "m-d-tension"),
    ("doc/model.md", "$6^{-2/3} = 0.3028534$", "m-x-separation"),
    ("doc/model.md", "maximum error of the force is $7.0\\times10^{-12}$",
     "w-table-err"),
    ("doc/model.md", "$$\\Delta W = 0.935503", "w-dW"),
    ("doc/model.md", "and $0.462014", "c2-load"),
    ("doc/model.md", "$1.542585", "w-dW-break-zero"),
    ("doc/model.md", "default spheres $v_c = 0.461$ m/s", "w-vc"),
    ("doc/model.md", "$3\\times10^{-4}$", "w-alpha-e1"),
    ("doc/model.md", "$e_n = 0.44$", "w-en-default"),
    ("doc/model.md", "$T_\\text{osc} = 149$ ns", "c7-tosc"),
    ("doc/model.md", "$t_H = 93$ ns", "c7-th"),
    ("doc/model.md", "$\\mathrm{d}t = 1.85$ ns", "c7-dt"),
    ("doc/model.md", "it is 3.2 µs", "c8-interval"),
    ("doc/model.md", "(15 µs for the defaults)", "c8-rest-window"),
    ("doc/model.md", "for the defaults it is 23.0 ms", "m-time-limit"),
    ("doc/model.md", "0.2 µs for the", "m-check-interval"),
    ("doc/model.md", "$Ad = 24$", "m-Ad-s2"),
    ("doc/model.md", "$F_C = 7.07\\times10^{-8}$ N", "w-FC"),
    ("doc/model.md", "$a_0 = 0.124$ µm", "w-a0"),
    ("doc/model.md", "$\\delta_C = 8.4$ nm", "w-dC"),
] + [("doc/model.md", _text, "m-default-" + _default_key(_text))
     for _text in MODEL_DEFAULTS]


# -- reading stated numbers -----------------------------------------------

NUMBER = re.compile(
    r"([-−]?\d+(?:\.\d+)?)"
    r"(?:\s*\\times\s*10\^\{?([-−]?\d+)\}?|[eE]([-+]?\d+))?")
POWER = re.compile(r"10\^\{?([-−]?\d+)\}?")
ANSWER = re.compile(r"\[([^\[\]]+)\]\{\.answer\s+#([A-Za-z0-9_.-]+)\}")


def stated(text):
    """(value, half a unit of the last digit shown) of the first number,
    or of the first after the last '=' if there is one."""
    text = text.replace("\n", " ")
    if "=" in text:                  # "$a_0 = 0.124$ µm": what follows "="
        text = text[text.rindex("=") + 1:]
    m = NUMBER.search(text)
    if not m:
        return None
    if text[m.start():].startswith("10^") and not m.group(2):
        p = POWER.match(text[m.start():])
        e = int(p.group(1).replace("−", "-"))
        return 10.0**e, 0.5 * 10.0**e
    mant = m.group(1).replace("−", "-")
    exp = m.group(2) or m.group(3) or "0"
    exp = int(exp.replace("−", "-"))
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return float(mant) * 10.0**exp, 0.5 * 10.0**(exp - decimals)


def judge(name, text, where, results, verbose):
    if name is None:
        results.append(True)
        return
    if name not in CHECKS:
        print("FAIL %s: %r names no check '%s'" % (where, text, name))
        results.append(False)
        return
    fn, tol = CHECKS[name]
    s = stated(text)
    if s is None:
        print("FAIL %s: no number in %r" % (where, text))
        results.append(False)
        return
    value, half = s
    try:
        computed = fn()
    except Exception as e:          # a tool failed, or a cross-check did
        print("FAIL %s [%s]: %s" % (where, name, e))
        results.append(False)
        return
    allowed = (tol if tol is not None else half) + 1e-9 * abs(computed)
    ok = abs(computed - value) <= allowed
    results.append(ok)
    if verbose or not ok:
        print("%s %s [%s]: stated %s, computed %.6g (allowed %.2g)"
              % ("ok  " if ok else "FAIL", where, name,
                 " ".join(text.split()), computed, allowed))


def main():
    global ROOT, TOOLS, WORK
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", required=True)
    ap.add_argument("--tools", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("-v", "--verbose", action="store_true")
    ap.add_argument("--list", action="store_true",
                    help="print every check's value and exit")
    args = ap.parse_args()
    ROOT, TOOLS = os.path.abspath(args.root), os.path.abspath(args.tools)
    WORK = os.path.abspath(args.work)
    os.makedirs(WORK, exist_ok=True)
    if args.list:
        for name, (fn, _) in CHECKS.items():
            print("%-24s %.10g" % (name, fn()))
        return 0

    results = []
    appendix = os.path.join(ROOT, "doc", "A-solutions.md")
    with open(appendix, encoding="utf-8") as fh:
        text = fh.read()
    used = set()
    for m in ANSWER.finditer(text):
        body, name = m.group(1), m.group(2)
        if name in used:
            print("FAIL doc/A-solutions.md: answer #%s is marked twice" % name)
            results.append(False)
        line = text[:m.start()].count("\n") + 1
        judge(name, body, "doc/A-solutions.md:%d" % line, results,
              args.verbose)
        used.add(name)
    for path, snippet, name in WORKED:
        with open(os.path.join(ROOT, path), encoding="utf-8") as fh:
            chapter = fh.read()
        if snippet not in chapter:
            print("FAIL %s: the text %r is not there (edited? update "
                  "doc/check_numbers.py)" % (path, snippet))
            results.append(False)
            continue
        line = chapter[:chapter.index(snippet)].count("\n") + 1
        judge(name, snippet, "%s:%d" % (path, line), results, args.verbose)
        used.add(name)
    for name in CHECKS:
        if name not in used:
            print("FAIL check '%s' is not used: no answer span or worked "
                  "number names it" % name)
            results.append(False)
    failed = results.count(False)
    print("%d passed, %d failed" % (len(results) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
