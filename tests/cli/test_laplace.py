"""CLI tests of laplace, ilaplace, parfrac, ode and tf --ode: JSON fields with the right
mathematics, exit statuses, the derivation text, round trips of the time functions through
SymPy and sdomain's own parser, and the rules working from any directory."""
import os
import random
import subprocess

import sympy as sp

from clitest import BIN, check, finish, run, run_json

rng = random.Random(4)
T = sp.Symbol("t", positive=True)
S = sp.Symbol("s")


def sym(text, **extra):
    names = {n: sp.Symbol(n, real=True) for n in ("a", "b", "zeta", "wn", "K", "J", "F", "alpha", "w")}
    names.update({"t": T, "s": S, "Heaviside": sp.Heaviside, "DiracDelta": sp.DiracDelta, "I": sp.I, "pi": sp.pi})
    names.update(extra)
    return sp.sympify(text.replace("^", "**"), locals=names)


def same_t(got, want, point=None, times=(0.3, 1.1, 2.9)):
    g, w = sym(got), sym(want)
    pt = dict(point or {})
    for tv in times:
        pt[T] = tv
        x, y = complex(g.subs(pt).evalf()), complex(w.subs(pt).evalf())
        if abs(x - y) > 1e-9 * max(1, abs(y)):
            return False
    return True


def same_s(got, want):
    g, w = sym(got), sym(want)
    for _ in range(4):
        pt = {S: complex(rng.uniform(0.5, 2), rng.uniform(-1, 1))}
        for x in (g.free_symbols | w.free_symbols) - {S}:
            pt[x] = rng.uniform(0.3, 0.9)
        if abs(complex(g.subs(pt).evalf()) - complex(w.subs(pt).evalf())) > 1e-9:
            return False
    return True


# --- ilaplace ---------------------------------------------------------------------------
j = run_json("ilaplace", "(s+3)/((s+1)*(s+2))")
check(j["result"] == "2*exp(-t) - exp(-2*t)", f"ilaplace result {j['result']}")
check([(x["pole"], x["multiplicity"], x["coefficients"]) for x in j["terms"]] == [("-1", 1, ["2"]), ("-2", 1, ["-1"])],
      f"ilaplace terms {j['terms']}")
check(j["exact"] is True and j["cases"] == [], "exact, no cases")
check(j["initial_value"] == "1" and j["final_value"] == "0", "theorems")

j = run_json("ilaplace", "3/(s*(s^2+2*s+5))")
check("I" not in j["result"], f"real form: {j['result']}")
check(same_t(j["result"], "3/5 - 3/10*exp(-t)*sin(2*t) - 3/5*exp(-t)*cos(2*t)"), "complex pair")
pair = [x for x in j["terms"] if x["conjugate"]]
check(len(pair) == 1 and pair[0]["pole"] == "-1 + 2*I", f"the pair {pair}")
check(j["final_value"] == "3/5", "final value 3/5")

j = run_json("ilaplace", "1/(s^2+4)")
check(j["final_value"] is None and j["final_value_note"].startswith("pole at s = ±2j"), f"FVT note {j.get('final_value_note')}")

j = run_json("ilaplace", "1/(s^3+s+1)")
check(j["exact"] is False and j["factors"][0]["factor"] == "s^3 + s + 1", "numeric poles, exact factor kept")
check("I" not in j["result"], "numeric result is real")

j = run_json("ilaplace", "1/((s+a)*(s+b))")
check(j["result"] is None and [c["condition"] for c in j["cases"]] == ["a != b", "a == b"], f"cases {j['cases']}")
check(same_t(j["cases"][1]["result"], "t*exp(-b*t)", {sym("b"): 0.7}), "a == b branch")

j = run_json("ilaplace", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "0<zeta<1", "--assume", "wn>0")
check(j["result"] is not None and j["cases"] == [], "assumptions pick the underdamped form")
check(same_t(j["result"], "wn/sqrt(1-zeta^2)*exp(-zeta*wn*t)*sin(wn*sqrt(1-zeta^2)*t)",
             {sym("zeta"): 0.4, sym("wn"): 2.0}), "underdamped impulse response")
j = run_json("ilaplace", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "zeta>0", "--assume", "wn>0")
check([c["condition"] for c in j["cases"]] == ["zeta < 1", "zeta == 1", "zeta > 1"], f"zeta cases {[c['condition'] for c in j['cases']]}")

