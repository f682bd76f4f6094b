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
check(code == 0 and "\\begin{longtable}" in out and "\\epsilon" in out, "latex table")
code, out, _ = run("routh", "s^3+2*s^2+s+2", "--format", "markdown")
check(code == 0 and out.startswith("## Routh array") and "$\\epsilon$" in out, "markdown table")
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

finish()
