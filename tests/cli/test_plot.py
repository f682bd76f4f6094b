"""CLI tests of `sdomain plot`: what is drawn, checked against the mathematics.

Step marks sit at the course's closed-form values (tp = pi/wd, Mp = e^(-zeta pi/sqrt(1-zeta^2)),
c(td) = 1/2, c(ts) on the band edge) both in the JSON and as SVG pixels; pole-zero markers sit
at the roots; locus marks carry the exact gains; region boundary points satisfy their
equations, and random points inside / outside the shaded set agree with an independent exact
Routh test in Python fractions; the bad-input cases exit 2 (or 3) with one error line."""
import cmath
import math
import os
import random
import re
import struct
import subprocess
import tempfile
from fractions import Fraction

from clitest import BIN, check, finish, run, run_json

tmp = tempfile.mkdtemp(prefix="sdomain-plot-test-")


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(b))


def markers(j, name):
    return [m for m in j["markers"] if m.get("name") == name]


# --- step response of 4/(s^2+2s+4): wn = 2, zeta = 1/2 ---------------------------------------
svg_path = os.path.join(tmp, "step.svg")
j = run_json("plot", "step", "4/(s^2+2*s+4)", "-o", svg_path)
zeta, wn = 0.5, 2.0
wd = wn * math.sqrt(1 - zeta ** 2)
sig = zeta * wn


def c_step(t):  # the course's closed form
    return 1 - math.exp(-sig * t) * (math.cos(wd * t) + sig / wd * math.sin(wd * t))


tp = markers(j, "tp")
check(len(tp) == 1 and close(tp[0]["t_value"], math.pi / wd), f"tp marker at pi/wd: {tp}")
check(close(tp[0]["c_value"], 1 + math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2))), "tp marker height 1 + Mp")
check(close(tp[0]["Mp_value"], math.exp(-math.pi / math.sqrt(3))), "Mp value")
check(tp[0].get("formula") == "pi*sqrt(3)/3", f"tp formula {tp[0].get('formula')}")
tr = markers(j, "tr")
check(len(tr) == 1 and close(tr[0]["value_value"], (math.pi - math.acos(zeta)) / wd), "tr = (pi - acos zeta)/wd")
check(close(tr[0]["t_value"], tr[0]["value_value"]) and close(tr[0]["c_value"], 1.0), "tr marker at c = 1 (0-100%)")
td = markers(j, "td")
check(len(td) == 1 and close(c_step(td[0]["t_value"]), 0.5, 1e-9), "c(td) = 1/2")
ts = markers(j, "ts")
check(len(ts) == 1 and close(abs(c_step(ts[0]["t_value"]) - 1), 0.02, 1e-7), "c(ts) on the 2% band edge")
after = [ts[0]["t_value"] + k * 0.01 for k in range(1, 2000)]
check(all(abs(c_step(t) - 1) <= 0.02 + 1e-12 for t in after), "inside the band after ts")
before = [ts[0]["t_value"] - k * 1e-3 for k in range(1, 30)]
check(any(abs(c_step(t) - 1) > 0.02 for t in before), "outside the band just before ts")
curve = [c for c in j["curves"] if c.get("role") == "response"][0]
check(max(abs(y - c_step(t)) for t, y in curve["points"]) < 1e-12, "the curve is the closed form")
band = [r for r in j["regions"] if r.get("role") == "band"][0]
check(close(band["lower_value"], 0.98) and close(band["upper_value"], 1.02), "band 0.98..1.02")
fv = [l for l in j["lines"] if l.get("role") == "final_value"][0]
check(fv["c"] == "1" and fv["from"][1] == 1 and fv["to"][1] == 1, "final value line at 1")

# the same marks as pixels in the SVG
svg = open(svg_path).read()
frame = re.search(r'<rect class="frame" x="([-\d.]+)" y="([-\d.]+)" width="([-\d.]+)" height="([-\d.]+)"[^>]*'
                  r'data-xmin="([-\deE.+]+)" data-xmax="([-\deE.+]+)" data-ymin="([-\deE.+]+)" data-ymax="([-\deE.+]+)"', svg)
