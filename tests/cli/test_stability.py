"""Golden tests of `routh` and `stability`: the JSON contract of DESIGN.md §3, the formats,
stdin, errors, the text layout, round trips of the expression fields through SymPy."""
import json

from clitest import check, finish, run, run_json

# --- JSON contract ----------------------------------------------------------------------
j = run_json("routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50")
for key in ("rows", "first_column", "special_cases", "sign_changes", "roots", "stable", "conditions", "ranges"):
    check(key in j, f"routh JSON has {key}")
check(all(set(r) >= {"power", "entries"} for r in j["rows"]), "rows are {power, entries}")
check([r["power"] for r in j["rows"]] == [5, 4, 3, 2, 1, 0], "rows from s^5 to s^0")
check(j["special_cases"][0]["kind"] == "zero_row" and j["special_cases"][0]["power"] == 3, "zero row at s^3")
check(j["special_cases"][0]["auxiliary"] == "2*s^4 + 48*s^2 - 50", f"auxiliary {j['special_cases'][0]['auxiliary']}")
check(j["roots"] == {"rhp": 1, "lhp": 2, "jw": 2, "origin": 0}, f"roots {j['roots']}")
check(j["ranges"] is None and j["conditions"] == [] and j["stable"] is False, "numeric: no ranges, no conditions")

j = run_json("routh", "s^3+3*s^2+2*s+K")
check(j["roots"] is None and j["stable"] is None and j["sign_changes"] is None, "parametric: open counts")
check(j["conditions"] == ["K > 0", "K < 6"], f"conditions {j['conditions']}")
iv = j["ranges"]["K"][0]
check(iv["lower"] == "0" and iv["upper"] == "6" and iv["lower_open"] and iv["upper_open"], f"range {iv}")
check(iv["lower_value"] == 0.0 and iv["upper_value"] == 6.0, "range values")

j = run_json("stability", "K/(s*(s+1)*(s+2))")
check(j["characteristic"] == "s^3 + 3*s^2 + 2*s + K", f"characteristic {j['characteristic']}")
b = [x for x in j["boundary"] if x["K"] == "6"]
check(len(b) == 1 and b[0]["omega"] == "sqrt(2)" and b[0]["roots"] == ["I*sqrt(2)", "-I*sqrt(2)"], f"boundary {j['boundary']}")
b0 = [x for x in j["boundary"] if x["K"] == "0"]
check(len(b0) == 1 and b0[0]["omega"] == "0" and b0[0]["kind"] == "origin", "a root through the origin")

j = run_json("routh", "s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)")
check(j["ranges"] is None and j["boundary"] == [] and sorted(j["conditions"]) == ["K1 > 0", "K2 > 0"], "two gains")
check(j["regions"] and j["regions"][0]["sample"].keys() == {"K1", "K2"}, "two gains: regions")

j = run_json("routh", "s*(s+1)*(s+2)*(s+3)*(s+4)*(s+5)*(s+6)+K")
up = j["ranges"]["K"][0]
check(up["upper"].startswith("CRootOf(K^3 - 74874240*K^2") and up["upper_interval"] == ["512", "1024"], f"algebraic end {up}")
check(abs(up["upper_value"] - 665.374243858736) < 1e-9, "algebraic end value")
check("conditions_polynomial" in j, "a polynomial form next to the CRootOf bound")

# Every expression field reads back into SymPy (a round trip through sympify).
try:
    import sympy
    from sympy.parsing.sympy_parser import parse_expr, standard_transformations, convert_xor
    T = standard_transformations + (convert_xor,)
    for args in (("routh", "s^3-3*s+2"), ("routh", "s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)"),
                 ("stability", "K/(s*(s+1)*(s+2)*(s+3)*(s+4)*(s+5)*(s+6))")):
        j = run_json(*args)
        fields = [e for r in j["rows"] for e in r["entries"]] + j["first_column"] + j["first_column_limits"]
        fields += [x for c in j["conditions"] for x in [c]]
        for b in j.get("boundary", []):
            fields += [b["omega"]] + b["roots"]
        for f in fields:
            try:
                e = parse_expr(f.split(" > ")[0].split(" < ")[0], transformations=T)
            except Exception as exc:  # noqa: BLE001
                check(False, f"{args}: {f!r} does not read back: {exc}")
                continue
            # sdomain's own parser reads it back too (CRootOf is SymPy's notation only)
            side = f.split(" > ")[0].split(" < ")[0]
            if "CRootOf" in side:
                continue
            code, out, err = run("tf", side, "--format", "json")
            if code != 0:
                check(False, f"sdomain cannot read back {side!r}: {err.strip()}")
                continue
            back = parse_expr(json.loads(out)["transfer_function"], transformations=T)
            check(sympy.simplify(back - e) == 0, f"round trip of {side!r}")
