"""CLI tests of `sdomain locus`: JSON fields with the right answers, exit statuses and
error lines, --at / --negative / --samples / csv, and the round trip of every exact string
the command writes (SymPy's sympify and sdomain's own parser read the same number)."""
import cmath
import json
import math

import sympy as sp

from clitest import check, finish, run, run_json


def num(text):
    return complex(sp.N(sp.sympify(str(text).replace("^", "**"), locals={"I": sp.I, "pi": sp.pi})))


def close(a, b, tol=1e-9):
    return abs(complex(a) - complex(b)) <= tol * max(1.0, abs(complex(b)))


# --- the course's first example --------------------------------------------------------
j = run_json("locus", "K/(s*(s+1)*(s+2))")
check(j["command"] == "locus" and j["n"] == 3 and j["m"] == 0 and j["n_minus_m"] == 3, "n, m")
check(sorted(num(p).real for p in j["poles"]) == [-2, -1, 0], f"poles {j['poles']}")
check(j["asymptotes"]["centroid"] == "-1", f"centroid {j['asymptotes']['centroid']}")
check([num(a).real for a in j["asymptotes"]["angles"]] == [60, 180, -60], f"angles {j['asymptotes']['angles']}")
segs = [(s["lower_value"], s["upper_value"]) for s in j["real_axis_segments"]]
check(segs == [(None, -2.0), (-1.0, 0.0)], f"segments {segs}")
bp = {round(b["s_value"][0], 6): b for b in j["break_points"]}
b = bp[round(-1 + 3 ** 0.5 / 3, 6)]
check(close(num(b["s"]), -1 + 3 ** 0.5 / 3) and close(num(b["K"]), 2 * 3 ** 0.5 / 9), f"break point {b}")
check(b["on_locus"] is True and b["kind"] == "locus" and b["exact"] is True, "break point on the locus")
c = bp[round(-1 - 3 ** 0.5 / 3, 6)]
check(c["on_locus"] is False and c["kind"] == "complementary" and c["K_value"] < 0, "complementary break point")
check(len(j["jw_crossings"]) == 1, f"crossings {j['jw_crossings']}")
x = j["jw_crossings"][0]
check(x["omega"] == "sqrt(2)" and x["K"] == "6" and x["K_value"] == 6.0, f"crossing {x}")
check(sorted(x["roots"]) == sorted(["I*sqrt(2)", "-I*sqrt(2)"]), f"crossing roots {x['roots']}")
check(j["departure_angles"] == [] and j["arrival_angles"] == [], "no complex poles or zeros")
check(len(j["branches"]) == 3, "three branches")
for br in j["branches"]:
    check(len(br["points"]) == len(br["K"]) == j["gain_range"]["steps"] + 1, "points per branch")
    check(br["K"][0] == 0 and br["to"] == "oo" and br["asymptote_angle"] in (60, 180, -60), f"branch {br['from']}")
    for (re, im), k in zip(br["points"][::25], br["K"][::25]):
        s = complex(re, im)
        res = abs(s**3 + 3 * s**2 + 2 * s + k) / max(abs(s) ** 3 + 3 * abs(s) ** 2 + 2 * abs(s) + abs(k), 1e-300)
        check(res < 1e-9, f"traced point {s} at K={k}: residual {res}")
check(j["gain_range"]["steps"] == 400 and j["gain_range"]["complete"] is True, "default 400 steps")
v = j["view"]
check(v["xmin"] < -2 and v["xmax"] > 0 and v["ymin"] < -1.5 and v["ymax"] > 1.5, f"view {v}")

# --- the second example: departure angle, break-in -------------------------------------
j = run_json("locus", "K*(s+2)/(s^2+2*s+3)", "--samples", "50")
d = {a["pole"]: a for a in j["departure_angles"]}
check(set(d) == {"-1 + I*sqrt(2)", "-1 - I*sqrt(2)"}, f"departure poles {list(d)}")
check(abs(d["-1 + I*sqrt(2)"]["angle_value"] - 144.7356103) < 1e-6, "departure 144.7356")
check(close(num(d["-1 + I*sqrt(2)"]["angle"]), 90 + math.degrees(math.atan(2 ** 0.5))), "exact departure angle")
check(abs(d["-1 - I*sqrt(2)"]["angle_value"] + 144.7356103) < 1e-6, "mirror departure")
check(any(close(num(b["s"]), -2 - 3 ** 0.5) and close(num(b["K"]), 2 + 2 * 3 ** 0.5) for b in j["break_points"]),
      "break-in at -2 - sqrt(3)")
check(j["jw_crossings"] == [] and len(j["complementary_jw_crossings"]) == 1, "only the complementary crossing")
check(len(j["branches"][0]["points"]) == 51, "--samples 50 gives 51 points")
ends = sorted(str(b["to"]) for b in j["branches"])
check(ends == ["-2", "oo"], f"branch ends {ends}")

