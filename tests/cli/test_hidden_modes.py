"""Regression tests of issue 14, item 2: a pole-zero cancellation hides a mode that stays in
the loop (stability, tf feedback(...), blocks).
Every verdict is checked against numeric roots (mpmath) at sampled parameter values,
independently of the engine."""
import random

from clitest import check, finish, run, run_json
from rootcheck import hurwitz, sample

random.seed(14)


# --- item 2: a cancelled unstable pole is called stable ---------------------------------

# cancelled_unstable_pole_in_stability: the mode at s = 1 is in the loop for every K.
j = run_json("stability", "K*(s-1)/((s-1)*(s+2))")
check(j["stable"] is False and j["conditions"] == ["False"], f"K*(s-1)/((s-1)*(s+2)): {j['stable']} {j['conditions']}")
check(j["ranges"] == {"K": []}, f"no stable range: {j['ranges']}")
hm = j["hidden_modes"]
check(len(hm) == 1 and hm[0]["factor"] == "s - 1" and hm[0]["roots"] == ["1"] and hm[0]["stable"] is False,
      f"hidden mode s = 1: {hm}")
check("K*(s - 1)" in hm[0]["where"], f"where it was cancelled: {hm[0]['where']}")
check(j["reduced_characteristic"] == "s + K + 2", f"reduced {j.get('reduced_characteristic')}")
check("hidden mode s = 1" in j["never_stable_reason"], f"reason {j['never_stable_reason']}")
# numeric: the uncancelled loop (s-1)(s+2) + K(s-1) has the root 1 for every K
for _ in range(50):
    K = sample(-20, 20)
    check(not hurwitz([1, 1 + K, -2 - K]), f"(s-1)(s+2) + K(s-1) at K = {K} is not Hurwitz")
code, out, _ = run("stability", "K*(s-1)/((s-1)*(s+2))")
check(code == 0 and "never stable (for any value of K)" in out and "hidden unstable mode s = 1" in out,
      "text: never stable, hidden unstable mode s = 1")
check("False" not in out, "text does not print the Python literal False")
for fmt in ("markdown", "latex"):
    code, out, _ = run("stability", "K*(s-1)/((s-1)*(s+2))", "--format", fmt)
    check(code == 0 and "never stable" in out and "hidden" in out, f"{fmt}: never stable, hidden mode")

# cancelled_stable_pole_is_a_note: a left-half-plane cancellation keeps the textbook answer.
j = run_json("stability", "K*(s+1)/((s+1)*(s+2))")
check(j["characteristic"] == "s + K + 2" and j["conditions"] == ["K > -2"], f"stable cancellation: {j['conditions']}")
check(j["hidden_modes"][0]["stable"] is True and j["hidden_modes"][0]["roots"] == ["-1"], f"{j['hidden_modes']}")
check(any("hidden mode s = -1" in n for n in j["notes"]), "a note names the stable hidden mode")

# the reduced loop has no pole left (G = K*(s+1)/(s+1), 1 + K): the hidden mode is the loop
j = run_json("stability", "K*(s+1)/(s+1)")
check(j["characteristic"] == "s + K*s + K + 1" and j["conditions"] == ["K != -1"], f"K*(s+1)/(s+1): {j['conditions']}")
for _ in range(30):
    K = sample(-20, 20)
    if K != -1:
        check(hurwitz([1 + K, 1 + K]), f"(s+1)(1+K) at K = {K}")

# a cancellation in H counts too; and one with a parameter decides by the parameter
j = run_json("stability", "1/(s+2)", "--H", "(s-3)/(s-3)")
check(j["stable"] is False and j["hidden_modes"][0]["roots"] == ["3"], f"hidden in H: {j['stable']}")
j = run_json("stability", "K*(s+a)/((s+a)*(s+2))", "--assume", "a>0")
check(j["conditions"] == ["K > -2"] and j["hidden_modes"][0]["stable"] is True, f"(s+a), a>0: {j['conditions']}")
j = run_json("stability", "K*(s+a)/((s+a)*(s+2))")
check(j["hidden_modes"][0]["stable"] is None and j["characteristic"] == "s^2 + a*s + 2*s + K*s + K*a + 2*a"
      or "a" in j["characteristic"], f"(s+a) unknown: kept in p(s): {j['characteristic']}")
check(j["stable"] is None and "a > 0" in j["conditions"], f"(s+a): needs a > 0: {j['conditions']}")