except ImportError:
    pass

# --- formats, steps, stdin ----------------------------------------------------------------
code, out, _ = run("routh", "s^3+2*s^2+s+2", "--format", "latex")
check(code == 0 and "\\begin{longtable}" in out and "\\varepsilon" in out, "latex table")
code, out, _ = run("routh", "s^3+2*s^2+s+2", "--format", "markdown")
check(code == 0 and out.startswith("## Routh array") and "$\\varepsilon$" in out, "markdown table")
j = run_json("routh", "s^3+3*s^2+2*s+K", "--steps")
titles = [s["title"] for s in j["steps"]]
check(titles[:3] == ["Necessary condition", "Rows s^3 and s^2", "Row s^1"], f"steps {titles}")
check(titles[-2:] == ["Stability conditions", "At the ends of the range"], f"steps {titles}")
check("Critical values of K" not in titles, f"the critical values are a proof step: {titles}")
check("steps" not in run_json("routh", "s^3+3*s^2+2*s+K"), "no steps unless asked")
code, out, _ = run("routh", "-", "--format", "json", stdin="s^2+2*s+1\n")
check(code == 0 and json.loads(out)["stable"] is True, "stdin")
j = run_json("routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50", "--verify")
check(j["verified"] is True, "--verify")

# --- errors: one line, exit status ----------------------------------------------------------
for args, status in [(("routh", "1/s + 1"), 2), (("routh", "(s+1)^101"), 3), (("routh", "s^2+epsilon*s+1"), 2),
                     (("routh", "s^2+I*s+1"), 3), (("routh", "(s+K)^41"), 3), (("stability", "exp(-s)/(s+1)"), 3),
                     (("routh", "s+1", "--shift", "s"), 2), (("stability", "1/(s+1)", "--H", "1/(s-"), 2)]:
    code, out, err = run(*args)
    lines = err.strip().splitlines()
    check(code == status, f"{args}: exit {code}, want {status}")
    check(len(lines) == 1 and lines[0].startswith("error: "), f"{args}: one error line, got {err!r}")
code, _, err = run("routh", "s^2+epsilon*s+1")
check("(column 5)" in err, f"column of the reserved name: {err!r}")

# --- text layout (golden) ----------------------------------------------------------------
code, out, _ = run("routh", "s^3+2*s^2+s+2")
want = """Routh array
===========
  A(s) = s^3 + 2*s^2 + s + 2

  s^3  1        1  
  s^2  2        2  
  s^1  epsilon     (0 -> epsilon)
  s^0  2           

first column  1, 2, epsilon, 2
signs         + + + +
sign changes  0
special case  row s^1: zero first element, replaced by epsilon; the signs above and below epsilon (row s^1) agree: a pair of imaginary roots, from the row above: p(s) = 2*s^2 + 2 = 0, s = ±j.
roots         0 right half-plane, 1 left half-plane, 2 imaginary axis
stable        no
"""
check(out == want, f"routh text layout:\n{out}")

# --- teaching grade (issue 15; teaching review defects 2, 3, 5, 11, 12, 16, 22) ----------
# Golden lines of the course's notation; the rest of each report may change with the printer.


def has(out, line, what):
    check(line in out, f"{what}: want {line!r} in\n{out}")


def lacks(out, text, what):
    check(text not in out, f"{what}: {text!r} must not appear in\n{out}")


# defect 16, the epsilon case: the pair of roots from the row above (course: s = ±j)
code, out, _ = run("routh", "s^3+2*s^2+s+2", "--steps")
has(out, "The signs above and below epsilon (row s^1) agree: a pair of imaginary roots, from the row "
         "above: p(s) = 2*s^2 + 2 = 0, s = ±j.", "epsilon_pair_of_roots text")
has(out, "  s^1  epsilon     (0 -> epsilon)", "defect 22: the row is labelled s^1 in the table")
code, out, _ = run("routh", "s^3+2*s^2+s+2", "--steps", "--format", "latex")
has(out, "agree: a pair of imaginary roots, from the row above: $p(s) = 2 s^{2} + 2 = 0$, $s = \\pm j$.",
    "epsilon_pair_of_roots latex")
has(out, "judged by its leading term as $\\varepsilon \\to 0^+$.", "epsilon limit typeset")

