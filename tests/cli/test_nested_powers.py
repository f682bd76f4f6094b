"""Regression (issue 14, item 1): nested powers were printed without parentheses.

`sdomain ilaplace "1/((s^2+a^2)*(s^2+b^2))"` printed its a == b case as
sin(t*sqrt(b^2))/(2*b^2^(3/2)) in text and JSON and b^{2}^{\\frac{3}{2}} in LaTeX (a double
superscript). b^2^(3/2) reads back -- in sdomain's parser, in SymPy, in Python -- as
b^(2^(3/2)), not the (b^2)^(3/2) that was meant. Now every case must read back, through SymPy
and through sdomain's own parser, as the true inverse transform; no format may show sqrt(b^2)
(the root of b^2 is |b|, or b under b > 0) or a double superscript."""
import json
import re

import sympy as sp

from clitest import check, finish, run, run_json

T = sp.Symbol("t", positive=True)
S = sp.Symbol("s")
A, B = sp.Symbol("a", real=True), sp.Symbol("b", real=True)
K = sp.Symbol("K", real=True)
NAMES = {"t": T, "s": S, "a": A, "b": B, "K": K}
F = "1/((s^2+a^2)*(s^2+b^2))"

# the true inverse transforms: 1/((s^2+a^2)(s^2+b^2)) = (1/(s^2+a^2) - 1/(s^2+b^2))/(b^2-a^2),
# and for a^2 = b^2, L^-1[1/(s^2+b^2)^2] = (sin(bt) - bt cos(bt))/(2 b^3)
GENERIC = (sp.sin(A * T) / A - sp.sin(B * T) / B) / (B**2 - A**2)
DOUBLE = (sp.sin(B * T) - B * T * sp.cos(B * T)) / (2 * B**3)


def read(text):
    return sp.sympify(text, locals=NAMES)  # the JSON contract: ^ is read as a power


def same(text, want, points):
    got = read(text)
    for pt in points:
        x, y = complex(got.subs(pt).evalf()), complex(want.subs(pt).evalf())
        if abs(x - y) > 1e-9 * max(1, abs(y)):
            return False
    return True


def double_superscript(tex):
    """A superscript group ^{...} (or ^x) directly followed by another ^."""
    i = tex.find("^")
    while i >= 0:
        j = i + 1
        if j < len(tex) and tex[j] == "{":
            depth = 0
            while j < len(tex):
                depth += {"{": 1, "}": -1}.get(tex[j], 0)
                if depth == 0:
                    break
                j += 1
        if j + 1 < len(tex) and tex[j + 1] == "^":
            return True
        i = tex.find("^", i + 1)
    return False


# a power of a power written without parentheses: x^2^(3/2), b^2^3
NESTED_TEXT = re.compile(r"\^(\d+|[A-Za-z_]\w*|\([^()]*\))\^")

generic_points = [{A: 0.7, B: -1.3, T: 0.4}, {A: -1.9, B: 0.6, T: 1.7}, {A: 1.1, B: 2.3, T: 3.2}]
double_points = [{B: 0.7, T: 0.4}, {B: -1.3, T: 1.7}, {B: 2.1, T: 3.2}]

# --- JSON: each case is the true inverse, as SymPy reads it ---------------------------------
j = run_json("ilaplace", F)
cases = j["cases"]
# the cases: a^2 != b^2 (both nonzero), a^2 == b^2 (a double pole pair), and where a pole pair
# meets the origin: b == 0, a == 0, both
EXPECTED = {
    "a != 0 & b != 0 & a^2 != b^2": (GENERIC, generic_points),
    "a != 0 & b != 0 & a^2 == b^2": (DOUBLE, double_points),
    "a != 0 & b == 0": (T / A**2 - sp.sin(A * T) / A**3, [{A: 0.7, T: 0.4}, {A: -1.9, T: 1.7}]),
    "a == 0 & b != 0": (T / B**2 - sp.sin(B * T) / B**3, [{B: 0.7, T: 0.4}, {B: -1.9, T: 1.7}]),
    "a == 0 & b == 0": (T**3 / 6, [{T: 0.4}, {T: 1.7}]),
}
check(sorted(c["condition"] for c in cases) == sorted(EXPECTED),
      f"the cases {[c['condition'] for c in cases]}")
