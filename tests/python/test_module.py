"""The Python module: results as objects, errors as exceptions, Jupyter displays, SymPy.
Run with PYTHONPATH=build/python (CTest sets it)."""
import sys

import sdomain

from checks import check, failures  # noqa: E402 - tests/python/checks.py


r = sdomain.tf("(s+3)/((s+1)*(s+2))").analysis()
check(r.poles == ["-1", "-2"] and r.zeros == ["-3"], f"tf poles/zeros {r.poles} {r.zeros}")
check(r.dc_gain == "3/2" and r.type == 0 and r["order"] == 2, "tf fields")
check("poles" in r and "poles" in dir(r), "fields listed")
check(r.json()["strictly_proper"] is True, "json()")
md = r._repr_markdown_()
check(md.startswith("## Transfer function") and "\\frac{s + 3}{s^{2} + 3 s + 2}" in md, "markdown display")
check("denominator  s^2 + 3*s + 2" in repr(r), "repr is the text form")
check("\\frac" in r.latex(), "latex()")

r = sdomain.tf("wn^2/(s^2+2*zeta*wn*s+wn^2)", assume=["0<zeta<1", "wn>0"]).analysis(steps=True)
check(r.poles[0] == "-zeta*wn + I*wn*sqrt(1 - zeta^2)", f"assume keyword: {r.poles}")
check(isinstance(r.steps, list) and r.steps, "steps keyword")

try:
    import sympy
    s = sdomain.roots("s^3+2*s^2+s+2").sympy()
    check(set(s["roots"]) == {sympy.Integer(-2), sympy.I, -sympy.I}, f"sympy roots {s['roots']}")
    k = sdomain.tf("K/(s+1)").analysis().sympy()
    check(sympy.simplify(k["numerator"] - sympy.Symbol("K", real=True)) == 0, "sympy keeps parameters real")
    # abstract functions: F(s) and f'(0) as SymPy's own objects (issue 14 item 11)
    a = sdomain.laplace("diff(f(t), t, 2)").sympy()
    S, T = sympy.Symbol("s"), sympy.Symbol("t", real=True)
    F, f = sympy.Function("F"), sympy.Function("f")
    want = S**2 * F(S) - S * f(0) - sympy.Subs(sympy.Derivative(f(T), T), T, 0)
    check(sympy.simplify(a["result"] - want) == 0, f"sympy of an abstract transform: {a['result']!r}")
except ImportError:
    pass

for text, cls, column in [("(s+1))/(s+2", sdomain.ParseError, 6), ("1/0", sdomain.ParseError, 2),
                          ("exp(2*s)/(s+1)", sdomain.Unsupported, None)]:
    try:
        sdomain.tf(text)
        check(False, f"{text}: no exception")
    except cls as e:
        check(e.column == column, f"{text}: column {e.column}, want {column}")
        check(isinstance(e, sdomain.Error) and e.message, f"{text}: message")

try:
    r.nosuchfield
    check(False, "missing field raises")
except AttributeError as e:
    check("has no field" in str(e), "AttributeError names the fields")

# regression: bindings compiled with hidden visibility (pybind11's default) beside the engine's
# default-visibility objects made the in-process engine miss the delay rule
r = sdomain.laplace("Heaviside(t-T)")
check([c["result"] for c in r.cases] == ["exp(-T*s)/s", "1/s"], f"in-process laplace of Heaviside(t-T): {r.cases}")
check("tf" in sdomain.commands() and "roots" in sdomain.commands(), "commands()")
# the frequency-domain commands (issue 16) are in the module too
for c in ("freq", "margins", "nyquist", "bode"):
    check(c in sdomain.commands() and callable(getattr(sdomain, c, None)), f"sdomain.{c}")
m = sdomain.margins("K/(s*(s+1)*(s+2))")
check(m.gain_margin == "6/K" and m.phase_crossovers[0]["omega"] == "sqrt(2)", f"margins: GM {m.gain_margin}")
m1 = sdomain.margins("K/(s*(s+1)*(s+2))", subs="K=1")
check(abs(m1.phase_margin - 53.4107861777) < 1e-9, f"margins --subs: PM {m1.phase_margin}")
n = sdomain.nyquist("K*(s+1)/(s*(s-1))")
check(n.P == 1 and n.routh_agrees and n.ranges[-1]["Z"] == 0, "nyquist")
f = sdomain.freq("1/(s+1)", omega="1")
check(f.at[0]["magnitude"] == "sqrt(2)/2" and f.at[0]["phase_deg_exact"] == "-45", "freq --omega")
check(sdomain.bode("10/(s*(s+10))").corner_frequencies[0]["omega"] == "10", "bode")
b = sdomain.plot("bode", "1/(s*(s+1)*(s+2))")
check(b.svg.startswith("<svg") and b.data["kind"] == "bode", "plot bode")
# design (issue 17): the zeta-ray gain and a spec set, keywords as the options
d = sdomain.design("K/(s*(s+1)*(s+2))", zeta="1/2")
check(d.gains[0]["K"] == "28/27" and d.gains[0]["dominant"], f"design --zeta: {d.gains}")
a = sdomain.design("K/(s*(s+2))", mp="10%", ess_ramp="0.2")
check(a.empty and "needs K >= 10" in a.conflict, f"design specs: {a.admissible}")
l = sdomain.plot("locus", "K/(s*(s+1)*(s+2))", zeta="1/2")
check(any(m.get("role") == "design_point" for m in l.data["markers"]), "plot locus zeta=")

