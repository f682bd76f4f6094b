"""numpy sampling (issue 18 item 3): response samples against the exact closed form, the
locus branches against the characteristic polynomial, G(jw) against the coefficients, and
the CLI's CSV against the in-process samples. Run with PYTHONPATH=build/python
(CTest sets it and SDOMAIN_BIN)."""
import os
import subprocess
import sys

import numpy as np

import sdomain

from checks import check, failures  # noqa: E402 - tests/python/checks.py


# ---- response samples = the closed form to 1e-12 -------------------------------------------

try:
    import mpmath
    import sympy
except ImportError:  # SymPy (and its mpmath) are in the setup's packages
    sympy = None

T = sympy.Symbol("t", real=True) if sympy else None


def exact_function(text):
    """The engine's exact c(t) text as a 40-digit mpmath function of t (SymPy parses it)."""
    local = {"t": T, "Heaviside": sympy.Heaviside, "exp": sympy.exp, "sqrt": sympy.sqrt,
             "sin": sympy.sin, "cos": sympy.cos, "sinh": sympy.sinh, "cosh": sympy.cosh}
    expr = sympy.sympify(text.replace("^", "**"), locals=local)
    f = sympy.lambdify(T, expr, modules=[{"Heaviside": lambda x, h0=None: mpmath.mpf(1) if x >= 0 else mpmath.mpf(0)},
                                         "mpmath"])

    def at(t):
        with mpmath.workdps(40):
            return float(f(mpmath.mpf(t)))

    return at


def input_value(name, t):
    return {"step": 1.0, "ramp": t, "parabola": t * t / 2}[name]


