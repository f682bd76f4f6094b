"""Markdown and LaTeX that render (issue 15): every formula of the --format markdown and
--format latex output of every worked example and tour stop, with and without --steps, is
rendered by KaTeX (Debian's libjs-katex under node, throwOnError: true). Also what MathJax 2
(Jupyter) shows literally: no \\% inside \\text{}, no backslash before < in Markdown words."""
import json
import os
import re
import shutil
import subprocess
import tempfile

from clitest import BIN, check, finish
from typeset_corpus import markdown_math, render_all

KATEX = "/usr/share/javascript/katex/katex.js"
NODE = shutil.which("node") or shutil.which("nodejs")
check(NODE is not None and os.path.exists(KATEX), "node and libjs-katex are installed (by ./setup.sh)")
if NODE is None or not os.path.exists(KATEX):
    finish()


def latex_math(tex):
    """The formulas of a LaTeX fragment: each align* block (as aligned), \\[...\\], $...$."""
    out = []
    for m in re.finditer(r"\\begin\{align\*\}(.*?)\\end\{align\*\}", tex, flags=re.S):
        out.append(("\\begin{aligned}" + m.group(1) + "\\end{aligned}", True))
    rest = re.sub(r"\\begin\{align\*\}.*?\\end\{align\*\}", " ", tex, flags=re.S)
    for m in re.finditer(r"\\\[(.*?)\\\]", rest, flags=re.S):
        # LaTeX's own layout around a display (\resizebox of graphicx) is not KaTeX's
        inner = re.sub(r"^\\resizebox\{[^}]*\}\{!\}\{\$(.*)\$\}$", r"\1", m.group(1).strip(), flags=re.S)
        out.append((inner, True))
    rest = re.sub(r"\\\[.*?\\\]", " ", rest, flags=re.S)
    for m in re.finditer(r"(?<!\\)\$(.+?)(?<!\\)\$", rest, flags=re.S):
        out.append((m.group(1), False))
    return out


items = []
for fmt in ("markdown", "latex"):
    for (cid, steps), (code, out, err) in sorted(render_all(BIN, fmt).items()):
        if code != 0:
            continue
        where = f"{cid} --format {fmt}{' --steps' if steps else ''}"
        # issue 15 item 4: a student's derivation cites no file of the project
        check(not re.search(r"DESIGN|\.md\b|rules/", out), f"{where}: cites a project file")
        if fmt == "markdown":
            formulas, words = markdown_math(out)
            check("\\<" not in words, f"{where}: \\< in Markdown words (MathJax 2 shows it literally)")
        else:
            formulas = latex_math(out)
        for tex, display in formulas:
            check(not re.search(r"\\text\{[^{}]*\\%", tex), f"{where}: \\% inside \\text{{}} (MathJax 2 shows it): {tex[:120]}")
            items.append({"where": where, "tex": tex, "display": display})
check(len(items) > 1000, f"the corpus has its formulas ({len(items)})")

with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
    json.dump(items, f)
    path = f.name
p = subprocess.run([NODE, os.path.join(os.path.dirname(os.path.abspath(__file__)), "katex_check.js"), KATEX, path],
                   capture_output=True, text=True, timeout=600)
os.unlink(path)
print(p.stdout.strip().splitlines()[-1] if p.stdout.strip() else p.stderr[:500])
for line in p.stdout.splitlines():
    if line.startswith("FAIL"):
        check(False, line[5:])
check(p.returncode == 0, "KaTeX renders every formula")
finish()
