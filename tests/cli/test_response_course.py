"""Golden tests of the second-order and first-order time response in the course's notation
(issue 15; teaching review defects 5, 9, 14, 17, 25): the four damping cases of
wn^2/(s^2 + 2 zeta wn s + wn^2), c(t) in sigma, wd, s1, s2, the input's own first-order facts,
the final value theorem's hint."""
from clitest import check, finish, run, run_json

STD = "wn^2/(s^2+2*zeta*wn*s+wn^2)"
ASSUME = ("--assume", "zeta>=0", "--assume", "wn>0")

# --- defect 17: zeta = 0 is its own case beside 0 < zeta < 1, zeta = 1, zeta > 1 -------------
code, out, err = run("response", STD, *ASSUME, "--steps")
check(code == 0, f"second order symbolic: exit {code} {err}")
for line in ("Case zeta = 0 (undamped):",
             "c(t) = 1 - cos(wn t)",
             "Case 0 < zeta < 1 (underdamped):",
             "c(t) = 1 - e^(-sigma t) (cos(wd t) + (sigma/wd) sin(wd t))",
             "sigma = zeta wn",
             "wd = wn sqrt(1 - zeta^2)",
             "Case zeta = 1 (critically damped):",
             "c(t) = 1 - e^(-wn t) (1 + wn t)",
             "Case zeta > 1 (overdamped):",
             "c(t) = 1 + wn/(2 sqrt(zeta^2 - 1)) (e^(-s1 t)/s1 - e^(-s2 t)/s2)",
             "s1 = (zeta + sqrt(zeta^2 - 1)) wn",
             "s2 = (zeta - sqrt(zeta^2 - 1)) wn",
             "class                                    zeta = 0: undamped; 0 < zeta < 1: underdamped; "
             "zeta = 1: critically damped; zeta > 1: overdamped",
             "2 zeta wn = a1/a0",
             "wn^2 = a2/a0 = wn^2",
             "a1^2 - 4 a0 a2 = ",
             "4 cases, the course's"):
    check(line in out, f"symbolic second order (text): {line!r}")
# the header names wd for the underdamped case only; no list of poles shared by all cases
check("wd = wn sqrt(1 - zeta^2) (0 < zeta < 1)" in out, "wd labelled with its case")
check("dominant poles" not in out.split("Derivation")[0], "no dominant-pole list over all cases")
check("Case zeta < 1" not in out, "no case 'zeta < 1' that holds zeta = 0")
check("wn = sqrt(wn^2)" not in out, "no identity 'wn = sqrt(wn^2) = wn'")

j = run_json("response", STD, *ASSUME)
cases = [(c["label"], c["class"], c["final_value"]) for c in j["cases"]]
check(cases == [("zeta = 0", "undamped", None), ("0 < zeta < 1", "underdamped", "1"),
                ("zeta = 1", "critically damped", "1"), ("zeta > 1", "overdamped", "1")],
      f"four cases with their final values: {cases}")
check(j["cases"][1]["condition"] == "zeta > 0 & zeta < 1", "condition kept as an assumption")
check(j["cases"][0]["output"] == "1 - cos(t*wn)" or j["cases"][0]["output"] == "1 - cos(wn*t)",
      f"undamped c(t) = 1 - cos(wn t): {j['cases'][0]['output']}")

code, out, err = run("response", STD, *ASSUME, "--steps", "--format", "latex")
for line in (r"Case $\zeta = 0$ (undamped):",
             r"c(t) &= 1 - \cos\omega_n t",
             r"Case $0 < \zeta < 1$ (underdamped):",
             r"c(t) &= 1 - e^{-\sigma t}\left(\cos\omega_d t + \frac{\sigma}{\omega_d}\sin\omega_d t\right)",
             r"c(t) &= 1 - e^{-\omega_n t}\left(1 + \omega_n t\right)",
             r"s_1 &= \left(\zeta + \sqrt{\zeta^2 - 1}\right)\omega_n",
             r"\omega_n^2 &= \frac{a_2}{a_0}",
             r"2\zeta\omega_n &= \frac{a_1}{a_0}",
             r"\omega_d = \omega_n\sqrt{1 - \zeta^2}$ ($0 < \zeta < 1$)",
             r"\text{Case } {0 < \zeta < 1}:\ e(t) &="):
    check(line in out, f"symbolic second order (LaTeX): {line!r}")
check("zeta wn" not in out and "wd = wn" not in out, "no ASCII names in the LaTeX")

# without zeta >= 0 the damping may be negative: no undamped case is split off
j = run_json("response", STD, "--assume", "wn>0")
check(not any(c["class"] == "undamped" for c in j["cases"]), "no zeta = 0 case without zeta >= 0")

# a numeric overdamped system: s1, s2 with their values
code, out, err = run("response", "2/(s^2+3*s+2)")
check("s1 = (zeta + sqrt(zeta^2 - 1)) wn = 2" in out and "s2 = (zeta - sqrt(zeta^2 - 1)) wn = 1" in out,
      f"overdamped s1 = 2, s2 = 1: {out}")

