"""hurwitz: exact counts for integer coefficient lists; batch's fast lane writes the same
bytes as the general path."""
import json
import os
import subprocess
import tempfile

from clitest import BIN, check, finish, run, run_json

j = run_json("hurwitz", "1 8 28 56 70 56 28 8 1")
check(j["stable"] is True and j["roots"] == {"rhp": 0, "lhp": 8, "jw": 0, "origin": 0}, f"(s+1)^8: {j}")
j = run_json("hurwitz", "1 -1 1 1")
check(j["stable"] is False and j["roots"]["rhp"] == 2 and j["method"] == "routh-integer", f"rhp: {j}")
j = run_json("hurwitz", "1 2 1 2")
check(j["roots"] == {"rhp": 0, "lhp": 1, "jw": 2, "origin": 0} and j["method"] == "exact-split", f"special: {j}")
j = run_json("hurwitz", "1, 3, 2, 0")
check(j["roots"]["origin"] == 1 and j["roots"]["jw"] == 1 and j["roots"]["lhp"] == 2, f"origin: {j}")
# agrees with routh's verified counts
for coeffs, poly in [("1 2 24 48 -25 -50", "s^5+2*s^4+24*s^3+48*s^2-25*s-50"), ("1 0 -3 2", "s^3-3*s+2")]:
    a, b = run_json("hurwitz", coeffs), run_json("routh", poly)
    check((a["roots"]["rhp"], a["roots"]["lhp"], a["roots"]["jw"]) == (b["roots"]["rhp"], b["roots"]["lhp"], b["roots"]["jw"]),
          f"hurwitz {coeffs} vs routh: {a['roots']} {b['roots']}")
code, _, err = run("hurwitz", "1 2 x")
check(code == 2 and "(column 5)" in err, f"bad list: {err}")
code, _, err = run("hurwitz", "0 0")
check(code == 2, "zero polynomial")

lines = ['{"command": "hurwitz", "args": ["1 3 3 1"]}',             # fast lane
         '{"args": ["1 3 3 1"], "command": "hurwitz"}',             # general path, same answer
         '{"command":"hurwitz","args":["1 2 1 2"]}',
         '{"command": "hurwitz", "args": ["1 2 x"]}']
with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
    f.write("\n".join(lines) + "\n")
    path = f.name
out = subprocess.run([BIN, "batch", path], capture_output=True, text=True).stdout.splitlines()
os.unlink(path)
rows = [json.loads(l) for l in out]
check(out[0].split(",", 1)[1] == out[1].split(",", 1)[1], f"fast lane == general path:\n{out[0]}\n{out[1]}")
check(rows[2]["result"]["roots"]["jw"] == 2 and rows[3]["status"] == 2, f"batch rows {rows}")
finish()
