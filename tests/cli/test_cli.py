"""Golden tests of the CLI: JSON fields, text layout, errors with columns, stdin, help."""
import re

from clitest import check, finish, run, run_json

# --- tf: JSON fields ------------------------------------------------------------------
j = run_json("tf", "(s+3)/((s+1)*(s+2))")
check(j["numerator"] == "s + 3", f"tf numerator {j['numerator']}")
check(j["denominator"] == "s^2 + 3*s + 2", f"tf denominator {j['denominator']}")
check(j["poles"] == ["-1", "-2"], f"tf poles {j['poles']}")
check(j["zeros"] == ["-3"], f"tf zeros {j['zeros']}")
check(j["dc_gain"] == "3/2" and j["dc_gain_value"] == 1.5, "tf dc gain")
check(j["type"] == 0 and j["order"] == 2, "tf type/order")
check(j["proper"] is True and j["strictly_proper"] is True, "tf properness")
check(j["numerator_latex"] == "s + 3", "latex twin")

j = run_json("tf", "K/(s*(s+1)*(s+2))")
check(j["type"] == 1 and j["order"] == 3 and j["dc_gain"] == "oo", f"type 1: {j['type']} {j['order']}")

j = run_json("tf", "(s^2-1)/((s+1)*(s+4)*(s-2))")
check(sorted(j["poles"]) == ["-4", "2"] and j["zeros"] == ["1"], f"cancel: {j['poles']} {j['zeros']}")
check(j.get("cancelled") == "s + 1", f"cancelled factor {j.get('cancelled')}")

j = run_json("tf", "feedback(10/(s*(s+2)), 1)")
check(j["denominator"] == "s^2 + 2*s + 10", f"feedback {j['denominator']}")

j = run_json("tf", "(s^3+1)/(s+2)")
check(j["proper"] is False and j["relative_degree"] == -2, "improper")

# Regression (issue 14, item 15): the numerator (a+...+h)^6 has no s at all, yet it went to
# GiNaC's multivariate factor (1716 terms: more than 50 s). Its s-free content is split
# off first, and factoring is bounded by total degree and number of terms.
code, out, err = run("tf", "(a+b+c+d+e+f+g+h)^6/(s+1)", "--format", "json", "--timeout", "20")
check(code == 0, f"tf of a large s-free numerator: exit {code} {err.strip()[:80]}")
if code == 0:
    import json as _json
    j = _json.loads(out)
    check(j["poles"] == ["-1"] and j["zeros"] == [] and j["order"] == 1, f"tf large content: {j['poles']} {j['zeros']}")
code, out, err = run("roots", "(a^40 - b^40)*(s^2 - a^2)", "--format", "json", "--timeout", "20")
check(code == 0 and '"a"' in out and '"-a"' in out, f"roots with a costly s-free factor: exit {code}")

# --- roots ----------------------------------------------------------------------------
j = run_json("roots", "s^3+2*s^2+s+2")
check(sorted(j["roots"]) == sorted(["-2", "I", "-I"]) and j["exact"] is True, f"roots {j['roots']}")
check([f["factor"] for f in j["factors"]] == ["s + 2", "s^2 + 1"] or
      sorted(f["factor"] for f in j["factors"]) == ["s + 2", "s^2 + 1"], f"factors {j['factors']}")

j = run_json("roots", "s^5+s+1")
check(j["exact"] is False and len(j["roots"]) == 5, "s^5+s+1 numeric")
num = [r for r in j["distinct_roots"] if not r["exact"]]
check(len(num) == 3, "three numeric roots")
for r in num:
    z = complex(*r["value_numeric"])
    check(abs(z**5 + z + 1) < 1e-12, f"residual of {r['value']}")
    check(r["factor"] == "s^3 - s^2 + 1", f"factor kept exactly: {r['factor']}")

j = run_json("roots", "(s+1)^3*(s^2+4)")
check(sorted(j["roots"]) == sorted(["-1", "-1", "-1", "2*I", "-2*I"]), f"multiplicity {j['roots']}")

