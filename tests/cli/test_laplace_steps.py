"""Golden tests of the Laplace derivations as the course writes them (issue 15, teaching review
defects 2, 6, 9, 10, 12, 13, 15, 25): partial fractions with distinct, repeated, complex and
improper F(s) in text and LaTeX, the names of the transform and the time function, the forward
transform's steps, and the prose mathematics typeset in Markdown and LaTeX."""
from clitest import check, finish, run


def steps(*args):
    code, out, err = run(*args)
    check(code == 0, f"{args}: exit {code} {err}")
    return out


def derivation(out):
    """The part of a text report after its 'Derivation' heading."""
    k = out.find("Derivation\n")
    return out[k:] if k >= 0 else ""


def has_lines(out, lines, what):
    for line in lines:
        check(line in out, f"{what}: missing {line!r}")


def has_none(out, pieces, what):
    for p in pieces:
        check(p not in out, f"{what}: {p!r} should not appear")


# --- defect 10: distinct poles by cover-up, the cancelled form written out ----------------------
F = "(s+3)/((s+1)*(s+2))"
out = steps("ilaplace", F, "--steps")
has_lines(out, [
    "F(s) = (s + 3)/((s + 1)*(s + 2)) = a1/(s + 1) + a2/(s + 2)",
    "Cover-up: multiply F(s) by s + 1, cancel, and put s = -1.",
    "a1 = [(s + 1)*F(s)] at s = -1 = [(s + 3)/(s + 2)] at s = -1 = 2",
    "a2 = [(s + 2)*F(s)] at s = -2 = [(s + 3)/(s + 1)] at s = -2 = -1",
    "F(s) = 2/(s + 1) - 1/(s + 2)",
], "distinct poles")
tex = steps("ilaplace", F, "--steps", "--format", "latex")
has_lines(tex, [
    r"a_{1} &= \left[\left(s + 1\right) F(s)\right]_{s = -1} = \left[\frac{s + 3}{s + 2}\right]_{s = -1} = 2",
    r"a_{2} &= \left[\left(s + 2\right) F(s)\right]_{s = -2} = \left[\frac{s + 3}{s + 1}\right]_{s = -2} = -1",
    r"\textbf{Residue at $s = -1$} Cover-up: multiply $F(s)$ by $s + 1$",
], "distinct poles, LaTeX")

# --- defect 10: a repeated pole by the derivative formula, (s+1)^3 F(s) differentiated ---------
F = "(s^2+2*s+3)/(s+1)^3"
out = steps("ilaplace", F, "--steps")
has_lines(out, [
    "F(s) = (s^2 + 2*s + 3)/(s + 1)^3 = a1/(s + 1) + a2/(s + 1)^2 + a3/(s + 1)^3",
    "a_(m-k) = (1/k!) d^k/ds^k [(s - p)^m F(s)] at s = p",
    "[(s + 1)^3*F(s)] = s^2 + 2*s + 3",
    "d/ds [(s + 1)^3*F(s)] = 2*s + 2",
    "d^2/ds^2 [(s + 1)^3*F(s)] = 2",
    "a3 = [(s + 1)^3*F(s)] at s = -1 = [s^2 + 2*s + 3] at s = -1 = 2",
    "a2 = d/ds [(s + 1)^3*F(s)] at s = -1 = [2*s + 2] at s = -1 = 0",
    "a1 = (1/2!) d^2/ds^2 [(s + 1)^3*F(s)] at s = -1 = (1/2!)[2] at s = -1 = 1",
    "F(s) = 1/(s + 1) + 2/(s + 1)^3",
], "repeated pole")
has_none(derivation(out), ["no differentiation", "truncated series", "s = p + h"], "repeated pole, course steps")
proof = steps("ilaplace", F, "--steps=proof")
check("[check]" in proof and "truncated series" in proof, "repeated pole: the series method is a proof step")
tex = steps("ilaplace", F, "--steps", "--format", "latex")
has_lines(tex, [
    r"\left[\left(s + 1\right)^{3} F(s)\right] &= s^{2} + 2 s + 3",
    r"\frac{d}{ds}\left[\left(s + 1\right)^{3} F(s)\right] &= 2 s + 2",
    r"\frac{d^{2}}{ds^{2}}\left[\left(s + 1\right)^{3} F(s)\right] &= 2",
    r"a_{1} &= \frac{1}{2!}\frac{d^{2}}{ds^{2}}\left[\left(s + 1\right)^{3} F(s)\right]_{s = -1} = "
    r"\frac{1}{2!}\left[2\right]_{s = -1} = 1",
], "repeated pole, LaTeX")

