"""The bad-input corpus (tests/bad_input/corpus.json): malformed and hostile inputs for every
command, each with its exit status (2 bad input, 3 unsupported or over a limit, 0 where the
input is in fact valid, e.g. an exact 1e400) and the start of its one-line message."""
import json
import os
import re

from clitest import BIN, check, finish, run

HERE = os.path.dirname(os.path.abspath(__file__))
corpus = json.load(open(os.path.join(HERE, "..", "bad_input", "corpus.json"), encoding="utf-8"))
check(len(corpus) >= 100, f"the corpus has {len(corpus)} entries, fewer than 100")
commands = {e["args"][0] for e in corpus}
for c in ("tf", "roots", "routh", "stability", "hurwitz", "laplace", "ilaplace", "parfrac", "ode",
          "locus", "blocks", "batch", "freq", "margins", "nyquist", "bode", "design"):
    check(c in commands, f"the corpus has no entry for {c}")

names = set()
for e in corpus:
    name = e["name"]
    check(name not in names, f"{name}: duplicate name")
    names.add(name)
    code, out, err = run(*e["args"], stdin=e.get("stdin", ""))
    check(code == e["status"], f"{name}: exit {code}, expected {e['status']} ({err.strip()[:120]})")
    if e["status"] == 0:
        check(e["stdout_contains"] in out, f"{name}: output lacks {e['stdout_contains']!r}")
        if "message" in e:
            check(e["message"] in out, f"{name}: output lacks {e['message']!r}")
        continue
    lines = err.strip().splitlines()
    check(len(lines) == 1, f"{name}: the error is {len(lines)} lines, not one")
    check(out == "", f"{name}: something on stdout besides the error")
    line = lines[0] if lines else ""
    check(line.startswith(e["message"]), f"{name}: message {line[:120]!r}, expected {e['message']!r}")
    m = re.search(r"\(column (\d+)\)$", line)
    if "column" in e:
        check(m is not None and int(m.group(1)) == e["column"],
              f"{name}: column {m.group(1) if m else None}, expected {e['column']}")
    check("internal error" not in line, f"{name}: an internal error")
finish()
