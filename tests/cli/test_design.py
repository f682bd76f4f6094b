"""Golden tests of design (issue 17 item 1): the gain for a damping ratio on the zeta-ray and
for a closed-loop pole, exactly; bad input."""
import math

from clitest import check, finish, run, run_json

j = run_json("design", "K/(s*(s+1)*(s+2))", "--zeta", "1/2")
g = j["gains"]
check(len(g) == 1 and g[0]["K"] == "28/27" and g[0]["wn"] == "2/3", f"K = 28/27: {g}")
check(g[0]["pole"] == "-1/3 + I*sqrt(3)/3" and g[0]["other_poles"] == ["-7/3"] and g[0]["dominant"] is True,
      f"poles: {g[0]['poles']}")
# the same K from the pole: the magnitude criterion at -1/3 + j sqrt(3)/3
j = run_json("design", "K/(s*(s+1)*(s+2))", "--pole", "-1/3+j*sqrt(3)/3")
check(j["on_locus"] is True and j["K"] == "28/27", f"--pole: {j.get('K')}")
j = run_json("design", "K/(s*(s+1)*(s+2))", "--pole", "-1+j")
check(j["on_locus"] is False and j["K"] is None, "a point off the locus")
# 0.5 reads as 1/2
check(run_json("design", "K/(s*(s+1)*(s+2))", "--zeta", "0.5")["gains"][0]["K"] == "28/27", "zeta = 0.5")
# zeta = 1: the break-away point, K = 2 sqrt(3)/9
j = run_json("design", "K/(s*(s+1)*(s+2))", "--zeta", "1")
check(abs(j["gains"][0]["K_value"] - 2 * math.sqrt(3) / 9) < 1e-12, f"zeta = 1: {j['gains']}")

# --wn and --sigma: the circle and the line
j = run_json("design", "K/(s*(s+1)*(s+2))", "--sigma", "1/3")
check([g["K"] for g in j["gains"]] == ["10/27", "28/27"] and j["method"] == "sigma", f"--sigma: {j['gains']}")
j = run_json("design", "K/(s*(s+1)*(s+2))", "--wn", "2/3")
check([g["zeta"] for g in j["gains"]] == ["1/2", "1"], f"--wn: {j['gains']}")

# specification sets: the course's compromise, stated exactly
j = run_json("design", "K/(s*(s+2))", "--mp", "10%", "--ess-ramp", "0.2")
check(j["empty"] is True and j["admissible"] == [], f"empty set: {j['admissible']}")
check("e_ss (ramp) <= 1/5 needs K >= 10" in j["conflict"] and "Mp <= 10 % needs 0 < K <= 1 + pi^2/log(10)^2" in j["conflict"],
      f"the conflict named: {j.get('conflict')}")
j = run_json("design", "K/(s*(s+2))", "--mp", "0.2", "--ess-ramp", "1")
a = j["admissible"]
check(len(a) == 1 and a[0]["lower"] == "2" and not a[0]["lower_open"] and abs(a[0]["upper_value"] - (1 + math.pi**2 / math.log(5)**2)) < 1e-12,
      f"interval: {a}")
check(j["reasons"] == [{"lower": "ess_ramp", "upper": "Mp"}], f"reasons: {j['reasons']}")
# a higher-order loop: the Mp end is bracketed on the exact response, exact: false
j = run_json("design", "K/(s*(s+1)*(s+2))", "--mp", "20%", "--ess-ramp", "2")
a = j["admissible"]
check(j["exact"] is False and len(a) == 1 and a[0]["lower"] == "1" and abs(a[0]["upper_value"] - 1.1958) < 1e-3,
      f"sampled Mp end: {a}")

# plot locus --zeta: the ray and the design point with its exact K
j = run_json("plot", "locus", "K/(s*(s+1)*(s+2))", "--zeta", "1/2")
pts = [m for m in j["markers"] if m.get("role") == "design_point"]
check(len(pts) == 2 and pts[0]["K"] == "28/27" and abs(pts[0]["re_value"] + 1 / 3) < 1e-12, f"design points: {pts}")
check(any(l.get("role") == "zeta_ray" for l in j["lines"]), "the zeta-ray is drawn")
# plot step --mp --ts: the limits, met or not, from the exact specs (Mp 15.5 %, ts 12.49)
j = run_json("plot", "step", "(28/27)/(s^3+3*s^2+2*s+28/27)", "--mp", "20%", "--ts", "12")
lim = {l["name"]: l for l in j["lines"] if l.get("role") == "spec_limit"}
check(lim["Mp"]["met_value"] == 1.0 and lim["Mp"]["from"][1] == 1.2, f"Mp limit: {lim.get('Mp')}")
check(lim["ts"]["met_value"] == 0.0 and abs(lim["ts"]["measured_value"] - 12.4876) < 1e-3, f"ts limit: {lim.get('ts')}")

# regressions from a fuzz of the design forms: --steps with a spec left unsearched (the exact
# ones leave no gain) was a division by zero; a sampled spec is searched only where the exact
# specs hold (this loop took 36 s when Mp was searched over the whole stable range)
for loop in ["K*s/(s+1)", "K*s*(s+4/3)*(s+9/4)*(s+5)/((s+3)*(s+9)*s*(s^2+2*s+4)*(s^2+1))"]:
    j = run_json("design", loop, "--mp", "0.3", "--ess-ramp", "1", "--steps")
    mp = [c for c in j["specs"] if c["spec"] == "Mp"][0]
    check(j["empty"] and mp["searched"] is False, f"{loop}: Mp not searched: {mp}")

for args, status, what in [
    (["design", "K/(s*(s+1))", "--zeta", "0"], 2, "zeta = 0"),
    (["design", "K/(s*(s+1))", "--zeta", "3/2"], 2, "zeta > 1"),
    (["design", "K/(s*(s+1))", "--zeta", "abc"], 2, "zeta not a number"),
    (["design", "K/(s*(s+1))"], 2, "neither --zeta nor --pole"),
    (["design", "K*T/(s*(s+1))", "--zeta", "1/2"], 3, "two parameters"),
    (["design", "zn"], 2, "zn without a loop"),
    (["design", "K/(s*(s+2))", "--mp", "150"], 2, "Mp of 150 without %"),
    (["design", "K/(s*(s+2))", "--ts", "-1"], 2, "negative ts"),
    (["design", "K/(s*(s+2))", "--band", "3", "--ts", "1"], 2, "band 3"),
    (["plot", "pzmap", "1/(s+1)", "--zeta", "1/2"], 2, "--zeta on a pzmap"),
    (["plot", "step", "1/(s+1)", "2/(s+2)", "--mp", "10%"], 2, "--mp on a family"),
]:
    code, out, err = run(*args)
    check(code == status and err.startswith("error:"), f"{what}: exit {code} {err.strip()}")
finish()
