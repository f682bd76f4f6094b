"""CLI tests of response, specs and sserror: JSON fields with the right mathematics (checked
with SymPy), the sampled CSV against the closed form, exit statuses and error lines, round
trips of the time functions through SymPy and sdomain's own parser, and the derivation."""
import cmath
import math

import sympy as sp

from clitest import check, finish, run, run_json

T = sp.Symbol("t", positive=True)
S = sp.Symbol("s")


def sym(text):
    names = {n: sp.Symbol(n, positive=True) for n in ("T", "zeta", "wn", "K", "J", "F", "Kp", "Kd", "Kh", "T1", "T2")}
    names.update({"t": T, "s": S, "Heaviside": sp.Heaviside, "DiracDelta": sp.DiracDelta, "I": sp.I, "pi": sp.pi})
    return sp.sympify(text.replace("^", "**"), locals=names)


def same(got, want, point=None, var=T, at=(0.3, 1.1, 2.9)):
    g, w = sym(got), sym(want)
    pt = {sp.Symbol(k, positive=True): v for k, v in (point or {}).items()}
    for x in at:
        pt[var] = x
        a, b = complex(g.subs(pt).evalf()), complex(w.subs(pt).evalf())
        if abs(a - b) > 1e-9 * max(1, abs(b)):
            return False
    return True


# --- response -----------------------------------------------------------------------------
j = run_json("response", "1/(T*s+1)", "--input", "ramp", "--assume", "T>0")
check(same(j["output"], "t - T + T*exp(-t/T)", {"T": 1.7}), f"first-order ramp {j['output']}")
check(same(j["error"], "T*(1 - exp(-t/T))", {"T": 1.7}), f"ramp error {j['error']}")
check(j["final_error"] == "T" and j["final_value"] is None and "does not apply" in j["final_value_note"],
      f"final values {j['final_value']} {j.get('final_value_note')} {j['final_error']}")
fo = j["identification"]["first_order"]
check(fo["T"] == "T" and abs(fo["c_at_T_value"] - (1 - math.exp(-1))) < 1e-12, f"first-order id {fo}")
check(sym(fo["half_life"]).equals(sym("T*log(2)")), f"half-life {fo['half_life']}")

j = run_json("response", "6000/((s^2+12*s+100)*(s+0.6))", "--input", "step")
check(j["final_value"] == "100", f"final value {j['final_value']}")
check(j["dominant_poles"] == ["-3/5"] and j["dominant_ratio"] == "10", f"dominant {j['dominant_poles']} {j['dominant_ratio']}")
check(j["reduced_model"] == "60/(s + 3/5)", f"reduced model {j['reduced_model']}")
check(same(j["output"], "100 - 250000/2329*exp(-3/5*t) + 17100/2329*exp(-6*t)*cos(8*t) - 5925/2329*exp(-6*t)*sin(8*t)"),
      "third-order step response")
# the closed form goes back through the Laplace rules to C(s): a round trip through our parser
k = run_json("laplace", j["output"])
check(same(k["result"], "6000/(s*(s^2+12*s+100)*(s+3/5))", var=S, at=(0.7, 1.9, 3.1)), f"round trip {k['result']}")
# and SymPy reads every expression field
for key in ("output", "error", "transform", "error_transform", "reduced_model"):
    sym(j[key])

j = run_json("response", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "zeta>0", "--assume", "wn>0")
check(j["output"] is None and [c["condition"] for c in j["cases"]] == ["zeta < 1", "zeta == 1", "zeta > 1"],
      f"cases {[c['condition'] for c in j['cases']]}")
under = j["cases"][0]
check(same(under["output"], "1 - exp(-zeta*wn*t)*(cos(wn*sqrt(1-zeta^2)*t) + zeta/sqrt(1-zeta^2)*sin(wn*sqrt(1-zeta^2)*t))",
           {"zeta": 0.4, "wn": 2.5}), "underdamped case")
