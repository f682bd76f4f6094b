"""CLI tests of `sdomain plot bode|nyquist|nichols`: what is drawn, checked against the mathematics.

The Bode phase is the exact continuous phase (K/(s(s+1)(s+2)) falls from -90 deg to -270 deg
without a 360 deg jump, 1/s^3 stays at -270 deg), the magnitude is 20 log10 |G(jw)|, the GM
marker sits at w = sqrt(2) with 20 log10 6 = 15.56 dB and the PM marker at the gain crossover
with 53.4107861777 deg; the Nyquist curve is G(jw) with its mirror image, the crossings carry
their exact values (-1/6 at sqrt(2)), the arcs at infinity of the indentations turn clockwise
by 180 deg per multiplicity; the data (csv/json) are the samples; the SVG is well-formed XML
with one curve per system and panel."""
import json
import math
import os
import random
import tempfile
import xml.etree.ElementTree as ET

from clitest import check, finish, run, run_json

tmp = tempfile.mkdtemp(prefix="sdomain-plot-frequency-test-")


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(b))


def curves(j, role):
    return [c for c in j["curves"] if c.get("role") == role]


def markers(j, role):
    return [m for m in j["markers"] if m.get("role") == role]


def points(c):
    return [p for p in c["points"] if p is not None]


def G3(w, K=1.0):  # K/(s(s+1)(s+2)) at s = jw
    s = 1j * w
    return K / (s * (s + 1) * (s + 2))


# --- Bode of K/(s(s+1)(s+2)) at K = 1 ---------------------------------------------------------
j = run_json("plot", "bode", "K/(s*(s+1)*(s+2))", "--subs", "K=1")
check(j["kind"] == "bode", "kind bode")
check([p["name"] for p in j["panels"]] == ["magnitude", "phase"], f"two panels {j.get('panels')}")
check(all(p["x_scale"] == "log" for p in j["panels"]), "logarithmic frequency axes")
check(j["panels"][0]["x_range"] == j["panels"][1]["x_range"], "the panels share the frequency axis")
lo, hi = j["panels"][0]["x_range"]
check(lo <= 0.45 / 10 and hi >= 2 * 10, f"the range spans a decade beyond the corners: {lo}, {hi}")
ph = curves(j, "phase")
check(len(ph) == 1, "one phase curve")
pp = points(ph[0])
check(abs(pp[0][1] + 90) < 1.5, f"the phase starts near -90 deg: {pp[0]}")
check(-270 < pp[-1][1] < -265, f"the phase falls to near -270 deg: {pp[-1]}")
check(all(b[1] <= a[1] + 1e-9 for a, b in zip(pp, pp[1:])), "the phase falls monotonically")
check(max(abs(b[1] - a[1]) for a, b in zip(pp, pp[1:])) < 5, "no phase jump (no 360 deg unwrapping)")
exact_phase = lambda w: -90 - math.degrees(math.atan(w)) - math.degrees(math.atan(w / 2))
check(max(abs(y - exact_phase(w)) for w, y in pp) < 1e-9, "the phase is -90 - atan(w) - atan(w/2)")
check(all(pp[i][0] < pp[i + 1][0] for i in range(len(pp) - 1)), "increasing frequencies")
mag = points(curves(j, "magnitude")[0])
check(max(abs(y - 20 * math.log10(abs(G3(w)))) for w, y in mag) < 1e-9, "the magnitude is 20 log10 |G(jw)|")
# adaptive sampling: a light resonance (zeta = 0.01) is refined where the curve bends
jr = run_json("plot", "bode", "1/(s^2+0.02*s+1)")
pr = points(curves(jr, "magnitude")[0])
per_decade = lambda a, b: sum(1 for w, _ in pr if a <= w < b) / math.log10(b / a)
check(per_decade(0.98, 1.02) > 20 * per_decade(10, 100), "denser sampling at the resonance")
check(abs(max(y for _, y in pr) - 20 * math.log10(1 / (2 * 0.01 * math.sqrt(1 - 0.01 ** 2)))) < 0.01,
      "the resonance peak M_r = 1/(2 zeta sqrt(1 - zeta^2)) is on the curve")
gm = markers(j, "gain_margin")
check(len(gm) == 1, f"one GM marker: {gm}")
if gm:
    check(close(gm[0]["omega_value"], math.sqrt(2)) and gm[0]["omega"] == "sqrt(2)", f"GM at w = sqrt(2): {gm[0]}")
    check(close(gm[0]["db_value"], 20 * math.log10(6), 1e-9), "GM = 20 log10 6 = 15.56 dB")
    check(close(gm[0]["y"], -20 * math.log10(6), 1e-9), "the GM marker on the magnitude curve")
    check(gm[0]["panel"] == "magnitude" and "15.56 dB" in gm[0]["label"], f"GM label {gm[0]['label']}")
