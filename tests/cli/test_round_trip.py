"""Round trip: every expression string the CLI writes is read back by SymPy's sympify and
by sdomain's own parser, and both readings are the same function."""
import cmath
import json
import random

import sympy as sp

from clitest import check, finish, run, run_json

rng = random.Random(2)
S = sp.Symbol("s")


def sym(text):
    names = {n: sp.Symbol(n, real=True) for n in ("K", "zeta", "wn", "T", "a", "J", "F")}
    names["s"] = S
    return sp.sympify(text.replace("^", "**"), locals=names)


def same(a, b):
    free = sorted((a.free_symbols | b.free_symbols) - {S}, key=str)
    for _ in range(5):
        pt = {x: rng.uniform(0.3, 0.9) for x in free}
        pt[S] = complex(rng.uniform(0.5, 2), rng.uniform(-1, 1))
        x, y = complex(a.subs(pt).evalf()), complex(b.subs(pt).evalf())
        if abs(x - y) > 1e-9 * max(1, abs(x)):
            return False
    return True


inputs = [
    ("tf", "(s+3)/((s+1)*(s+2))"), ("tf", "K/(s*(s+1)*(s+2))"), ("tf", "feedback(10/(s*(s+2)), 1)"),
    ("tf", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "0<zeta<1", "--assume", "wn>0"),
    ("tf", "K/(J*s^2+F*s+K)"), ("tf", "0.6/(s+0.5)"), ("tf", "(s^2+2*s+3)/(s+1)^3"),
    ("roots", "s^5+s+1"), ("roots", "s^4+1"), ("roots", "s^4+2*s^2+3"), ("roots", "(s+1)^3*(s^2+4)"),
    ("roots", "s^2+2*s+3"), ("roots", "T*s^2+s"),
]
for args in inputs:
    j = run_json(*args)
    fields = []
    for key in ("transfer_function", "numerator", "denominator", "dc_gain", "polynomial"):
        if key in j and j[key] != "oo":
            fields.append(j[key])
    fields += j.get("poles", []) + j.get("zeros", []) + j.get("roots", [])
    for text in fields:
        try:
            e = sym(text)
        except Exception as exc:  # noqa: BLE001
            check(False, f"sympify({text!r}) failed: {exc}")
            continue
        # sdomain's own parser reads the same text back: tf of it must be the same function
        code, out, err = run("tf", text, "--format", "json")
        if code != 0:
            check(False, f"sdomain cannot read back {text!r}: {err.strip()}")
            continue
        back = json.loads(out)
        b = sym(back["transfer_function"])
        check(same(e, b), f"round trip of {text!r} gave {back['transfer_function']!r}")

finish()