check(all(c["final_value"] == "1" and c["final_error"] == "0" for c in j["cases"]), "final values per case")

j = run_json("response", "(s+2)/(s+1)", "--input", "impulse")
check(j["output"] == "DiracDelta(t) + exp(-t)", f"impulse response {j['output']}")
code, out, err = run("response", "1/(s+1)", "--input", "sin(2*t)", "--format", "json")
check(code == 0 and "oscillating" in out, "sine input: the FVT does not apply")

# sampled CSV from the compiled modes, against the closed form
code, out, err = run("response", "4/(s^2+2*s+4)", "--samples", "201", "--tmax", "10", "--format", "csv")
lines = out.strip().split("\n")
check(code == 0 and lines[0] == "t,c,e" and len(lines) == 202, f"csv shape {lines[:2]} {len(lines)}")
worst = 0
for line in lines[1::20]:
    t, c, e = map(float, line.split(","))
    w = math.sqrt(3)
    want = 1 - math.exp(-t) * (math.cos(w * t) + math.sin(w * t) / w)
    worst = max(worst, abs(c - want), abs(e - (1 - want)))
check(worst < 1e-13, f"csv values off by {worst}")
check(float(lines[-1].split(",")[0]) == 10.0, "last sample at tmax")
j = run_json("response", "1/(s+1)", "--samples", "3", "--tmax", "2")
check(j["samples"]["t"] == [0, 1, 2] and abs(j["samples"]["c"][2] - (1 - math.exp(-2))) < 1e-14, "json samples")

# bad input
code, out, err = run("response", "1/(s+1)", "--input", "foo")
check(code == 2 and err.startswith("error:") and "foo" in err and "column" in err, f"--input foo: {code} {err}")
code, out, err = run("response", "1/(s+1)", "--format", "csv")
check(code == 2 and "--samples" in err, f"csv without samples: {code} {err}")
code, out, err = run("response", "1/(T*s+1)", "--samples", "10", "--format", "csv")
check(code == 3 and "T" in err, f"csv with a parameter: {code} {err}")
code, out, err = run("response", "1/(s+1)", "--samples", "1")
check(code == 2, f"one sample: {code} {err}")
code, out, err = run("response", "1/(s+1)", "--samples", "100", "--tmax", "-1", "--format", "csv")
check(code == 2, f"negative tmax: {code} {err}")
code, out, err = run("response", "1/(s+1)", "--input", "step(")
check(code == 2 and "column" in err, f"bad syntax in --input: {code} {err}")

# --- specs --------------------------------------------------------------------------------
j = run_json("specs", "4/(s^2+2*s+4)")
check(j["zeta"] == "1/2" and j["wn"] == "2" and j["wd"] == "sqrt(3)" and j["sigma"] == "1", "identification")
check(j["class"] == "underdamped" and j["order"] == 2, "class and order")
check(abs(j["tp"]["value"] - math.pi / math.sqrt(3)) < 1e-12, f"tp {j['tp']}")
check(abs(j["tp"]["formula_value"] - math.pi / math.sqrt(3)) < 1e-12 and j["tp"]["formula_general"] == "pi/wd", "tp formula")
check(abs(j["Mp"]["value"] - math.exp(-math.pi / math.sqrt(3))) < 1e-12, f"Mp {j['Mp']}")
check(abs(j["Mp"]["percent"] - 100 * j["Mp"]["value"]) < 1e-9, "Mp in percent")
check(j["tr"]["definition"] == "0-100%" and j["tr"]["value"] == j["tr"]["value_0_100"]
      and j["tr"]["value_10_90"] is not None, f"tr {j['tr']}")