# --- --negative, --at, --gain ----------------------------------------------------------
j = run_json("locus", "K/(s*(s+1)*(s+2))", "--negative", "--samples", "40")
check(j["negative"] is True and [num(a).real for a in j["asymptotes"]["angles"]] == [0, 120, -120], "complementary asymptotes")
check(all(k <= 0 for k in j["branches"][0]["K"]), "K <= 0 on the complementary locus")
check(any(b["on_locus"] and b["K_value"] < 0 for b in j["break_points"]), "complementary break point is on it")

j = run_json("locus", "K/(s*(s+1)*(s+2))", "--at", "-1/3+I*sqrt(5)/3", "--samples", "10")
a = j["at"]
check(a["on_locus"] is False and a["kind"] == "off" and a["K"] is None, f"at off the locus {a}")
s0 = complex(-1 / 3, 5 ** 0.5 / 3)
check(close(num(a["K_magnitude"]), abs(s0 * (s0 + 1) * (s0 + 2))), "magnitude criterion")
check(close(a["angle_value"], -math.degrees(cmath.phase(s0 * (s0 + 1) * (s0 + 2)))), "angle of G")
j = run_json("locus", "K/(s*(s+1)*(s+2))", "--at", "-3")
check(j["at"]["on_locus"] is True and j["at"]["K"] == "6" and j["at"]["angle"] == "180", f"at -3: {j['at']}")
check(len(j["at"]["closed_loop_poles"]) == 3, "closed-loop poles at the gain")

j = run_json("locus", "a/(s*(s+a))", "--gain", "a", "--samples", "10")
check(j["gain"] == "a" and j["denominator"] == "s^2" and j["numerator"] == "s + 1", f"--gain a: {j['numerator']}/{j['denominator']}")
j = run_json("locus", "1/(s*(s+4))", "--samples", "10")
check(j["loop"] == "K/(s^2 + 4*s)" and j["asymptotes"]["centroid"] == "-2", f"gain multiplies the loop: {j['loop']}")
check(any(b["s"] == "-2" and b["K"] == "4" for b in j["break_points"]), "break point of K/(s(s+4))")

# --- csv --------------------------------------------------------------------------------
code, out, err = run("locus", "K/(s*(s+1))", "--samples", "20", "--format", "csv")
lines = out.strip().splitlines()
check(code == 0 and lines[0] == "branch,K,re,im" and len(lines) == 1 + 2 * 21, f"csv: {code} {len(lines)} lines")
for line in lines[1:]:
    _, k, re, im = line.split(",")
    s = complex(float(re), float(im))
    check(abs(s * s + s + float(k)) <= 1e-9 * (abs(s) ** 2 + abs(s) + float(k)), f"csv point {line}")

# --- errors -------------------------------------------------------------------------------
for args, status, needle in [
    (("locus", "K^2/(s+1)"), 3, "non-linearly"),
    (("locus", "K*sin(s)/(s+1)"), 2, "not a rational function"),
    (("locus", "K*exp(-s)/(s+1)"), 3, "dead time"),
    (("locus", "K*(s+1)^2/(s+2)"), 3, "more zeros than poles"),
    (("locus", "a*K/(s+1)"), 2, "depends on a"),
    (("locus", "K/(s+1)", "--at", "s"), 2, "--at"),
    (("locus", "K/(s+1)", "--samples", "x"), 2, "--samples"),
    (("locus", "K/(s+1)", "--gain", "s"), 2, ""),
    (("locus", "K/(s+1))"), 2, "column"),
]:
    code, out, err = run(*args)
    lines = err.strip().splitlines()
    check(code == status and len(lines) == 1 and lines[0].startswith("error:") and needle in lines[0],
          f"{args}: exit {code}, stderr {err.strip()!r}")

# --- round trip of every exact string -------------------------------------------------------
def strings(j):
    out = list(j["poles"]) + list(j["zeros"]) + [j["asymptotes"]["centroid"]] + j["asymptotes"]["angles"]
    for b in j["break_points"]:
        out += [b["s"], b["K"]]
    for c in j["jw_crossings"] + j["complementary_jw_crossings"]:
        out += [c["omega"], c["K"]]
    for a in j["departure_angles"] + j["arrival_angles"]:
        out += [a["angle"], a.get("pole", a.get("zero"))]
    for g in j["real_axis_segments"]:
        out += [x for x in (g["lower"], g["upper"]) if x is not None]
    return [x for x in out if x is not None]


for loop in ["K*(s+2)/(s^2+2*s+3)", "K*(s+3)/(s*(s+1)*(s+2)*(s+4))", "K*(s^2+2*s+2)/(s*(s+3)*(s+4))",
             "K/(s*(s+4)*(s^2+4*s+20))", "K/((s^2+1)^2*s)"]:
    j = run_json("locus", loop, "--samples", "10")
    for text in strings(j):
        try:
            value = num(text)
        except Exception as exc:  # noqa: BLE001
            check(False, f"sympify({text!r}) failed: {exc}")
            continue
        code, out, err = run("tf", text, "--format", "json")
        if code != 0:
            check(False, f"sdomain cannot read back {text!r}: {err.strip()}")
            continue
        back = json.loads(out)["transfer_function"]
        check(close(num(back), value, 1e-12), f"round trip of {text!r} gave {back!r}")

finish()
