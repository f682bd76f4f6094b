"""Golden tests of `sdomain locus --steps` in the course's notation (issue 15; teaching
review defects 2, 9 and 25): the rules 3-7 lines of K/(s(s+1)(s+2)) and K(s+2)/(s^2+2s+3),
the student's factored loop in the headline, mathematics typeset in the prose of LaTeX and
Markdown, break-point tables whose cells stay short."""
import re

from clitest import check, finish, run

COURSE = "K/(s*(s+1)*(s+2))"
DEPARTURE = "K*(s+2)/(s^2+2*s+3)"


def lines_of(out):
    return [l.strip() for l in out.splitlines()]


# --- K/(s(s+1)(s+2)): every rule as the course writes it --------------------------------
code, out, err = run("locus", COURSE, "--steps")
check(code == 0, f"locus --steps: {code} {err}")
got = lines_of(out)
for want in [
    # defect 9: the headline keeps the factored form the student typed
    "G(s)H(s) = K/(s*(s + 1)*(s + 2))",
    "1 + K/(s*(s + 1)*(s + 2)) = 0",
    "A(s) = s*(s + 1)*(s + 2)",
    # rules 4 and 5: asymptotes at +-60 deg and 180 deg through the centroid -1
    "phi_A = (2k + 1)*180 deg/3 = 60 deg, 180 deg, -60 deg",
    "sigma_A = (sum of poles - sum of zeros)/(n - m) = (-3 - 0)/3 = -1",
    # rule 6: dK/ds = 0, the break point -1 + sqrt(3)/3 with K = 2 sqrt(3)/9
    "K = -A(s)/B(s) = -s^3 - 3*s^2 - 2*s",
    "B(s)A'(s) - B'(s)A(s) = 3*s^2 + 6*s + 2 = 0",
    "s = -1 + sqrt(3)/3  (~ -0.42265)",
    "K = 2*sqrt(3)/9  (~ 0.3849)  > 0: on the root locus",
    "s = -1 - sqrt(3)/3  (~ -1.57735)",
    "K = -2*sqrt(3)/9  (~ -0.3849)  < 0: on the complementary root locus",
    # the jw crossing: K = 6 at omega = sqrt(2)
    "A(j*omega) + K*B(j*omega) = (j*omega)^3 + 3*(j*omega)^2 + 2*(j*omega) + K",
    "A(j*omega) + K*B(j*omega) = (K - 3*omega^2) + j*(2*omega - omega^3) = 0",
    "omega = sqrt(2)  (~ 1.41421)",
    "K = 6  (K > 0: the locus crosses here)",
]:
    check(want in got, f"locus --steps shows {want!r}")
check("K/(s^3 + 3*s^2 + 2*s)" not in out, "the headline is not the expanded loop")
# the engine's tracing is a certificate (--steps=proof), not a course step
check("minimum-cost assignment" not in out, "the trace's algorithm is not a course step")
code, proof, err = run("locus", COURSE, "--steps=proof")
check(code == 0 and "minimum-cost assignment" in proof, "--steps=proof shows how the branches were traced")


def test_locus_headline_keeps_the_factored_loop():
    j_out = run("locus", "10*K/((s+1)*(s+4))", "--format", "latex")[1]
    check("\\frac{10 K}{\\left(s + 1\\right) \\left(s + 4\\right)}" in j_out, f"latex headline: {j_out[:300]}")


test_locus_headline_keeps_the_factored_loop()

# --- rule 7: the departure angle at -1 + j sqrt(2), phi written as its sum ----------------
code, out, err = run("locus", DEPARTURE, "--steps")
got = lines_of(out)
for want in [
    "at the pole p = -1 + j*sqrt(2)",
    "angle(1 + j*sqrt(2)) = 54.7356 deg   (from the zero -2)",
    "angle(2*j*sqrt(2)) = 90 deg   (from the pole -1 - j*sqrt(2))",
    "phi = 54.7356 deg - 90 deg = -35.2644 deg",
    "s = -2 - sqrt(3)  (~ -3.73205)",
    "K = 2 + 2*sqrt(3)  (~ 5.4641)  > 0: on the root locus",
    "K = -A(s)/B(s) = -(s^2 + 2*s + 3)/(s + 2)",
]:
    check(want in got, f"departure --steps shows {want!r}")