j = run_json("ilaplace", "exp(-2*s)/(s+1) + 1/s")
check(same_t(j["result"], "1 + exp(-(t-2))*Heaviside(t-2)"), f"delay {j['result']}")
j = run_json("ilaplace", "(s^3+5*s^2+9*s+7)/((s+1)*(s+2))")
check(j["result"] == "DiracDelta(t, 1) + 2*DiracDelta(t) + 2*exp(-t) - exp(-2*t)", f"impulses {j['result']}")
check(j["initial_value"] is None and "strictly proper" in j["initial_value_note"], "IVT does not apply")

# --- every parametric case is right, the degenerate ones included (issue 14 item 9) -------
import mpmath as mp
import re as _re


def case_valuations(cond, params, rng):
    """Parameter values that satisfy a case condition "x & y & ...": each equality, in order,
    substitutes its first parameter (a == b: a -> b; b^2 == a^2 gives both roots); the others
    are random and the inequalities are checked."""
    parts = []
    for c in (cond.split("&") if cond else []):
        c = c.strip()
        if c.count("<") == 2:
            x, y, z = c.split("<")
            parts += [x + "<" + y, y + "<" + z]
        else:
            parts.append(c)
    base = {p: sp.Rational(rng.randint(3, 17), 7) * rng.choice([1, -1]) for p in params.values()}

    def solve(subs, eqs):
        if not eqs:
            vals = {}
            for p in params.values():
                e = p
                for _ in range(4):
                    e = e.subs(subs)
                vals[p] = e.subs(base)
            return [vals]
        lhs, rhs = (sym(x, **params).subs(subs) for x in eqs[0].split("=="))
        var = sorted((lhs - rhs).free_symbols, key=str)[0]
        out = []
        for sol in sp.solve(sp.Eq(lhs, rhs), var):
            s2 = {k: v.subs(var, sol) for k, v in subs.items()}
            s2[var] = sol
            out += solve(s2, eqs[1:])
        return out

    good = []
    for vals in solve({}, [c for c in parts if "==" in c]):
        ok = True
        for c in parts:
            if "==" in c:
                continue
            if "!=" in c:
                l, r = c.split("!=")
                ok = ok and sp.simplify((sym(l, **params) - sym(r, **params)).subs(vals)) != 0
            else:
                ok = ok and bool(sym(c, **params).subs(vals))
        if ok:
            good.append(vals)
    return good


def cases_are_right(F, *extra):
    """Each case of ilaplace F, at parameter values inside its condition, has the Laplace
    transform F (the defining integral, numerically, at two real s right of the poles)."""
    j = run_json("ilaplace", F, *extra)
    cases = j["cases"] or [{"condition": "", "result": j["result"]}]
    words = set(_re.findall(r"[A-Za-z_][A-Za-z0-9_]*", F + " " + " ".join(c["condition"] for c in cases)))
    params = {n: sp.Symbol(n, real=True) for n in words - {"s", "t", "exp", "sin", "cos", "sinh", "cosh", "sqrt", "I"}}
    Fs = sym(F, **params)
    rng = random.Random(1)
    checked = 0
    for c in cases:
        f = sym(c["result"], **params)
        for _ in range(4):
            for vals in case_valuations(c["condition"], params, rng):
                Fv = sp.together(Fs.subs(vals))
                den = sp.Poly(sp.denom(Fv), S)
                bound = 1 + max([abs(complex(x)) / abs(complex(den.LC())) for x in den.all_coeffs()[1:]] + [0])
                for sv in (bound + 0.5, bound + 1.7):
                    g = sp.lambdify(T, f.subs(vals) * sp.exp(-sv * T), "mpmath")
                    got, want = complex(mp.quad(g, [0, 1, 5, mp.inf])), complex(Fv.subs(S, sv))
                    if abs(got - want) > 1e-8 * max(1, abs(want)):
                        return f"case {c['condition']} at {vals}, s = {sv}: {got} != {want}"
                    checked += 1
    return checked


