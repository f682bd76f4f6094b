"""Golden tests of design lead|lag (issue 17 item 4): Ogata's lead example exactly (bisector
and a given zero), a lag for a ramp error, the course's angle sum in --steps, bad input."""
import math

import sympy as sp

from clitest import check, finish, run, run_json

S3 = math.sqrt(3)
S = sp.Symbol("s")

# G = 4/(s(s+2)), zeta = 1/2, wn = 4: s0 = -2 + j 2 sqrt(3), deficiency 30°, bisector zero
# 4 sqrt(3) - 4 (Ogata's -2.9), pole 2 + 2 sqrt(3) (-5.4), K = 3 + sqrt(3) (4.68 rounded)
j = run_json("design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "4", "--verify")
check(j["desired_pole"] == "-2 + 2*I*sqrt(3)", f"s0: {j['desired_pole']}")
check(j["angle_deficiency"] == "pi/6", f"phi: {j['angle_deficiency']}")
check(abs(j["angle_deficiency_deg"] - 30) < 1e-12 and j["angle_deficiency_deg_exact"] == "30", "phi in degrees")
check(j["placement"] == "bisector", "bisector by default")
check(j["zero"] == "-4 + 4*sqrt(3)" and abs(j["zero_value"] - (4 * S3 - 4)) < 1e-12, f"zero: {j['zero']}")
check(j["pole"] == "2 + 2*sqrt(3)", f"pole: {j['pole']}")
check(j["K"] == "3 + sqrt(3)", f"K: {j['K']}")
check(j["desired_pole_is_closed_loop_pole"] is True and j["dominant"] is True, "s0 a dominant closed-loop pole")
check(sorted(j["closed_loop_poles"]) == sorted(["-2 + 2*I*sqrt(3)", "-2 - 2*I*sqrt(3)", "-2*sqrt(3)"]),
      f"closed loop: {j['closed_loop_poles']}")
check(j["specs"]["exact"] is False and j["specs"]["Mp"] is not None, f"specs: {j['specs']}")
check(j["verified"] is True, "--verify")
gc = sp.sympify(j["compensator"], locals={"s": S})
want = (3 + sp.sqrt(3)) * (S + 4 * sp.sqrt(3) - 4) / (S + 2 + 2 * sp.sqrt(3))
check(sp.simplify(gc - want) == 0, f"compensator: {j['compensator']}")

# --zero 2: the pole from the angle condition, -4; K = 4
j = run_json("design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "4", "--zero", "2")
check(j["placement"] == "zero" and j["pole"] == "4" and j["K"] == "4", f"--zero 2: {j['pole']} {j['K']}")
check("-2" in j["other_poles"], f"the cancelled pole: {j['other_poles']}")

# --at is the same as zeta and wn
j = run_json("design", "lead", "4/(s*(s+2))", "--at", "-2+2*sqrt(3)*j")
check(j["K"] == "3 + sqrt(3)", f"--at: {j['K']}")

# no lead needed: s0 on the locus (gain alone), or too much angle already
j = run_json("design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "2")
check(j["lead_needed"] is False and j["placement"] == "gain" and j["K"] == "1", f"gain alone: {j['K']}")
j = run_json("design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "1")
check(j["lead_needed"] is False and j["compensator"] is None and j["angle_deficiency_deg"] < 0,
      "negative deficiency: no lead")

# the course's angle sum in --steps
code, out, err = run("design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "4", "--steps")
check(code == 0, f"steps: {err}")
check("theta2 = angle(s0 + 2) = angle(2*j*sqrt(3)) = pi/2 = 90°" in out, "a pole's angle at s0")
check("angle G(s0) = -theta1 - theta2 = -120° - 90° = -210°" in out, "the course's angle sum")
check("phi = -180° - angle G(s0) = 30°" in out, "the deficiency")
check("angle(s0 + z) = (theta + phi)/2 = 75°" in out and "angle(s0 + p) = (theta - phi)/2 = 45°" in out,
      "the bisector's lines")
check("(s^2 + 4*s + 16)(s + 2*sqrt(3))" in out, "the closed loop divided by the pair")

# lag: K/(s(s+2)) at zeta = 1/2 (K = 4, Kv = 2), ramp error 1/20: beta = 10, zero -1/10,
# pole -1/100, the angle -atan(30 sqrt(3)/1297) = -2.294°
j = run_json("design", "lag", "K/(s*(s+2))", "--ess-ramp", "1/20", "--zeta", "1/2", "--verify")
check(j["K"] == "4" and j["constant_now"] == "2" and j["constant_needed"] == "20", f"Kv: {j['constant_now']}")
check(j["beta"] == "10" and j["zero"] == "1/10" and j["pole"] == "1/100", f"lag pair: {j['zero']} {j['pole']}")
check(abs(j["angle_deficiency_deg"] + 2.2940) < 1e-3, f"angle: {j['angle_deficiency_deg']}")
check(j["verified"] is True, "lag --verify")
check(len(j["closed_loop_poles"]) == 3, "three closed-loop poles")

for args, status, what in [
    (["design", "lead", "4/(s*(s+2))", "--zeta", "3/2", "--wn", "4"], 2, "zeta > 1"),
    (["design", "lead", "4/(s*(s+2))", "--zeta", "0", "--wn", "4"], 2, "zeta = 0"),
    (["design", "lead", "4/(s*(s+2))", "--zeta", "1/2"], 2, "no wn"),
    (["design", "lead", "4/(s*(s+2))"], 2, "no desired pole"),
    (["design", "lead", "4/(s*(s+2))", "--at", "1+j"], 2, "s0 in the right half-plane"),
    (["design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "4", "--zero", "10"], 2,
     "a zero that adds too little"),
    (["design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "4", "--mp", "10%"], 2, "an option of another form"),
    (["design", "lead", "4/(s*(s+2))", "--zeta", "abc", "--wn", "4"], 2, "zeta not a number"),
    (["design", "lag", "K/(s*(s+2))", "--zeta", "1/2"], 2, "lag without an error"),
    (["design", "lag", "K/(s*(s+2))", "--ess-ramp", "1/20"], 2, "lag with a free gain"),
    (["design", "lag", "8/((s+1)*(s+4))", "--ess-ramp", "1/20"], 3, "type 0 for a ramp"),
    (["design", "lag", "K/(s*(s+2))", "--ess-ramp", "-1", "--zeta", "1/2"], 2, "a negative error"),
]:
    code, out, err = run(*args)
    check(code == status and err.startswith("error:"), f"{what}: exit {code} {err.strip()}")
finish()