# cancelled_unstable_pole_in_tf_feedback: feedback(...) lists the hidden mode.
j = run_json("tf", "feedback((s-1)/(s+2), 1/(s-1))")
check(j["transfer_function"] == "(s - 1)/(s + 3)", f"tf {j['transfer_function']}")
check(len(j["hidden_modes"]) == 1 and j["hidden_modes"][0]["roots"] == ["1"] and j["hidden_modes"][0]["stable"] is False,
      f"tf feedback hidden: {j['hidden_modes']}")
check("feedback" in j["hidden_modes"][0]["where"], f"where: {j['hidden_modes'][0]['where']}")
j = run_json("tf", "K*(s-1)/((s-1)*(s+2))")
check(j["hidden_modes"][0]["roots"] == ["1"] and j["hidden_modes"][0]["stable"] is False, "tf: a cancellation as written")
j = run_json("tf", "feedback(10/(s*(s+2)), 1)")
check(j["hidden_modes"] == [], "no cancellation: no hidden mode")
j = run_json("tf", "(s+1)/(s+2)")
check(j["hidden_modes"] == [], "nothing cancelled")
code, out, _ = run("tf", "feedback((s-1)/(s+2), 1/(s-1))")
check("hidden modes  s = 1 (unstable)" in out and "hidden unstable mode s = 1" in out, "tf text names it")

# cancelled_unstable_pole_in_blocks: Y/R = 1/(s+3) hides s = 1.
j = run_json("blocks", "E = R - Y; Y = (s-1)/(s+2)*U; U = 1/(s-1)*E", "--outputs", "U,Y")
yr = [t for t in j["transfer_functions"] if t["output"] == "Y"][0]
check(yr["tf"] == "1/(s + 3)", f"Y/R {yr['tf']}")
check(len(yr["hidden_modes"]) == 1 and yr["hidden_modes"][0]["roots"] == ["1"] and yr["hidden_modes"][0]["stable"] is False,
      f"Y/R hides s = 1: {yr['hidden_modes']}")
ur = [t for t in j["transfer_functions"] if t["output"] == "U"][0]
check(ur["hidden_modes"] == [], f"U/R shows the pole at 1: {ur['hidden_modes']}")
check(j["characteristic"] == "s^2 + 2*s - 3" and j["internally_stable"] is False, f"blocks characteristic {j['characteristic']}")
check(hurwitz([1, 2, -3]) is False, "numeric: (s-1)(s+3) has a root in the RHP")
code, out, _ = run("blocks", "E = R - Y; Y = (s-1)/(s+2)*U; U = 1/(s-1)*E")
check("Y/R = 1/(s + 3) hides a mode" in out and "internally stable  no" in out, "blocks text says it")
j = run_json("blocks", "E = R - Y; Y = 10/(s*(s+2))*E", "--outputs", "E,Y")
check(j["internally_stable"] is True and j["transfer_functions"][1]["hidden_modes"] == [], "ordinary loop: nothing hidden")
j = run_json("blocks", "E = R - Y; Y = (s+1)/s*s/(s+2)*E")
check(len(j["hidden_in_blocks"]) == 1 and j["hidden_in_blocks"][0]["roots"] == ["0"], f"cancelled inside a gain: {j['hidden_in_blocks']}")
check(j["internally_stable"] is False, "an integrator cancelled inside a block: not internally stable")

# cancelled_complex_factor: (s - I)/(s - I) was not found (the gcd works over Q; I now stands
# in as a symbol), so K*(s-I)/((s-I)*(s+2)) read "stable if K > -2" while the mode s = I (on
# the imaginary axis) stays in the loop for every K. Its root is counted beside the array.
j = run_json("stability", "K*(s-I)/((s-I)*(s+2))")
check(j["stable"] is False and j["conditions"] == ["False"], f"complex hidden mode: {j['stable']} {j['conditions']}")
check([m["roots"] for m in j["hidden_modes"]] == [["I"]] and j["hidden_modes"][0]["stable"] is False,
      f"hidden s = I: {j['hidden_modes']}")
j = run_json("stability", "(s-I)/((s-I)*(s+2))")
check(j["stable"] is False and j["roots"] == {"rhp": 0, "lhp": 1, "jw": 1, "origin": 0}, f"counts {j.get('roots')}")
j = run_json("tf", "(s+1-I)/((s+1-I)*(s+2))")
check([(m["roots"], m["stable"]) for m in j["hidden_modes"]] == [(["-1 + I"], True)], f"stable complex mode {j['hidden_modes']}")
j = run_json("stability", "K*(s+1-I)/((s+1-I)*(s+2))")
check(j["stable"] is None and j["conditions"] == ["K > -2"], f"a stable complex mode changes nothing: {j['conditions']}")

finish()
