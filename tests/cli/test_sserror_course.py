"""Golden tests of sserror (issue 15; teaching review defects 4, 12, 25): the course's
actuating error E = R - HC beside the output error for non-unity feedback, no empty or
doubled Routh headings, typeset labels."""
import re

from clitest import check, finish, run, run_json

# --- defect 4 (fixed in issue 14, pinned here): E = R - HC is the course's error ----------
NU = ("sserror", "10/(s*(s+2))", "--H", "1/(s+5)")
j = run_json(*NU)
check(j["error"] == "E = R - H*C" and j["type"] == 1 and j["Kv"] == "1", f"actuating: {j}")
check(j["ess"] == {"step": "0", "ramp": "1", "parabola": "oo"}, f"course e_ss step 0, ramp 1: {j['ess']}")
o = j["output_error"]
check(o["error"] == "r - c" and o["type"] == 0 and o["ess"]["step"] == "-4" and o["ess"]["ramp"] == "oo",
      f"output error beside it: {o}")
code, out, err = run(*NU)
check("actuating error E = R - H*C (course)" in out and "output error r - c" in out, f"two columns: {out}")
check(re.search(r"e_ss, unit step r = 1\s+0\s+-4", out) is not None, "step row: 0 | -4")
check(re.search(r"e_ss, unit ramp r = t\s+1\s+oo", out) is not None, "ramp row: 1 | oo")
code, out, err = run(*NU, "--format", "latex")
check(r"\textbf{actuating error $E = R - HC$ (course)}" in out and r"$K_v$ & $1$ & $0$" in out,
      f"latex table typeset: {out}")
check(r"$e_{ss}$, unit ramp $r = t$ & $1$ & $\infty$" in out, "latex ramp row")

# --- defect 12: no empty steps, no doubled headings ----------------------------------------
PD = ("sserror", "(Kp+Kd*s)/(s*(J*s+F))", "--assume", "J>0", "--assume", "F>0", "--assume", "Kp>0",
      "--assume", "Kd>0", "--steps")
for args in (PD, NU + ("--steps",)):
    code, out, err = run(*args)
    steps = re.split(r"\n(?=\d+\. )", out.split("Derivation")[1])
    check("Routh: Routh" not in out, f"{args[1]}: no 'Routh: Routh array'")
    for st in steps[1:]:
        lines = [l for l in st.strip().splitlines() if l.strip()]
        check(len(lines) >= 2 and not (len(lines) == 2 and lines[1].rstrip().endswith(":")),
              f"{args[1]}: empty step {lines[:2]}")
code, out, err = run(*PD[:-1], "--steps", "--format", "latex")
check("lim_{s->0}" not in out and r"K_p = \lim_{s\to 0} G(s)H(s)" in out, "limits typeset in the prose")

finish()