# defect 2: the prose of s^3 - 3s + 2 in LaTeX has its maths in $...$
code, out, _ = run("routh", "s^3-3*s+2", "--steps", "--format", "latex")
has(out, "Row $s^{3}$ holds $a_0, a_2, a_4, \\ldots$; row $s^{2}$ holds $a_1, a_3, a_5, \\ldots$", "rows typeset")
has(out, "as $b_{1} = (a_{1} a_{2} - a_{0} a_{3})/a_{1}$.", "b1 rule typeset")
has(out, "\\item \\textbf{Row $s^{1}$}", "row title typeset")
for bad in ("\\textasciicircum", "\\textgreater", "-\\textgreater", "epsilon -", "DESIGN", "Sturm", "gcd"):
    lacks(out, bad, f"routh s^3-3s+2 latex (--steps): {bad}")

# defect 16, a second zero row with one entry: repeated roots on the axis
code, out, _ = run("routh", "s^5+s^4+2*s^3+2*s^2+s+1", "--steps")
has(out, "The only element is 0: a second row of zeros, with the auxiliary polynomial p(s) = s^2 + 1 "
         "from row s^2.", "second_zero_row")
has(out, "repeated roots on the imaginary axis, so the response grows without bound", "second_zero_row: unbounded")

# defect 5, the zero row: A(s) is tested, p(s) is the auxiliary polynomial (course: p(s) = 2s^4 + 48s^2 - 50)
code, out, _ = run("routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50", "--steps")
has(out, "  A(s) = s^5 + 2*s^4 + 24*s^3 + 48*s^2 - 25*s - 50", "zero_row: A(s) tested")
has(out, "     p(s) = 2*s^4 + 48*s^2 - 50\n     dp/ds = 8*s^3 + 96*s\n", "zero_row: p(s) and dp/ds")
has(out, "     p(s) = 0:  s = ±1, ±5j", "zero_row: the roots of p(s)")
has(out, "row s^3 all zero; the auxiliary polynomial is p(s) = 2*s^4 + 48*s^2 - 50, with the roots s = ±1, ±5j",
    "zero_row field")
lacks(out, "Exact root count", "zero_row: --steps has no proof step")
code, out, _ = run("routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50", "--steps", "--format", "latex")
has(out, "p(s) &= 2 s^{4} + 48 s^{2} - 50 \\\\", "zero_row latex: p(s)")

# --steps keeps the course's steps, --steps=proof adds the engine's (defect 11)
j = run_json("routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50", "--steps")
check("proof_steps" not in j or not j["proof_steps"], "--steps: no proof steps in JSON")
check(all("Exact root count" != s_["title"] for s_ in j["steps"]), "--steps: no root count step")
j = run_json("routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50", "--steps=proof")
check([s_["title"] for s_ in j.get("proof_steps", [])] == ["Exact root count"], f"--steps=proof: {j.get('proof_steps')}")
check("DESIGN" not in json.dumps(j), "no output cites DESIGN.md")
code, out, _ = run("routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50", "--steps=proof")
has(out, "[check] Exact root count", "text --steps=proof: the count")
has(out, "g = gcd(A(s), A(-s))", "text --steps=proof: gcd(A(s), A(-s))")

# defect 3, K1/K2: conditions with subscripts, ? explained, the counts as words (a proof step)
code, out, _ = run("routh", "s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)", "--steps", "--format", "latex")
has(out, "signs & $+\\ ?\\ ?\\ ?\\ ?$, where ? is a sign that depends on $K_{1}$ and $K_{2}$ \\\\", "k1k2: signs explained")
has(out, "stable for & $K_{1} > 0$ and $K_{2} > 0$ \\\\", "k1k2: stable for")
has(out, "    &K_{2} > 0 \\\\", "k1k2: condition K_2 > 0")
has(out, "&\\frac{K_{2}}{", "k1k2: K_2/(1 + K_1) > 0 as a fraction")
has(out, "Stable for $K_{1} > 0$ and $K_{2} > 0$.", "k1k2: the conclusion")
for bad in ("boundary factors", "cells", "K2 > 0", "K2/(1"):
    lacks(out, bad, f"k1k2 latex --steps: {bad}")
code, out, _ = run("routh", "s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)", "--steps=proof", "--format", "latex")
has(out, "4 boundary factors, 3 critical values of $K_{1}$, 8 cells, 1 of them stable.", "k1k2 proof: counts in words")
lacks(out, "4boundary", "k1k2: no words in maths mode")

# K/(s(s+1)(s+2)): 0 < K < 6, and at K = 6 the course's auxiliary polynomial 3s^2 + 6 = 0
code, out, _ = run("stability", "K/(s*(s+1)*(s+2))", "--steps")
has(out, "stable for    0 < K < 6\n", "gain: stable for 0 < K < 6")
lacks(out, "stable if", "gain: no 'stable if K > 0 and K < 6'")
has(out, "boundary      K = 6: roots s = ±j*sqrt(2) on the imaginary axis (oscillation at omega = sqrt(2)); "
         "from row s^2, p(s) = 3*s^2 + 6 = 0", "gain: the boundary at K = 6")
