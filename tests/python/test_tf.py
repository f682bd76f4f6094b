"""sdomain.TransferFunction: construction, arithmetic and feedback against the CLI's tf,
num/den round trips, SymPy round trips on 200+ random rational functions, poles, zeros,
DC gain, evaluation, errors. Run with PYTHONPATH=build/python and SDOMAIN_BIN (CTest sets
both)."""
import cmath
import json
import os
import random
import subprocess
import sys
import time
from fractions import Fraction

import sdomain
from sdomain import Expr, TransferFunction, tf

from checks import check, failures, raises  # noqa: E402 - tests/python/checks.py



BIN = os.environ.get("SDOMAIN_BIN")


def cli_tf(expr, *assume):
    """The CLI's normalised transfer function (its JSON transfer_function field)."""
    argv = [BIN, "tf", expr, "--format", "json"] + [a for c in assume for a in ("--assume", c)]
    p = subprocess.run(argv, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


# --- construction and the canonical text ----------------------------------------------
G = tf("(s+3)/((s+1)*(s+2))")
check(isinstance(G, TransferFunction), "tf returns a TransferFunction")
check(str(G) == "(s + 3)/(s^2 + 3*s + 2)" or tf(str(G)) == G, f"str {G}")
check(repr(G) == f"TransferFunction({str(G)!r})", f"repr {G!r}")
check(tf(str(G)).text == G.text, "the canonical text reads back to itself")
check(tf(G) == G and tf(G) is not G, "tf(G) copies")
check(G.latex().startswith("G(s) = \\frac{s + 3}{s^{2} + 3 s + 2}"), f"latex {G.latex()}")
check(G._repr_latex_() == "$" + G.latex() + "$", "_repr_latex_")
check(G.order == 2 and G.type == 0 and G.relative_degree == 1 and G.is_proper and G.is_strictly_proper,
      "order, type, relative degree, properness")
check(G.dcgain() == Expr("3/2") and float(G.dcgain()) == 1.5, f"dc gain {G.dcgain()!r}")
check([str(p) for p in G.poles()] == ["-1", "-2"] and [str(z) for z in G.zeros()] == ["-3"],
      f"poles {G.poles()} zeros {G.zeros()}")
I1 = tf("K/(s^2*(s+1))")
check(I1.type == 2 and I1.dcgain().text == "oo" and float(I1.dcgain()) == float("inf"), "type 2, dc gain oo")
check(I1.free_symbols == ("K",) and I1.delay is None, "free symbols")
D = tf("exp(-2*s)/(s+1)")
check(D.delay == Expr("2") and tf(str(D)) == D, f"delay {D.delay!r} / {D}")
check(not tf("(s^2+1)/(s+1)").is_proper, "improper")
check(tf("wn^2/(s^2+2*zeta*wn*s+wn^2)", assume=["wn>0"]).assume == ["wn>0"], "assume kept")
check("assume=['K>0']" in repr(tf("K/s", assume=["K>0"])), "repr shows assumptions")

# ODE: Y(s)/U(s)
O = tf(ode="y'' + 3*y' + 2*y = u' + u")
check(O == tf("1/(s+2)"), f"ode tf {O}")
check(len(O.hidden_modes) == 1 and O.hidden_modes[0]["factor"] == "s + 1", f"ode hidden mode {O.hidden_modes}")

check(O.numerator == "s + 1" and O.denominator == "s^2 + 3*s + 2" and O.common_factor == "s + 1",
      "the analysis of an ODE keeps its polynomials (tf --ode), fields as attributes")
A = tf("K/(s*(s+1))", assume=["K>0"]).analysis(steps=True)
check(isinstance(A, sdomain.Result) and A.poles == ["0", "-1"] and A.steps, "analysis() with options")
check(tf("(s+1)/((s+1)*(s+2))").transfer_function == "1/(s + 2)", "a field of the analysis as an attribute")
check(raises(AttributeError, getattr, tf("1/s"), "no_such_field") is not None, "an unknown attribute raises")
import copy
import pickle

P = tf("K/(s+1)", assume=["K>0"])
P.poles()
P.numerator
check(pickle.loads(pickle.dumps(P)) == P and copy.deepcopy(P).assume == ["K>0"] and copy.copy(P).text == P.text,
      "pickle and copy")

# --- arithmetic and feedback against the CLI's tf --------------------------------------
pairs = [
    ("10/(s*(s+2))", "1"), ("1/(s+1)", "1/(s+2)"), ("K/(s*(s+1))", "1"), ("K/(s*(s+1))", "1/(s+5)"),
    ("(s+1)/(s^2+2*s+5)", "(s+3)/(s+4)"), ("wn^2/(s^2+2*zeta*wn*s+wn^2)", "1"),
    ("K*(s+a)/(s*(s+b))", "1/(T*s+1)"), ("(s-1)/(s+2)", "1/(s-1)"), ("1/s^2", "K*(s+1)"),
    ("exp(-s)/(s+1)", "2"), ("(2*s+1)/(3*s^2+s+4)", "5/(s+1/2)"), ("K1/(s+1)", "K2/(s+3)"),
]
for gt, ht in pairs:
    g, h = tf(gt), tf(ht)
    cases = [(lambda: g.feedback(h), f"feedback({gt},{ht})"), (lambda: g * h, f"({gt})*({ht})"),
             (lambda: g + h, f"({gt})+({ht})"), (lambda: g - h, f"({gt})-({ht})"),
             (lambda: sdomain.series(g, h), f"series({gt},{ht})"),
             (lambda: sdomain.parallel(g, h), f"parallel({gt},{ht})"),
             (lambda: g.feedback(h, sign=+1), f"feedback({gt},{ht},+1)"), (lambda: g ** 2, f"({gt})^2"),
             (lambda: -g, f"-({gt})"), (lambda: h / g, f"({ht})/({gt})")]
    if "exp" in gt:  # a delay: products only (a sum of delayed terms is no single G, and a
        # quotient by a delay a time advance); the CLI refuses the same (Unsupported)
        for make, expr in cases[:1]:
            check(isinstance(raises(sdomain.Error, make), sdomain.Unsupported), f"{expr} unsupported")
        cases = [cases[i] for i in (1, 4, 7, 8)]
    for make, expr in cases:
        obj = make()
        want = cli_tf(expr)["transfer_function"]
        check(obj == want and obj.text == tf(want).text, f"{expr}: {obj} vs the CLI's {want}")
# the canonical text is a function of G alone: the same whatever symbols the process made
# before (GiNaC orders terms by hashes that follow symbol creation)
texts = set()
for i in range(30):
    Expr("*".join(f"z{i}_{k}" for k in range(i % 7 + 1)) + "+T*a*K*b")
    texts.add(tf("K*(s+a)/(s*(s+b))").feedback("1/(T*s+1)", sign=+1).text)
    texts.add(tf("(-K*T*s^2 - (K + K*T*a)*s - K*a)/(-T*s^3 - (1 + T*b)*s^2 + (K - b)*s + K*a)").text)
check(len(texts) == 1, f"one canonical text, not {texts}")
check(tf("1/(-T*s+1)").den[0] == Expr("T") and tf("1/(-a*s+1)", assume=["a<0"]).den[0] == Expr("-a"),
      "an undecided leading sign reads positive; a decided one is made positive")
check(sdomain.feedback("10/(s*(s+2))") == "10/(s^2+2*s+10)", "sdomain.feedback with a string")
check(tf("K/(s*(s+1))").feedback() == "K/(s^2+s+K)", "feedback with H = 1")
check(tf("1/(s+1)") ** -2 == "(s+1)^2" and tf("1/(s+1)") ** 0 == 1, "negative and zero powers")
check(raises(TypeError, lambda: tf("1/s") ** 0.5) is not None, "non-integer power raises")
# numbers and strings on either side
g = tf("1/(s+1)")
check(2 * g == "2/(s+1)" and g * 2 == 2 * g and g / 2 == "1/(2*s+2)", "numbers times G")
check(g + 1 == "(s+2)/(s+1)" and 1 - g == "s/(s+1)" and 1 / g == "s+1", "numbers plus G")
check("1/s" * g == "1/(s*(s+1))" and g * "K" == "K/(s+1)", "strings times G")
check(Fraction(1, 2) * g == "1/(2*(s+1))" and 0.5 * g == Fraction(1, 2) * g, "fractions and floats exact")
check(sdomain.series(g, g, g) == g ** 3 and sdomain.parallel(g, g) == 2 * g, "series and parallel of 3 and 2")
# hidden modes: a cancelled unstable pole stays in the loop
P = tf("1/(s-1)")
C = tf("(s-1)/(s+2)")
L = C * P
check(L == "1/(s+2)", f"cancelled product {L}")
hm = L.hidden_modes
check(len(hm) == 1 and hm[0]["factor"] == "s - 1" and hm[0]["stable"] is False and hm[0]["roots"] == ["1"],
      f"hidden mode of the product {hm}")
check(len(L.feedback().hidden_modes) == 1, "the hidden mode stays in the loop built from it")
check(tf("K*(s-1)/((s-1)*(s+2))").hidden_modes[0]["factor"] == "s - 1", "a mode cancelled inside one string")
check(not tf("1/(s+1)").hidden_modes, "no hidden mode")

# --- subs, evaluation -------------------------------------------------------------------
K = tf("K/(s*(s+1))")
check(K.subs(K=2) == "2/(s*(s+1))" and K.subs({"K": "1/2"}) == "1/(2*s*(s+1))", "subs")
check(K.subs(K=0.5) == K.subs(K=Fraction(1, 2)), "subs with a float is exact")
check(raises(sdomain.ParseError, K.subs, L=1) is not None, "subs of a name not in G raises ParseError")
check(abs(g(1j) - 1 / (1 + 1j)) < 1e-15 and abs(g(0) - 1) < 1e-15, "G(s0)")
check(abs(K.evalf(s=1j, K=2) - 2 / (1j * (1j + 1))) < 1e-15, "evalf with parameters")
check(tf("1/(s^2+1)")(1j) == complex("inf"), "G at a pole is inf")
check(abs(D(1j) - cmath.exp(-2j) / (1 + 1j)) < 1e-15, "G(s0) with a delay")
check(raises(TypeError, K, 1j) is not None, "G(s0) with symbols raises TypeError")
try:
    import numpy

    w = numpy.array([0.0, 1.0, 10.0])
    vals = g(1j * w)
    check(isinstance(vals, numpy.ndarray) and numpy.allclose(vals, 1 / (1j * w + 1), rtol=1e-15, atol=0),
          "G over a numpy array")
except ImportError:
    numpy = None

# --- python-control num/den round trips -------------------------------------------------
# The engine cancels common factors and makes a numeric denominator monic (dividing num and
# den by its leading coefficient); a symbolic denominator keeps its coefficients, sign made
# positive where the assumptions decide it.
def as_texts(coeffs):
    return [c.text for c in coeffs]


roundtrips = [
    (([1, 3], [1, 3, 2]), (["1", "3"], ["1", "3", "2"])),
    (([2, 6], [2, 6, 4]), (["1", "3"], ["1", "3", "2"])),  # monic denominator
    (([0.5], [1, 0.25]), (["1/2"], ["1", "1/4"])),  # floats as exact rationals
    (([1, 1], [1, 3, 2]), (["1"], ["1", "2"])),  # (s+1)/((s+1)(s+2)) cancels
    ((["K"], [1, 1, 0]), (["K"], ["1", "1", "0"])),
    ((["K", "K*a"], ["T", 1]), (["K", "K*a"], ["T", "1"])),  # symbolic denominator kept
    (([Fraction(1, 3), 1], [3, 0, 0]), (["1/9", "1/3"], ["1", "0", "0"])),
    (([1], [1, 0.1, 0.01]), (["1"], ["1", "1/10", "1/100"])),
    (([-1, 2], [-1, -1]), (["1", "-2"], ["1", "1"])),  # -s-1 made monic
]
for (n, d), (wn, wd) in roundtrips:
    G = tf(num=n, den=d)
    check(as_texts(G.num) == wn and as_texts(G.den) == wd, f"num/den {n}/{d}: {as_texts(G.num)}/{as_texts(G.den)}")
    check(tf(num=G.num, den=G.den) == G, f"num/den round trip {G}")
if numpy is not None:
    G = tf(num=[1, 3], den=[1, 3, 2])
    check(G.num_array.dtype == float and list(G.num_array) == [1.0, 3.0] and list(G.den_array) == [1.0, 3.0, 2.0],
          "num_array/den_array")
    err = raises(TypeError, lambda: tf(num=["K"], den=[1, 1]).num_array)
    check(err is not None and "K" in str(err), "num_array with symbols raises TypeError")
check(as_texts(tf("0").num) == ["0"] and tf("0").is_strictly_proper, "G = 0")

# --- SymPy round trips on random rational functions -------------------------------------
try:
    import sympy
except ImportError:
    sympy = None
if sympy is not None:
    rng = random.Random(18)
    s = sympy.Symbol("s")
    Ks = sympy.Symbol("K", real=True)

    def coeff():
        r = rng.random()
        if r < 0.6:
            return sympy.Integer(rng.randint(-9, 9))
        return sympy.Rational(rng.randint(-9, 9), rng.randint(1, 9))

    def poly(deg, symbolic):
        p = sum(coeff() * s ** k for k in range(deg))
        lead = coeff()
        while lead == 0:
            lead = coeff()
        p += lead * s ** deg
        if symbolic and rng.random() < 0.5:
            p += Ks * coeff() * s ** rng.randint(0, deg)
        return p

    count = 0
    start = time.time()
    for i in range(220):
        symbolic = i % 3 == 0
        num = poly(rng.randint(0, 5), symbolic)
        den = poly(rng.randint(0, 5), symbolic)
        if den == 0 or sympy.cancel(den) == 0:
            continue
        e = num / den
        G = sdomain.from_sympy(e)
        back = G.sympy()
        ok = sympy.cancel(sympy.together(back - e)) == 0
        check(ok, f"from_sympy round trip {e}: {G}")
        check(tf(str(G)) == G and G == tf(sympy.sstr(e).replace("**", "^")), f"tf(str) equality {e}")
        count += 1
    check(count >= 200, f"{count} SymPy round trips")
    print(f"{count} SymPy round trips in {time.time() - start:.2f} s")
    check(sdomain.from_sympy(Ks / (s * (s + 1))) == "K/(s*(s+1))", "from_sympy with a real K")
    check(sdomain.from_sympy(sympy.exp(-2 * s) / (s + 1)).delay == Expr("2"), "from_sympy with a delay")

# --- roots ------------------------------------------------------------------------------
G = tf("1/((s+1)^2*(s^2+4))")
p = G.poles()
check(len(p) == 4 and [r.multiplicity for r in p].count(2) == 2, f"poles with multiplicity {p}")
check(sorted(complex(r).imag for r in p) == [-2.0, 0.0, 0.0, 2.0], "pole values")
Q = tf("1/(s^3+s+K)")
check(not Q.poles().complete and Q.poles().unsolved[0][0] == Expr("s^3+s+K"), f"unsolved poles {Q.poles().unsolved}")

# --- errors -----------------------------------------------------------------------------
for text, cls, column in [("(s+1))/(s+2", sdomain.ParseError, 6), ("1/0", sdomain.ParseError, 2),
                          ("K/(s+", sdomain.ParseError, 6), ("exp(2*s)/(s+1)", sdomain.Unsupported, None),
                          ("sin(s)", sdomain.ParseError, None), ("1/(t+1)", sdomain.ParseError, 4)]:
    err = raises(sdomain.Error, tf, text)
    check(isinstance(err, cls) and (column is None or err.column == column),
          f"{text}: {type(err).__name__} column {err and err.column}, want {cls.__name__} {column}")
check(raises(sdomain.ParseError, tf, "1/s", assume=["K>"]) is not None, "bad assumption")
check(raises(TypeError, tf) is not None and raises(TypeError, tf, "1/s", num=[1]) is not None, "tf arguments")

# --- str(G) is a valid CLI argument (every command reads it back as the same G) -------
for G in [tf("K/(s*(s+1))").feedback(), tf("exp(-2*s)/(s+1)") * tf("1/(s+3)"), tf(num=[0.5, 1], den=[3, 1, 2]),
          tf("(1/2)/(s+1)"), tf("wn^2/(s^2+2*zeta*wn*s+wn^2)", assume=["0<zeta<1", "wn>0"]), -tf("1/(s-2)")]:
    got = cli_tf(str(G), *G.assume)
    check(G == got["transfer_function"] and got["order"] == G.order and got["type"] == G.type,
          f"the CLI reads str(G) = {G} as {got['transfer_function']}")
    check(len(got["poles"]) == len(G.poles()) and all(p == q for p, q in zip(G.poles(), got["poles"])),
          f"poles of {G} agree with the CLI's")
ode = "y''' + 6*y'' + 11*y' + 6*y = 2*u' + u"
cli_ode = json.loads(subprocess.run([BIN, "tf", "--ode", ode, "--format", "json"], capture_output=True,
                                    text=True).stdout)
check(tf(ode=ode) == cli_ode["transfer_function"] and tf(ode=ode).order == 3, f"ode against tf --ode: {tf(ode=ode)}")

# --- threads: the engine lock serialises; results equal the serial ones -----------------
from concurrent.futures import ThreadPoolExecutor

systems = [tf(f"{k}/(s*(s+{k % 5 + 1})*(s+{k % 3 + 2}))") for k in range(1, 41)]


def work(G):
    L = G.feedback()
    return (L.text, [r.text for r in L.poles()], L.dcgain().text, (2 * G - G).text)


serial = [work(G) for G in systems]
with ThreadPoolExecutor(4) as pool:
    threaded = list(pool.map(work, systems * 2))
check(threaded == serial * 2, "4 threads give the serial results")

# --- speed: one locked engine call per operation ----------------------------------------
g, h = tf("10/(s*(s+2))"), tf("1/(s+5)")
n = 300
t0 = time.perf_counter()
for _ in range(n):
    g.feedback(h)
per_call = (time.perf_counter() - t0) / n
print(f"feedback of small systems: {per_call * 1e6:.0f} us per call")
check(per_call < 5e-3, f"feedback takes {per_call * 1e3:.2f} ms")

check(tf("1/s") != "t+1" and tf("1/s") != "(s" and not (tf("1/s") == object()), "== with no TF is False")

# --- the docstrings' examples -----------------------------------------------------------
import doctest

from sdomain import _expr, _tf

names = {"sdomain": sdomain, "tf": tf, "from_sympy": sdomain.from_sympy, "feedback": sdomain.feedback,
         "Expr": Expr}
for module in (_expr, _tf):
    result = doctest.testmod(module, extraglobs=names)
    check(result.failed == 0 and result.attempted > 0, f"doctests of {module.__name__}: {result}")

# regression (review of issue 18): G(nan) made CLN throw a bare RuntimeError
for bad in (float("nan"), complex(1, float("inf"))):
    try:
        sdomain.tf("1/(s+1)")(bad)
        check(False, f"G({bad}) raises")
    except sdomain.ParseError as e:
        check("finite" in str(e), f"G({bad}): {e}")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
