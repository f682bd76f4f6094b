"""Golden tests of design pid (issue 17 item 5): the PID stabilising set in the (Kp, Ki)
plane for a given Kd and in the (Kp, Kd) plane for a given Ki, with its boundary curves,
checked by hand with Routh; bad input."""
import sympy as sp

from clitest import check, finish, run, run_json

Kp, Ki, Kd, s = sp.symbols("Kp Ki Kd s", real=True)
names = {"Kp": Kp, "Ki": Ki, "Kd": Kd, "s": s}


def expr(text):
    return sp.sympify(text, locals=names)


# G = 1/((s+1)(s+2)(s+3)), Kd = 1: A(s) = s^4 + 6s^3 + 12s^2 + (6 + Kp)s + Ki, stable iff
# Ki > 0 and 36 Ki < (66 - Kp)(Kp + 6): bounded.
j = run_json("design", "pid", "1/((s+1)*(s+2)*(s+3))", "--kd", "1")
check(j["command"] == "design" and j["method"] == "pid", "command and method")
check(sp.expand(expr(j["characteristic"]) - (s**4 + 6*s**3 + 12*s**2 + (6 + Kp)*s + Ki)) == 0,
      f"characteristic: {j['characteristic']}")
check(j["parameters"] == ["Kp", "Ki"] and j["fixed"] == {"Kd": "1"}, f"{j['parameters']} {j['fixed']}")
want = sp.And(Ki > 0, 36*Ki < (66 - Kp)*(Kp + 6))
got = sp.And(*[sp.sympify(c, locals=names) for c in j["conditions"]])
import random
rng = random.Random(3)
for _ in range(400):
    pt = {Kp: sp.Rational(rng.randint(-20000, 80000), 1000), Ki: sp.Rational(rng.randint(-10000, 50000), 1000)}
    check(bool(got.subs(pt)) == bool(want.subs(pt)), f"conditions {j['conditions']} at {pt}")
curves = {c["kind"]: expr(c["curve"]) for c in j["boundary"]}
check(sorted(curves) == ["complex_root", "real_root"], f"boundary kinds: {sorted(curves)}")
check(sp.simplify(curves["real_root"] / Ki).is_number, f"real-root curve: {curves.get('real_root')}")
check(sp.simplify(curves["complex_root"] / (36*Ki + Kp**2 - 60*Kp - 396)).is_number,
      f"complex-root curve: {curves.get('complex_root')}")
check(j["empty"] is False and j["bounded"] is True, f"empty {j['empty']} bounded {j['bounded']}")
pt = {Kp: expr(j["stable_sample"]["Kp"]), Ki: expr(j["stable_sample"]["Ki"])}
check(bool(want.subs(pt)), f"stable sample {j['stable_sample']}")
check(j["plot_command"].startswith('sdomain plot region "(Kd*s^2+Kp*s+Ki)/s*(')
      and '--subs Kd=1 --x Kp --y Ki --box ' in j["plot_command"], f"plot_command: {j['plot_command']}")
# the stability command's two-parameter fields come along
check("rows" in j and "first_column" in j and "regions" in j, "the Routh array and the regions")

# the plot command it prints runs
import shlex
code, out, err = run(*shlex.split(j["plot_command"])[1:], "--format", "json")
check(code == 0, f"plot_command runs: {err.strip()}")

# Ki = 1: the (Kp, Kd) plane, unbounded above in Kd; only the hyperbola bounds it.
j = run_json("design", "pid", "1/((s+1)*(s+2)*(s+3))", "--ki", "1")
check(j["parameters"] == ["Kp", "Kd"] and j["fixed"] == {"Ki": "1"}, f"{j['parameters']} {j['fixed']}")
check(j["bounded"] is False and len(j["boundary"]) == 1 and j["boundary"][0]["kind"] == "complex_root",
      f"Ki = 1: bounded {j['bounded']}, boundary {j['boundary']}")
check(sp.simplify(expr(j["boundary"][0]["curve"]) / ((6*Kd + 60 - Kp)*(Kp + 6) - 36)).is_number,
      f"hyperbola: {j['boundary'][0]['curve']}")

