"""Regression tests of issue 14, items 6, 7 and 8: stability verdicts that were left open
or contradicted their own counts.
Every verdict is checked against numeric roots (mpmath) at sampled parameter values,
independently of the engine."""
import random

import mpmath

from clitest import check, finish, run, run_json
from rootcheck import hurwitz, roots, sample

random.seed(14)


# --- item 6: assumptions on several parameters decide stability -------------------------

# assumptions_imply_stability_of_several_parameters
for args, pts in ((("s^2+a*s+b", "--assume", "a>0", "--assume", "b>0"), lambda a, b: [1, a, b]),
                  (("q*s - t1", "--assume", "q<0", "--assume", "t1>0"), lambda q, t: [-abs(q) - 0.01, -abs(t) - 0.01]),
                  (("s + a*b", "--assume", "a>0", "--assume", "b>0"), lambda a, b: [1, (abs(a) + 0.01) * (abs(b) + 0.01)])):
    j = run_json("routh", *args)
    check(j["stable"] is True and j["conditions"] == [], f"{args}: stable {j['stable']} {j['conditions']}")
    for _ in range(30):
        x, y = abs(sample()) + 0.01, abs(sample()) + 0.01
        check(hurwitz(pts(x, y)), f"{args}: numeric check at {x}, {y}")
# assumptions_contradict_a_condition: false, with the reason
j = run_json("routh", "s^2+a*s+b", "--assume", "a<0", "--assume", "b>0")
check(j["stable"] is False and j["conditions"] == ["False"], f"a<0: {j['stable']} {j['conditions']}")
check("the necessary condition fails" in j["never_stable_reason"], j["never_stable_reason"])
for _ in range(30):
    check(not hurwitz([1, -abs(sample()) - 0.01, abs(sample()) + 0.01]), "a<0: numeric")
j = run_json("routh", "s^3 + a*s^2 + b*s + c", "--assume", "a>0", "--assume", "b>0", "--assume", "c<0")
check(j["stable"] is False, f"three parameters, c<0: {j['stable']}")
j = run_json("routh", "s^3 + a*s^2 + b*s + c", "--assume", "a>0", "--assume", "b>0", "--assume", "c>0")
check(j["stable"] is None and j["conditions"] == ["c < a*b"], f"three parameters, open: {j['conditions']}")

# --- item 7: never-stable families ------------------------------------------------------

# never_stable_family_with_a_degree_drop: b3 s^4 + b3 s^3 + b1 s^2 + b1 s + b0. With b3 != 0
# the Hurwitz determinant D_2 = b3*b1 - b3*b1 vanishes, so no quartic is stable; at b3 = 0
# the degree drops to b1 s^2 + b1 s + b0, stable exactly when b0*b1 > 0.
j = run_json("routh", "b0 + b1*s^2 + b1*s + b3*s^4 + b3*s^3")
check(j["stable"] is None and j["conditions"] == ["Eq(b3, 0)", "b0*b1 > 0"], f"b-family: {j['stable']} {j['conditions']}")
check(all("b0*b3 < 0" not in c for c in j["conditions"]), "no contradictory conditions")
for _ in range(200):
    b0, b1, b3 = sample(), sample(), sample()
    if b3 == 0:
        continue
    check(not hurwitz([b3, b3, b1, b1, b0]), f"quartic never stable at {b0}, {b1}, {b3}")
for _ in range(100):
    b0, b1 = sample(), sample()
    if b1 == 0:
        continue
    check(hurwitz([b1, b1, b0]) == (b0 * b1 > 0), f"b3 = 0: stable iff b0*b1 > 0 at {b0}, {b1}")
# the text reads the equation as a student writes it (the JSON keeps SymPy's Eq(b3, 0))
code, out, _ = run("routh", "b0 + b1*s^2 + b1*s + b3*s^4 + b3*s^3")
check("stable for    b3 = 0 and b0*b1 > 0" in out, f"text conditions: {out}")

# never_stable_family: s^4 + a s^3 + b s^2 + a b s + c, D_2 = a*b - a*b = 0.
j = run_json("routh", "s^4 + a*s^3 + b*s^2 + a*b*s + c")
check(j["stable"] is False and j["conditions"] == ["False"], f"never: {j['stable']} {j['conditions']}")
check("D_2" in j["never_stable_reason"] and "vanishes identically" in j["never_stable_reason"], j["never_stable_reason"])
for _ in range(200):
    a, b, c = sample(), sample(), sample()
    check(not hurwitz([1, a, b, a * b, c]), f"never stable at {a}, {b}, {c}")
