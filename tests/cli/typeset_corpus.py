"""The examples a teacher would hand out, for the typesetting tests: every worked example of
tests/cases (those that are not bad input) and every stop of `sdomain tour`, each as the
argument list of one sdomain command."""
import json
import os
import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.join(HERE, "..", "cases")
# Commands with a typeset report (plot writes pictures; batch and tour write other commands).
TYPESET = {"tf", "roots", "routh", "stability", "hurwitz", "laplace", "ilaplace", "parfrac", "ode",
           "response", "specs", "sserror", "locus", "blocks", "freq", "margins", "nyquist", "bode", "design"}


def examples(bin_path):
    """(id, argv) pairs, in a fixed order."""
    out = []
    for name in sorted(os.listdir(CASES)):
        if not name.endswith(".json"):
            continue
        with open(os.path.join(CASES, name)) as f:
            for case in json.load(f)["cases"]:
                if "error" in case or case["args"][0] not in TYPESET:
                    continue
                out.append((case["id"], case["args"]))
    listing = subprocess.run([bin_path, "tour", "--list"], capture_output=True, text=True, check=True).stdout
    for k, line in enumerate(listing.splitlines(), 1):
        argv = json.loads(line)
        if argv[0] in TYPESET:
            out.append((f"tour-{k}", argv))
    return out


def render_all(bin_path, fmt, extra=(), steps_modes=(False, True)):
    """{(id, steps): text} for every example that the command answers (exit 0)."""
    jobs = [(cid, argv, steps) for cid, argv in examples(bin_path) for steps in steps_modes]

    def one(job):
        cid, argv, steps = job
        args = [bin_path, *argv, "--format", fmt, *extra] + (["--steps"] if steps else [])
        p = subprocess.run(args, capture_output=True, text=True, timeout=120)
        return (cid, steps), (p.returncode, p.stdout, p.stderr)

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(pool.map(one, jobs))


def markdown_math(md):
    """The formulas of a Markdown text: $$...$$ (display) and $...$ (inline), not \\$."""
    out = []
    rest = md
    for m in re.finditer(r"\$\$(.+?)\$\$", md, flags=re.S):
        out.append((m.group(1), True))
    rest = re.sub(r"\$\$(.+?)\$\$", " ", md, flags=re.S)
    for m in re.finditer(r"(?<![\\$])\$(?!\$)(.+?)(?<!\\)\$", rest):
        out.append((m.group(1), False))
    return out, rest
