"""Golden tests of bode (issue 16 item 4): the Bode gain and type, the corners, the
straight-line magnitude and phase (Nise), the resonance and the closed-loop bandwidth,
exact where the polynomial allows; bad input."""
import json
import math

from clitest import check, finish, run, run_json


def slopes(j):
    return [m["slope_db_per_decade"] for m in j["magnitude_asymptotes"]]


# --- 10/(s(s + 10)): K_B = 1, type 1, one pole corner at 10, -20 then -40 dB/decade ----------
j = run_json("bode", "10/(s*(s+10))")
check(j["bode_gain"] == "1" and j["type"] == 1, f"K_B 1, type 1: {j['bode_gain']} {j['type']}")
c = j["corner_frequencies"]
check(len(c) == 1 and c[0]["omega"] == "10" and c[0]["kind"] == "pole" and c[0]["order"] == 1
      and c[0]["factor"] == "real" and c[0]["omega_value"] == 10, f"corner 10: {c}")
check(slopes(j) == [-20, -40], f"slopes -20, -40: {slopes(j)}")
m = j["magnitude_asymptotes"]
check(m[0]["from"] == "0" and m[0]["to"] == "10" and m[1]["to"] == "oo", f"segments 0..10..oo: {m}")
check(abs(m[1]["from_db_value"] + 20) < 1e-12 and m[1]["from_magnitude"] == "1/10", f"level -20 dB at 10: {m[1]}")
check(j["low_frequency_line_db"] == "-20*log(omega)/log(10)", f"low line: {j['low_frequency_line_db']}")
check(run_json("bode", "1000/(s+1)")["low_frequency_line_db"] == "60", "20 log10 1000 = 60 exactly")
check(j["bode_form"] == "1/(s*(1 + s/10))", f"Bode form: {j['bode_form']}")
p = j["phase_asymptotes"]
check([(x["from"], x["to"], x["from_phase_deg"], x["to_phase_deg"], x["slope_deg_per_decade"]) for x in p] ==
      [("0", "1", "-90", "-90", "0"), ("1", "100", "-90", "-180", "-45"), ("100", "oo", "-180", "-180", "0")],
      f"Nise phase: {p}")
bw = j["bandwidth"]
check(bw["computed"] and bw["exact"] and bw["omega"] == "sqrt(-40 + 10*sqrt(17))"
      and bw["equation_in_omega_squared"] == "x^2 + 80*x - 100 = 0", f"bandwidth exact: {bw}")
check(abs(bw["omega_value"] - math.sqrt(10 * math.sqrt(17) - 40)) < 1e-14, "bandwidth value")

# --- 100(s + 1)/(s(s^2 + 4s + 100)): a zero at 1, a pair wn = 10, zeta = 1/5 --------------------
j = run_json("bode", "100*(s+1)/(s*(s^2+4*s+100))")
c = j["corner_frequencies"]
check(j["bode_gain"] == "1" and j["type"] == 1, "K_B 1, type 1")
check([(x["omega"], x["kind"], x["order"], x["factor"], x.get("zeta")) for x in c] ==
      [("1", "zero", 1, "real", None), ("10", "pole", 2, "quadratic", "1/5")], f"corners: {c}")
check(slopes(j) == [-20, 0, -40], f"slopes: {slopes(j)}")
r = j["resonances"]
check(len(r) == 1 and r[0]["omega_r"] == "2*sqrt(23)" and r[0]["M_r"] == "25*sqrt(6)/24",
      f"w_r = 10 sqrt(0.92) = 2 sqrt(23), M_r = 25 sqrt(6)/24: {r}")
w = j["bandwidth"]["omega_value"]
G = lambda s: 100 * (s + 1) / (s * (s * s + 4 * s + 100))
T = abs(G(1j * w) / (1 + G(1j * w)))
check(j["bandwidth"]["exact"] is False and abs(T - 1 / math.sqrt(2)) < 1e-12, f"|T(j w_BW)| = 1/sqrt(2): {T}")

xs = [c["omega_value"] for c in j["bandwidth"]["crossings"]]
check(len(xs) == 3 and all(abs(abs(G(1j * x) / (1 + G(1j * x))) - 1 / math.sqrt(2)) < 1e-12 for x in xs),
      f"the resonant rise crosses -3 dB twice more: {xs}")
check(any("3 times" in n for n in j["notes"]), "the crossings noted")

# --- 1/s^3: -60 dB/decade, phase -270 deg (not +90) ---------------------------------------------
j = run_json("bode", "1/s^3")
check(j["type"] == 3 and slopes(j) == [-60], f"1/s^3: {slopes(j)}")
check(j["low_frequency_phase_deg"] == "-270" and j["high_frequency_phase_deg"] == "-270", "phase -270")
check(j["bandwidth"]["computed"] is False and "not stable" in j["bandwidth"]["note"], "unstable closed loop")

# --- the all-pass (1 - s)/(1 + s): flat, phase 0 -> -180 -----------------------------------------
j = run_json("bode", "(1-s)/(1+s)")
check(slopes(j) == [0, 0] and j["high_frequency_phase_deg"] == "-180" and j["low_frequency_phase_deg"] == "0",
      f"all-pass: {slopes(j)} {j['high_frequency_phase_deg']}")
