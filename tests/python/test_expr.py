"""sdomain.Expr and sdomain.Root: canonical text, numeric values, substitution, LaTeX,
exact equality, errors. Run with PYTHONPATH=build/python (CTest sets it)."""
import cmath
import math
import sys
from fractions import Fraction

import sdomain
from sdomain import Expr

from checks import check, failures, raises  # noqa: E402 - tests/python/checks.py



# canonical text, repr, str
e = Expr("K/(s+1)")
check(str(e) == e.text and repr(e) == f"Expr({e.text!r})", f"str/repr {e!r}")
check(e.free_symbols == ("K", "s") and not e.is_number, f"free symbols {e.free_symbols}")
check(Expr("1/2 + 1/3").text == "5/6", f"5/6: {Expr('1/2 + 1/3').text}")
check(Expr(0.1).text == "1/10" and Expr(Fraction(3, 4)).text == "3/4" and Expr(7).text == "7",
      "numbers read exactly")
check(Expr(Expr("2*K")) == Expr("K*2"), "copy and equality")

# numeric values
check(float(Expr("sqrt(2)/2")) == math.sqrt(2) / 2, "float(sqrt(2)/2)")
check(float(Expr("5/6")) == 5 / 6, "float(5/6)")
check(complex(Expr("-1+2*I")) == complex(-1, 2), "complex(-1+2*I)")
check(abs(complex(Expr("exp(I*pi/3)")) - cmath.exp(1j * math.pi / 3)) < 1e-15, "complex(exp(I*pi/3))")
check(raises(TypeError, float, Expr("1+I")) is not None, "float of a complex number raises")
err = raises(TypeError, float, Expr("K*zeta + 1"))
check(err is not None and "K" in str(err) and "zeta" in str(err), f"TypeError names the symbols: {err}")
check(raises(TypeError, complex, Expr("wn^2")) is not None, "complex with a symbol raises")
check(Expr("3").is_number and Expr("pi").is_number, "is_number")

# evalf and subs
check(e.evalf(K=2, s=1) == 1.0, f"evalf(K=2, s=1) = {e.evalf(K=2, s=1)}")
check(Expr("K/(s+1)").evalf(s="I") == Expr("K/(1+I)"), "evalf leaving a symbol gives an Expr")
part = Expr("K*zeta").evalf(K=2)
check(isinstance(part, Expr) and part == Expr("2*zeta"), f"partial evalf {part!r}")
check(Expr("wn^2").evalf({"wn": "1/2"}) == 0.25, "evalf with a dict of exact strings")
check(Expr("s^2+1").evalf(s=1j) == 0, "evalf at s = j is 0")
v = Expr("1/(s+1)").evalf(s=1j)
check(isinstance(v, complex) and abs(v - 1 / (1 + 1j)) < 1e-15, f"complex evalf {v}")
check(Expr("K*s").subs(K=Fraction(1, 2)) == Expr("s/2"), "subs exact")
check(raises(ValueError, Expr("K").evalf, L=1) is not None, "evalf of an unknown name raises")

# LaTeX only when asked
check(Expr("wn^2/(s+zeta)").latex() == "\\frac{\\omega_{n}^{2}}{s + \\zeta}",
      f"latex {Expr('wn^2/(s+zeta)').latex()}")
check(Expr("1/2")._repr_latex_() == "$\\frac{1}{2}$", f"_repr_latex_ {Expr('1/2')._repr_latex_()}")

# exact equality through the engine, hashing on the text
check(Expr("(s+1)^2") == Expr("s^2+2*s+1"), "(s+1)^2 == s^2+2s+1")
check(Expr("1/(s+1) - 1/(s+2)") == "1/((s+1)*(s+2))", "partial fractions equal, with a string")
check(Expr("sqrt(2)") != Expr("1.4142135623730951"), "sqrt(2) is not its float")
check(Expr("1/2") == 0.5 and Expr("K") != Expr("k"), "numbers and case-sensitive names")
check(Expr("s") != "(s" and Expr("s") != [1], "== with no expression is False")
check(len({Expr("s+1"), Expr("1+s"), Expr("s+2")}) == 2, "hash on the canonical text")

# infinity (a DC gain with a pole at 0)
inf = Expr("oo")
check(float(inf) == math.inf and inf.latex() == "\\infty" and str(inf.sympy()) == "oo", "oo")

# SymPy
try:
    import sympy

    K = sympy.Symbol("K", real=True)
    s = sympy.Symbol("s")
    check(sympy.simplify(Expr("K/(s+1)").sympy() - K / (s + 1)) == 0, "sympy(): K real, s complex")
    check(Expr(sympy.Rational(1, 3) + sympy.sqrt(2)) == "1/3 + sqrt(2)", "Expr from SymPy")
except ImportError:
    pass

# errors
err = raises(sdomain.ParseError, Expr, "(s+1))")
check(err is not None and err.column == 6, f"ParseError column: {err and err.column}")
err = raises(sdomain.ParseError, Expr, "1/0")
check(err is not None and err.column == 2, f"division by zero column: {err and err.column}")
check(raises(sdomain.ParseError, Expr, "foo(s)") is not None, "unknown function")

# roots: exact closed forms and numeric approximations
G = sdomain.tf("1/((s^2+2*s+5)*(s+3)^2)")
poles = G.poles()
check(len(poles) == 4 and all(isinstance(p, sdomain.Root) for p in poles), f"poles {poles}")
check(all(p.exact for p in poles) and poles.exact and poles.complete, "exact poles")
want = {complex(-1, 2): 1, complex(-1, -2): 1, complex(-3, 0): 2}
for p in poles:
    match = [w for w in want if abs(complex(p) - w) < 1e-12]
    check(len(match) == 1 and p.multiplicity == want[match[0]], f"pole {p!r} value {p.value}")
    check(p.value == complex(p), "value is complex(r)")
check(sum(1 for p in poles if p == Expr("-3")) == 2, "multiplicity repeated in the list")
# s^5 + s + 1 = (s^2+s+1)(s^3-s^2+1): two exact roots, three numeric ones
z = sdomain.tf("(s^5+s+1)/(s+7)").zeros()
exact = [r for r in z if r.exact]
numeric = [r for r in z if not r.exact]
check(len(exact) == 2 and len(numeric) == 3 and not z.exact, f"exact/numeric zeros {z}")
for r in exact:
    check(abs(complex(r) - complex(-0.5, math.sqrt(3) / 2 * (1 if complex(r).imag > 0 else -1))) < 1e-12,
          f"exact zero {r}")
for r in numeric:
    x = complex(r)
    check(abs(x ** 3 - x ** 2 + 1) < 1e-12, f"numeric zero {r} of s^3-s^2+1")
# a parametric root has no value until the parameter has one
p = sdomain.tf("1/(s+a)").poles()[0]
check(p == Expr("-a") and p.value is None and p.evalf(a=2) == -2.0, f"parametric root {p!r}")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
