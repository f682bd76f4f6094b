"""LaTeX a teacher can hand out (issue 15): the --standalone LaTeX of every worked example and
every tour stop, with and without --steps, compiles with `pdflatex -halt-on-error` (plain
article, as on Overleaf), with no Overfull \\hbox wider than 20pt, and no ASCII mathematics in
the typeset words (no < > -> * ^ oo outside math mode)."""
import os
import re
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

from clitest import BIN, check, finish
from typeset_corpus import render_all

PDFLATEX = shutil.which("pdflatex")
check(PDFLATEX is not None, "pdflatex is installed (texlive-latex-base, by ./setup.sh)")
if PDFLATEX is None:
    finish()

docs = render_all(BIN, "latex", extra=("--standalone",))
check(len(docs) >= 100, f"the corpus has its examples ({len(docs)} documents)")


def words_outside_math(tex):
    """The typeset words of a document: math ($...$, align*, \\[...\\]) and commands removed."""
    body = tex.split("\\begin{document}", 1)[-1]
    body = re.sub(r"\\begin\{align\*\}.*?\\end\{align\*\}", " ", body, flags=re.S)
    body = re.sub(r"\\\[.*?\\\]", " ", body, flags=re.S)
    body = re.sub(r"(?<!\\)\$.*?(?<!\\)\$", " ", body, flags=re.S)
    body = re.sub(r"\\(subsection|paragraph|begin|end)\*?(\{[^}]*\})?(\{[^}]*\})?", " ", body)
    body = re.sub(r"\\begin\{longtable\}\{.*", " ", body)
    return body


# What a reader must never see in words: ASCII for mathematics.
ASCII_MATH = [(r"\\textless\{\}|\\textgreater\{\}", "< or >"), (r"\\textasciicircum\{\}", "^"),
              (r"(?<![\\\w])\*", "*"), (r"-\{\}?\\textgreater", "->"), (r"\boo\b", "oo"),
              (r"\+-", "+-")]


def compile_one(item):
    (cid, steps), (code, out, err) = item
    if code != 0:
        return cid, steps, None, None
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "x.tex"), "w") as f:
            f.write(out)
        p = subprocess.run([PDFLATEX, "-halt-on-error", "-interaction=nonstopmode", "-no-shell-escape", "x.tex"],
                           cwd=d, capture_output=True, text=True, errors="replace", timeout=120)
        log = open(os.path.join(d, "x.log"), errors="replace").read() if os.path.exists(os.path.join(d, "x.log")) else p.stdout
        return cid, steps, p.returncode, log


compiled = 0
with ThreadPoolExecutor(max_workers=2) as pool:
    for cid, steps, rc, log in pool.map(compile_one, docs.items()):
        name = f"{cid}{' --steps' if steps else ''}"
        if rc is None:
            continue
        compiled += 1
        errors = [l for l in log.splitlines() if l.startswith("!")]
        check(rc == 0, f"{name}: pdflatex failed: {' | '.join(errors[:3])}")
        for m in re.finditer(r"Overfull \\hbox \(([\d.]+)pt too wide\)[^\n]*\n([^\n]*)", log):
            check(float(m.group(1)) <= 20, f"{name}: Overfull \\hbox {m.group(1)}pt: {m.group(2)[:120]}")
for (cid, steps), (code, out, err) in sorted(docs.items()):
    if code != 0:
        continue
    words = words_outside_math(out)
    for pattern, what in ASCII_MATH:
        hit = re.search(pattern, words)
        if hit:
            around = words[max(0, hit.start() - 60):hit.end() + 40].replace("\n", " ")
            check(False, f"{cid}{' --steps' if steps else ''}: ASCII {what} in typeset words: ...{around}...")
check(compiled >= 100, f"{compiled} documents compiled")
finish()