check(abs(j["tr"]["value"] - (math.pi - math.acos(0.5)) / math.sqrt(3)) < 1e-12, "tr value")
check(j["ts"]["approx"] == "4" and j["ts"]["band"] == 2 and 3.9 < j["ts"]["value"] < 4.2, f"ts {j['ts']}")
j5 = run_json("specs", "4/(s^2+2*s+4)", "--band", "5")
check(j5["ts"]["approx"] == "3" and j5["ts"]["value"] < j["ts"]["value"], "5% band")
marks = {m["name"]: m for m in j["marks"]}
check(abs(marks["tp"]["c"] - (1 + j["Mp"]["value"])) < 1e-12 and abs(marks["td"]["c"] - 0.5) < 1e-12, "plot marks")

j = run_json("specs", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "0<zeta<1", "--assume", "wn>0")
check(j["tp"]["value"] is None and same(j["tp"]["formula"], "pi/(wn*sqrt(1-zeta^2))", {"zeta": 0.3, "wn": 2}, at=(0,)),
      f"symbolic tp {j['tp']}")
check(same(j["Mp"]["formula"], "exp(-zeta*pi/sqrt(1-zeta^2))", {"zeta": 0.3, "wn": 2}, at=(0,)), "symbolic Mp")
check(same(j["ts"]["approx"], "4/(zeta*wn)", {"zeta": 0.3, "wn": 2}, at=(0,)), "symbolic ts")

j = run_json("specs", "2/(3*s+1)")
check(j["time_constant"] == "3" and j["tr"]["definition"] == "10-90%" and j["tp"]["value"] is None, "first order")
check(abs(j["td"]["value"] - 3 * math.log(2)) < 1e-12 and j["td"]["formula"] == "3*log(2)", f"first-order td {j['td']}")
check(j["Mp"]["value"] == 0, "no overshoot")

j = run_json("specs", "6/((s+3)*(s^2+s+2))")
check(j["order"] == 3 and j["damping_from"] == "dominant poles" and j["class"] == "underdamped", "third order: dominant pair")
check(abs(j["wn"+"_value"] - math.sqrt(2)) < 1e-12, f"dominant wn {j['wn']}")

code, out, err = run("specs", "1/(s^2-s+1)")
check(code == 3 and "right half-plane" in err and "1/2 + I*sqrt(3)/2" in err, f"unstable: {code} {err}")
code, out, err = run("specs", "1/(s^2+4)")
check(code == 3 and "imaginary axis" in err, f"marginal: {code} {err}")
code, out, err = run("specs", "4/(s^2+2*s+4)", "--band", "7")
check(code == 2 and "--band" in err, f"band 7: {code} {err}")

code, out, err = run("specs", "4/(s^2+2*s+4)", "--steps")
check(code == 0 and out.index("Compare with the standard form") < out.index("The poles") < out.index("Formulas")
      and "wn^2 = a2/a0" in out and "tp = pi/wd = pi/(sqrt(3)) = pi*sqrt(3)/3" in out, "specs derivation order")
for fmt in ("latex", "markdown"):
    code, out, err = run("specs", "4/(s^2+2*s+4)", "--format", fmt, "--steps")
    check(code == 0 and "\\omega_d" in out, f"specs as {fmt}")

# --- issue 14.4: tp and Mp describe the same peak ------------------------------------------
# The step response computed independently: poles by SymPy's nroots, residues of G(s)/s,
# every local maximum above the final value refined by Newton on c'(t) = 0.
def step_peaks(num, den, t_end, dt=1e-3):
    n, d = sp.Poly(sym(num), S), sp.Poly(sym(den), S)
    final = float(n.eval(0) / d.eval(0))
    dd = d.diff(S)
    modes = [(complex(n.eval(p) / (p * dd.eval(p))), complex(p)) for p in d.nroots(n=30)]
    c = lambda t: final + sum(r * cmath.exp(p * t) for r, p in modes).real
    dc = lambda t: sum(r * p * cmath.exp(p * t) for r, p in modes).real
    ddc = lambda t: sum(r * p * p * cmath.exp(p * t) for r, p in modes).real
    peaks = []
    k = 1
    while k * dt < t_end:
        if dc((k - 1) * dt) > 0 >= dc(k * dt):
            t = k * dt
            for _ in range(30):
                t -= dc(t) / ddc(t)
            if c(t) > final:
                peaks.append((t, c(t) / final - 1))
        k += 1
    return peaks