# --- defect 17: the PD example's critical case in the same form, (F + Kd)^2 factored ---------
PD = ("(Kp+Kd*s)/(J*s^2+(F+Kd)*s+Kp)", "--assume", "J>0", "--assume", "F>0", "--assume", "Kp>0",
      "--assume", "Kd>0")
j = run_json("response", *PD)
labels = [c["label"] for c in j["cases"]]
check(len(labels) == 3 and all("(F + Kd)^2" in l and "J*Kp" in l for l in labels)
      and [l[-3:] for l in labels] == ["< 0", "= 0", "> 0"],
      f"PD cases in one form: {labels}")
check([c["class"] for c in j["cases"]] == ["underdamped", "critically damped", "overdamped"],
      "PD cases' classes")

# the transform's own extra case (K = 0: G = 0) keeps its condition; no course form for it
j = run_json("response", "K/(s^2+2*s+K)", "--assume", "K>=0")
check([c["label"] for c in j["cases"]] == ["K < 1 & K != 0", "K < 1 & K = 0", "K = 1", "K > 1"]
      and [c["class"] for c in j["cases"]] == ["overdamped", None, "critically damped", "underdamped"],
      f"K >= 0: cases kept: {[(c['label'], c['class']) for c in j['cases']]}")

# --- defect 17: the FVT refusal names the assumption that would decide it -----------------
code, out, err = run("response", "1/(T*s+1)")
check('add --assume "T>0"' in out, f"FVT hint: {out}")

# --- defect 14: each input its own first-order facts --------------------------------------
code, out, err = run("response", "1/(T*s+1)", "--input", "ramp", "--assume", "T>0")
check(code == 0 and "c(T)" not in out and "initial slope" not in out and "0.632" not in out,
      f"ramp: no step facts: {out}")
check("steady-state lag   T" in out and "final error e(oo)  T" in out, f"ramp: lag T, e(oo) = T: {out}")
code, out, err = run("response", "1/(T*s+1)", "--input", "impulse", "--assume", "T>0")
check(code == 0 and "c(T)" not in out and "initial slope" not in out, f"impulse: no step facts: {out}")
check("c(0+) = K/T (the peak)  1/T" in out, f"impulse: c(0+) = 1/T, the peak: {out}")
code, out, err = run("response", "1/(T*s+1)", "--assume", "T>0")
check("1 - exp(-1) = 0.6321205588" in out and "initial slope" in out, f"step keeps c(T): {out}")
code, out, err = run("response", "1/(T*s+1)", "--input", "ramp", "--assume", "T>0", "--steps")
check(not any(l.strip() == "T = T" for l in out.splitlines()), "no identity 'T = T'")

# Issue 15 item 3 (review defect 9): the headline keeps the pole form the student typed,
# (s + 3/5) with the gain 6000, not GiNaC's (5*s + 3) with 30000; the time-constant form
# 1/(2*s + 1) stays as it is.
code, out, _ = run("response", "6000/((s^2+12*s+100)*(s+0.6))")
check("C(s) = G(s) R(s) = 6000/(s*(s + 3/5)*(s^2 + 12*s + 100))" in out, f"pole form headline: {out[:300]}")
code, out, _ = run("specs", "6000/((s^2+12*s+100)*(s+0.6))", "--format", "latex")
check(r"G(s) &= \frac{6000}{\left(s + \frac{3}{5}\right) \left(s^{2} + 12 s + 100\right)}" in out, "pole form headline (LaTeX)")
code, out, _ = run("response", "1/(2*s+1)")
check("C(s) = G(s) R(s) = 1/(s*(2*s + 1))" in out, f"time-constant form kept: {out[:200]}")
# Review defect 18: the course's impulse specs t0 and c(t0) of an underdamped system, checked
# on the exact response: c'(t0) = 0 at the first peak, and c(t0) is its value.
import sympy as _sp
_t = _sp.Symbol("t", positive=True)
for g in ["4/(s^2+2*s+4)", "8/(s^2+2*s+4)", "10/(s^2+s+10)"]:
    j = run_json("response", g, "--input", "impulse")
    pk = j["identification"]["second_order"]["impulse_peak"]
    c = _sp.sympify(j["output"], locals={"t": _t})
    t0 = _sp.sympify(pk["t0"])
    check(abs(float(_sp.diff(c, _t).subs(_t, t0))) < 1e-12, f"{g}: c'(t0) = 0 at t0 = {pk['t0']}")
    check(abs(float(c.subs(_t, t0)) - pk["c_t0_value"]) < 1e-12, f"{g}: c(t0) = {pk['c_t0']}")
code, out, _ = run("response", "4/(s^2+2*s+4)", "--input", "impulse")
check("first peak t0" in out and "pi*sqrt(3)/9 = 0.6045997881" in out and "2*exp(-pi*sqrt(3)/9) = 1.092586032" in out,
      f"impulse peak fields: {out[:900]}")
finish()