# --- errors: one line, exit status, column --------------------------------------------
for args, status, column in [
    (("tf", "(s+1))/(s+2"), 2, 6),
    (("tf", ""), 2, 1),
    (("tf", "1/0"), 2, 2),
    (("tf", "foo(s)/(s+1)"), 2, 1),
    (("tf", "1/(s-s)"), 2, 2),
    (("tf", "s^(1/2)"), 2, 2),
    (("routh" if False else "tf", "s^3 + 2*s^^2"), 2, 11),
    (("tf", "1/(s+1", "--assume", "K>"), 2, None),
]:
    code, out, err = run(*args)
    lines = err.strip().splitlines()
    check(code == status, f"{args}: exit {code}, want {status}")
    check(len(lines) == 1 and lines[0].startswith("error: "), f"{args}: one error line, got {err!r}")
    if column is not None:
        check(f"(column {column})" in err, f"{args}: column {column} in {err!r}")
    check(out == "", f"{args}: nothing on stdout")

code, _, err = run("tf", "s^(1/2)")
check("not a rational function of s" in err, "s^(1/2) message")
code, _, err = run("tf", "exp(2*s)/(s+1)")
check(code == 3 and "non-causal" in err, "time advance is unsupported (3)")
code, _, err = run("tf", "s^5000")
check(code == 3 and "limit" in err, "exponent limit (3)")
code, _, err = run("nosuch", "1")
check(code == 2 and err.startswith("error: unknown command"), "unknown command")
code, _, err = run("tf", "1/s", "--bogus")
check(code == 2 and "unknown option --bogus" in err, "unknown option")
code, _, err = run("tf")
check(code == 2 and "needs an argument" in err, "missing argument")
code, _, err = run("tf", "1/s", "--format", "yaml")
check(code == 2 and "unknown format" in err, "bad format")
code, _, err = run("tf", "K/s", "--assume", "K>0", "--assume", "K<-1")
check(code == 2 and "contradictory" in err, "contradictory assumptions")

# --- stdin, formats, help, version -----------------------------------------------------
code, out, _ = run("tf", "-", "--format", "json", stdin="1/(s+1)\n")
check(code == 0 and '"poles": [\n    "-1"\n  ]' in out, "stdin argument")
code, out, _ = run("tf", "1/(s+1)", "--format", "markdown")
check(code == 0 and out.startswith("## Transfer function") and "$-1$" in out, "markdown")
code, out, _ = run("tf", "1/(s+1)", "--format", "latex")
check(code == 0 and "\\frac{1}{s + 1}" in out, "latex")
code, out, _ = run("tf", "1/(s+1)", "--steps")
check(code == 0 and "Derivation" in out and "Poles" in out, "steps in text")
j = run_json("tf", "1/(s+1)", "--steps")
check(isinstance(j.get("steps"), list) and j["steps"][0]["title"] == "Normalise", "steps in json")
code, out, _ = run("--help")
check(code == 0 and "tf" in out and "roots" in out and "tour" in out, "main help")
code, out, _ = run("tf", "--help")
check(code == 0 and out.startswith("usage: sdomain tf EXPR"), "command help")
code, out, _ = run("--version")
check(code == 0 and re.match(r"sdomain \d+\.\d+\.\d+", out), "version")

# --- determinism: GiNaC orders terms by hash; our output must not depend on it -----------
for args in [("roots", "s^3+2*s^2+s+2"), ("roots", "s^6+3*s^5+s^2+7"), ("tf", "K/(J*s^2+F*s+K)"),
             ("tf", "(s^2-1)/((s+1)*(s+4)*(s-2))", "--steps")]:
    outs = {run(*args, "--format", "json")[1] for _ in range(4)}
    check(len(outs) == 1, f"{args}: the same output every run")

# --- text layout (golden) --------------------------------------------------------------
code, out, _ = run("tf", "(s+3)/((s+1)*(s+2))")
want = """Transfer function
=================
  G(s) = (s + 3)/(s^2 + 3*s + 2)

numerator    s + 3
denominator  s^2 + 3*s + 2
order        2
poles        -1, -2
zeros        -3
DC gain      3/2
type         0
properness   strictly proper (relative degree 1)
"""
check(out == want, f"tf text layout:\n{out}")

