"""sdomain.ilaplace in-process (issue 18 items 2 and 3): the result built from the engine's
inverse_result directly equals the ilaplace command's JSON on every ilaplace case of
tests/cases (same f(t), terms, impulses, theorem values and cases, as exact text), its
expressions are sdomain.Expr values, and the command path (steps, errors) still works."""
import glob
import json
import os
import sys

import sdomain

HERE = os.path.dirname(os.path.abspath(__file__))
from checks import check, failures  # noqa: E402 - tests/python/checks.py


def plain(value):
    """The JSON-comparable form: Exprs as their text, no *_latex twins, no steps."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items() if not k.endswith("_latex") and k not in ("factors", "steps")}
    if isinstance(value, list):
        return [plain(v) for v in value]
    if isinstance(value, sdomain.Expr):
        return value.text
    if isinstance(value, complex):
        return [value.real, value.imag]
    return value


compared = 0
for path in sorted(glob.glob(os.path.join(HERE, "..", "cases", "*.json"))):
    for case in json.load(open(path, encoding="utf-8"))["cases"]:
        args = case["args"]
        if args[0] != "ilaplace" or len(args) != 2:
            continue
        try:
            want = json.loads(sdomain.run("ilaplace", args[1]))
        except sdomain.Error as e:  # a bad-input case: the fast path raises the same
            try:
                sdomain.ilaplace(args[1])
                check(False, f"{args[1]}: no exception (the command says {e})")
            except sdomain.Error as f:
                check((type(f), f.column, str(f)) == (type(e), e.column, str(e)), f"{args[1]}: {f} != {e}")
            continue
        try:
            got = sdomain.ilaplace(args[1])
        except sdomain.Error as e:
            check(False, f"{args[1]}: the fast path raised {e}")
            continue
        a, b = plain(got.json()), plain(want)
        for key in sorted(set(a) | set(b)):
            if key in ("verified", "verify_method"):
                continue
            check(a.get(key) == b.get(key), f"{args[1]}: field {key}: {a.get(key)!r} != {b.get(key)!r}")
        compared += 1
check(compared >= 10, f"at least 10 ilaplace cases compared ({compared})")

# values: Expr with exact equality, float, LaTeX on demand
r = sdomain.ilaplace("3/(s*(s^2+2*s+5))")
check(isinstance(r.result, sdomain.Expr), "result is an Expr")
check(r.result == "3/5 - 3/5*exp(-t)*cos(2*t) - 3/10*exp(-t)*sin(2*t)", f"f(t) = {r.result}")
check(abs(r.result.evalf(t=1) - (0.6 - 0.6 * 0.36787944117144233 * -0.4161468365471424
                                 - 0.3 * 0.36787944117144233 * 0.9092974268256817)) < 1e-14, "f(1)")
check(float(r.final_value) == 0.6 and r.initial_value == 0, "theorem values")
check(r.terms[1]["pole"] == "-1 + 2*I" and r.terms[1]["pole_value"] == complex(-1, 2), "a pole")
check("\\cos" in r.result.latex(), "LaTeX when asked")
check(r._repr_markdown_().startswith("## Inverse Laplace"), "Jupyter shows the derivation")

# cases with parameters, assumptions from a TransferFunction
r = sdomain.ilaplace("1/(s^2+2*zeta*s+1)")
check(r.result is None and len(r.cases) >= 3, "parametric: cases")
G = sdomain.tf("1/(s^2+2*zeta*s+1)", assume=["zeta>1"])
check(sdomain.ilaplace(G).result is not None, "the TransferFunction's assumptions apply")
check(sdomain.ilaplace("1/(s^2+2*zeta*s+1)", assume="zeta>1").result == sdomain.ilaplace(G).result,
      "assume= as a string")

# the command path: steps, constants set aside, errors with their column
check(sdomain.ilaplace("1/(s+1)", steps=True).steps, "steps=True gives the derivation")
check(sdomain.ilaplace("exp(-2*s - 2)/(s+1)").result == "exp(-t)*Heaviside(t - 2)", "a constant factor")
try:
    sdomain.ilaplace("(s+1))/(s+2")
    check(False, "bad input raises")
except sdomain.ParseError as e:
    check(e.column == 6, f"column {e.column}")
try:
    sdomain.ilaplace("exp(2*s)/(s+1)")
    check(False, "a time advance raises")
except sdomain.Unsupported:
    pass

print(f"{compared} cases compared")
print("all passed" if not failures else f"{len(failures)} failed")
sys.exit(1 if failures else 0)
