"""The SymPy half of the printing property test (issue 14, item 1).

Runs the doctest case "core: printed random trees read back ..." of the unit-test binary with
SDOMAIN_PRINT_CORPUS set, which writes each of its 5000 seeded random trees as printed by the
text printer, with a sample point and the tree's value there. Every text must be read by
SymPy's sympify (the JSON contract of DESIGN.md section 3) as the same function: the same
value at that point. A printer that writes b^2^(3/2) for (b^2)^(3/2) fails here, since SymPy,
like sdomain's parser, reads it as b^(2^(3/2)).

usage: print_round_trip_sympy.py PATH/TO/sdomain_tests
"""
import os
import subprocess
import sys
import tempfile

import sympy as sp

TESTS = sys.argv[1] if len(sys.argv) > 1 else "build/sdomain_tests"
CASE = "core: printed random trees read back*"

REAL = {n: sp.Symbol(n, real=True) for n in ("a", "b", "c", "t")}
S = sp.Symbol("s")
NAMES = dict(REAL, s=S)


def read(text):
    # the JSON contract: ^ for powers (sympify's convert_xor), pi, I, Abs, Heaviside
    return sp.sympify(text, locals=NAMES)


def point(shown):
    # name=value;...;s=re,im with decimal values (n/8, exact)
    at = {}
    for item in shown.split(";"):
        name, value = item.split("=")
        if name == "s":
            re, im = value.split(",")
            at[S] = sp.Float(re, 30) + sp.I * sp.Float(im, 30)
        else:
            at[NAMES[name]] = sp.Float(value, 30)
    return at


def main():
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "corpus.tsv")
        env = dict(os.environ, SDOMAIN_PRINT_CORPUS=path)
        p = subprocess.run([TESTS, "-tc=" + CASE], env=env, capture_output=True, text=True, timeout=300)
        if p.returncode != 0:
            print(p.stdout[-4000:], p.stderr[-2000:])
            print("FAIL the unit test itself failed")
            return 1
        with open(path, encoding="utf-8") as f:
            lines = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    if len(lines) < 5000:
        print(f"FAIL only {len(lines)} printed trees (5000 expected)")
        return 1
    failures = 0
    for text, shown, re, im in lines:
        want = complex(float(re), float(im))
        try:
            got = complex(sp.N(read(text).xreplace(point(shown)), 20))
        except (sp.SympifyError, TypeError, ValueError, SyntaxError, ZeroDivisionError) as err:
            failures += 1
            print(f"FAIL sympify cannot read {text!r}: {err}")
            continue
        if abs(got - want) > 1e-9 * max(1.0, abs(want)):
            failures += 1
            print(f"FAIL {text!r} at {shown}: SymPy gives {got}, the tree is {want}")
        if failures >= 20:
            break
    if failures:
        print(f"{failures} failed")
        return 1
    print(f"all {len(lines)} printed trees read back by SymPy")
    return 0


if __name__ == "__main__":
    sys.exit(main())