for F in ["1/((s+a)*(s^2+b^2))", "1/((s^2+a^2)*(s^2+b^2))", "1/((s+a)*(s^2-b^2))", "k/(s*(s+a))",
          "s/((s^2+a^2)*(s^2-b^2))", "1/((s+a)^2*(s^2+b^2))", "1/(s^2*(s^2+b^2)^2)"]:
    r = cases_are_right(F)
    check(isinstance(r, int) and r > 0, f"ilaplace {F}: {r}")
j = run_json("ilaplace", "1/((s+a)*(s^2+b^2))")
check([c["condition"] for c in j["cases"]] == ["b != 0", "b == 0 & a != 0", "b == 0 & a == 0"],
      f"b = 0 is a case: {[c['condition'] for c in j['cases']]}")
check(same_t(j["cases"][1]["result"], "t/a - 1/a^2 + exp(-a*t)/a^2", {sym("a"): 0.7}), "b = 0: t/a - 1/a^2 + e^(-at)/a^2")
check(all(c["conditions"] == [] for c in j["cases"]), "no case relies on an unstated b != 0")
j = run_json("ilaplace", "1/((s^2+a^2)*(s^2+b^2))")
check([c["condition"] for c in j["cases"]] == ["a != 0 & b != 0 & a^2 != b^2", "a != 0 & b != 0 & a^2 == b^2",
                                               "a != 0 & b == 0", "a == 0 & b != 0", "a == 0 & b == 0"],
      f"two quadratics: {[c['condition'] for c in j['cases']]}")
check(same_t(j["cases"][4]["result"], "t^3/6"), "a = b = 0: t^3/6")

# the derivation as the course writes it
code, out, err = run("ilaplace", "(s+3)/((s+1)*(s+2))", "--steps")
check("a1 = [(s + 1)*F(s)] at s = -1 = [(s + 3)/(s + 2)] at s = -1 = 2" in out, "residue line")
code, out, err = run("ilaplace", "(s^2+2*s+3)/(s+1)^3", "--steps")
check("a2 = d/ds [(s + 1)^3*F(s)] at s = -1 = [2*s + 2] at s = -1 = 0" in out and "a1 = (1/2!) d^2/ds^2" in out,
      "derivative formula")
code, out, err = run("ilaplace", "3/(s*(s^2+2*s+5))", "--steps")
check("s^2 + 2*s + 5 = (s + 1)^2 + 2^2" in out, "completing the square")
code, out, err = run("ilaplace", "1/(s^2+1)", "--verify", "--format", "json")
check(code == 0 and '"verified": true' in out, "verify")

# --- bad input ----------------------------------------------------------------------------
code, out, err = run("ilaplace", "sin(s)/s")
check(code == 2 and err.startswith("error:") and "column" in err, f"sin(s)/s: {code} {err}")
code, out, err = run("ilaplace", "exp(2*s)/(s+1)")
check(code == 3 and "time advance" in err, f"exp(2s): {code} {err}")
code, out, err = run("ilaplace", "1/(s*(1-exp(-s)))")
check(code in (2, 3) and err.startswith("error:"), f"periodic: {code} {err}")
code, out, err = run("laplace", "t*tan(t)")
check(code == 3 and "no transform rule covers tan(t)" in err, f"no rule: {code} {err}")
code, out, err = run("laplace", "s*t")
check(code == 2, f"s in laplace: {code}")
code, out, err = run("ode", "x'' + x = 0", "--ic", "x(1)=0")
check(code == 2 and "initial value" in err, f"bad ic: {code} {err}")
code, out, err = run("ode", "x'' + x*x' = 0")
check(code == 3 and "not linear" in err, f"non-linear: {code} {err}")

# --- laplace ------------------------------------------------------------------------------
j = run_json("laplace", "exp(-3*t)*sin(5*t)")
check(same_s(j["result"], "5/((s+3)^2+25)") and j["rules_used"] == ["damped sine"], f"laplace {j['result']}")
j = run_json("laplace", "Heaviside(t-c)")
check(j["result"] is None and [c["condition"] for c in j["cases"]] == ["c >= 0", "c < 0"], "shift cases")
code, out, err = run("laplace", "t*sin(w*t)", "--steps")
check("Property: multiplication by a power of t" in out and "Pair: sine" in out, "laplace steps")

