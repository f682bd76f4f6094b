"""Markdown that MathJax renders (issue 18 item 7: results display in Jupyter, whose MathJax
is version 2 in Debian's notebook and version 3 in JupyterLab): every macro and environment
in the formulas of the --format markdown output of every worked example and tour stop (with
and without --steps) is defined by MathJax 2.7's TeX input with the AMS extensions (the
definitions read from Debian's libjs-mathjax), and none is one that MathJax 3 dropped or moved
to an optional package (\\color's v2 form, \\bbox, \\class, \\style, \\cssId, \\href, \\unicode)."""
import os
import re

from clitest import BIN, check, finish
from typeset_corpus import markdown_math, render_all

MATHJAX = "/usr/share/javascript/mathjax/unpacked"
SOURCES = ["jax/input/TeX/jax.js", "extensions/TeX/AMSmath.js", "extensions/TeX/AMSsymbols.js"]
TABLES = ("mathchar0mi", "mathchar0mo", "mathchar7", "delimiter", "macros", "environment")
NOT_PORTABLE = {"color", "bbox", "class", "style", "cssId", "href", "unicode", "mmlToken", "require"}

check(all(os.path.exists(os.path.join(MATHJAX, f)) for f in SOURCES), "libjs-mathjax is installed (by ./setup.sh)")
if not all(os.path.exists(os.path.join(MATHJAX, f)) for f in SOURCES):
    finish()


def definitions():
    """(macro names, environment names) of MathJax 2's TeX tables: the keys of each
    `NAME: { key: ..., }` block of TABLES in the sources."""
    macros, environments = set(), set()
    for name in SOURCES:
        text = open(os.path.join(MATHJAX, name), encoding="utf-8").read()
        for table in TABLES:
            for m in re.finditer(r"\b" + table + r":\s*\{", text):
                depth, k = 1, m.end()
                while depth and k < len(text):
                    depth += {"{": 1, "}": -1}.get(text[k], 0)
                    k += 1
                body = text[m.end():k]
                keys = re.findall(r"^\s*(?:'([^']+)'|\"([^\"]+)\"|([A-Za-z]+\*?))\s*:", body, flags=re.M)
                names = {a or b or c for a, b, c in keys}
                (environments if table == "environment" else macros).update(names)
    return macros, environments


MACROS, ENVIRONMENTS = definitions()
check({"frac", "left", "text", "quad", "sqrt", "pm"} <= MACROS and {"vmatrix", "aligned", "array"} <= ENVIRONMENTS,
      f"MathJax's tables read ({len(MACROS)} macros, {len(ENVIRONMENTS)} environments)")

seen_macros, seen_envs, formulas = set(), set(), 0
for (cid, steps), (code, out, err) in sorted(render_all(BIN, "markdown").items()):
    if code != 0:
        continue
    where = f"{cid} --format markdown{' --steps' if steps else ''}"
    for tex, display in markdown_math(out)[0]:
        formulas += 1
        for env in re.findall(r"\\begin\{([^}]+)\}", tex):
            seen_envs.add(env)
            check(env in ENVIRONMENTS, f"{where}: environment {env} is not MathJax's: {tex[:120]}")
        for macro in re.findall(r"\\([A-Za-z]+)", tex):
            seen_macros.add(macro)
            check(macro in MACROS or macro in ("begin", "end"), f"{where}: \\{macro} is not a MathJax macro: {tex[:120]}")
            check(macro not in NOT_PORTABLE, f"{where}: \\{macro} renders differently in MathJax 3: {tex[:120]}")
check(formulas > 1000, f"the formulas were read ({formulas})")
print(f"{formulas} formulas, {len(seen_macros)} macros, {len(seen_envs)} environments: "
      f"{' '.join(sorted(seen_envs))}")
finish()