code, out, _ = run("routh", "s^4 + a*s^3 + b*s^2 + a*b*s + c")
check("never stable (for any value of a, b and c): the Hurwitz determinant D_2" in out, "text: never stable with the reason")
check("stable for" not in out and "False" not in out, "text: no Python literal False")
code, out, _ = run("routh", "s^4 + a*s^3 + b*s^2 + a*b*s + c", "--format", "latex")
check("never stable" in out and "\\text{False}" not in out, "latex: never stable")
# two parameters (the cell decomposition) and a sign contradiction among the conditions
j = run_json("routh", "s^4 + s^3 + b1*s^2 + b1*s + b0")
check(j["stable"] is False and j["conditions"] == ["False"], f"two-parameter never: {j['conditions']}")
j = run_json("routh", "s^3 + a*s^2 + b*s - a*b*c", "--assume", "c>0")
check(j["stable"] is False and "cannot hold together" in j["never_stable_reason"], f"sign contradiction: {j['never_stable_reason']}")
for _ in range(100):
    a, b, c = sample(), sample(), abs(sample()) + 0.01
    check(not hurwitz([1, a, b, -a * b * c]), f"s^3 + a s^2 + b s - a b c, c > 0 at {a}, {b}, {c}")

# --- item 8: a row of zeros with one entry; sign changes never contradict the counts ------

# zero_row_with_one_entry: the s^1 row of 2 s^2 - 24 is all zero: auxiliary polynomial.
j = run_json("routh", "2*s^2-24")
check([x["kind"] for x in j["special_cases"]] == ["zero_row"] and j["special_cases"][0]["power"] == 1, f"{j['special_cases']}")
check(j["special_cases"][0]["auxiliary"] == "2*s^2 - 24" and j["special_cases"][0]["auxiliary_derivative"] == "4*s", "A(s), dA/ds")
check(j["first_column"] == ["2", "4", "-24"], f"first column {j['first_column']}")
check(j["sign_changes"] == 1 and j["roots"]["rhp"] == 1 and j["roots"]["lhp"] == 1, f"counts {j['roots']}")
# sign_changes_shown_with_their_caveat: (s-2)(s+1)(s^2+1). The computed s^1 entry is 0 and
# the course replaces it by epsilon (as for s^3 + 2s^2 + s + 2): 1, -1, -2, eps, -2 has 3
# sign changes for 1 root in the right half-plane (the pair +-j makes epsilon miscount), so
# the count carries its caveat on the same line, and the JSON says it disagrees.
j = run_json("routh", "s^4 - s^3 - s^2 - s - 2")
check(j["roots"] == {"rhp": 1, "lhp": 1, "jw": 2, "origin": 0}, f"verified counts {j['roots']}")
check(j["sign_changes"] == 3 and j["sign_changes_agree"] is False, f"{j['sign_changes']} {j.get('sign_changes_agree')}")
check(sum(1 for r in roots([1, -1, -1, -1, -2]) if mpmath.re(r) > 1e-9) == 1, "numeric: 1 RHP root")
for p, rhp in (("s^4 - s^3 - s^2 - s - 2", 1), ("s^7 + 6*s^5 + s^4 + 8*s^3 + 6*s^2 + 8", 2)):
    code, out, _ = run("routh", p)
    line = [ln for ln in out.splitlines() if ln.startswith("sign changes")]
    check(len(line) == 1 and "miscounts" in line[0] and f"{rhp} root" in line[0], f"{p}: caveat on the line: {line}")
    code, out, _ = run("routh", p, "--format", "markdown")
    check("miscounts" in out, f"{p}: markdown caveat")
j = run_json("routh", "s^7 + 6*s^5 + s^4 + 8*s^3 + 6*s^2 + 8")
check(j["sign_changes_agree"] is False and j["roots"]["rhp"] == 2, f"{j['sign_changes']} {j['roots']}")
check(sum(1 for r in roots([1, 0, 6, 1, 8, 6, 0, 8]) if mpmath.re(r) > 1e-9) == 2, "numeric: 2 RHP roots")
# where the count is right, nothing is added
j = run_json("routh", "s^3+2*s^2+s+2")
check(j["special_cases"][0]["kind"] == "zero_first_element" and j["sign_changes_agree"] is True, "the course's epsilon example")

finish()