# --- powers and products of sin, cos, sinh, cosh (issue 14 item 10): against SymPy's own
# laplace_transform, with --verify (the defining integral) and the rule named in --steps ------
C = sp.Symbol("c", real=True)
W = {sym("a"): sp.Rational(-3, 4), sym("b"): sp.Rational(5, 3), C: sp.Rational(2, 7), sym("w"): sp.Rational(3, 2)}
for f, rule in [("sin(t)^2", "power reduction of the sine"), ("cos(w*t)^2", "power reduction of the cosine"),
                ("sin(t)^4", "power reduction of the sine"), ("sinh(2*t)^2", "power reduction of the hyperbolic sine"),
                ("cosh(t)^2", "power reduction of the hyperbolic cosine"), ("sin(t)*sin(3*t)", "product of two sines"),
                ("cos(2*t)*sin(t)", "product of a sine and a cosine"),
                ("sinh(t)*cosh(2*t)", "product of a hyperbolic sine and a hyperbolic cosine"),
                ("sin(t)^3*cosh(t)", "hyperbolic cosine beside a sine"),
                ("exp(a*t)*sin(b*t)^2", "power reduction of the sine"),
                ("sinh(t+c)", "hyperbolic sine with a phase"), ("cosh(t+c)", "hyperbolic cosine with a phase")]:
    j = run_json("laplace", f, "--verify", "--steps")
    check(j["result"] is not None and j.get("verified") is True, f"laplace {f} --verify: {j.get('verified')}")
    check(rule in j["rules_used"], f"laplace {f} uses {rule}: {j['rules_used']}")
    check(any(st["title"] == "Identity: " + rule or st["title"] == "Pair: " + rule for st in j["steps"]),
          f"--steps names {rule}")
    # the defining integral of f e^(-st) by mpmath, the parameters at values (SymPy 1.11's own
    # laplace_transform is wrong for sinh(2*t)^2 and cosh(t)^2: s^3 - 16*s^2)
    g = sym(f, c=C).subs(W)
    got = sym(j["result"], c=C).subs(W)
    for sv in (6.3, 7.9):
        want = mp.quad(sp.lambdify(T, g * sp.exp(-sv * T), "mpmath"), [0, 1, 4, mp.inf])
        check(abs(complex(got.subs(S, sv)) - complex(want)) < 1e-10 * max(1, abs(want)),
              f"laplace {f} = {j['result']} at s = {sv}: the integral gives {want}")
    back = run_json("ilaplace", j["combined"], "--assume", "b>0", "--assume", "w>0") if "c" not in f else None
    if back is not None:
        res = back["result"] if back["result"] is not None else back["cases"][0]["result"]
        check(same_t(res, f, {sym("a"): -0.75, sym("b"): 5 / 3, sym("w"): 1.5}), f"ilaplace(laplace({f})) = {res}")
code, out, err = run("laplace", "sin(t)*sin(3*t)", "--steps")
check("sin(3*t)*sin(t) = 1/2*cos(2*t) - 1/2*cos(4*t)" in out, f"the identity's instance in --steps: {out}")
code, out, err = run("laplace", "sin(t)^2", "--format", "latex", "--steps")
check(r"\sin^{2} x &= \frac{1 - \cos 2x}{2}" in out, "the identity in LaTeX")

# a factor free of s is a constant: the round trip of exp(-a*t - b)
j = run_json("laplace", "exp(-a*t-b)")
back = run_json("ilaplace", j["result"])
check(back["result"] == "exp(-a*t - b)" and back["cases"] == [], f"ilaplace(laplace(exp(-a*t-b))) = {back['result']}")
check(same_t(back["result"], "exp(-a*t-b)", {sym("a"): 0.3, sym("b"): 1.2}), "constant factor round trip")
j = run_json("ilaplace", "exp(-2*s-2)/(s+1)")
check(j["result"] == "exp(-t)*Heaviside(t - 2)", f"exp(-2)*exp(-2*s)/(s+1): {j['result']}")
code, out, err = run("ilaplace", "K/(s^2+s+sqrt(K))")
check(code == 3 and "sqrt of a parameter" in err and "column 10" in err, f"a parameter in a pole: {code} {err}")

# --- theorems on an abstract function (issue 14 item 11): the JSON as SymPy reads it equals
# SymPy's own laplace_transform (LaplaceTransform(f(t), t, s) is F(s)); LaTeX as the course ---
from sympy.parsing.sympy_parser import parse_expr, standard_transformations, convert_xor