pm = markers(j, "phase_margin")
check(len(pm) == 1, f"one PM marker: {pm}")
if pm:
    check(close(pm[0]["phase_margin_value"], 53.4107861777, 1e-9), f"PM 53.4107861777 deg: {pm[0]}")
    w = pm[0]["omega_value"]
    check(close(abs(G3(w)), 1.0, 1e-9), "the PM marker at |G| = 1")
    x = w * w
    check(abs(x ** 3 + 5 * x ** 2 + 4 * x - 1) < 1e-9, "w_gc^2 a root of x^3 + 5x^2 + 4x - 1")
    check(pm[0]["panel"] == "phase" and "53.41°" in pm[0]["label"], f"PM label {pm[0]['label']}")
guides = [l for l in j["lines"] if l.get("role") == "guide"]
check(any(l["name"] == "0 dB" and l["panel"] == "magnitude" for l in guides), "the 0 dB guide")
check(any(l["name"] == "-180 deg" and l["panel"] == "phase" for l in guides), "the -180 deg guide")
sysf = j["systems"][0]
check(sysf.get("gain_margin") == "6" and close(sysf.get("gain_margin_value", 0), 6), f"GM fact 6: {sysf}")
check(close(sysf.get("phase_margin_value", 0), 53.4107861777, 1e-9), "PM fact")
check(sysf.get("P_value") == 0 and sysf.get("N_value") == 0 and sysf.get("Z_value") == 0, "N = P = Z = 0")
check(sysf.get("stable") == "true", "closed loop stable")
data = j["data"][0]
check(data["columns"] == ["omega", "re", "im", "db", "phase_deg"], f"data columns {data['columns']}")
check(all(close(complex(r[1], r[2]), G3(r[0]), 1e-9) for r in data["rows"][:: max(1, len(data["rows"]) // 50)]),
      "the data rows are G(jw)")
asym = curves(j, "magnitude_asymptote")
if asym:  # the asymptotes of `bode` (when the construction is on the branch)
    a = points(asym[0])
    low = [p for p in a if p[0] < 0.1]
    check(all(close(y, -20 * math.log10(2 * w), 1e-6) for w, y in low), "the low-frequency asymptote 1/(2w)")

# --- type 3: 1/s^3 keeps -270 deg -----------------------------------------------------------------
j3 = run_json("plot", "bode", "1/s^3")
p3 = points(curves(j3, "phase")[0])
check(all(abs(y + 270) < 1e-9 for _, y in p3), "1/s^3: -270 deg at every frequency (never +90)")
check(all(close(y, -60 * math.log10(w), 1e-9) for w, y in points(curves(j3, "magnitude")[0])), "1/s^3: -60 dB/decade")
j2 = run_json("plot", "bode", "1/(s^2*(s+1))")
p2 = points(curves(j2, "phase")[0])
check(abs(p2[0][1] + 180) < 1 and abs(p2[-1][1] + 270) < 1, "type 2: from -180 deg to -270 deg")

# --- a delay: the phase -atan(w) - w T continues past -180 deg --------------------------------------
jd = run_json("plot", "bode", "exp(-s)/(s+1)", "--omega-max", "10")
pd = points(curves(jd, "phase")[0])
check(max(abs(y - (-math.degrees(math.atan(w)) - math.degrees(w))) for w, y in pd) < 1e-9,
      "delay: phase -atan(w) - w (degrees), continuous")
check(close(jd["panels"][1]["x_range"][1], 10), "--omega-max sets the range")

# --- a family: one curve per value in each panel, a legend ------------------------------------------
svg_path = os.path.join(tmp, "family.svg")
jf = run_json("plot", "bode", "K/(s*(s+1)*(s+2))", "--family", "K=1,2,5", "-o", svg_path)
check(len(curves(jf, "magnitude")) == 3 and len(curves(jf, "phase")) == 3, "three systems, two panels")
check([s["label"] for s in jf["systems"]] == ["K = 1", "K = 2", "K = 5"], f"family labels {[s['label'] for s in jf['systems']]}")
gms = [s.get("gain_margin") for s in jf["systems"]]
check(gms == ["6", "3", "6/5"], f"GM = 6/K for K = 1, 2, 5: {gms}")
tree = ET.parse(svg_path)  # well-formed
ns = "{http://www.w3.org/2000/svg}"
polys = tree.getroot().iter(ns + "polyline")
roles = [p.get("data-role") for p in polys]
check(roles.count("magnitude") == 3 and roles.count("phase") == 3, f"SVG curves: {roles}")
panels = [g.get("data-panel") for g in tree.getroot().iter(ns + "g") if g.get("data-panel")]
check(panels == ["magnitude", "phase"], f"SVG panels {panels}")
legend = "".join(t.text or "" for g in tree.getroot().iter(ns + "g") if g.get("class") == "legend"
                 for t in g.iter(ns + "text"))
check("K = 5" in legend, f"legend {legend}")

# --- Nyquist of K/(s(s+1)(s+2)), K = 1 --------------------------------------------------------------
jn = run_json("plot", "nyquist", "1/(s*(s+1)*(s+2))")
check(jn["kind"] == "nyquist", "kind nyquist")
pos = points(curves(jn, "nyquist")[0])
neg = points(curves(jn, "nyquist_mirror")[0])
check(len(pos) == len(neg) and all(close(a[0], b[0]) and close(a[1], -b[1]) for a, b in zip(pos, reversed(neg))),
      "the mirror image is the conjugate, traversed from w = -oo")
rows = jn["data"][0]["rows"]
check(all(close(complex(r[1], r[2]), G3(r[0]), 1e-9) for r in rows[:: max(1, len(rows) // 50)]), "the samples are G(jw)")
xs = markers(jn, "real_axis_crossing")
check(len(xs) == 1 and xs[0]["value"] == "-1/6" and xs[0]["omega"] == "sqrt(2)", f"crossing -1/6 at sqrt(2): {xs}")
check(xs and close(xs[0]["x"], -1 / 6) and xs[0]["y"] == 0, "the crossing marker on the real axis")
check(xs and "-0.1667" in xs[0]["label"].replace("\u2212", "-"), f"crossing label {xs and xs[0]['label']}")
crit = markers(jn, "critical_point")
check(len(crit) == 1 and crit[0]["x"] == -1 and crit[0]["y"] == 0, "the -1 point")
unit = curves(jn, "unit_circle")
check(len(unit) == 1 and all(abs(math.hypot(*p) - 1) < 1e-12 for p in points(unit[0])), "the unit circle")
arcs = curves(jn, "indentation_arc")
check(len(arcs) == 1, f"one arc (the pole at the origin): {len(arcs)}")
if arcs:
    a = points(arcs[0])
    r = arcs[0]["radius_value"]
    check(all(abs(math.hypot(*p) - r) < 1e-9 * r for p in a), "the arc lies on the figure's radius")
    ang = [math.atan2(p[1], p[0]) for p in a]
    turn = sum(math.remainder(b - x, 2 * math.pi) for x, b in zip(ang, ang[1:]))
    check(turn < 0 and abs(math.degrees(-turn) - 180) < 45, f"clockwise by about 180 deg: {math.degrees(turn)}")
    check(max(p[0] for p in a) > 0.99 * r, "the arc passes the positive real axis (to the right)")
    check(close(math.hypot(*pos[0]), r, 1e-9), "the curve is clipped at the arc's radius")
    check(close(a[-1][0], pos[0][0], 1e-9) and close(a[-1][1], pos[0][1], 1e-9), "the arc joins the curve")
    check(abs(arcs[0]["start_deg_value"] - 90) < 1e-3 and abs(arcs[0]["end_deg_value"] + 90) < 1e-3,
          f"the engine's arc at infinity from 90 deg to -90 deg: {arcs[0]}")
    check(math.degrees(math.atan2(a[0][1], a[0][0])) > 90, "drawn from the mirror's end, beyond +90 deg (Re -> -3/4)")
sn = jn["systems"][0]
check(sn.get("N_value") == 0 and sn.get("P_value") == 0 and sn.get("Z_value") == 0, f"N P Z: {sn}")

# --- poles on the axis: 1/(s(s^2+4)) and 1/(s^2+1) --------------------------------------------------
jq = run_json("plot", "nyquist", "1/(s*(s^2+4))")
aq = curves(jq, "indentation_arc")
check(len(aq) == 3, f"arcs for s = 0 and s = +-2j: {[a.get('omega_value') for a in aq]}")
for a in aq:
    pts = points(a)
    ang = [math.atan2(p[1], p[0]) for p in pts]
    turn = math.degrees(sum(math.remainder(b - x, 2 * math.pi) for x, b in zip(ang, ang[1:])))
    check(abs(turn + 180 * a["multiplicity_value"]) < 1e-6, f"arc at w = {a.get('omega_value')} turns -180 deg: {turn}")
left = [a for a in aq if abs(a["omega_value"]) == 2]
check(len(left) == 2 and all(min(p[0] for p in points(a)) < -0.99 * a["radius_value"] for a in left),
      "the arcs at +-2j pass the negative real axis")
sq = jq["systems"][0]
check(sq.get("P_value") == 0 and sq.get("N_value") == 2 and sq.get("Z_value") == 2, f"1/(s(s^2+4)): N = Z = 2: {sq}")
notes = [t for t in jq["texts"] if t.get("role") == "indentation_note"]
check(len(notes) == 2, f"a note for each pole's arc: {[t['text'] for t in notes]}")
check(any("arcs at infinity" in n for n in jq["notes"]), "the note on the arcs' radius")
jc = run_json("plot", "nyquist", "1/(s^2+1)")
check(len(curves(jc, "indentation_arc")) == 2, "1/(s^2+1): arcs at +-j")
xc = markers(jc, "real_axis_crossing")  # G(jw) is real for every w: no count, the curve drawn
check(all(abs(p[1]) < 1e-12 for p in points(curves(jc, "nyquist")[0])), "1/(s^2+1): the curve on the real axis")

# --- the picture's own count: the drawn closed curve (w > 0, its mirror image, the arcs at
# infinity) winds around -1 as often as the engine's N says, clockwise (also when --radius cuts
# the crossings out of the disc: the arcs then turn as the stretch outside does) -----------------


def drawn_N(j):
    """Clockwise windings of the drawn curves around -1 (signed crossings of the ray x < -1)."""
    ccw = 0
    segments = []
    for c in j["curves"]:
        if c.get("role") not in ("nyquist", "nyquist_mirror", "indentation_arc"):
            continue
        pts = c["points"]
        segments += list(zip(pts, pts[1:]))
        first = points(c)[0]
        row = j["data"][0]["rows"][0]
        if c["role"] == "nyquist" and first == [row[1], row[2]]:
            # no arc through w = 0: the mirror image meets the curve at G(0) (the first sample
            # and its conjugate, a step too small to see)
            segments.append(([first[0], -first[1]], first))
    for a, b in segments:
        if a is None or b is None or (a[1] > 0) == (b[1] > 0):
            continue
        x = a[0] + (b[0] - a[0]) * (0 - a[1]) / (b[1] - a[1])
        if x < -1:
            ccw += 1 if a[1] > 0 else -1
    return -ccw


for args, want in (
    (("K/(s*(s+1)*(s+2))", "--subs", "K=1"), 0),
    (("K/(s*(s+1)*(s+2))", "--subs", "K=10"), 2),
    (("1/(s*(s^2+4))",), 2),
    (("(s+1)/(s^2*(s-1))",), None),
    (("K*(s+1)/(s*(s-1))", "--subs", "K=1/2"), None),
    (("K*(s+1)/(s*(s-1))", "--subs", "K=2"), None),
    (("10*(s+1)^2/(s^3*(s/20+1)^2)",), 0),
    (("10*(s+1)^2/(s^3*(s/20+1)^2)", "--radius", "3"), 0),
    (("(s+1)/(s^2*(s+10))",), 0),
    (("40*(s-1)/(s^2+6)",), 1),  # G(0) = -20/3 < -1: the curve meets its mirror image there
    (("10/((s^2+3*s+1)*(s-1))",), 1),
):
    jw = run_json("plot", "nyquist", *args)
    n = jw["systems"][0].get("N_value")
    check(n is not None and (want is None or n == want), f"{args}: N = {n}, expected {want}")
    check(drawn_N(jw) == n, f"{args}: the drawn curve winds {drawn_N(jw)} times around -1, N = {n}")
# seeded random loops (poles at the origin and on the axis, unstable factors, gains of both
# signs): the picture's winding is the engine's N every time
rng = random.Random(16)
for k in range(60):
    factors = []
    for _ in range(rng.randint(1, 4)):
        t = rng.random()
        if t < 0.2:
            factors.append("s")
        elif t < 0.35:
            factors.append(f"(s^2+{rng.randint(1, 9)})")
        elif t < 0.6:
            factors.append(f"(s+{rng.randint(-3, 6)})")
        else:
            factors.append(f"(s^2+{rng.randint(-2, 4)}*s+{rng.randint(1, 12)})")
    num = rng.choice(["1", "(s+1)", "(s+2)", "(s-1)", "(s^2+s+1)", "(s+3)^2"])
    g = f"{rng.choice(['1/2', '1', '3', '10', '40', '-1'])}*{num}/({'*'.join(factors)})"
    code, out, err = run("plot", "nyquist", g, "--format", "json")
    if code != 0:
        check(code == 3, f"{g}: exit {code} {err.strip()}")
        continue
    jw = json.loads(out)
    n = jw["systems"][0].get("N_value")
    if n is not None:  # None: the curve passes through -1
        check(drawn_N(jw) == n, f"{g}: the drawn curve winds {drawn_N(jw)} times around -1, N = {n}")

jr = run_json("plot", "nyquist", "10*(s+1)^2/(s^3*(s/20+1)^2)", "--radius", "3")
ar = curves(jr, "indentation_arc")
check(len(ar) == 1 and ar[0]["radius_value"] == 3, "--radius 3: one arc on the circle of radius 3")
check([round(m["x"], 4) for m in markers(jr, "real_axis_crossing")] == [-0.3118],
      f"--radius 3: only the crossing inside the disc is marked: {markers(jr, 'real_axis_crossing')}")
check(any("-16.04" in n and "outside" in n for n in jr["notes"]), f"the crossing outside named in a note: {jr['notes']}")
check(max(math.hypot(*p) for p in points(curves(jr, "nyquist")[0])) <= 3 + 1e-9, "--radius 3: the curve inside the disc")

# --- Nichols ------------------------------------------------------------------------------------------
jh = run_json("plot", "nichols", "1/(s*(s+1)*(s+2))")
hc = points(curves(jh, "nichols")[0])
hr = jh["data"][0]["rows"]
check(all(close(r[4], exact_phase(r[0]), 1e-9) and close(r[3], 20 * math.log10(abs(G3(r[0]))), 1e-9) for r in hr),
      "Nichols samples: the exact phase and dB")
box = jh["x_range"] + jh["y_range"]
check(all(box[0] - 1e-9 <= x <= box[1] + 1e-9 and box[2] - 1e-6 <= y <= box[3] + 1e-6 for x, y in hc),
      "the Nichols curve clipped to the chart")
check(any(m["x"] == -180 and m["y"] == 0 for m in markers(jh, "critical_point")), "the critical point (-180 deg, 0 dB)")
hg = markers(jh, "gain_margin")
check(len(hg) == 1 and close(hg[0]["x"], -180, 1e-9) and close(hg[0]["y"], -20 * math.log10(6), 1e-9),
      f"Nichols GM at (-180 deg, -15.56 dB): {hg}")

# --- csv ----------------------------------------------------------------------------------------------
code, out, err = run("plot", "bode", "1/(s+1)", "--format", "csv")
lines = out.strip().splitlines()
check(code == 0 and lines[0] == "system,omega,re,im,db,phase_deg", f"csv header {lines[:1]} {err}")
ok = True
for ln in lines[1:]:
    _, w, re_, im_, db, phd = ln.split(",")
    w, re_, im_, db, phd = map(float, (w, re_, im_, db, phd))
    g = 1 / (1 + 1j * w)
    ok = ok and close(re_, g.real, 1e-9) and close(im_, g.imag, 1e-9)
    ok = ok and close(db, 20 * math.log10(abs(g)), 1e-9) and close(phd, -math.degrees(math.atan(w)), 1e-9)
check(ok and len(lines) > 50, "csv rows: omega, G(jw), dB and phase")

# --- pictures --------------------------------------------------------------------------------------------
for kind, g in (("bode", "K/(s*(s+1)*(s+2))"), ("nyquist", "1/(s*(s^2+4))"), ("nichols", "1/(s*(s+1)*(s+2))")):
    png = os.path.join(tmp, kind + ".png")
    code, out, err = run("plot", kind, g, "--subs", "K=1", "-o", png) if "K" in g else run("plot", kind, g, "-o", png)
    if code == 3 and "rsvg-convert" in err:
        continue
    check(code == 0 and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", f"{kind}: PNG written ({err.strip()})")
    code, out, err = run("plot", kind, g.replace("K", "2"))
    check(code == 0 and ET.fromstring(out).tag == "{http://www.w3.org/2000/svg}svg", f"{kind}: SVG on stdout")

# --- bad input -------------------------------------------------------------------------------------------
for args, want in (
    (("plot", "bode", "1/(s+1)", "--omega-min", "-1"), 2),
    (("plot", "bode", "1/(s+1)", "--omega-min", "x"), 2),
    (("plot", "bode", "1/(s+1)", "--omega-min", "10", "--omega-max", "1"), 2),
    (("plot", "step", "1/(s+1)", "--omega-max", "10"), 2),
    (("plot", "nyquist", "K/(s+1)"), 2),
):
    code, out, err = run(*args)
    check(code == want and err.count("\n") == 1 and err.startswith("error:"), f"{args}: exit {code} {err!r}")

finish()
