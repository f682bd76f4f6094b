"""Golden tests of `sdomain blocks --steps` in the course's notation (issue 15 item 5;
teaching review defects 9 and 19): the outputs that are sinks by default, each output
derived once by elimination (the Table 4-3 reduction once), -GH/(1 + CGH) without odd
parentheses, the single-loop rule with G_f and H_f, Mason's formula with Delta and
P_k Delta_k in the course's signs, and the velocity-feedback loop collected in s."""
from clitest import check, finish, run, run_json

COURSE = "E = R - H*Y; U = C*E; F = D + U; Y = G*F"
# Ogata Fig. 4-20: a positive feedback loop H1 inside the negative loops H2 and 1
TWO_LOOP = "E1 = R - C; E2 = E1 + H1*X2; X1 = G1*E2; E3 = X1 - H2*C; X2 = G2*E3; C = G3*X2"
TWO_LOOP_GRAPH = ("R -> E1 : 1\nC -> E1 : -1\nE1 -> E2 : 1\nX2 -> E2 : H1\nE2 -> X1 : G1\nX1 -> E3 : 1\n"
                  "C -> E3 : -H2\nE3 -> X2 : G2\nX2 -> C : G3")
VELOCITY = "E = R - C; U = K*E - Kh*s*K*C; C = 1/(s*(J*s+F))*U"


def lines_of(out):
    return [l.strip() for l in out.splitlines()]


# --- the outputs are the sinks: Y, not E, U, F (defect 19) --------------------------------
j = run_json("blocks", COURSE, "--inputs", "R,D")
check(j["outputs"] == ["Y"], f"default outputs {j['outputs']}")
check([(t["output"], t["input"]) for t in j["transfer_functions"]] == [("Y", "R"), ("Y", "D")],
      f"transfer functions {[(t['output'], t['input']) for t in j['transfer_functions']]}")
j = run_json("blocks", "E = R - Y; Y = G*E; Z = K*Y")
check(j["outputs"] == ["Z"], f"a sink after the loop: {j['outputs']}")
j = run_json("blocks", TWO_LOOP_GRAPH)
check(j["outputs"] == ["C"], f"signal-flow graph default outputs {j['outputs']}")

# --- each output derived once: the elimination, then the reduction once --------------------
code, out, err = run("blocks", COURSE, "--inputs", "R,D", "--steps")
check(code == 0, f"--steps: {code} {err}")
titles = [l for l in out.splitlines() if l[:1].isdigit() and ". " in l[:4]]
check(len(titles) <= 12, f"a short derivation ({len(titles)} steps): {titles}")
check(out.count("Reduce the diagram to") == 1 and "Reduce the diagram to Y" in out,
      "the Table 4-3 reduction once, for Y")
for gone in ["Substitute back: U", "Substitute back: F", "Reduce the diagram to E", "rules/block_algebra.txt"]:
    check(gone not in out, f"no {gone!r}")
got = lines_of(out)
for want in ["E = R - G*H*(D + U)", "E = R - G*H*D - C*G*H*E", "(1 + C*G*H)*E = R - G*H*D",
             "Y = G*D + C*G*E", "Y/R = C*G/(1 + C*G*H)   (D = 0)", "Y/D = G/(1 + C*G*H)   (R = 0)"]:
    check(want in got, f"the course's elimination: {want!r}")

# --- E/D = -GH/(1 + CGH) -----------------------------------------------------------------
code, out, err = run("blocks", COURSE, "--inputs", "R,D", "--outputs", "E,Y", "--steps")
got = lines_of(out)
check("E/D = -G*H/(1 + C*G*H)" in got, "headline E/D = -G*H/(1 + C*G*H)")
check("E/D = -G*H/(1 + C*G*H)   (R = 0)" in got, "superposition E/D")
check("(-G*H)" not in out, "no (-G*H)")
j = run_json("blocks", COURSE, "--inputs", "R,D", "--outputs", "E")
tfs = {t["input"]: t for t in j["transfer_functions"]}
check(tfs["D"]["tf"] == "-G*H/(1 + C*G*H)" and tfs["D"]["tf_latex"] == "-\\frac{G H}{1 + C G H}",
      f"E/D in JSON: {tfs['D']}")

# --- the single loop: generic blocks G_f, H_f, never the user's G = G, H = -H -----------------
code, out, err = run("blocks", "E = R - H*Y; Y = G*E", "--steps")
check("The loop closed at the summing point E has the forward block G_f = G and the feedback block "
      "H_f = -H (its sign included); it reduces to G_f/(1 - G_f*H_f) = G/(1 + G*H)." in out,
      "single loop names G_f and H_f")