rhp = [x for x in j["corner_frequencies"] if x["right_half_plane"]]
check(len(rhp) == 1 and rhp[0]["kind"] == "zero" and rhp[0]["bode_factor"] == "1 - s", f"RHP zero: {rhp}")

# --- a symbolic gain is the Bode gain; in a corner it is refused (exit 3) ----------------------
j = run_json("bode", "K/(s*(s+1))")
check(j["bode_gain"] == "K" and j["bode_gain_value"] is None and slopes(j) == [-20, -40], f"K: {j['bode_gain']}")
code, out, err = run("bode", "1/(s*(T*s+1))")
check(code == 3 and "parameter T" in err, f"parameter in a corner: exit {code} {err}")

# --- bad input, delay, undamped pair -------------------------------------------------------------
code, out, err = run("bode", "sin(s)")
check(code == 2, f"not rational: exit {code}")
code, out, err = run("bode", "0")
check(code == 2 and "G = 0" in err, f"G = 0: exit {code} {err}")
code, out, err = run("bode", "1/(s+I)")
check(code == 3 and "complex coefficient" in err, f"complex coefficients: exit {code} {err}")
j = run_json("bode", "exp(-2*s)/(s+1)")
check(j["delay"] == "2" and slopes(j) == [0, -20] and any("delay" in n for n in j["notes"]), "delay noted")
j = run_json("bode", "1/(s^2+4)")
jumps = [x for x in j["phase_asymptotes"] if x.get("jump")]
check(j["corner_frequencies"][0]["zeta"] == "0" and len(jumps) == 1 and jumps[0]["from"] == "2"
      and jumps[0]["to_phase_deg"] == "-180", f"undamped pair jumps at 2: {jumps}")

# --- the bandwidth of each loop against |T(jw)| evaluated directly ------------------------------
for g, f in (("10/(s*(s+10))", lambda s: 10 / (s * (s + 10))),
             ("100*(s+1)/(s*(s^2+4*s+100))", lambda s: 100 * (s + 1) / (s * (s * s + 4 * s + 100))),
             ("1/(4*(s^2+2*s+4))", lambda s: 1 / (4 * (s * s + 2 * s + 4))),
             ("5*(s+2)^2/(s^2*(s+5)^3)", lambda s: 5 * (s + 2) ** 2 / (s ** 2 * (s + 5) ** 3))):
    b = run_json("bode", g)["bandwidth"]
    T = lambda w: abs(f(1j * w) / (1 + f(1j * w)))
    T0 = T(1e-9)
    check(b["computed"] and abs(T(b["omega_value"]) / T0 - 1 / math.sqrt(2)) < 1e-10, f"{g}: bandwidth {b}")

# --- every expression field reads back in SymPy and agrees with its value -----------------------
try:
    import sympy
except ImportError:
    sympy = None
if sympy is not None:
    j = run_json("bode", "-2*s^2*(s+3)/((s-2)*(s^2-s+4))")
    s = sympy.Symbol("s")
    form = sympy.sympify(j["bode_form"])
    check(sympy.simplify(form - sympy.sympify("-2*s^2*(s+3)/((s-2)*(s^2-s+4))")) == 0, f"Bode form = G: {form}")
    for p in j["phase_asymptotes"]:
        v = float(sympy.sympify(p["to_phase_deg"]))
        check(abs(v - p["to_phase_value"]) < 1e-9, f"phase {p['to_phase_deg']} = {p['to_phase_value']}")
    for c in j["corner_frequencies"]:
        check(abs(float(sympy.sympify(c["omega"])) - c["omega_value"]) < 1e-12, f"corner {c['omega']}")

# --- --verify: the Bode form is G, the end lines meet |G(jw)|, the crossings hold --------------
for g in ("10/(s*(s+10))", "100*(s+1)/(s*(s^2+4*s+100))", "1/(s^7+s+1)", "-2*s^2*(s+3)/((s-2)*(s^2-s+4))",
          "1/(s^4+3*s^2+1)", "exp(-2*s)/(s+1)"):
    code, out, err = run("bode", g, "--verify", "--format", "json")
    jj = json.loads(out) if code == 0 else {}
    check(code == 0 and jj.get("verified") is True and jj["verify_max_error"] < 1e-9, f"{g} --verify: {code} {err}")

# --- the course's construction with --steps -----------------------------------------------------
code, out, err = run("bode", "10/(s*(s+10))", "--steps")
check(code == 0 and "G(s) = 10/(s^2 + 10*s) = 1/(s*(1 + s/10))" in out, "Bode form in the steps")
check("w > 10: -20 - 20 = -40 dB/decade" in out, f"slopes added: {out}")
code, out, err = run("bode", "10/(s*(s+10))", "--steps", "--format", "latex")
check(r"\frac{1}{s \left(1 + \frac{s}{10}\right)}" in out and "zeta" not in out.replace(r"\zeta", ""),
      "latex Bode form, zeta typeset")

finish()