# a plant no PID stabilises: (1 - s)/(s + 1) with Kd = 1
j = run_json("design", "pid", "(1-s)/(s+1)", "--kd", "1")
check(j["empty"] is True and j["conditions"] == ["False"] and j["stable_sample"] is None,
      f"empty: {j['empty']} {j['conditions']}")

# --subs fixes the plant's parameters; --verify passes; --steps has the course's steps
j = run_json("design", "pid", "1/((s+a)*(s+2)*(s+3))", "--subs", "a=1", "--kd", "1", "--verify")
check(j["verified"] is True and j["bounded"] is True, f"--subs, --verify: {j.get('verified')}")
j = run_json("design", "pid", "1/(s^2+3*s+2)", "--kd", "1", "--steps")
titles = [st["title"] for st in j["steps"]]
check(titles[:2] == ["PID controller", "Characteristic equation"] and "Stability conditions" in titles
      and titles[-1] == "Boundary of the stable set", f"steps: {titles}")
code, out, err = run("design", "pid", "1/(s^2+3*s+2)", "--kd", "1", "--steps")
check(code == 0 and "Kp > 1/4*Ki - 2" in out and "Ki = 4*Kp + 8: a pair of roots crosses" in out,
      f"text output:\n{out}")

# Ki = 0: a PD controller, no root at s = 0 (s*D(s) would make it never stable)
j = run_json("design", "pid", "1/((s+1)*(s+2))", "--ki", "0")
check(j["empty"] is False and sp.expand(expr(j["characteristic"]) - (s**2 + (3 + Kd)*s + Kp + 2)) == 0,
      f"Ki = 0: {j['characteristic']} empty {j['empty']}")
# the box prints short numbers
j = run_json("design", "pid", "10/(2*s^3+12*s^2+22*s+12)", "--kd", "0")
box = j["plot_command"].split("--box ")[1]
check(all(len(v) <= 6 for v in box.split(",")), f"--box {box}")

# regression: plot region kept no hidden mode, so (Kd*s^2+Kp*s+Ki)/s * s/(s+1) (s cancelled)
# was shaded stable for Kp > -1, Ki > -1; the root at s = 0 makes it never stable, as
# design pid and stability say
j = run_json("design", "pid", "s/(s+1)", "--kd", "1")
check(j["empty"] is True, f"s/(s+1): empty {j['empty']}")
code, out, err = run("plot", "region", "(Kd*s^2+Kp*s+Ki)/s*(s/(s+1))", "--subs", "Kd=1", "--x", "Kp",
                     "--y", "Ki", "--format", "json")
import json
p = json.loads(out) if code == 0 else {}
check(code == 0 and p["systems"][0]["conditions"] == "False" and "no stable point in the box" in p["notes"],
      f"plot region with a hidden mode: {p.get('systems')} {p.get('notes')}")

for args, status, what in [
    (["design", "pid", "1/((s+a)*(s+2))", "--kd", "1"], 3, "a free parameter"),
    (["design", "pid", "1/(s+1)", "--kd", "1", "--ki", "2"], 2, "both --kd and --ki"),
    (["design", "pid", "1/(s+1)"], 2, "neither --kd nor --ki"),
    (["design", "pid", "1/(s+1)", "--kd", "1", "--zeta", "1/2"], 2, "an option of another form"),
    (["design", "pid", "1/(s+1)", "--kd", "x"], 2, "--kd not a number"),
    (["design", "pid", "1/(s^2+sqrt(2)*s+1)", "--kd", "1"], 3, "irrational coefficients"),
]:
    code, out, err = run(*args)
    check(code == status and err.startswith("error:"), f"{what}: exit {code} {err.strip()}")
code, out, err = run("design", "pid", "1/((s+a)*(s+2))", "--kd", "1")
check("a" in err and "--subs" in err, f"names the parameter: {err.strip()}")
# regression: without --box, plot region probed [-10, 10]^2 only and cut this bounded region
# (-6 < Kp < 66, 0 < Ki < 36) off, so it looked unbounded
j = run_json("plot", "region", "(Kd*s^2+Kp*s+Ki)/s*(1/((s+1)*(s+2)*(s+3)))", "--subs", "Kd=1", "--x", "Kp", "--y", "Ki")
check(j["x_range"][0] <= -6 and j["x_range"][1] >= 66 and j["y_range"][1] >= 36, f"default box holds the region: {j['x_range']} {j['y_range']}")
finish()

