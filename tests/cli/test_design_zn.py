"""Golden tests of design zn (issue 17 item 3): Ziegler-Nichols from the exact critical gain,
the JSON fields of DESIGN.md (Ku, omega_u, Pu, table) and bad input."""
import math

import sympy

from clitest import check, finish, run, run_json


def same(got, want):
    """The exact string `got` is the number `want` (SymPy: the printer may order factors)."""
    return isinstance(got, str) and sympy.simplify(sympy.sympify(got) - sympy.sympify(want)) == 0


# K/(s(s+1)(s+2)): Ku = 6 at omega = sqrt(2), Pu = sqrt(2)*pi
j = run_json("design", "zn", "K/(s*(s+1)*(s+2))")
check(j["ultimate_gain"] is True and j["Ku"] == "6" and j["omega_u"] == "sqrt(2)", f"Ku: {j.get('Ku')}")
check(same(j["Pu"], "sqrt(2)*pi") and abs(j["Pu_value"] - math.sqrt(2) * math.pi) < 1e-12, f"Pu: {j['Pu']}")
check(j["Ku_value"] == 6 and abs(j["omega_u_value"] - math.sqrt(2)) < 1e-12, "the *_value floats")
rows = {r["controller"]: r for r in j["table"]}
check(list(rows) == ["P", "PI", "PID"], f"rows: {list(rows)}")
check(rows["P"]["Kp"] == "3" and rows["P"]["Ti"] == "oo" and rows["P"]["Td"] == "0", f"P: {rows['P']}")
check(rows["PI"]["Kp"] == "27/10" and same(rows["PI"]["Ti"], "5*sqrt(2)*pi/6"), f"PI: {rows['PI']['Ti']}")
pid = rows["PID"]
check(pid["Kp"] == "18/5" and same(pid["Ti"], "sqrt(2)*pi/2") and same(pid["Td"], "sqrt(2)*pi/8"),
      f"PID: {pid['Kp']}, {pid['Ti']}, {pid['Td']}")
check(abs(pid["Ki_value"] - 3.6 / (math.sqrt(2) * math.pi / 2)) < 1e-12, f"Ki: {pid['Ki']}")
check(abs(pid["Kd_value"] - 3.6 * math.sqrt(2) * math.pi / 8) < 1e-12, f"Kd: {pid['Kd']}")
for r in j["table"]:
    check(r["specs"] is None or r["specs"]["exact"] is False, f"{r['controller']}: specs are numeric")
check(pid["specs"] is not None and pid["specs"]["Mp"] > 0, f"PID specs: {pid['specs']}")

# a numeric loop: the gain multiplies G, the critical gain is 12 at omega = sqrt(11)
j = run_json("design", "zn", "10/(2*s^3+12*s^2+22*s+12)", "--verify")
check(j["Ku"] == "12" and j["omega_u"] == "sqrt(11)" and j["gain_multiplies_loop"] is True,
      f"10/(2s^3+...): Ku = {j['Ku']}, omega_u = {j['omega_u']}")
check(j["verified"] is True, "--verify")

# symbolic: Ku = a*b*(a + b), omega_u = sqrt(a*b) under a, b > 0
j = run_json("design", "zn", "K/(s*(s+a)*(s+b))", "--assume", "a>0", "--assume", "b>0")
check(j["Ku"] == "a*b*(a + b)" and j["omega_u"] == "sqrt(a*b)", f"symbolic: {j['Ku']}, {j['omega_u']}")
check(j["Ku_value"] is None and j["conditions"] == [] and "specs" not in j["table"][0], "symbolic: the table only")
j = run_json("design", "zn", "K/(s*(s+a)*(s+b))")
check(len(j["conditions"]) == 2, f"without assumptions the conditions are stated: {j['conditions']}")

# no ultimate gain: an answer (exit 0), not an error
j = run_json("design", "zn", "K/(s+1)^2")
check(j["ultimate_gain"] is False and j["Ku"] is None and j["table"] == [] and "stable" in j["reason"],
      f"K/(s+1)^2: {j.get('reason')}")
# conditionally stable: the first end, the others listed
j = run_json("design", "zn", "K*(s^2+2*s+4)/(s*(s+4)*(s+6)*(s^2+7/5*s+1))")
check(abs(j["Ku_value"] - 15.6106) < 1e-3 and len(j["other_crossings"]) == 2, f"conditional: {j['Ku_value']}")
check(j["Ku"].startswith("CRootOf(") and j["exact"] is False, f"an algebraic Ku: {j['Ku']}")

# open-loop unstable: stable between two gains; the PI row's tuned loop is unstable and says so
j = run_json("design", "zn", "K*(s+1)/(s*(s-1)*(s+6)*(s+10))")
check(same(j["Ku"], "555/2 + 15*sqrt(601)/2") and same(j["stable_range"]["lower"], "555/2 - 15*sqrt(601)/2"),
      f"stable between two gains: {j['stable_range']}")
check(j["table"][1]["tuned_loop_stable"] is False and j["table"][1]["specs"] is None,
      f"the unstable PI loop: {j['table'][1].get('specs_note')}")

# the text shows the table; --steps the course's derivation
code, out, err = run("design", "zn", "K/(s*(s+1)*(s+2))", "--steps")
check(code == 0 and "row s^1" in out and "3*s^2 + 6" in out and "PID" in out, f"steps: {out[:400]}")

for args, status, what in [
    (["design", "zn", "K/(s*(s+1)*(s+2))", "--zeta", "1/2"], 2, "an option of another form"),
    (["design", "zn", "K/(s*(s+1)*(s+2))", "--band", "3"], 2, "a band that is not 2 or 5"),
    (["design", "zn", "K/(s*(s+1)*(s+2))", "--gain", "T"], 2, "a gain that is not in G"),
    (["design", "zn", "K*T/(s*(s+1)*(s+2))"], 3, "two gains without --gain"),
    (["design", "zn", "K*exp(-s)/(s+1)"], 3, "a dead time"),
    (["design", "zn", "s^3/(s+1)"], 3, "an improper loop"),
    (["design", "zn", "1/(s+"], 2, "a parse error"),
]:
    code, out, err = run(*args)
    check(code == status and err.startswith("error:"), f"{what}: exit {code} {err.strip()}")
# --gain picks one of two
j = run_json("design", "zn", "K*T/(s*(s+1)*(s+2))", "--gain", "K", "--subs", "T=1")
check(j["Ku"] == "6", f"--gain with --subs: {j.get('Ku')}")
finish()