# (G, input, t grid): a delay, an underdamped pair, a repeated pole, ramp/parabola e(t),
# an eighth-order system (the benchmark), an imaginary-axis repeated pair (growing t*sin t)
cases = [
    ("exp(-0.5*s)/((s+1)*(s^2+s+4))", "step", np.linspace(0, 12, 20001)),
    ("1/((s+1)^3*(s+2))", "step", np.linspace(0, 15, 30001)),
    ("(s+3)/(s^2+2*s+5)", "ramp", np.arange(0, 10, 0.001)),
    ("10/(s*(s+2))", "parabola", np.linspace(0, 5, 5001)),
    ("1/((s+1)*(s+2)*(s+3)*(s+4)*(s^2+s+1)*(s^2+2*s+5))", "step", np.linspace(0, 16, 1000001)),
    ("1/((s^2+1)^2)", "step", np.linspace(0, 30, 40001)),
    ("2*exp(-1.25*s)*(s+0.5)/((s+0.2)^2*(s^2+0.4*s+9))", "ramp", np.linspace(0, 40, 64001)),
]
if sympy:
    rng = np.random.default_rng(18)
    for G, inp, t in cases:
        r = sdomain.response(G, input=inp)
        c_exact, e_exact = exact_function(r.c_text), exact_function(r.e_text)
        c, e = r.samples(t)
        check(c.dtype == np.float64 and c.shape == t.shape and e.shape == t.shape, f"{G}: shape/dtype")
        # a few dozen points of the grid (the end points, around the delay, random ones)
        idx = np.unique(np.concatenate([[0, 1, 2, len(t) // 2, len(t) - 1], rng.integers(0, len(t), 40)]))
        ce = np.array([c_exact(t[i]) for i in idx])
        ee = np.array([e_exact(t[i]) for i in idx])
        scale = max(1.0, float(np.max(np.abs(ce))))
        err_c = float(np.max(np.abs(c[idx] - ce))) / scale
        err_e = float(np.max(np.abs(e[idx] - ee))) / max(1.0, float(np.max(np.abs(ee))))
        check(err_c <= 1e-12, f"{G} {inp}: uniform c off the closed form by {err_c:.2e}")
        check(err_e <= 1e-12, f"{G} {inp}: uniform e off the closed form by {err_e:.2e}")
        # e = r - c (the error for the input)
        rr = np.array([input_value(inp, ti) for ti in t[idx]])
        check(np.max(np.abs(c[idx] + e[idx] - rr)) <= 1e-12 * max(scale, float(np.max(np.abs(rr)))),
              f"{G}: c + e = r")
        # non-uniform times: the closed form per point
        tn = np.sort(rng.uniform(0, t[-1], 41))
        cn, en = r.samples(tn)
        cne = np.array([c_exact(x) for x in tn])
        ene = np.array([e_exact(x) for x in tn])
        check(np.max(np.abs(cn - cne)) <= 1e-12 * scale, f"{G}: non-uniform c")
        check(np.max(np.abs(en - ene)) <= 1e-12 * max(1.0, float(np.max(np.abs(ene)))), f"{G}: non-uniform e")

# an independent closed form (not the engine's text): 1/(s+1)^2 step = 1 - e^-t - t e^-t
t = np.linspace(0, 20, 200001)
c, e = sdomain.response("1/(s+1)^2").samples(t)
want = 1 - np.exp(-t) - t * np.exp(-t)
check(np.max(np.abs(c - want)) <= 1e-13, f"1/(s+1)^2: {np.max(np.abs(c - want)):.2e}")
check(np.max(np.abs(e - (1 - want))) <= 1e-13, "1/(s+1)^2: e")
# a delay: nothing before T = 1, c(t) = 1 - e^-(t-1) after
c, e = sdomain.response("exp(-s)/(s+1)").samples(np.linspace(0, 5, 501))
tt = np.linspace(0, 5, 501)
want = np.where(tt >= 1, 1 - np.exp(-(tt - 1)), 0.0)
check(np.max(np.abs(c - want)) <= 1e-14, "delay: zero before T, 1 - e^-(t-T) after")

# shapes: a scalar gives floats, a list and a 2-D array keep their shape
r = sdomain.response("1/(s+1)")
c0, e0 = r.samples(1.0)
check(isinstance(c0, float) and abs(c0 - (1 - np.exp(-1))) < 1e-15, "scalar t")
c2, _ = r.samples(np.linspace(0, 1, 12).reshape(3, 4))
check(c2.shape == (3, 4) and abs(c2[2, 3] - (1 - np.exp(-1))) < 1e-15, "2-D t keeps its shape")
check(r.samples([0.0, 0.5])[0].shape == (2,), "list t")

# parameters: a TypeError naming them, or values as keywords; subs= as the CLI's --subs
r = sdomain.response("K/(T*s+1)", assume=["T>0"])
try:
    r.samples([0.0, 1.0])
    check(False, "parameters left: no TypeError")
except TypeError as ex:
    check("K" in str(ex) and "T" in str(ex), f"TypeError names the parameters: {ex}")
c, _ = r.samples(np.array([0.0, 2.0]), K=3, T=2)
check(abs(c[1] - 3 * (1 - np.exp(-1))) < 1e-14, f"keyword values {c}")
c, _ = sdomain.response("K/(s+2)", subs="K=4").samples(np.array([1.0]))
check(abs(c[0] - 2 * (1 - np.exp(-2))) < 1e-14, "subs=")

# the generic result's fields and renderings are kept (notebooks call it so)
r = sdomain.response("1/(T*s+1)", input="ramp", assume=["T>0"])
check(r.output == "t - T + T*exp(-t/T)" and r.final_error == "T", f"fields kept: {r.output} {r.final_error}")
check("c(t)" in r.text() and r._repr_markdown_().startswith("##"), "text() and markdown")
r = sdomain.response("1/(s+1)", samples=5, tmax=4)
check(isinstance(r.json()["samples"]["c"], list), "samples= option kept")
# the notebooks index the report's samples: r.samples["t"] still works beside r.samples(t)
check(r.samples["t"] == [0, 1, 2, 3, 4] and abs(r.samples["c"][1] - (1 - np.exp(-1))) < 1e-15, "samples[...]")
check(np.allclose(r.samples(np.array(r.samples["t"]))[0], r.samples["c"], rtol=0, atol=1e-15), "samples(t) = samples['c']")

# impulses of c(t) cannot be samples
r = sdomain.response("(s+2)/(s+1)", input="impulse")
try:
    r.samples([0.0, 1.0])
    check(False, "impulses: no error")
except sdomain.Unsupported as ex:
    check("impulse" in str(ex), f"impulses named: {ex}")
c, _ = r.samples(np.array([1.0]), impulses="omit")
check(abs(c[0] - np.exp(-1)) < 1e-15, "impulses omitted: the smooth part")

# errors are the package's exceptions
try:
    sdomain.response("1/(s+")
    check(False, "bad input accepted")
except sdomain.ParseError as ex:
    check(ex.column == 6, f"column {ex.column}")

# ---- locus branches --------------------------------------------------------------------------

for G, n in [("K/(s*(s+1)*(s+2))", 3), ("K*(s+2)/(s*(s+1))", 2), ("K*(s+3)/((s+1)*(s^2+4*s+8))", 3)]:
    L = sdomain.locus(G)
    check(L.points.shape == (n, len(L.gains)) and L.points.dtype == np.complex128, f"{G}: shape")
    check(len(L.branches) == n and L.gains.dtype == np.float64 and L.gains[0] == 0, f"{G}: gains from 0")
    check(np.all(np.diff(L.gains) > 0), f"{G}: gains increasing")
    # at K = 0 the branches start at the open-loop poles
    start = np.sort_complex(L.points[:, 0])
    poles = np.sort_complex(np.roots(L.A))
    check(np.max(np.abs(start - poles)) < 1e-9, f"{G}: start at the open-loop poles {start} {poles}")
    # at every gain: the sum of the points is the sum of the closed-loop poles (-a1/a0 of
    # A + K B), and at some gains they are the roots themselves
    B = np.concatenate([np.zeros(len(L.A) - len(L.B)), L.B])
    sums = np.array([-(L.A[1] + K * B[1]) / (L.A[0] + K * B[0]) for K in L.gains])
    check(np.max(np.abs(L.points.sum(axis=0) - sums)) < 1e-7 * max(1, np.max(np.abs(sums))), f"{G}: sums")
    for j in (len(L.gains) // 3, len(L.gains) - 1):
        roots = np.sort_complex(np.roots(L.A + L.gains[j] * B))
        pts = np.sort_complex(L.points[:, j])
        check(np.max(np.abs(roots - pts)) < 1e-6 * max(1, np.max(np.abs(roots))), f"{G}: roots at gain {j}")
    check("asymptotes" in L.keys() and "branches" in L.json(), f"{G}: the report's fields kept")
    # the notebooks read the report's branches as br["points"] ([re, im] pairs): still so
    pts = np.array([complex(x, y) for x, y in L.branches[0]["points"]])
    check(len(pts) > 10 and abs(pts[0] - L.branches[0][0]) < 1e-9, f"{G}: br['points'] as before")

L = sdomain.locus("K*(s+2)/(s*(s+1))", samples=50, kmax=20)
check(len(L.gains) >= 51 and abs(L.gains[-1] - 20) < 1e-12, f"samples/kmax: {len(L.gains)} {L.gains[-1]}")
L = sdomain.locus("K/(s*(s+1))", negative=True)
check(L.gains[-1] < 0, "negative: signed gains")

# ---- frequency evaluation ---------------------------------------------------------------------

w = np.logspace(-2, 2, 2001)
F = sdomain.freq("10*exp(-0.1*s)*(s+1)/(s*(s^2+2*s+10))")
s = 1j * w
want = 10 * np.exp(-0.1 * s) * (s + 1) / (s * (s**2 + 2 * s + 10))
g = F.evaluate(w)
check(g.dtype == np.complex128 and np.max(np.abs(g - want) / np.abs(want)) < 1e-13, "evaluate = G(jw)")
check(np.max(np.abs(F.magnitude_db(w) - 20 * np.log10(np.abs(want)))) < 1e-11, "magnitude_db")
ph = F.phase_deg(w)
diff = (ph - np.degrees(np.angle(want)) + 180) % 360 - 180
check(np.max(np.abs(diff)) < 1e-9, "phase = arg G mod 360")
check(np.max(np.abs(np.diff(ph))) < 10, "phase continuous (no 360 jumps; the delay turns 2.6 deg a step at w = 100)")
check(abs(ph[0] - (-90 + np.degrees(np.arctan(0.01) - np.arctan2(0.02, 10 - 1e-4)) - 0.1 * 0.01 * 180 / np.pi)) < 1e-9,
      f"phase at low w {ph[0]}")
# against the CLI's exact values at given frequencies (1/(s-1): -180 + atan(w))
F = sdomain.freq("1/(s-1)", omega=["1", "2"])
for point in F.at:
    wv = point["omega_value"]
    check(abs(F.phase_deg(wv) - point["phase_deg"]) < 1e-12, f"phase at {wv}: {F.phase_deg(wv)} {point['phase_deg']}")
    check(abs(F.magnitude_db(wv) - point["magnitude_db"]) < 1e-12, "magnitude at a point")
    check(abs(F.evaluate(wv) - complex(point["value_real"], point["value_imag"])) < 1e-15, "value at a point")
F = sdomain.freq("K/(s+1)")
try:
    F.evaluate(w)
    check(False, "symbolic gain: no TypeError")
except TypeError as ex:
    check("K" in str(ex), "TypeError names the gain")
check(abs(F.evaluate(1.0, K=2) - (1 - 1j)) < 1e-15, "gain as a keyword")

# ---- the CLI's CSV = the in-process samples ------------------------------------------------

cli = os.environ.get("SDOMAIN_BIN")
if cli:
    G = "1/((s+1)*(s+2)*(s+3)*(s+4)*(s^2+s+1)*(s^2+2*s+5))"
    p = subprocess.run([cli, "response", G, "--samples", "250001", "--tmax", "16", "--format", "csv"],
                       capture_output=True, text=True, check=True)
    lines = p.stdout.splitlines()
    check(lines[0] == "t,c,e" and len(lines) == 250002, f"CSV rows {len(lines)}")
    data = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])
    t = np.linspace(0, 16, 250001)
    c, e = sdomain.response(G).samples(t)
    check(np.max(np.abs(data[:, 0] - t)) <= 4e-15 * 16, "CSV t")
    check(np.array_equal(data[:, 1], c) and np.array_equal(data[:, 2], e), "CSV c, e = samples (the same numbers)")
else:
    print("SDOMAIN_BIN not set: the CSV comparison is skipped")

# ---- threads: compiling (engine lock) and sampling (no lock, GIL released) from 4 threads ----

from concurrent.futures import ThreadPoolExecutor  # noqa: E402

systems = [f"{k}/((s+1)*(s^2+{k}*s+{k + 3}))" for k in range(1, 9)]
tt = np.linspace(0, 10, 50001)


def job(i):
    G = systems[i % len(systems)]
    c, e = sdomain.response(G).samples(tt)
    L = sdomain.locus(f"K/((s+{i % 3 + 1})*(s^2+2*s+5))", samples=40)
    g = sdomain.freq(G).evaluate(np.array([0.5, 2.0]))
    return c[::997].tolist(), e[-1], L.points[:, -1].tolist(), g.tolist()


serial = [job(i) for i in range(32)]
with ThreadPoolExecutor(4) as pool:
    parallel = list(pool.map(job, range(32)))
check(serial == parallel, "4 threads: the same results as the serial run")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("ok")