check(frame is not None, "frame with its data range")
fx, fy, fw, fh, x0, x1, y0, y1 = map(float, frame.groups())


def pixel(x, y):
    return fx + (x - x0) / (x1 - x0) * fw, fy + fh - (y - y0) / (y1 - y0) * fh


for name, shape in (("tp", "circle"), ("ts", "circle")):
    m = re.search(r'<circle class="marker" data-role="spec" data-name="%s"[^>]*cx="([-\d.]+)" cy="([-\d.]+)"' % name, svg)
    mk = markers(j, name)[0]
    px, py = pixel(mk["t_value"], mk["c_value"])
    check(m is not None and abs(float(m.group(1)) - px) < 0.02 and abs(float(m.group(2)) - py) < 0.02,
          f"{name} drawn at ({px:.2f}, {py:.2f})")
label = re.search(r'data-name="tp" x="[-\d.]+" y="[-\d.]+"[^>]*>(.*?)</text>', svg, re.S)
check(label is not None and "1.814" in label.group(1) and "16.3%" in label.group(1), "tp label with value and Mp")

# --band 5 moves ts to the 5% edge; --envelope draws 1 +- e^(-sigma t)/sqrt(1 - zeta^2)
j5 = run_json("plot", "step", "4/(s^2+2*s+4)", "--band", "5", "--envelope")
ts5 = markers(j5, "ts")[0]
check(close(abs(c_step(ts5["t_value"]) - 1), 0.05, 1e-7), "c(ts) on the 5% band edge")
env = [c for c in j5["curves"] if c.get("role") == "envelope"]
check(len(env) == 2, "two envelope curves")
for e in env:
    sign = 1 if e["name"] == "upper" else -1
    check(max(abs(y - (1 + sign * math.exp(-sig * t) / math.sqrt(1 - zeta ** 2))) for t, y in e["points"]) < 1e-12,
          f"envelope {e['name']}")
    check(all(abs(c_step(t) - 1) <= abs(y - 1) + 1e-12 for t, y in e["points"]), "c(t) inside its envelope")

# --- issue 14.4: tp with Mp of the first peak; the largest, later peak marked as Mp_max -------------
jm = run_json("plot", "step", "(s^2+5*s+5)/(s^4+33/20*s^3+5*s^2+13/2*s+2)", "-o", os.path.join(tmp, "peaks.svg"))
fv = 5 / 2
tp4, tmax4 = markers(jm, "tp"), markers(jm, "tmax")
check(len(tp4) == 1 and len(tmax4) == 1, f"both peaks marked: {tp4} {tmax4}")
if tp4 and tmax4:
    check(close(tp4[0]["Mp_value"], tp4[0]["c_value"] / fv - 1, 1e-12) and tp4[0]["t_value"] < 5.2,
          f"Mp on the tp marker is the first peak's: {tp4[0]}")
    check(close(tmax4[0]["Mp_max_value"], tmax4[0]["c_value"] / fv - 1, 1e-12) and tmax4[0]["t_value"] > 8
          and tmax4[0]["Mp_max_value"] > tp4[0]["Mp_value"], f"the largest peak: {tmax4[0]}")
    check("Mp,max = 7.513%" in tmax4[0]["label"] and "Mp = 2.479%" in tp4[0]["label"], f"labels {tp4[0]['label']} {tmax4[0]['label']}")