G_NUM, G_DEN = "s^2+5*s+5", "s^4+1.65*s^3+5*s^2+6.5*s+2"
peaks = step_peaks(G_NUM, G_DEN.replace("1.65", "33/20").replace("6.5", "13/2"), 40)
first, largest = peaks[0], max(peaks, key=lambda p: p[1])
j = run_json("specs", f"({G_NUM})/({G_DEN})", "--verify")
check(abs(j["tp"]["value"] - first[0]) < 1e-8 and abs(j["Mp"]["value"] - first[1]) < 1e-10,
      f"specs: tp {j['tp']} and Mp {j['Mp']} of the first peak {first}")
check(j["Mp_max"] is not None and abs(j["Mp_max"]["value"] - largest[1]) < 1e-10
      and abs(j["t_max"]["value"] - largest[0]) < 1e-8 and largest[0] > first[0] + 1,
      f"specs: Mp_max {j['Mp_max']} at t_max {j['t_max']}, want the largest peak {largest}")
check(abs(j["Mp"]["percent"] - 100 * first[1]) < 1e-8 and j["verified"] is True, f"specs Mp percent {j['Mp']}")
code, out, err = run("specs", f"({G_NUM})/({G_DEN})")
check(code == 0 and "Mp (at tp)" in out and "Mp_max (at t_max)" in out and "t_max (largest peak)" in out,
      f"specs text, both peaks {out}")
j = run_json("specs", "4/(s^2+2*s+4)")
check(j["Mp_max"] is None and j["t_max"] is None, f"second order: the first peak is the largest {j['Mp_max']}")

# --- sserror ------------------------------------------------------------------------------
j = run_json("sserror", "K/(s*(T1*s+1))", "--assume", "K>0", "--assume", "T1>0")
check(j["type"] == 1 and j["Kp"] == "oo" and j["Kv"] == "K" and j["Ka"] == "0", f"type 1 constants {j}")
check(j["ess"] == {"step": "0", "ramp": "1/K", "parabola": "oo"}, f"type 1 errors {j['ess']}")
check(j["closed_loop_stable"] is True, "stable under the assumptions")
j = run_json("sserror", "10/(s*(s+1))", "--H", "10/(s+10)")
check(j["unity_feedback"] is False and j["type"] == 1 and j["output_error"]["type"] == 2, "non-unity")
check(j["ess"]["ramp"] == "1/10" and j["output_error"]["ess"]["ramp"] == "0"
      and j["output_error"]["ess"]["parabola"] == "11/100", f"non-unity errors {j['ess']} {j['output_error']}")
j = run_json("sserror", "10/(s*(s-1))")
check(j["closed_loop_stable"] is False and j["ess"]["ramp"] is None and j["ess_if_stable"]["ramp"] == "-1/10",
      f"unstable loop {j}")


def error_row(L, what):
    """type, Kp, Kv, Ka and e_ss (step, ramp, parabola) of the actuating error of a unity loop
    with open loop L, by exact SymPy limits at s = 0 (what: 'oo' for infinity)."""
    num, den = sp.fraction(sp.cancel(sp.together(L)))
    N = 0
    while sp.Poly(den, S).eval(0) == 0:
        den = sp.cancel(den / S)
        N += 1
    lim = lambda e: sp.limit(e, S, 0, "+")
    consts = [lim(S**k * L) for k in range(3)]
    ess = [lim(S * S**-k / (1 + L)) for k in (1, 2, 3)]
    return N, consts, ess


def same_limit(got, want):
    if want in (sp.oo, -sp.oo, sp.zoo):
        return got == "oo"
    return got != "oo" and got is not None and sp.simplify(sym(got) - want) == 0


