"""CLI tests of `sdomain blocks`: input from an argument, stdin and --file, from any
directory (the rules are embedded), errors with line and column, JSON fields, formats."""
import json
import os
import re
import subprocess
import tempfile

from clitest import BIN, check, finish, run, run_json

BIN = os.path.abspath(BIN)
COURSE = "E = R - H*Y; U = C*E; F = D + U; Y = G*F"

# --- JSON fields ----------------------------------------------------------------------
j = run_json("blocks", COURSE, "--inputs", "R,D", "--outputs", "Y")
tfs = {(t["output"], t["input"]): t["tf"] for t in j["transfer_functions"]}
check(tfs == {("Y", "R"): "C*G/(1 + C*G*H)", ("Y", "D"): "G/(1 + C*G*H)"}, f"course tfs {tfs}")
check(j["superposition"] == [{"output": "Y", "expression": "C*G/(1 + C*G*H)*R + G/(1 + C*G*H)*D",
                              "expression_latex": j["superposition"][0]["expression_latex"]}],
      f"superposition {j['superposition']}")
check([l["path"] for l in j["loops"]] == ["E -> U -> F -> Y -> E"], f"loops {j['loops']}")
check(j["loops"][0]["gain"] == "-C*G*H", f"loop gain {j['loops'][0]}")
check("delta" not in j and "forward_paths" not in j, "no Mason fields without --mason")
check(j["cut_signals"] == ["E"], f"cut {j['cut_signals']}")
check([e["rhs"] for e in j["equations"]] == ["R - H*Y", "C*E", "D + U", "G*F"], f"equations {j['equations']}")

j = run_json("blocks", COURSE, "--inputs", "R,D", "--outputs", "Y", "--mason")
check(j["delta"] == "1 + C*G*H", f"delta {j.get('delta')}")
check(sorted(p["path"] for p in j["forward_paths"]) == ["D -> F -> Y", "R -> E -> U -> F -> Y"],
      f"forward paths {j.get('forward_paths')}")
check(all(p["delta_k"] == "1" for p in j["forward_paths"]), "delta_k = 1")

# --- stdin, --file, another directory -------------------------------------------------
graph = "R -> E : 1\nY -> E : -H\nE -> Y : G\n"
code, out, err = run("blocks", "-", "--format", "json", stdin=graph)
check(code == 0 and [(t["output"], t["tf"]) for t in json.loads(out)["transfer_functions"]] == [("Y", "G/(1 + G*H)")],
      f"stdin graph: {code} {err} {out[:300]}")
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "loop.txt")
    with open(path, "w") as f:
        f.write("# a unity loop\nE = R - Y   # the error\n\nY = 10/(s*(s+2))*E\n")
    p = subprocess.run([BIN, "blocks", "--file", path, "--outputs", "Y", "--format", "json", "--steps"],
                       capture_output=True, text=True, cwd=d, timeout=60)
    check(p.returncode == 0, f"--file from another directory: {p.stderr}")
    if p.returncode == 0:
        jj = json.loads(p.stdout)
        check(jj["transfer_functions"][0]["tf"] == "10/(s^2 + 2*s + 10)", f"--file tf {jj['transfer_functions']}")
        titles = [s["title"] for s in jj["steps"]]
        check("Eliminating a feedback loop" in titles, f"rules used from the embedded file: {titles}")
    p = subprocess.run([BIN, "blocks", "--file", os.path.join(d, "nope.txt")], capture_output=True, text=True, cwd=d)
    check(p.returncode == 2 and p.stderr.startswith("error: --file"), f"missing file: {p.returncode} {p.stderr}")

# --- the course's elimination in --steps ----------------------------------------------
code, out, err = run("blocks", COURSE, "--inputs", "R,D", "--steps")
for line in ["E = R - H*Y", "E = R - G*H*(D + U)", "E = R - G*H*D - C*G*H*E", "(1 + C*G*H)*E = R - G*H*D",
             "E = 1/(1 + C*G*H)*R - G*H/(1 + C*G*H)*D", "Y = G*D + C*G*E",
             "Y/D = G/(1 + C*G*H)   (R = 0)"]:
    check(line in out, f"--steps shows {line!r}")
check("Moving a summing point beyond a block" in out, "--steps uses the block-diagram rules")

# --- formats and --verify -------------------------------------------------------------
for fmt in ["latex", "markdown", "text"]:
    code, out, err = run("blocks", COURSE, "--inputs", "R,D", "--mason", "--steps", "--format", fmt)
    check(code == 0 and "G" in out, f"format {fmt}: {code} {err}")
code, out, err = run("blocks", COURSE, "--inputs", "R,D", "--format", "latex")
check("\\frac{C G}{1 + C G H}" in out, "latex fraction")
j = run_json("blocks", COURSE, "--inputs", "R,D", "--verify", "--mason")
check(j["verified"] is True, f"--verify {j.get('verified')} {j.get('verify_method')}")

# --- errors: one line, exit status, line and column -----------------------------------
for args, status, line, column in [
    (("blocks", "E = R - H*Y\nY = G*E^2"), 2, 2, 7),
    (("blocks", "Y = E^2"), 2, 1, 5),
    (("blocks", "E = R - H*Y; Y = G*E; Y = K*E"), 2, 1, 23),
    (("blocks", "E = R - H*Y; Y = G*E", "--outputs", "H"), 2, 1, 9),
    (("blocks", "E = R - H*Y; Y = G*E", "--outputs", "Z"), 2, None, None),
    (("blocks", "Y = G*E + 1", "--inputs", "E"), 2, 1, 5),
    (("blocks", "A -> B : G\nB -> C : 2*B"), 2, 2, 12),
    (("blocks", "Y = G*E/("), 2, 1, 10),
    (("blocks", "X = Y + R; Y = X"), 3, None, None),
    (("blocks", "Y = G*E", "--inputs", "E,,F"), 2, None, 3),
    (("blocks",), 2, None, None),
]:
    code, out, err = run(*args)
    lines = err.strip().splitlines()
    check(code == status, f"{args}: exit {code}, want {status} ({err.strip()})")
    check(len(lines) == 1 and lines[0].startswith("error: "), f"{args}: one error line: {err!r}")
    if line is not None:
        check(f"line {line}:" in err, f"{args}: line {line} in {err.strip()}")
    if column is not None:
        check(re.search(rf"\(column {column}\)$", err.strip()) is not None, f"{args}: column {column} in {err.strip()}")
code, out, err = run("blocks", "X = Y + R; Y = X")
check("X -> Y -> X" in err, f"the algebraic loop is named: {err.strip()}")

# --- help -----------------------------------------------------------------------------
code, out, err = run("blocks", "--help")
check(code == 0 and "--mason" in out and "--inputs" in out and "--file" in out, "blocks --help")

finish()