# --- the zeta family: one curve per value, peaks at pi/sqrt(1 - zeta^2) --------------------------
jf = run_json("plot", "step", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--subs", "wn=1", "--family", "zeta=0.1,0.2,...,1")
curves = [c for c in jf["curves"] if c.get("role") == "response"]
check([c["label"] for c in curves] == [f"ζ = {z}" for z in ("0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1")],
      f"family labels {[c['label'] for c in curves]}")
peaks = markers(jf, "tp")
check(len(peaks) == 9, f"a peak for each zeta < 1: {len(peaks)}")
for k, p in enumerate(peaks):
    z = (k + 1) / 10
    check(close(p["t_value"], math.pi / math.sqrt(1 - z * z)), f"tp for zeta = {z}")
    check(close(p["Mp_value"], math.exp(-z * math.pi / math.sqrt(1 - z * z))), f"Mp for zeta = {z}")

# zero and third-pole comparisons: final value 1 for every member
for g, fam in (("(s/a+1)/(s^2+s+1)", "a=0.5,1,2,5"), ("1/((s^2+s+1)*(s/p+1))", "p=0.5,1,2,5")):
    jc = run_json("plot", "step", g, "--family", fam)
    check(len(jc["systems"]) == 4 and all(close(s["final_value_value"], 1) for s in jc["systems"]), f"{g}: 4 systems, c(oo)=1")
jz = run_json("plot", "step", "(s/a+1)/(s^2+s+1)", "--family", "a=1,100")
check(jz["systems"][0]["Mp_value"] > jz["systems"][1]["Mp_value"] > 0.16, "a zero near the poles adds overshoot")

# impulse and ramp: the curves are the closed forms
ji = run_json("plot", "impulse", "4/(s^2+2*s+4)")
ci = [c for c in ji["curves"] if c.get("role") == "response"][0]
check(max(abs(y - wn / math.sqrt(1 - zeta ** 2) * math.exp(-sig * t) * math.sin(wd * t)) for t, y in ci["points"]) < 1e-12,
      "impulse response closed form")
jr = run_json("plot", "ramp", "1/(s+1)")
cr = [c for c in jr["curves"] if c.get("role") == "response"][0]
check(max(abs(y - (t - 1 + math.exp(-t))) for t, y in cr["points"]) < 1e-12, "ramp response t - 1 + e^-t")

# --- pole-zero map ---------------------------------------------------------------------------
jp = run_json("plot", "pzmap", "(s+3)/((s+1)*(s^2+4*s+8))", "--zeta-lines", "0.5,0.7", "--wn-circles", "2")
poles = sorted((m["re_value"], m["im_value"]) for m in jp["markers"] if m["role"] == "pole")
check(all(close(a[0], b[0]) and close(a[1], b[1]) for a, b in zip(poles, [(-2, -2), (-2, 2), (-1, 0)])) and len(poles) == 3,
      f"pole markers {poles}")
zeros = [(m["x"], m["y"]) for m in jp["markers"] if m["role"] == "zero"]
check(zeros == [(-3, 0)], f"zero marker {zeros}")
zl = [l for l in jp["lines"] if l.get("role") == "zeta_line"]
check(len(zl) == 4 and all(close(-l["to"][0] / math.hypot(*l["to"]), l["zeta_value"]) for l in zl), "zeta lines at acos(zeta)")
wc = [c for c in jp["curves"] if c.get("role") == "wn_circle"]
check(len(wc) == 1 and all(close(math.hypot(x, y), 2) for x, y in wc[0]["points"]), "wn circle of radius 2")

# --- root loci -------------------------------------------------------------------------------
jl = run_json("plot", "locus", "K/(s*(s+1)*(s+2))")
jw = [m for m in jl["markers"] if m["role"] == "jw_crossing" and m["omega_value"] > 0]
check(len(jw) == 1 and jw[0]["K"] == "6" and close(jw[0]["omega_value"], math.sqrt(2)), f"jw crossing K=6 at sqrt(2): {jw}")
check(jw[0]["x"] == 0 and close(jw[0]["y"], math.sqrt(2)), "crossing drawn on the axis")
bp = [m for m in jl["markers"] if m["role"] == "break_point"]
check(len(bp) == 1 and close(bp[0]["re_value"], -1 + math.sqrt(3) / 3) and close(bp[0]["K_value"], 2 * math.sqrt(3) / 9),
      f"break point -1 + sqrt(3)/3 with K = 2 sqrt(3)/9: {bp}")
check(sorted(m["x"] for m in jl["markers"] if m["role"] == "pole") == [-2, -1, 0], "open-loop poles")
asym = [l for l in jl["lines"] if l.get("role") == "asymptote"]
check(sorted(round(l["angle_value"]) for l in asym) == [-60, 60, 180] and all(l["from"] == [-1, 0] for l in asym),
      "asymptotes from the centroid -1")
for br in [c for c in jl["curves"] if c.get("role") == "branch"]:
    # every drawn point is a closed-loop pole for some K >= 0: K = -A(s)/B(s) real and >= 0
    for p in br["points"][::7]:
        if p is None:
            continue
        s = complex(*p)
        k = -(s * (s + 1) * (s + 2))
        check(abs(k.imag) <= 1e-6 * max(1, abs(k)) and k.real >= -1e-9, f"branch point {p} on the locus (K = {k})")
jl2 = run_json("plot", "locus", "K*(s+2)/(s^2+2*s+3)")
bp2 = [m for m in jl2["markers"] if m["role"] == "break_point"]
check(len(bp2) == 1 and close(bp2[0]["re_value"], -2 - math.sqrt(3)) and close(bp2[0]["K_value"], 2 + 2 * math.sqrt(3)),
      f"break point -2 - sqrt(3), K = 2 + 2 sqrt(3): {bp2}")
dep = [m for m in jl2["markers"] if m["role"] == "pole" and m["im_value"] > 0]
# 180 - 90 (from the other pole) + atan(sqrt(2)) (from the zero)
check(len(dep) == 1 and close(dep[0]["angle_value"], 90 + math.degrees(math.atan(math.sqrt(2)))), f"departure angle {dep}")


# --- teaching review defect 8 / issue 15.5: the jw crossing's approximation is omega's -------------
lsvg = os.path.join(tmp, "l.svg")
code, out, err = run("plot", "locus", "K/(s*(s+1)*(s+2))", "-o", lsvg, "--steps")
row = [l for l in out.splitlines() if l.startswith("jw_crossing")]
check(code == 0 and len(row) >= 1 and row[0].split(None, 1)[1] == "K = 6, omega = sqrt(2)  (~ 1.414)",
      f"locus summary: K = 6, omega = sqrt(2) (~ 1.414): {row}")
jx = run_json("plot", "locus", "K/(s*(s+1)*(s+2))")
check(jx["jw_crossing"] == "K = 6, omega = sqrt(2)" and close(jx["jw_crossing_value"], math.sqrt(2)),
      f"jw_crossing_value is omega = sqrt(2): {jx.get('jw_crossing_value')}")

# --- defect 22 / issue 15.6: -o in the help, PDF, one line for what was written ---------------------
code, out, _ = run("plot", "--help")
check(re.search(r"^  -o FILE ", out, re.M) is not None and "--o " not in out, "plot --help lists -o FILE")
check("FILE.pdf" in out, "plot --help names PDF")
code, out, err = run("plot", "locus", "K/(s*(s+1)*(s+2))", "-o", lsvg)
lines = out.splitlines()
check(code == 0 and len(lines) == 1 and lines[0].startswith(f"wrote {lsvg}: root locus of K/(")
      and "*" not in lines[0] and "s(s + " in lines[0], f"plot -o: one line: {out!r}")
pdf = os.path.join(tmp, "l.pdf")
code, out, err = run("plot", "locus", "K/(s*(s+1)*(s+2))", "-o", pdf)
check(code == 0 and open(pdf, "rb").read(5) == b"%PDF-" and out.startswith(f"wrote {pdf}: "),
      f"-o f.pdf writes a PDF: {code} {err!r}")
code, out, err = run("plot", "step", "2.5/(s+1)", "-o", os.path.join(tmp, "n.svg"))
check(out.splitlines()[1:] == ["note: 2.5 read as the exact 5/2"], f"notes follow the line: {out!r}")
# family titles list the values as given; a progression keeps its "..."
jt = run_json("plot", "step", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--subs", "wn=1", "--family", "zeta=0.5,1,2,5,10")
check(jt["title"].endswith("for ζ = 0.5, 1, 2, 5, 10"), f"non-progression listed: {jt['title']}")
jt2 = run_json("plot", "step", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--subs", "wn=1", "--family", "zeta=0.1,0.2,...,1")
check(jt2["title"].endswith("for ζ = 0.1, 0.2, ..., 1"), f"progression: {jt2['title']}")

# --- issue 15.6: titles typeset the names as the legends do ----------------------------------------
check(jt["title"] == "Step responses of 1/(s^2 + 2ζs + 1) for ζ = 0.5, 1, 2, 5, 10", f"title {jt['title']}")
jw2 = run_json("plot", "step", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--subs", "zeta=0.5", "--family", "wn=1,2")
check(jw2["title"] == "Step responses of ωn^2/(s^2 + ωn s + ωn^2) for ωn = 1, 2", f"title {jw2['title']}")
code, svgt, _ = run("plot", "step", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--subs", "wn=2", "--family", "zeta=0.5,1")
title = re.search(r'<text class="title"[^>]*>(.*?)</text>', svgt, re.S).group(1)
check("4ζs" in title and "zeta" not in title and "*" not in title and "<tspan" in title,
      f"the SVG title: ζ, juxtaposed products, s² as a superscript: {title[:200]}")
jsg = run_json("plot", "step", "4/(s^2+2*s+4)")
check(jsg["title"] == "Step response of G(s) = 4/(s^2 + 2s + 4)", f"single title {jsg['title']}")

# --- defect 26: e_ss marked on the ramp plot, e_ss = T between r = t and c ---------------------
for T in (1, 2):
    jr = run_json("plot", "ramp", "1/(T*s+1)", "--subs", f"T={T}")
    ess = [t for t in jr["texts"] if t.get("role") == "steady_state_error"]
    arrows = [c for c in jr["curves"] if c.get("role") == "steady_state_error"]
    check(len(ess) == 1 and ess[0]["e_ss"] == str(T) and close(ess[0]["e_ss_value"], T), f"T={T}: e_ss = T {ess}")
    check(len(ess) == 1 and ess[0].get("e_ss_symbolic") == "T" and ess[0]["text"] == f"ess = T = {T}",
          f"T={T}: the label names the lag T: {ess}")
    if ess and len(arrows) == 2:
        t = ess[0]["t_value"]
        ends = sorted(a["points"][1][1] for a in arrows)
        c_t = t - T + T * math.exp(-t / T)  # the ramp response c(t) = t - T + T e^(-t/T)
        check(close(ends[1], t) and close(ends[0], t - T) and abs(ends[0] - c_t) < 0.01 * T,
              f"T={T}: the arrow spans r(t) = t down to c(t) ~ t - T: {ends} at t = {t}")
        check(all(close(a["points"][0][0], t) and close(a["points"][1][0], t) for a in arrows), "a vertical arrow")
    else:
        check(False, f"T={T}: two arrow halves {arrows}")

# --- defect 26: departure angles drawn as rays at the poles ---------------------------------------
rays = [c for c in jl2["curves"] if c.get("role") == "departure_ray"]
dep_angle = 90 + math.degrees(math.atan(math.sqrt(2)))  # 144.7356 deg at -1 + j sqrt(2)
check(len(rays) == 2, f"a ray at each complex pole: {len(rays)}")
for r in rays:
    (x0, y0), (x1, y1) = r["points"]
    want = dep_angle if y0 > 0 else -dep_angle
    check(close(x0, -1) and close(abs(y0), math.sqrt(2)) and close(math.degrees(math.atan2(y1 - y0, x1 - x0)), want, 1e-9),
          f"ray from the pole at {want:.4f} deg: {r['points']}")
jz2 = run_json("plot", "locus", "K*(s^2+2*s+2)/(s*(s+3))")
arr = [c for c in jz2["curves"] if c.get("role") == "arrival_ray"]
check(len(arr) == 2 and all(close(abs(c["points"][1][1]), 1) and close(c["points"][1][0], -1) for c in arr),
      f"arrival rays end at the zeros -1 ± j: {[c['points'] for c in arr]}")

# --- defect 26: a family's time span from its members, the same for impulse and step ---------------
fam = ("wn^2/(s^2+2*zeta*wn*s+wn^2)", "--subs", "wn=1", "--family", "zeta=0.1,0.3,0.5,0.7,1,2")
ji6 = run_json("plot", "impulse", *fam)
js6 = run_json("plot", "step", *fam)
tm = ji6["x_range"][1]
period = 2 * math.pi / math.sqrt(1 - 0.1 ** 2)
check(tm == js6["x_range"][1], f"impulse and step families share the span: {tm} vs {js6['x_range'][1]}")
check(3 * period <= tm <= 30, f"impulse family span {tm}: not 80 s, but 3 periods of zeta = 0.1 ({3 * period:.1f} s)")
for z in (0.3, 0.5, 0.7, 1):  # every member but the lightest two settled (2% of its peak) by then
    cu = [c for c in ji6["curves"] if c.get("role") == "response" and c["label"] == f"ζ = {z}"][0]
    peak = max(abs(y) for _, y in cu["points"])
    check(all(abs(y) < 0.05 * peak for t, y in cu["points"] if t > 0.9 * tm), f"zeta = {z} settled inside the span")

# --- defect 26: pole-zero grid labels that neither overlap nor clip ---------------------------------
pzs = os.path.join(tmp, "pz.svg")
code, _, _ = run("plot", "pzmap", "(s+3)/((s+1)*(s^2+4*s+8))", "--grid", "-o", pzs)
svgp = open(pzs).read()
frame = re.search(r'<rect class="frame" x="([-\d.]+)" y="([-\d.]+)" width="([-\d.]+)" height="([-\d.]+)"', svgp)
fx, fy, fw, fh = map(float, frame.groups())
boxes = []
for m in re.finditer(r'<text[^>]*data-role="(zeta_label|wn_label)"[^>]*x="([-\d.]+)" y="([-\d.]+)"[^>]*>(.*?)</text>', svgp, re.S):
    role, x, y, body = m.group(1), float(m.group(2)), float(m.group(3)), re.sub(r"<[^>]+>", "", m.group(4))
    w = 0.6 * 10 * len(body)
    boxes.append((body, x - w / 2, y - 8, x + w / 2, y + 2.5))
check(sum(1 for b in boxes if b[0].startswith("ζ")) == 4 and sum(1 for b in boxes if b[0].startswith("ω")) >= 2,
      f"the zeta and wn labels: {[b[0] for b in boxes]}")
for b in boxes:
    check(b[1] >= fx and b[3] <= fx + fw and b[2] >= fy and b[4] <= fy + fh, f"label {b[0]} inside the plot box")
for i in range(len(boxes)):
    for k in range(i + 1, len(boxes)):
        a, b = boxes[i], boxes[k]
        check(a[3] <= b[1] or b[3] <= a[1] or a[4] <= b[2] or b[4] <= a[2], f"labels {a[0]} and {b[0]} apart")
jpz = run_json("plot", "pzmap", "(s+3)/((s+1)*(s^2+4*s+8))", "--grid")
for t in jpz["texts"]:
    if t.get("role") == "zeta_label":  # on its own line: the angle from the negative real axis is acos(zeta)
        x, y = t["at"]
        check(close(-x / math.hypot(x, y), t["zeta_value"]), f"{t['text']} on its line")

# --- stability regions -----------------------------------------------------------------------
def routh_rhp(coeffs):
    """RHP roots by Routh's array in exact fractions; None when a first-column entry is 0."""
    a = [Fraction(c) for c in coeffs]
    while a and a[0] == 0:
        a = a[1:]
    if len(a) <= 1:
        return 0
    rows = [a[0::2], a[1::2]]
    n = len(a) - 1
    while len(rows) < n + 1:
        r0, r1 = rows[-2], rows[-1]
        if r1[0] == 0:
            return None
        r1e = r1 + [Fraction(0)] * (len(r0) - len(r1) + 1)
        nxt = [(r1e[0] * r0[k + 1] - r0[0] * r1e[k + 1]) / r1e[0] for k in range(len(r0) - 1)]
        rows.append(nxt if nxt else [Fraction(0)])
    first = [r[0] for r in rows]
    if any(f == 0 for f in first):
        return None
    return sum(1 for u, v in zip(first, first[1:]) if (u > 0) != (v > 0))


def inside(polys, x, y):
    hit = False
    for poly in polys:
        pts = [p for p in poly if p is not None]
        for (ax, ay), (bx, by) in zip(pts, pts[1:] + pts[:1]):
            if (ay > y) != (by > y) and x < ax + (y - ay) * (bx - ax) / (by - ay):
                hit = not hit
    return hit


def region_case(poly_text, coeffs, box, boundaries, extra=()):
    jr = run_json("plot", "region", poly_text, "--x", "K1", "--y", "K2", "--box", ",".join(map(str, box)), *extra)
    shade = [r for r in jr["regions"] if r.get("role") == "stable_region"]
    polys = shade[0]["polygons"] if shade else []
    rng = random.Random(8)
    agree = tested = 0
    h = 0.01 * (box[1] - box[0])
    while tested < 300:
        x = Fraction(rng.randint(0, 10 ** 6), 10 ** 6) * (box[1] - box[0]) + box[0]
        y = Fraction(rng.randint(0, 10 ** 6), 10 ** 6) * (box[3] - box[2]) + box[2]
        near = [routh_rhp(coeffs(x + dx, y + dy)) for dx, dy in ((0, 0), (h, 0), (-h, 0), (0, h), (0, -h))]
        if None in near or len(set(n == 0 for n in near)) > 1:
            continue  # on or next to a boundary
        tested += 1
        agree += (near[0] == 0) == inside(polys, float(x), float(y))
    check(agree == tested, f"{poly_text}: shading agrees with Routh at {agree}/{tested} points")
    for name, residual in boundaries.items():
        cu = [c for c in jr["curves"] if c.get("name") == name]
        check(len(cu) == 1, f"{poly_text}: a {name} boundary")
        pts = [p for p in cu[0]["points"] if p is not None] if cu else []
        check(len(pts) > 20 and max(residual(x, y) for x, y in pts) < 1e-7, f"{poly_text}: {name} points satisfy the equation")
    for t in jr["texts"]:
        if t.get("role") != "region_label":
            continue
        x, y = Fraction(t["x"]), Fraction(t["y"])
        n = routh_rhp(coeffs(x, y))
        if n is None:  # a zero in Routh's first column: count the numeric roots
            n = sum(1 for z in roots(coeffs(x, y)) if z.real > 1e-9)
        check(n == t["rhp_value"], f"{poly_text}: label {t['text']} at ({x}, {y})")
    return jr


def roots(coeffs):
    """Numeric roots (Durand-Kerner) of a polynomial, highest coefficient first."""
    a = [float(c) for c in coeffs]
    while abs(a[0]) < 1e-12:
        a = a[1:]
    n = len(a) - 1
    a = [c / a[0] for c in a]
    z = [(0.4 + 0.9j) ** k for k in range(n)]
    for _ in range(500):
        z = [zi - sum(c * zi ** (n - k) for k, c in enumerate(a)) /
             math.prod(zi - zj for j, zj in enumerate(z) if j != i) for i, zi in enumerate(z)]
    return z


def jw_residual(coeffs):
    """Distance of the nearest complex root to the imaginary axis."""
    def f(x, y):
        z = roots(coeffs(x, y))
        return min(abs(zi.real) for zi in z if abs(zi.imag) > 1e-9) / max(1, max(abs(zi) for zi in z))
    return f


course = lambda k1, k2: [1, k2, 2 + k1, k2, k1]
jr = region_case("s^4 + K2*s^3 + (2+K1)*s^2 + K2*s + K1", course, [-5, 15, -5, 15],
                 {"real_root": lambda x, y: abs(x), "complex_root": lambda x, y: abs(y)})
check(jr["systems"][0]["conditions"] == "K1 > 0, K2 > 0", "course example: K1 > 0, K2 > 0")
labels = sorted(t["rhp_value"] for t in jr["texts"] if t.get("role") == "region_label")
check(labels == [0, 1, 3, 4], f"course example: four regions with 0, 1, 3, 4 RHP roots: {labels}")
pid = lambda k1, k2: [1, 3, 2 + k2, k1]
region_case("s^3 + 3*s^2 + (2+K2)*s + K1", pid, [-2, 12, -3, 4],
            {"real_root": lambda x, y: abs(x), "complex_root": jw_residual(pid)})
curved = lambda k1, k2: [1, k1, k1 * k2, 1]
region_case("s^3 + K1*s^2 + K1*K2*s + 1", curved, [-3, 3, -3, 3],
            {"complex_root": lambda x, y: abs(x * x * y - 1) / max(1, abs(x * x * y))})
lead = lambda k1, k2: [k1 - 1, k2, 1]
region_case("(K1-1)*s^2 + K2*s + 1", lead, [-3, 4, -3, 3],
            {"infinite_root": lambda x, y: abs(x - 1), "complex_root": lambda x, y: abs(y)})

# one parameter: the gain axis
jg = run_json("plot", "region", "K/(s*(s+1)*(s+2))")
check(jg.get("stable_range") == "(0, 6)", f"stable range {jg.get('stable_range')}")
crit = sorted(m["K_value"] for m in jg["markers"] if m.get("role") == "critical")
check(crit == [0, 6], f"critical gains {crit}")

# --- PNG --------------------------------------------------------------------------------------
png = os.path.join(tmp, "step.png")
code, out, err = run("plot", "step", "4/(s^2+2*s+4)", "-o", png)
data = open(png, "rb").read() if os.path.exists(png) else b""
check(code == 0 and data[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">I", data[16:20])[0] == 640, "PNG 640 px wide")
p = subprocess.run([os.path.abspath(BIN), "plot", "step", "1/(s+1)", "-o", os.path.join(tmp, "x.png")],
                   capture_output=True, text=True, env=dict(os.environ, PATH="/nonexistent"))  # keep LSAN_OPTIONS etc.
check(p.returncode == 3 and "rsvg-convert" in p.stderr and "librsvg2-bin" in p.stderr, f"no rsvg-convert: {p.returncode} {p.stderr}")

# --- bad input --------------------------------------------------------------------------------
for args, what in (
    (("plot", "hodograph", "1/(s+1)"), "unknown plot kind"),
    (("plot", "region", "s^2 + K1*s + K2", "--x", "K1", "--y", "K3"), "does not occur"),
    (("plot", "step", "1/(s^2+2*zeta*s+1)", "--family", "wn=1,2"), "does not occur"),
    (("plot", "step", "1/(s^2+2*zeta*s+1)"), "give it a value"),
    (("plot", "step", "1/(s+1)", "-o", os.path.join(tmp, "x.jpg")), ".svg, .png or .pdf"),
    (("plot", "step", "1/(s+1", "-o", os.path.join(tmp, "x.svg")), "column"),
    (("plot", "pzmap", "1/(s+1)", "--band", "5"), "step plots only"),
    (("plot", "region", "s^2 + K1*s + K2", "--box", "1,0,0,1"), "increasing"),
    (("plot", "step", "1/(s+1)", "--band", "3"), "2 or 5"),
):
    code, out, err = run(*args)
    lines = err.strip().splitlines()
    check(code == 2 and len(lines) == 1 and lines[0].startswith("error: ") and what in lines[0], f"{what}: {code} {err!r}")
code, out, err = run("plot", "step", "1/(s-1)")
check(code == 0, "an unstable step response is drawn (without specs)")

finish()
