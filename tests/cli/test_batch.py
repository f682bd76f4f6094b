"""batch: JSON lines in and out, in order; bad lines in place; same output for any --jobs;
--skip resumes; per-line time limits; progress on stderr for long batches."""
import json
import os
import tempfile

from clitest import BIN, check, finish
import subprocess


def batch(lines, *args):
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
        f.write("\n".join(lines) + "\n")
        path = f.name
    try:
        p = subprocess.run([BIN, "batch", path, *args], capture_output=True, text=True, timeout=300)
    finally:
        os.unlink(path)
    return p.returncode, p.stdout, p.stderr


lines = [
    json.dumps({"command": "tf", "args": ["(s+3)/((s+1)*(s+2))"]}),
    "not json",
    json.dumps({"command": "roots", "args": ["s^3+2*s^2+s+2"]}),
    "",
    json.dumps({"command": "tf", "args": ["1/0"]}),
    json.dumps({"command": "nosuch", "args": ["1"]}),
    json.dumps({"command": "tf", "args": ["wn^2/(s^2+2*zeta*wn*s+wn^2)"], "assume": ["0<zeta<1", "wn>0"]}),
    json.dumps({"command": "roots", "args": ["s^199+s+1"], "options": {"timeout": 0.2}}),
    json.dumps({"command": "tf", "args": ["K/(s*(s+1))"], "options": {"steps": True}}),
]
code, out1, err = batch(lines, "--jobs", "1")
check(code == 0, f"batch exit {code}: {err}")
rows = [json.loads(l) for l in out1.splitlines()]
check([r["line"] for r in rows] == list(range(1, len(lines) + 1)), "one output line per input line, in order")
check([r["status"] for r in rows] == [0, 2, 0, 2, 2, 2, 0, 3, 0], f"statuses {[r['status'] for r in rows]}")
check(rows[0]["result"]["poles"] == ["-1", "-2"], "tf result embedded")
check(sorted(rows[2]["result"]["roots"]) == sorted(["-2", "I", "-I"]), "roots result")
check(rows[4]["error"].startswith("error: division by zero (column 2)"), f"error in place: {rows[4]}")
check("unknown command" in rows[5]["error"], "unknown command in place")
check(rows[6]["result"]["poles"][0] == "-zeta*wn + I*wn*sqrt(1 - zeta^2)", "assumptions applied")
check("time limit" in rows[7]["error"], "per-line time limit")
check(isinstance(rows[8]["result"].get("steps"), list), "options passed through")
check(err == "", f"nothing on stderr for a short batch: {err!r}")

code, out2, _ = batch(lines, "--jobs", "2")
check(out2 == out1, "--jobs 2 gives the same output as --jobs 1")
code, out3, _ = batch(lines, "--jobs", "2", "--skip", "6")
check(out3.splitlines() == out1.splitlines()[6:], "--skip resumes with the same line numbers")

many = [json.dumps({"command": "roots", "args": [f"s^2+{k}*s+1"]}) for k in range(1200)]
many[500] = "{broken"
code, out4, err4 = batch(many, "--jobs", "2")
rows4 = [json.loads(l) for l in out4.splitlines()]
check(len(rows4) == 1200 and rows4[500]["status"] == 2 and rows4[501]["status"] == 0, "bad line in a long batch")
check("batch: 1200/1200 lines" in err4 and "lines/s" in err4 and "ETA" in err4, f"progress: {err4[-200:]!r}")
code, out5, err5 = batch(many, "--jobs", "1", "--quiet")
check(out5 == out4 and err5 == "", "--quiet, and jobs 1 == jobs 2 on a long batch")

finish()