check("forward block G = G" not in out and "G/(1 - G*H) = G/(1 + G*H)" not in out, "no G = G clash")
code, md, err = run("blocks", "E = R - H*Y; Y = G*E", "--steps", "--format", "markdown")
check("$G_f = G$" in md and "$H_f = -H$" in md and "$\\frac{G_f}{1 - G_f H_f} = \\frac{G}{1 + G H}$" in md,
      "single loop typeset in Markdown")
check("\\[Table" not in md, "no \\[ in Markdown (MathJax would open display math)")

# --- Mason's formula as the course writes it -------------------------------------------------
for text in [TWO_LOOP_GRAPH, TWO_LOOP]:
    args = ["blocks", text, "--steps"] + ([] if "->" in text else ["--inputs", "R", "--mason"])
    code, out, err = run(*args)
    check(code == 0, f"mason: {code} {err}")
    got = lines_of(out)
    delta = [l for l in got if l.startswith("Delta = 1 - (L1 + L2 + L3) = 1 - (")]
    check(len(delta) == 1 and delta[0].endswith(") = 1 + G1*G2*G3 - G1*G2*H1 + G2*G3*H2"), f"Delta line {delta}")
    check("P1 = G1*G2*G3   (R -> E1 -> E2 -> X1 -> E3 -> X2 -> C)" in got, "the forward path P1")
    check("Delta1 = 1" in got, "Delta1 = 1: every loop touches the path")
    check("C/R = (P1*Delta1)/Delta = G1*G2*G3/(1 + G1*G2*G3 - G1*G2*H1 + G2*G3*H2)" in got,
          "C/R = P1 Delta1/Delta over the Delta printed")
    check("(-1 +" not in out and "/(-" not in out, "no double negatives")
    check(out.count("Reduce the diagram to") == 0, "Mason is the second method: no reduction beside it")

# two non-touching loops and a path that misses one of them
code, out, err = run("blocks", "E1 = R - H1*X1; X1 = G1*E1; E2 = X1 - H2*C; C = G2*E2", "--inputs", "R",
                     "--mason", "--steps")
got = lines_of(out)
check("L1*L2 = G1*G2*H1*H2" in got, "the non-touching pair")
check("Delta = 1 - (L1 + L2) + L1*L2 = 1 - (-G1*H1 - G2*H2) + G1*G2*H1*H2 = 1 + G1*H1 + G2*H2 + G1*G2*H1*H2" in got,
      f"Delta with the pair: {[l for l in got if l.startswith('Delta =')]}")
code, out, err = run("blocks", "X = G1*R + H*X; C = G2*X + G3*R", "--mason", "--steps")
got = lines_of(out)
check("Delta2 = 1 - L1 = 1 - H" in got, "Delta_k of a path that misses the loop")
check("C/R = (P1*Delta1 + P2*Delta2)/Delta = (G1*G2 + G3*(1 - H))/(1 - H) = (G3 + G1*G2 - G3*H)/(1 - H)" in got,
      f"sum of P_k Delta_k: {[l for l in got if l.startswith('C/R')]}")
code, md, err = run("blocks", TWO_LOOP_GRAPH, "--steps", "--format", "markdown")
check("\\Delta = 1 - \\left(L_{1} + L_{2} + L_{3}\\right)" in md, "Delta typeset")
check("$P_k$" in md and "$\\Delta_k$" in md and "Delta\\_k" not in md, "P_k and Delta_k typeset in prose")

# --- velocity feedback collected in s as tf prints it (defect 9) ----------------------------
code, out, err = run("blocks", VELOCITY, "--inputs", "R", "--outputs", "C")
head = [l for l in lines_of(out) if l.startswith("C/R = ")]
check(len(head) == 1 and "(F + K*Kh)" in head[0] and "K*Kh*s + " not in head[0] and "F*s" not in head[0],
      f"velocity feedback collected in s: {head}")
code, tf_out, err = run("tf", "K/(s*(J*s+F))/(1+K/(s*(J*s+F))*(1+Kh*s))")
tf_den = [l.split("denominator", 1)[1].strip() for l in tf_out.splitlines() if l.startswith("denominator")]
check(len(head) == 1 and len(tf_den) == 1 and head[0].endswith("/(" + tf_den[0] + ")"),
      f"blocks and tf print the same denominator: {head} {tf_den}")

finish()