# issue 14.3: with H != 1 the contract fields are the course's actuating error E = R - HC
# (type and constants of G H), output_error is r - c (type and constants of the equivalent
# unity loop G_eq = G/(1 + G(H - 1))); each row's e_ss is also the limit taken directly from
# the closed loop T = G/(1 + GH): E = R(1 - H T), r - c = R(1 - T).
for G, H in [("10/(s*(s+2))", "1/(s+5)"), ("10/(s*(s+1))", "10/(s+10)"), ("4/(s+1)", "2"),
             ("K/(s*(J*s+F))", "1+Kh*s"), ("K/(s*(s+1)*(s+2))", "1")]:
    j = run_json("sserror", G, "--H", H, "--assume", "K>0", "--assume", "J>0", "--assume", "F>0", "--assume", "Kh>0", "--verify")
    g, h = sym(G), sym(H)
    T = g / (1 + g * h)
    for row, L, direct in [(j, g * h, 1 - h * T), (j["output_error"], sp.cancel(g / (1 + g * (h - 1))), 1 - T)]:
        N, consts, ess = error_row(L, row.get("error"))
        check(row["type"] == N, f"sserror {G} --H {H}: {row.get('error')} type {row['type']}, want {N}")
        for name, want in zip(("Kp", "Kv", "Ka"), consts):
            check(same_limit(row[name], want), f"sserror {G} --H {H}: {row.get('error')} {name} {row[name]}, want {want}")
        for k, (name, want) in enumerate(zip(("step", "ramp", "parabola"), ess)):
            straight = sp.limit(S * S**-(k + 1) * direct, S, 0, "+")
            check(same_limit(row["ess"][name], want) and same_limit(row["ess"][name], straight),
                  f"sserror {G} --H {H}: {row.get('error')} e_ss({name}) {row['ess'][name]}, want {want} = {straight}")
    check(j["error"] == "E = R - H*C" and j["output_error"]["error"] == "r - c", f"sserror labels {j['error']}")
    check(j["verified"] is True, f"sserror {G} --H {H} --verify: {j.get('verify_method')}")
# the equivalent loop as written: 10/(s^2 - s + 10), not GiNaC's -10/(-s^2 + s - 10)
j = run_json("sserror", "10/(s*(s-1))", "--H", "2")
check(j["output_error"]["open_loop"] == "10/(s^2 - s + 10)" and j["open_loop"] == "20/(s*(s - 1))",
      f"sserror open loops as written: {j['open_loop']} {j['output_error']['open_loop']}")
code, out, err = run("sserror", "10/(s*(s+2))", "--H", "1/(s+5)")
check(code == 0 and "actuating error E = R - H*C (course)" in out and "output error r - c" in out
      and "G_eq(s) = (10*s + 50)/(s^3 + 7*s^2 - 40)" in out and "G(s)H(s) = 10/(s*(s + 2)*(s + 5))" in out, f"sserror non-unity text {out}")
code, out, err = run("sserror", "K/(s*(s+2))", "--steps")
check(code == 0 and "Type 1:  0  |  1/Kv  |  oo  <- this system" in out and "K > 0" in out, f"sserror table {out}")

# regression (fuzz campaign 2026-12-22): a parameter entering non-rationally (a^b, sqrt(a))
# reached the Routh engine through sserror, whose fallback no longer swallowed GiNaC's
# "undefined degree" error: exit 1. The Routh engine refuses it (unsupported), and the
# stability of the quadratic is decided from its coefficients: stable iff a^b > 0.
for g, cond in (("1/(s^2+s*a^b+1)", "a^b > 0"), ("1/(s^2+s*sqrt(a)+1)", "sqrt(a) > 0")):
    code, out, err = run("sserror", g)
    check(code == 0 and cond in out, f"sserror {g}: exit {code} {err.strip()} {out[-300:]}")
code, out, err = run("routh", "s^2+s*a^b+1")
check(code == 3 and "parameters must enter rationally" in err, f"routh refuses a^b: {code} {err}")

finish()
