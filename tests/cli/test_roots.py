"""CLI tests of the poles, zeros and roots of parametric binomials and biquadratics (issue 14
item 5): the JSON lists are never empty for a nonconstant polynomial, they are read back by
SymPy and checked against SymPy's numeric roots at substituted parameter values, the sign
cases hold where their condition does, and a factor without a closed form is null with a note
naming it."""
import re

import sympy as sp

from clitest import check, finish, run, run_json

S = sp.Symbol("s")


def sym(text):
    names = {n: sp.Symbol(n, real=True) for n in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text)}
    names.update({"s": S, "I": sp.I, "pi": sp.pi, "sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos})
    return sp.sympify(text.replace("^", "**"), locals=names)


def values_at(texts, point):
    return [complex(sym(t).subs(point).evalf(30)) for t in texts]


def same_multiset(got, want, tol=1e-9):
    want = list(want)
    for g in got:
        if not want:
            return False
        k = min(range(len(want)), key=lambda i: abs(want[i] - g))
        if abs(want[k] - g) > tol * max(1, abs(g)):
            return False
        want.pop(k)
    return not want


def numeric_roots(poly_text, point):
    p = sp.Poly(sp.expand(sym(poly_text).subs(point)), S)
    return [complex(z) for z in p.nroots(n=30)]


def holds(condition, point):
    lhs, rel, rhs = re.split(r" (>|<) ", condition)
    d = float((sym(lhs) - sym(rhs)).subs(point))
    return d > 0 if rel == ">" else d < 0


POINTS = [(17, 3), (-6, 5), (23, -7), (-31, -2)]  # tenths, for up to two parameters

# (command, expression, which list, the polynomial it solves)
QUOTED = [
    ("k/(s^4-k)", "poles", "s^4-k"),
    ("(s^3-k)/k", "zeros", "s^3-k"),
    ("(7*s^3+q)/(s-q)", "zeros", "7*s^3+q"),
    ("(r - a1*s^3)/(a0*r+s)", "zeros", "r-a1*s^3"),
]
for expr, key, poly in QUOTED:
    j = run_json("tf", expr)
    roots = j[key]
    degree = sp.Poly(sym(poly), S).degree()
    check(isinstance(roots, list) and len(roots) == degree and j["exact"] is True and j["complete"] is True,
          f"tf {expr}: {key} {roots}")
    cases = j[f"{key}_cases"]
    check(len(cases) == 2, f"tf {expr}: two sign cases {cases}")
    params = sorted(str(x) for x in sym(poly).free_symbols if x != S)
    for pt in POINTS:
        point = {sp.Symbol(n, real=True): sp.Rational(v, 10) for n, v in zip(params, pt)}
        want = numeric_roots(poly, point)
        check(same_multiset(values_at(roots, point), want), f"tf {expr}: {key} at {point}")
        held = [c for c in cases if holds(c["condition"], point)]
        check(len(held) == 1 and same_multiset(values_at(held[0][key], point), want),
              f"tf {expr}: the case that holds at {point}: {held}")

# under an assumption the real form alone
j = run_json("tf", "k/(s^4-k)", "--assume", "k>0")
check(j["poles"] == ["k^(1/4)", "-k^(1/4)", "I*k^(1/4)", "-I*k^(1/4)"] and j["poles_cases"] == [],
      f"k > 0: the real form {j['poles']} {j['poles_cases']}")
j = run_json("tf", "1/(s^3+k)", "--assume", "k>0")
check(j["poles"][0] == "-k^(1/3)" and j["poles_cases"] == [], f"s^3 + k, k > 0: {j['poles']}")

# a parametric biquadratic: the quadratic in s^2
j = run_json("tf", "1/(s^4+a*s^2+b)")
check(len(j["poles"]) == 4, f"biquadratic poles {j['poles']}")
for pt in [(30, 10), (10, 30), (-30, 10), (20, -50)]:
    point = {sp.Symbol("a", real=True): sp.Rational(pt[0], 10), sp.Symbol("b", real=True): sp.Rational(pt[1], 10)}
    check(same_multiset(values_at(j["poles"], point), numeric_roots("s^4+a*s^2+b", point)),
          f"biquadratic poles at {point}")

# no closed form: null with a note naming the factor, never an empty list
j = run_json("tf", "1/((s+1)*(s^3+a*s+1))")
check(j["poles"] is None and j["poles_note"] == "no closed form: the roots of s^3 + a*s + 1"
      and j["poles_unsolved"] == [{"factor": "s^3 + a*s + 1", "multiplicity": 1, "degree": 3}]
      and j["complete"] is False and [d["value"] for d in j["poles_detail"]] == ["-1"],
      f"unsolved cubic: {j['poles']} {j.get('poles_note')}")
code, out, err = run("tf", "1/((s+1)*(s^3+a*s+1))")
check(code == 0 and "-1, no closed form: the roots of s^3 + a*s + 1" in out, f"tf text, unsolved factor {out}")
j = run_json("roots", "s^3+a*s+1")
check(j["roots"] is None and "s^3 + a*s + 1" in j["roots_note"] and j["complete"] is False, f"roots unsolved {j}")

# roots: a binomial is solved (the text never says "no closed form" for it), rational ones exactly
for poly in ("s^3-k", "s^5+3", "s^3-2", "s^6-2"):
    code, out, err = run("roots", poly)
    check(code == 0 and "no closed form" not in out, f"roots {poly}: {out}")
    j = run_json("roots", poly, "--verify")
    check(j["exact"] is True and j["complete"] is True and len(j["roots"]) == sp.Poly(sym(poly), S).degree(),
          f"roots {poly}: {j['roots']}")
    if not sym(poly).free_symbols - {S}:
        check(same_multiset(values_at(j["roots"], {}), numeric_roots(poly, {})) and j["verified"] is True,
              f"roots {poly} against SymPy: {j['roots']}")

finish()