# --- defects 6, 10: a complex pair by comparing coefficients, the square completed cleanly -----
F = "3/(s*(s^2+2*s+5))"
out = steps("ilaplace", F, "--steps")
has_lines(out, [
    "F(s) = 3/(s*(s^2 + 2*s + 5)) = a1/s + (a2*s + a3)/(s^2 + 2*s + 5)",
    "a1 = [s*F(s)] at s = 0 = [3/(s^2 + 2*s + 5)] at s = 0 = 3/5",
    "Compare coefficients",
    "3 = a1*(s^2 + 2*s + 5) + (a2*s + a3)*s",
    "s^2: a1 + a2 = 0",
    "s^1: 2*a1 + a3 = 0",
    "s^0: 5*a1 = 3",
    "a2 = -3/5,  a3 = -6/5",
    "s^2 + 2*s + 5 = (s + 1)^2 + 2^2",
    "-(3/5)*(s + 2)/(s^2 + 2*s + 5) = -(3/5)*(s + 1)/((s + 1)^2 + 2^2) - (3/10)*2/((s + 1)^2 + 2^2)",
    "  F(s) = 3/(5*s) - (3/5)*(s + 2)/(s^2 + 2*s + 5)\n",
    "the roots are -1 ± 2j",
], "complex pair")
d = derivation(out)
has_none(d, ["-1*", "+ -", "3/10*2", "extended Euclid", "modulo", "2*I"], "complex pair, course steps")
proof = steps("ilaplace", F, "--steps=proof")
check("extended Euclid" in proof, "complex pair: Euclid is a proof step")
tex = steps("ilaplace", F, "--steps", "--format", "latex")
has_lines(tex, [
    r"3 &= a_{1} \left(s^{2} + 2 s + 5\right) + \left(a_{2} s + a_{3}\right) s",
    r"s^{0}:\quad 5 a_{1} &= 3",
    r"= -\frac{3}{5}\cdot \frac{s + 1}{\left(s + 1\right)^{2} + 2^{2}} - "
    r"\frac{3}{10}\cdot \frac{2}{\left(s + 1\right)^{2} + 2^{2}}",
    r"the roots are $-1 \pm 2j$",
    r"F(s) &= \frac{3}{5 s} - \frac{3}{5}\cdot \frac{s + 2}{s^{2} + 2 s + 5}",
], "complex pair, LaTeX")
check("-1 \\frac" not in tex and "+ -" not in tex, "complex pair, LaTeX: no -1 or + -")

# --- defect 6 on the symbolic second order: the course's line, no -1* or + - -------------------
out = steps("response", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "0<zeta<1", "--assume", "wn>0", "--steps")
d = derivation(out)
has_none(d, ["-1*", "+ -"], "symbolic completed square")
check("a2 = -1,  a3 = -2*" in d, "symbolic pair: the unknowns solved")

# --- defect 9 (improper row), issue 15 item 3: long division, the polynomial part first -------
F = "(s^3+5*s^2+9*s+7)/((s+1)*(s+2))"
out = steps("ilaplace", F, "--steps")
has_lines(out, [
    "1. Long division",
    "The quotient s + 2 is the polynomial part",
    "the remainder s + 3 over the denominator is the proper part",
    "s^3 + 5*s^2 + 9*s + 7 = (s + 2)*(s^2 + 3*s + 2) + s + 3",
    "F(s) = s + 2 + (s + 3)/((s + 1)*(s + 2))",
    "= s + 2 + a1/(s + 1) + a2/(s + 2)",
    "a1 = [(s + 1)*F(s)] at s = -1 = [(s + 3)/(s + 2)] at s = -1 = 2",
    "a2 = [(s + 2)*F(s)] at s = -2 = [(s + 3)/(s + 1)] at s = -2 = -1",
    "  F(s) = s + 2 + 2/(s + 1) - 1/(s + 2)\n",
], "improper")
out = steps("parfrac", F)
check("  F(s) = s + 2 + 2/(s + 1) - 1/(s + 2)\n" in out, f"parfrac: the polynomial part first\n{out}")
tex = steps("ilaplace", F, "--steps", "--format", "latex")
has_lines(tex, [
    r"s^{3} + 5 s^{2} + 9 s + 7 &= \left(s + 2\right)\left(s^{2} + 3 s + 2\right) + s + 3",
    r"F(s) &= s + 2 + \frac{s + 3}{\left(s + 1\right) \left(s + 2\right)}",
    r"F(s) &= s + 2 + \frac{2}{s + 1} - \frac{1}{s + 2}",
    r"($\mathcal{L}^{-1}[s^k] = \delta^{(k)}(t)$)",
], "improper, LaTeX")