has(out, "     K = 6:  p(s) = 3*s^2 + 6 = 0,  s = ±j*sqrt(2)", "gain: the course's line at K = 6")
has(out, "   Stable for 0 < K < 6.", "gain: the conclusion")
lacks(out, "gcd", "gain --steps: the gcd method is a proof step")
lacks(out, "Critical values of K", "gain --steps: the critical values are a proof step")
code, out, _ = run("stability", "K/(s*(s+1)*(s+2))", "--steps=proof")
has(out, "[check] The ends of the range, checked", "gain --steps=proof: gcd kept as a proof step")
has(out, "[check] Critical values of K", "gain --steps=proof: the critical values")
code, out, _ = run("stability", "K/(s*(s+1)*(s+2))", "--steps", "--format", "latex")
has(out, "stable for & $0 < K < 6$ \\\\", "gain latex: stable for")
has(out, "K &= 6:\\quad p(s) = 3 s^{2} + 6 = 0,\\quad s = \\pm j \\sqrt{2}", "gain latex: the course's line")
code, out, _ = run("stability", "K/(s*(s+1)*(s+2))", "--format", "markdown")
has(out, "- **stable for:** $0 < K < 6$", "gain markdown: stable for")
has(out, "$K = 6$: roots $s = \\pm j \\sqrt{2}$ on the imaginary axis", "gain markdown: boundary")

# defect 12: no empty steps; no doubled heading in sserror's Routh steps
j = run_json("sserror", "(Kp+Kd*s)/(s*(J*s+F))", "--assume", "J>0", "--assume", "F>0", "--assume", "Kp>0",
             "--assume", "Kd>0", "--steps")
check(all(s_["text"] or s_["math"] for s_ in j["steps"]), f"no empty steps: {[s_['title'] for s_ in j['steps']]}")
check(not any(s_["title"].startswith("Routh: Routh") for s_ in j["steps"]), "no doubled heading")
check(not any(s_["title"].endswith("Conditions from the first column") for s_ in j["steps"]),
      "no conditions step without conditions")

# item 6: never stable in words, in text, Markdown and LaTeX
code, out, _ = run("routh", "s^4 + a*s^3 + b*s^2 + a*b*s + c", "--format", "latex")
has(out, "stable & never stable (for any value of $a$, $b$ and $c$): the Hurwitz determinant $\\Delta_{2}", "never latex")
lacks(out, "False", "never latex: no Python literal")
code, out, _ = run("stability", "K*(s-1)/((s-1)*(s+2))", "--format", "markdown")
has(out, "- **stable:** never stable (for any value of $K$): the hidden mode $s = 1$ (the cancelled factor $s - 1$)",
    "never markdown: the hidden mode")
lacks(out, "\\text{no: never", "never markdown: not a \\text block")

# item 7: the shift reads s = z - 1/2
code, out, _ = run("routh", "s^3+3*s^2+2*s+K", "--shift", "1/2", "--steps")
has(out, "  s = z - 1/2:  A(z - 1/2) = ", "shift header")
has(out, "   Substitute s = z - 1/2: ", "shift step")
lacks(out, "(1/2)", "shift: no parenthesised 1/2")

# Issue 15 item 4: a Routh entry as the 2x2 determinant of the two rows above, then the
# course's fraction with the numbers substituted (b1 = 1 for s^4 + 2s^3 + 3s^2 + 4s + 5).
code, out, _ = run("routh", "s^4+2*s^3+3*s^2+4*s+5", "--steps", "--format", "latex")
check(code == 0 and r"b_{1} &= -\frac{1}{a_{1}}\begin{vmatrix} a_{0} & a_{2} \\ a_{1} & a_{3} \end{vmatrix}" in out,
      "Routh entry as a 2x2 determinant (LaTeX)")
code, out, _ = run("routh", "s^4+2*s^3+3*s^2+4*s+5", "--steps")
check("b1 = -(1/a1)*|a0 a2; a1 a3| = (a1*a2 - a0*a3)/a1 = (2*3 - 1*4)/2 = 1" in out, "Routh entry as a 2x2 determinant (text)")
# regression: a radical coefficient with two gains was an internal error (the Hurwitz
# determinants' Bareiss division called GiNaC's divide, which wants Q)
j = run_json("stability", "(s^2+Kp*s+Ki)/s/(s^2+sqrt(2)*s+1)")
check(sorted(j["conditions"]) == sorted(["Ki < (1 + sqrt(2))*Kp + 1 + sqrt(2)", "Ki > 0"]), f"radical coefficient: {j['conditions']}")
finish()