FN, GN, FC, GC = sp.Function("f"), sp.Function("g"), sp.Function("F"), sp.Function("G")
TT = sp.Symbol("T", positive=True)


def sym_abstract(text):
    names = {"t": T, "s": S, "f": FN, "g": GN, "F": FC, "G": GC, "T": TT, "a": sym("a"), "Heaviside": sp.Heaviside}
    return parse_expr(text, local_dict=names, transformations=standard_transformations + (convert_xor,))


def sympy_transform(f):
    # SymPy's laplace_transform with F(s) for LaplaceTransform(f(t), t, s), f'(0) as it writes it
    L = sp.laplace_transform(f, T, S)
    return L.replace(lambda e: isinstance(e, sp.LaplaceTransform),
                     lambda e: {FN(T): FC(S), GN(T): GC(S)}[e.args[0]].subs(S, e.args[2]))


for f, want_latex in [("diff(f(t), t, 2)", "s^{2} F\\left(s\\right) - s f\\left(0\\right) - f'\\left(0\\right)"),
                      ("t*f(t)", "-\\frac{dF(s)}{ds}"), ("exp(-a*t)*f(t)", "F\\left(s + a\\right)"),
                      ("integral(f(t))", None), ("f(t-T)*Heaviside(t-T)", None), ("diff(g(t), t) + 3*g(t)", None)]:
    j = run_json("laplace", f, "--steps")
    check(j["result"] is not None, f"laplace {f}: {j['result']}")
    got = sym_abstract(j["result"])
    ref = {"diff(f(t), t, 2)": sp.diff(FN(T), T, 2), "t*f(t)": T * FN(T), "exp(-a*t)*f(t)": sp.exp(-sym("a") * T) * FN(T),
           "integral(f(t))": sp.Integral(FN(sp.Symbol("tau")), (sp.Symbol("tau"), 0, T)),
           "f(t-T)*Heaviside(t-T)": FN(T - TT) * sp.Heaviside(T - TT), "diff(g(t), t) + 3*g(t)": sp.diff(GN(T), T) + 3 * GN(T)}[f]
    if f == "integral(f(t))":
        want = FC(S) / S
    elif f == "t*f(t)":
        want = -sp.Derivative(FC(S), S)  # SymPy 1.11 leaves L[t f(t)] unevaluated
    else:
        want = sympy_transform(ref)
    check(sp.simplify(got - want) == 0, f"laplace {f} = {j['result']}, SymPy says {want}")
    if want_latex:
        check(j["result_latex"] == want_latex, f"LaTeX of L[{f}]: {j['result_latex']}")
    check("transform of an abstract function" in j["rules_used"], f"{f}: rules {j['rules_used']}")
    titles = [st["title"] for st in j["steps"]]
    check("Property: transform of an abstract function" in titles and
          any(t.startswith("Property: ") and t != "Property: transform of an abstract function" for t in titles),
          f"--steps names the theorem used for {f}: {titles}")
j = run_json("laplace", "f(t-T)*Heaviside(t-T)")
check(j["conditions"] == ["T >= 0"] and any("T < 0 is left out" in n for n in j["notes"]), f"delay of unknown sign: {j}")
j = run_json("laplace", "f(t-T)*Heaviside(t-T)", "--assume", "T>0", "--verify")
check(j["result"] == "exp(-T*s)*F(s)" and j["conditions"] == [] and j["verified"] is True, f"delay T > 0: {j}")
j = run_json("laplace", "diff(f(t), t, 2)", "--verify")
check(j["verified"] is True and "abstract functions taken as" in j["verify_method"], f"verify with a test function: {j.get('verify_method')}")
code, out, err = run("laplace", "diff(f(t), t, 2)")
check("L[Derivative(f(t), t, 2)] = s^2*F(s) - s*f(0) - Subs(Derivative(f(t), t), t, 0)" in out, f"text form: {out}")
code, out, err = run("laplace", "diff(f(t), t, 2)", "--format", "markdown")
check(r"\mathcal{L}\left[f''\left(t\right)\right] = s^{2} F\left(s\right) - s f\left(0\right) - f'\left(0\right)" in out,
      f"markdown as the course writes it: {out}")