# --- defect 13, item 2: names fit the object ---------------------------------------------------
out = steps("ode", "x'' + 2*x' + 5*x = 3", "--steps")
d = derivation(out)
has_lines(d, ["X(s) is a sum of fractions", "a1 = [s*X(s)] at s = 0", "x(t) = 3/5"], "ode names")
has_none(d, ["*F(s)]", "F(s) is a sum", "f(t) ="], "ode names")
out = steps("response", "1/(T*s+1)", "--assume", "T>0", "--steps")
d = derivation(out)
has_lines(d, ["a1 = [s*C(s)] at s = 0", "c(t) = 1 - exp(-t/T)"], "response names")
has_none(d, ["*F(s)]", "f(t) = 1"], "response names")
out = steps("tf", "--ode", "y'' + 3*y' + 2*y = u")
check("G(s) = Y(s)/U(s)" in out and "y(s)/u(s)" not in out, f"tf --ode: Y(s)/U(s)\n{out}")

# --- defects 12, 15: the forward transform's steps --------------------------------------------
out = steps("laplace", "exp(-a*t)", "--steps")
d = derivation(out)
check(d.count("L[exp(-a*t)] = 1/(s + a)") == 1, f"exp(-a*t): the pair once\n{d}")
has_none(d, ["with a = a", "Linearity", "Result"], "exp(-a*t)")
out = steps("laplace", "3*t^2+exp(-t)", "--steps")
check("1. Linearity" in out, "two terms: linearity")
out = steps("laplace", "t*sin(w*t)", "--steps")
d = derivation(out)
check("L[t*sin(t*w)] = -d/ds [w/(s^2 + w^2)] = " in d or "L[t*sin(w*t)] = -d/ds [w/(s^2 + w^2)] = " in d, f"t*sin(w*t): -d/ds written\n{d}")
has_none(d, ["Linearity", "with w = w", "diff(F(s), s, n)", "factorial(n)"], "t*sin(w*t)")
check("(-1)^n d^n/ds^n F(s)" in d, "t*sin(w*t): the theorem as people read it")
out = steps("laplace", "diff(f(t),t)", "--steps")
check("s*F(s) - f(0)" in derivation(out), "abstract derivative: sF(s) - f(0)")
out = steps("laplace", "exp(-a*t)*f(t)", "--steps")
d = derivation(out)
check("F(s + a)" in d and "f(t) = f(t)" not in d and "with a = a" not in d, f"abstract shift: F(s + a)\n{d}")

# --- defects 2, 25: prose mathematics typeset ---------------------------------------------------
md = steps("laplace", "exp(-a*t)*sin(w*t)", "--steps", "--format", "markdown")
check(r"\leftrightarrow" in md and r"\<->" not in md and "<->" not in md, f"markdown pair\n{md}")
md = steps("laplace", "t*sin(w*t)", "--steps", "--format", "markdown")
check(r"(-1)^{n} \frac{d^{n} F(s)}{ds^{n}}" in md and "diff(F(s), s, n)" not in md, "markdown theorem")
tex = steps("laplace", "t*sin(w*t)", "--steps", "--format", "latex")
check("<->" not in tex and "diff(F(s)" not in tex and r"\leftrightarrow" in tex, "latex theorem")
md = steps("ilaplace", "(s^3+5*s^2+9*s+7)/((s+1)*(s+2))", "--steps", "--format", "markdown")
check(r"$\mathcal{L}^{-1}[s^k] = \delta^{(k)}(t)$" in md and "DiracDelta(t, k)" not in md, "markdown impulses")
tex = steps("ilaplace", "(s^3+5*s^2+9*s+7)/((s+1)*(s+2))", "--format", "latex")
has_lines(tex, [r"initial value $f(0^+)$ & does not apply: $F(s)$ is not strictly proper",
                r"as $s \to \infty$", r"final value $f(\infty)$"], "theorem cells")
has_none(tex, ["f(0+)", "s -> oo", "->"], "theorem cells")
check(r"p{0.66\linewidth}" in tex, "the words-only cell wraps (a p column)")

finish()