# --- teaching review defect 20: help examples a shell runs as written ------------------------
def unquoted_shell_syntax(line):
    """The characters of `line` a POSIX shell would take as syntax (redirects, pipes, globs,
    subshells, variables) outside quotes."""
    bad, quote = [], None
    for ch in line:
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch in "<>|;&()*?[]$`":
            bad.append(ch)
    return bad


_, main_help, _ = run("--help")
names = [l.split()[0] for l in main_help.split("commands:\n")[1].split("\n\n")[0].splitlines() if l.strip()]
check("sserror" in names and "plot" in names, f"commands listed: {names}")
examples = 0
for name in names:
    code, text, _ = run(name, "--help")
    for line in text.splitlines():
        if line.startswith("usage:") or "sdomain " not in line:
            continue
        cmd = line[line.index("sdomain "):].strip()
        examples += 1
        check(not unquoted_shell_syntax(cmd), f"{name} --help: an example the shell would mangle: {cmd}")
        check("--assume" not in cmd or re.search(r'--assume "[^"]+"', cmd), f"{name} --help: --assume quoted: {cmd}")
check(examples >= 15, f"help examples found: {examples}")
code, text, _ = run("sserror", "--help")
check('--assume "K>0" --assume "T1>0"' in text, "sserror --help quotes its assumptions")
check('"K>0"' in text and "redirect" in text, "--assume's help says to quote it")
# what the shell leaves of an unquoted --assume K>0: the hint to quote it
code, out, err = run("sserror", "K/(s*(T1*s+1))", "--assume", "K")
check(code == 2 and len(err.strip().splitlines()) == 1 and
      'did the shell take > as a redirect? quote it: --assume "K>0"' in err, f"bare --assume K: {err!r}")
code, out, err = run("sserror", "K/(s*(T1*s+1))", "--assume", "K+1")
check(code == 2 and "redirect" not in err, f"no redirect hint for a non-name: {err!r}")

# --- teaching review defects 21, 22: j for the imaginary unit, s(s+1) -------------------------
for text, want in (("2j", "2*I"), ("1j", "I"), ("j", "I"), ("-1+j", "-1 + I"), ("0.5j", "1/2*I"),
                   ("-1+1j", "-1 + I"), ("3-2.5j", "3 - 5/2*I"), ("1e-3j", "1/1000*I")):
    j = run_json("tf", f"1/(s - ({text}))")
    check(j["poles"] == [want], f"{text} is the number {want}: {j['poles']}")
j = run_json("roots", "(s - 2j)*(s + 2j)")
check(sorted(j["roots"]) == ["-2*I", "2*I"], f"(s - 2j)(s + 2j): roots ±2j {j['roots']}")
j = run_json("locus", "K/(s*(s+1))", "--at", "-1+j")
check(j["at"]["s"] == "-1 + I" and j["at"]["angle"] == "135", f"--at -1+j: the test point -1 + j {j['at']}")
code, out, err = run("locus", "K/(s*(s+1))", "--at", "-1+j")
check(code == 0 and "-1 + j" in out, f"locus --at \"-1+j\": {code} {err!r}")
code, out, err = run("locus", "K/(s*(s+1))", "--at", "-1+1j")
check(code == 0 and "-1 + j" in out, f"locus --at \"-1+1j\": {code} {err!r}")
code, out, err = run("tf", "2*j")
check(code == 0, "j is a value, not a parameter")
code, out, err = run("tf", "s(s+1)")
check(code == 2 and err.strip() == "error: 's' is not a function: for a product write s*(s+1) (column 1)",
      f"s(s+1) suggests s*(s+1) with the column: {err!r}")
code, out, err = run("tf", "1/(s+1)/s(s+2)")
check(code == 2 and "write s*(s+2)" in err and "(column 9)" in err, f"s(s+2) inside: {err!r}")
code, out, err = run("tf", "10/(K(s+2))")
check(code == 2 and "for a product write K*(s+2)" in err, f"K(s+2): {err!r}")
code, out, err = run("tf", "Sin(s)")
check(code == 2 and err.strip() == "error: unknown function 'Sin' (column 1)", f"Sin(s) stays unknown: {err!r}")


finish()