check("theta = 180 deg + phi = 180 deg - 35.2644 deg = 144.7356 deg" in got, "theta = 180 deg + phi = 144.7356 deg")
check("theta = 180 deg + phi = 180 deg + 35.2644 deg = 215.2644 deg = -144.7356 deg (mod 360 deg)" in got,
      "the other pole's angle brought into (-180, 180]")
check("exactly: theta = (180 - 180*atan(sqrt(2)/2)/pi) deg" in got, "the exact departure angle")
# no stray index j (the imaginary unit) in the multiplicity rule of a simple pole
check("j*360" not in out, "no j*360 deg")


# --- defect 2: LaTeX prose has its mathematics in $...$ -------------------------------------
def derivation_prose(tex):
    """The \\item lines of the derivation (titles and texts), without their align* blocks."""
    return [l for l in tex.splitlines() if l.strip().startswith("\\item")]


code, tex, err = run("locus", DEPARTURE, "--steps", "--format", "latex")
check(code == 0, f"latex: {code} {err}")
prose = "\n".join(derivation_prose(tex))
for want in ["$K < 0$", "$K > 0$", "$K \\to \\infty$", "$dK/ds = 0$", "$A(s) + K B(s) = 0$",
             "$\\sigma_A$", "$\\phi_A$", "$s = j\\omega$", "$\\omega > 0$", "$j\\omega$ axis",
             "$\\theta = 180^\\circ + \\phi \\pmod{360^\\circ}$"]:
    check(want in prose, f"latex prose typesets {want!r}")
for bad in ["\\textless", "\\textgreater", " -> ", " oo", "sigma\\_A", "phi\\_A", "K*B"]:
    check(bad not in prose, f"latex prose has no bare {bad!r}")
check("\\paragraph{Crossings of the $j\\omega$ axis}" in tex, "table caption typeset")

# --- Markdown: maths in $...$, never two pieces run together into $$ -------------------------
code, md, err = run("locus", COURSE, "--steps", "--format", "markdown")
check(code == 0, f"markdown: {code} {err}")
steps_md = [l for l in md.splitlines() if re.match(r"^\d+\. \*\*", l)]
check(len(steps_md) >= 6, f"markdown derivation steps {len(steps_md)}")
for l in steps_md:
    check("$$" not in l, f"no $$ inside a step's prose: {l[:120]}")
    check(" -&gt; " not in l and " oo" not in l and "K &gt;" not in l, f"no ASCII maths in prose: {l[:120]}")
check("$K \\to \\infty$" in md and "$dK/ds = 0$" in md, "markdown prose typesets K -> oo and dK/ds")

# --- defect 25: break-point cells stay short (the decimal in its own column) ----------------
rows = [l for l in md.splitlines() if l.startswith("| $-1 ")]
check(len(rows) == 2, f"break-point rows {rows}")
check("| $-1 + \\frac{\\sqrt{3}}{3}$ | $-0.42265$ | $\\frac{2 \\sqrt{3}}{9}$ | $0.3849$ | on the locus ($K > 0$) |" in md,
      f"break-point row: {rows}")
for r in rows:
    check("\\approx" not in r, f"no (~ ...) inside a table cell: {r}")
check("| $\\sqrt{2}$ | $1.414214$ | $6$ | the locus crosses here |" in md, "jw crossing row")
check("(see (1))" not in md and "see (" not in md.split("### Derivation")[0], "no cell pushed below the table")

# --- review defect 21: --at reads the course's j ---------------------------------------------
for at, want in [("-1+j", "-1 + j"), ("-1+1j", "-1 + j"), ("j*sqrt(2)", "j*sqrt(2)"), ("I*sqrt(2)", "j*sqrt(2)")]:
    code, out, err = run("locus", COURSE, "--at", at)
    check(code == 0 and any(l.split() == ["s0"] + want.split() for l in out.splitlines()), f"--at {at}: {code} {err}")
code, out, err = run("locus", COURSE, "--at", "j*sqrt(2)")
check("|K| by the magnitude criterion  6" in out, f"the magnitude criterion at j*sqrt(2): {out[-400:]}")

finish()