# plots: an object with _repr_svg_ for Jupyter, and the figure's data beside it
p = sdomain.plot("step", "4/(s^2+2*s+4)")
svg = p._repr_svg_()
check(svg.startswith("<svg") and 'data-name="tp"' in svg, "plot step: SVG with the tp marker")
tp = [m for m in p.data["markers"] if m.get("name") == "tp"]
check(len(tp) == 1 and abs(tp[0]["t_value"] - 3.141592653589793 / 3 ** 0.5) < 1e-9, "plot data: tp = pi/sqrt(3)")
q = sdomain.plot("region", "s^4 + K2*s^3 + (2+K1)*s^2 + K2*s + K1", x="K1", y="K2")
check("stable region" in q._repr_svg_() and q.data["kind"] == "region", "plot region")

# teaching review defect 23: nbconvert's HTML export strips SVG markup, so a plot also comes
# as an <img> with the SVG as a data URI and as PNG (rsvg-convert)
import base64
import shutil
import tempfile

html = p._repr_html_()
prefix = '<img src="data:image/svg+xml;base64,'
check(html.startswith(prefix), f"_repr_html_ is an img with an SVG data URI: {html[:60]!r}")
b64 = html[len(prefix):html.index('"', len(prefix))]
check(base64.b64decode(b64).decode("utf-8") == svg, "the data URI holds the plot's SVG")
if shutil.which("rsvg-convert"):
    png = p._repr_png_()
    check(png is not None and png[:8] == b"\x89PNG\r\n\x1a\n", "_repr_png_ is a PNG")
    check(int.from_bytes(png[16:20], "big") == int(p.data["width"]), "the PNG is the chart's width")
    d = tempfile.mkdtemp()
    p.save(d + "/step.pdf")
    check(open(d + "/step.pdf", "rb").read(5) == b"%PDF-", "save('x.pdf') writes a PDF")
    p.save(d + "/step.png")
    check(open(d + "/step.png", "rb").read(4) == b"\x89PNG", "save('x.png') writes a PNG")
    shutil.rmtree(d)
try:
    sdomain.plot("hodograph", "1/(s+1)")
    check(False, "unknown plot kind raises")
except Exception as e:
    check("unknown plot kind" in str(e), f"unknown plot kind: {e}")

# Regression (issue 14, item 13): four threads calling the engine at once crashed the
# interpreter (the GIL was released around GiNaC with nothing else serialising the calls).
# 4 threads x 50 mixed calls must give exactly the serial results.
import threading

calls = [("routh", "s^3+2*s^2+3*s+K"), ("tf", "feedback(K/(s*(s+2)), 1)"),
         ("ilaplace", "1/((s+1)*(s^2+2*s+5))"), ("stability", "K/(s*(s+1)*(s+3))"),
         ("roots", "s^5+s+1"), ("locus", "K/(s*(s+1)*(s+2))")]
work = [calls[i % len(calls)] for i in range(50)]
serial = {c: sdomain.run(*c) for c in calls}
results = [[] for _ in range(4)]
errors = []


def worker(k):
    try:
        for c in work[k:] + work[:k]:
            results[k].append((c, sdomain.run(*c)))
    except Exception as e:  # noqa: BLE001 - any failure is a test failure
        errors.append(repr(e))


threads = [threading.Thread(target=worker, args=(k,)) for k in range(4)]
for th in threads:
    th.start()
for th in threads:
    th.join()
check(not errors, f"threads: {errors[:2]}")
check(all(len(r) == 50 for r in results), "threads: every call answered")
check(all(out == serial[c] for r in results for c, out in r), "threads: results equal the serial ones")

# Regression (issue 14, item 16): timeout= ended python3 with status 3 (the CLI's SIGALRM
# handler called _exit in-process). A deadline raises Unsupported in the caller; the
# interpreter and the engine go on.
slow = "s^8 + 2*s^2 + (K4*s + K1)*(s^2+1^4 + 2*s^2 + (K2*s + K1)*(s^2+1))"
try:
    sdomain.run("stability", slow, timeout=0.2)
    check(False, "timeout: no exception")
except sdomain.Unsupported as e:
    check("time limit exceeded" in e.message and e.status == 3, f"timeout message {e.message!r}")
check(sdomain.tf("1/(s+1)").poles() == ["-1"], "the engine works after a timeout")

if failures:
    print(f"{len(failures)} failed")
    sys.exit(1)
print("all passed")