for bad, status, msg in [("F(t)", 2, "'F' is a capital letter"), ("f*f(t)", 2, "'f' is used both"), ("u(t)", 2, "u(t) is the unit step"),
                         ("f(t)^2", 3, "no transform rule covers f(t)^2")]:
    code, out, err = run("laplace", bad)
    check(code == status and err.startswith("error: " + msg), f"laplace {bad}: {code} {err}")

# ode with the right side left abstract: Y(s) in terms of G(s), no y(t)
j = run_json("ode", "y'' + 3*y' + 2*y = g(t)")
check(j["result"] is None and j["transform_name"] == "Y" and "y(t) needs g(t)" in j["result_note"], f"ode abstract: {j}")
check(sp.simplify(sym_abstract(j["transform"]) - GC(S) / (S**2 + 3 * S + 2)) == 0, f"Y(s) = {j['transform']}")
j = run_json("ode", "y'' + 3*y' + 2*y = g(t)", "--ic", "y(0)=1", "--ic", "y'(0)=2")
check(sp.simplify(sym_abstract(j["transform"]) - (S + 5 + GC(S)) / (S**2 + 3 * S + 2)) == 0, f"Y(s) with ICs = {j['transform']}")
code, out, err = run("ode", "y'' + 3*y' + 2*y = g(t)", "--format", "latex")
check(r"Y(s) &= \frac{G\left(s\right)}{s^{2} + 3 s + 2}" in out, f"ode LaTeX: {out}")

# --- parfrac --------------------------------------------------------------------------------
j = run_json("parfrac", "(s^2+2*s+3)/(s+1)^3")
check(j["result"] == "1/(s + 1) + 2/(s + 1)^3", f"parfrac {j['result']}")
j = run_json("parfrac", "3/(s*(s^2+2*s+5))")
check(same_s(j["result"], "3/(5*s) - (3/5*s + 6/5)/(s^2+2*s+5)"), f"parfrac complex {j['result']}")

# --- ode, tf --ode ----------------------------------------------------------------------------
j = run_json("ode", "x'' + 3*x' + 2*x = 0", "--ic", "x(0)=a", "--ic", "x'(0)=b")
check(same_t(j["result"], "(2*a+b)*exp(-t) - (a+b)*exp(-2*t)", {sym("a"): 0.5, sym("b"): -1.2}), "ode free")
check(same_s(j["transform"], "((s+3)*a+b)/(s^2+3*s+2)"), f"ode transform {j['transform']}")
j = run_json("ode", "x' + x = Heaviside(t-c)", "--ic", "x(0)=0")
check(j["result"] is None and len(j["cases"]) == 2, "ode cases from the right side")
code, out, err = run("ode", "x'' + x = 0", "--ic", "x(0)=1", "--verify")
check(code == 0 and "verified" in out.lower(), "ode verify")
j = run_json("tf", "--ode", "y'' + 3*y' + 2*y = u' + u")
check(same_s(j["transfer_function"], "(s+1)/(s^2+3*s+2)"), f"tf --ode {j['transfer_function']}")
check(j["numerator"] == "s + 1" and j["denominator"] == "s^2 + 3*s + 2", f"tf --ode keeps the ODE's polynomials: {j}")
check(j.get("common_factor") == "s + 1" and any("minimal form is 1/(s + 2)" in n for n in j["notes"]),
      f"tf --ode names the shared factor: {j['notes']}")

# --- round trips: the time functions read back by sdomain itself and by SymPy --------------------
for F in ["(s+3)/((s+1)*(s+2))", "3/(s*(s^2+2*s+5))", "1/(s^2+1)^2", "(s+1)/(s^2+2*s-1)", "exp(-s)/(s*(s+2))"]:
    f = run_json("ilaplace", F)["result"]
    back = run_json("laplace", f)
    check(back["result"] is not None and same_s(back["result"], F), f"laplace(ilaplace({F})) = {back['result']}")
    sym(f)  # SymPy reads it

# --- from any directory: the rules are in the binary ------------------------------------------
p = subprocess.run([os.path.abspath(BIN), "laplace", "t^2*exp(-t)", "--format", "json"], capture_output=True,
                   text=True, cwd="/", timeout=60)
check(p.returncode == 0 and '"power of t times exponential"' in p.stdout, f"from /: {p.returncode} {p.stderr}")

finish()
