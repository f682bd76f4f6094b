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

for args, status, what in [
    (["design", "K/(s*(s+1))", "--zeta", "0"], 2, "zeta = 0"),
    (["design", "K/(s*(s+1))", "--zeta", "3/2"], 2, "zeta > 1"),
    (["design", "K/(s*(s+1))", "--zeta", "abc"], 2, "zeta not a number"),
    (["design", "K/(s*(s+1))"], 2, "neither --zeta nor --pole"),
    (["design", "K*T/(s*(s+1))", "--zeta", "1/2"], 3, "two parameters"),
    (["design", "zn"], 2, "zn without a loop"),
]:
    code, out, err = run(*args)
    check(code == status and err.startswith("error:"), f"{what}: exit {code} {err.strip()}")
finish()
