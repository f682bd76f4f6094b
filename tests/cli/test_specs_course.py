"""Golden tests of specs in the course's notation (issue 15; teaching review defects 1, 5, 18,
25): the \\cdot of substituted products, a_0 the leading coefficient, typeset table rows with
the % outside the maths, the empty formula column of a system with a zero explained, the
dominant-pole approximation ts ~ 4T beside the exact value."""
from clitest import check, finish, run, run_json

# --- defect 1: products of substituted numbers get \cdot ----------------------------------
code, out, err = run("specs", "4/(s^2+2*s+4)", "--steps", "--format", "latex")
check(code == 0, f"specs latex: {code} {err}")
for line in (r"\zeta &= \frac{a_1}{2 a_0 \omega_n} = \frac{2}{2\cdot 1\cdot 2} = \frac{1}{2}",
             r"\sigma &= \zeta\omega_n = \left(\frac{1}{2}\right)\cdot 2 = 1",
             r"t_s \approx \frac{4}{\zeta\omega_n} &= \frac{4}{\left(\frac{1}{2}\right)\cdot 2} = 4",
             # --- defect 5: a_0 is the leading coefficient, as in the Routh steps
             r"D(s) &= a_0 s^2 + a_1 s + a_2 = ",
             r"\omega_n^2 &= \frac{a_2}{a_0} = 4",
             r"2\zeta\omega_n &= \frac{a_1}{a_0} = 2",
             r"a_1^2 - 4a_0a_2 &= -12",
             # --- defect 25: labels typeset, % outside \text (MathJax 2)
             r"final value $c(\infty)$ & $1$",
             r"$\zeta$ & $\frac{1}{2}$",
             r"$t_r$ (0-100\%) &",
             r"$t_s$ (2\%) &"):
    check(line in out, f"specs 4/(s^2+2s+4) LaTeX: {line!r}")
check("2 1 2" not in out and r"\text{ts" not in out and "zeta wn" not in out,
      "no '2 1 2', no \\text{ts (2\\%)}, no ASCII names")
check("Brent" not in out, "the root finding is a proof step, not a course step")
code, out, err = run("specs", "4/(s^2+2*s+4)", "--steps=proof")
check("Brent" in out, "--steps=proof shows the root finding")

code, out, err = run("specs", "4/(s^2+2*s+4)", "--steps")
for line in ("wn^2 = a2/a0 = 4", "wn = sqrt(4) = 2", "2 zeta wn = a1/a0 = 2",
             "zeta = a1/(2 a0 wn) = 2/(2*1*2) = 1/2", "a1^2 - 4 a0 a2 = -12"):
    check(line in out, f"specs text: {line!r}")
code, out, err = run("specs", "4/(s^2+2*s+4)", "--format", "markdown")
check("| $t_s$ (2%) |" in out and "| $t_d$ |" in out, f"markdown rows: {out}")

# --- defect 18: a zero says why the formula column is empty -------------------------------
j = run_json("specs", "(s+2)/(s^2+2*s+4)")
check("formula" not in j["tp"] and any("formula column is empty" in n and "zero-free" in n
                                       for n in j["notes"]), f"zero note: {j['notes']}")
code, out, err = run("specs", "(s+2)/(s^2+2*s+4)")
check("G(s) has a zero (s = -2)" in out, "the zero named in the text")

# --- defect 18: the dominant pole's ts ~ 4T beside the exact value ------------------------
j = run_json("specs", "6000/((s^2+12*s+100)*(s+0.6))")
ts = j["ts"]
check(ts["approx_general"] == "4*T" and ts["approx"] == "20/3" and abs(ts["value"] - 6.638124577) < 1e-8,
      f"ts ~ 4T = 20/3 beside 6.638: {ts}")
code, out, err = run("specs", "6000/((s^2+12*s+100)*(s+0.6))")
check("4*T = 20/3 = 6.666666667" in out, f"ts row shows 4T: {out}")
code, out, err = run("specs", "6000/((s^2+12*s+100)*(s+0.6))", "--band", "5")
check("3*T = 5 " in out + " " or "3*T = 5" in out, f"5% band: 3T: {out}")

# a dominant complex pair: ts ~ 4/sigma, tp ~ pi/wd, Mp ~ e^(-sigma pi/wd) beside the exact values
j = run_json("specs", "6/((s+3)*(s^2+s+2))")
check(j["ts"]["approx_general"] == "4/sigma" and j["ts"]["approx"] == "8", f"pair ts ~ 4/sigma: {j['ts']}")
check(j["tp"]["approx_general"] == "pi/wd" and abs(j["tp"]["approx_value"] - 2.374820823) < 1e-8,
      f"pair tp ~ pi/wd: {j['tp']}")
check(abs(j["tp"]["value"] - 2.743099311) < 1e-8, "exact tp kept beside")

finish()