for c in cases:
    cond, res = c["condition"], c["result"]
    check("sqrt(b^2)" not in json.dumps(c) and "sqrt(a^2)" not in json.dumps(c),
          f"{cond}: no sqrt(b^2) in {json.dumps(c)[:300]}")
    check(not NESTED_TEXT.search(json.dumps(c)), f"{cond}: a power of a power without parentheses in {res}")
    check(not double_superscript(c["result_latex"]), f"{cond}: double superscript in {c['result_latex']}")
    if cond not in EXPECTED:
        continue
    want, points = EXPECTED[cond]
    check(same(res, want, points), f"{cond}: {res} is not the inverse transform {want}")
    if want is DOUBLE:
        # the terms: the pole pair +-I*b of multiplicity 2, its time function the same
        for term in c["terms"]:
            check(same(term["time_function"], DOUBLE, double_points), f"{cond}: term {term['time_function']}")
            check(read(term["pole"]) ** 2 + B**2 == 0, f"{cond}: pole {term['pole']} is a root of s^2 + b^2")

# the a == b case as a student reads it (was sin(t*sqrt(b^2))/(2*b^2^(3/2)) - ...)
eq = [c for c in cases if c["condition"].endswith("a^2 == b^2")][0]
check(eq["result"] == "-t*cos(b*t)/(2*b^2) + sin(b*t)/(2*b^3)", f"a == b: {eq['result']}")
check(eq["result_latex"] == "-\\frac{t \\cos\\left(b t\\right)}{2 b^{2}} + \\frac{\\sin\\left(b t\\right)}{2 b^{3}}",
      f"a == b LaTeX: {eq['result_latex']}")

# --- sdomain's own parser reads the printed result back: laplace of it is F with a = b -----
for c in cases:
    if not c["condition"].endswith("a^2 == b^2"):
        continue
    back = run_json("laplace", c["result"])
    got = sp.sympify(back["result"], locals=NAMES)
    want = 1 / (S**2 + B**2) ** 2
    ok = all(abs(complex((got - want).subs({S: sv, B: bv}).evalf())) < 1e-9
             for sv, bv in ((1.5 + 0.5j, 0.7), (0.8 - 1j, -1.3), (2.5, 2.1)))
    check(ok, f"laplace({c['result']}) = {back['result']}, not 1/(s^2 + b^2)^2")

# --- text, LaTeX, Markdown --------------------------------------------------------------------
code, text, err = run("ilaplace", F)
check(code == 0, f"text: exit {code} {err}")
lines = [ln.split("f(t) = ", 1)[1] for ln in text.splitlines() if ln.strip().startswith("f(t) = ")]
check(lines == [c["result"] for c in cases], f"text f(t) lines {lines} are the JSON results")
check("sqrt(b^2)" not in text and not NESTED_TEXT.search(text), "text: no sqrt(b^2), no x^2^(3/2)")
for fmt in ("latex", "markdown"):
    code, out, err = run("ilaplace", F, "--format", fmt)
    check(code == 0, f"{fmt}: exit {code} {err}")
    check("\\sqrt{b^{2}}" not in out and "^{2}^" not in out, f"{fmt}: no \\sqrt{{b^{{2}}}}, no b^{{2}}^{{...}}")
    check(not double_superscript(out), f"{fmt}: a double superscript in the output")
    check("\\frac{\\sin\\left(b t\\right)}{2 b^{3}}" in out, f"{fmt}: the a == b case sin(bt)/(2 b^3)")

# --- sqrt(K^2) is |K|, or K under K > 0, -K under K < 0 (specs: wn = sqrt(K^2)) -----------------
G = "K^2/(s^2+2*s+K^2)"
for assume, wn, zeta, value in (([], "Abs(K)", "1/Abs(K)", sp.Abs(K)), (["--assume", "K>0"], "K", "1/K", K),
                                (["--assume", "K<0"], "-K", "-1/K", -K)):
    sp_ = run_json("specs", G, *assume)
    check(sp_["wn"] == wn and sp_["zeta"] == zeta, f"specs {assume}: wn {sp_['wn']}, zeta {sp_['zeta']}")
    check(read(sp_["wn"]) == value, f"SymPy reads wn = {sp_['wn']} as {value}")
    code, out, err = run("tf", sp_["wn"] + "/(s+1)", "--format", "json")
    check(code == 0 and json.loads(out)["dc_gain"] == wn, f"sdomain reads back wn = {sp_['wn']}: {out[:200]} {err.strip()}")
sp_ = run_json("specs", G)
check(sp_.get("wn_latex", "\\left|K\\right|") == "\\left|K\\right|", f"wn LaTeX {sp_.get('wn_latex')}")

finish()
