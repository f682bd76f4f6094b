"""Golden tests of freq, margins and nyquist (issue 16): exact crossovers and margins, GM(K)
against the Routh critical gain of `stability`, the Nyquist count against Routh, continuous
phase, delays, and the bad-input contract."""
import math

from clitest import check, finish, run, run_json

# --- freq: 1/(s+1) at w = 1 is |G| = sqrt(2)/2 and -45 deg exactly -------------------------------
j = run_json("freq", "1/(s+1)", "--omega", "1", "--omega", "sqrt(3)")
check(j["real"] == "1/(omega^2 + 1)" and j["imag"] == "-omega/(omega^2 + 1)", f"parts: {j['real']} {j['imag']}")
check(j["magnitude_squared"] == "1/(omega^2 + 1)", f"|G|^2: {j['magnitude_squared']}")
check(j["phase"] == "-atan(omega)", f"phase: {j['phase']}")
a = j["at"][0]
check(a["magnitude"] == "sqrt(2)/2" and a["phase_deg_exact"] == "-45" and a["phase"] == "-pi/4", f"at 1: {a}")
check(abs(a["magnitude_db"] + 10 * math.log10(2)) < 1e-12, f"-3.01 dB: {a['magnitude_db']}")
check(j["at"][1]["phase_deg_exact"] == "-60" and j["at"][1]["magnitude"] == "1/2", f"at sqrt(3): {j['at'][1]}")
# with parameters: the parts as rational functions of w and the parameters; the phase needs signs
j = run_json("freq", "1/(T*s+1)")
check(j["symbolic"] is True and j["real"] == "1/(1 + omega^2*T^2)" and j["phase"] is None
      and "T*s + 1" in j["phase_note"], f"phase without the sign of T: {j.get('phase_note')}")
j = run_json("freq", "1/(T*s+1)", "--assume", "T>0")
check(j["phase"] == "-atan(omega*T)", f"phase with T > 0: {j['phase']}")
j = run_json("freq", "1/(T*s+1)", "--assume", "T<0")
# T < 0: the pole -1/T is in the right half-plane; G(0) = 1, so the phase starts at 0 and rises
check(j["phase"] == "-atan(omega*T)", f"phase with T < 0 (a right-half-plane pole): {j['phase']}")
# a type-3 loop: the phase is -270 deg, never +90
j = run_json("freq", "1/s^3", "--omega", "2")
check(j["phase"] == "-3*pi/2" and j["at"][0]["phase_deg"] == -270, f"1/s^3: {j['phase']} {j['at'][0]['phase_deg']}")
# a delay: -wT added
j = run_json("freq", "exp(-2*s)/(s+1)", "--omega", "1")
check(abs(j["at"][0]["phase_deg"] - (-45 - 2 * 180 / math.pi)) < 1e-9, f"delay phase: {j['at'][0]['phase_deg']}")

# --- margins: K/(s(s+1)(s+2)): GM = 6/K at w = sqrt(2), the Routh critical gain ---------------------
j = run_json("margins", "K/(s*(s+1)*(s+2))")
pc = j["phase_crossovers"]
check(len(pc) == 1 and pc[0]["omega"] == "sqrt(2)" and pc[0]["gain_margin"] == "6/K", f"GM(K): {pc}")
check(j["gain_margin"] == "6/K", f"governing GM: {j['gain_margin']}")
st = run_json("stability", "K/(s*(s+1)*(s+2))")
k_routh = [r for r in st["ranges"]["K"]]
check(len(k_routh) == 1 and k_routh[0]["upper"] == "6", f"Routh range: {k_routh}")
check([(r["lower"], r["upper"]) for r in j["stable_ranges"]] == [("0", "6")], f"stable K: {j['stable_ranges']}")
check(j["routh_agrees"] is True, "Routh agrees")
# PM as a function of K over the stable range: 0 at the Routh gain K = 6 (w_gc = sqrt(2) there)
curve = j["phase_margin_curve"]
check(len(curve) == 10 and abs(curve[-1]["K"] - 6) < 1e-12 and abs(curve[-1]["phase_margin"]) < 1e-9
      and abs(curve[-1]["omega"] - math.sqrt(2)) < 1e-12, f"PM(K) ends at 0 for K = 6: {curve[-1]}")
check(all(a["phase_margin"] > b["phase_margin"] for a, b in zip(curve, curve[1:])), "PM falls with K")
k1 = run_json("margins", "K/(s*(s+1)*(s+2))", "--subs", "K=3")
check(abs(k1["phase_margin"] - curve[4]["phase_margin"]) < 1e-9, "PM(3) of the curve = margins --subs K=3")

# K = 1: PM 53.4107861777 deg, w_gc^2 a root of x^3 + 5x^2 + 4x - 1
j = run_json("margins", "K/(s*(s+1)*(s+2))", "--subs", "K=1")
check(j["gain_margin"] == "6" and abs(j["gain_margin_db"] - 20 * math.log10(6)) < 1e-12, f"GM 6: {j['gain_margin']}")
check(abs(j["phase_margin"] - 53.4107861777) < 1e-9, f"PM: {j['phase_margin']}")
check(j["gain_crossover_polynomial"] == "x^3 + 5*x^2 + 4*x - 1", f"gc polynomial: {j['gain_crossover_polynomial']}")
gc = j["gain_crossovers"][0]
check(gc["omega_exact"] is False and gc["omega_polynomial"] == "omega^6 + 5*omega^4 + 4*omega^2 - 1",
      f"w_gc as a root: {gc}")
check(gc["omega_digits"].startswith("0.44574795963189"), f"30 digits: {gc['omega_digits']}")
check(j["stable"] is True, "stable at K = 1")

# MATLAB's allmargin example: 25/(s^3 + 10s^2 + 10s + 10)
j = run_json("margins", "25/(s^3+10*s^2+10*s+10)")
check(j["phase_crossovers"][0]["omega"] == "sqrt(10)" and j["gain_margin"] == "18/5", f"GM 18/5: {j['gain_margin']}")
check(abs(j["phase_margin"] - 29.1103691304) < 1e-9, f"PM: {j['phase_margin']}")
check(abs(j["delay_margin"] - 0.2847241) < 1e-6, f"DM: {j['delay_margin']}")
check(j["gain_margin_lower"] == "-2/5", f"downward margin (L(0) = 5/2 > 0): {j['gain_margin_lower']}")

# no phase crossover: GM oo with the reason
j = run_json("margins", "(s+1)/s^2")
check(j["gain_margin"] == "oo" and "never reaches" in j["gain_margin_reason"], f"GM oo: {j}")
# conditionally stable (Nise): GM 1.6356 upward, 0.6751 downward at K = 100
j = run_json("margins", "100*(s^2+2*s+4)/(s*(s+4)*(s+6)*(s^2+7/5*s+1))")
check(len(j["phase_crossovers"]) == 3 and j["stable"] is True, f"three crossovers: {j['phase_crossovers']}")
check(abs(j["gain_margin_value"] - 1.635567781) < 1e-8 and abs(j["gain_margin_lower_value"] - 0.675126005) < 1e-8,
      f"margins up and down: {j['gain_margin_value']} {j.get('gain_margin_lower_value')}")
# a delay: transcendental phase crossovers (exact: false), the gain crossover exact
j = run_json("margins", "2*exp(-s)/(s+1)")
check(j["exact"] is False and j["gain_crossovers"][0]["omega"] == "sqrt(3)", f"delay: {j['gain_crossovers']}")
w = j["phase_crossovers"][0]["omega_value"]
check(abs(-math.atan(w) - w + math.pi) < 1e-9, f"phase -180 deg at {w}")
check(abs(j["gain_margin_value"] - math.sqrt(1 + w * w) / 2) < 1e-9, f"GM {j['gain_margin_value']}")

# a symbolic gain with a delay: GM(K) = Kc/K with Kc the first critical gain (numeric)
j = run_json("margins", "K*exp(-s)/(s+1)")
w = j["phase_crossovers"][0]["omega_value"]
check(j["gain_margin"].endswith("/K") and abs(j["gain_margin_value"] - math.sqrt(1 + w * w)) < 1e-9,
      f"GM(K) with a delay: {j['gain_margin']}")
check([(r["lower_value"], r["stable"]) for r in j["stable_ranges"]] == [(0.0, True)]
      and abs(j["stable_ranges"][0]["upper_value"] - j["gain_margin_value"]) < 1e-12, f"stable K: {j['stable_ranges']}")
# never stable: no margin to give
j = run_json("margins", "K/(s^2*(s+1))")
check(j["gain_margin"] is None and "no K > 0" in j["gain_margin_reason"], f"never stable: {j['gain_margin']}")

# --- nyquist ------------------------------------------------------------------------------------
j = run_json("nyquist", "K*(s+1)/(s*(s-1))")
check(j["P"] == 1 and j["routh_agrees"] is True, f"P = 1: {j['P']}")
check([(r["lower"], r["upper"], r["N"], r["Z"]) for r in j["ranges"]] ==
      [("-oo", "0", 0, 1), ("0", "1", 1, 2), ("1", "oo", -1, 0)], f"N, Z per K range: {j['ranges']}")
j = run_json("nyquist", "1/(s*(s^2+4))")
check(j["N"] == 2 and j["Z"] == 2 and j["routh_agrees"] is True, f"poles at +-2j: {j}")
check([(i["omega"], i["multiplicity"]) for i in j["indentations"]] == [("0", 1), ("2", 1)], f"indentations: {j['indentations']}")
j = run_json("nyquist", "6/(s*(s+1)*(s+2))")
check(j["N"] is None and j["through_minus_one"] is True and j["routh_agrees"] is True, "through -1 at K = 6")
j = run_json("nyquist", "1/(s^2*(s+1))")
check(j["Z"] == 2 and j["routh_rhp"] == 2, f"type 2: {j['Z']}")

# L(jw) real at every w (an even loop): no isolated crossing, but the count is still decided
j = run_json("nyquist", "1/(s^4+1)")
check(j["N"] == 0 and j["Z"] == 2 and j["routh_agrees"] is True, f"even loop missing -1: {j['N']} {j['Z']}")
j = run_json("nyquist", "(s^2-1)/(s^4+1)")
check(j["through_minus_one"] is True and j["routh_agrees"] is True, "even loop through -1 at w = 1")
code, out, err = run("margins", "(s^2-1)/(s^4+1)")
check(code == 3 and "band" in err, f"margins of a loop at -180 deg over a band: {code} {err}")
j = run_json("margins", "2")
check(j["gain_margin"] == "oo" and j["stable"] is True, "a constant loop")

# --- bad input -------------------------------------------------------------------------------------
code, out, err = run("margins", "s^2/(s+1)")
check(code == 3 and "proper" in err, f"improper: {code} {err}")
code, out, err = run("margins", "K*T/(s+1)")
check(code == 3 and "--subs" in err, f"two parameters: {code} {err}")
code, out, err = run("nyquist", "1/(s*(T*s+1))")
check(code == 3 and "T" in err, f"not a gain: {code} {err}")
code, out, err = run("freq", "1/(s+1)", "--omega", "-1")
check(code == 2 and err.startswith("error:"), f"negative omega: {code} {err}")
code, out, err = run("freq", "1/(s+1)", "--omega", "abc")
check(code == 2 and err.startswith("error:"), f"omega not a number: {code} {err}")
code, out, err = run("margins", "1/(s+1)", "--subs", "K=2")
check(code == 2, f"--subs of a missing parameter: {code} {err}")
code, out, err = run("freq", "1/(s+1)", "--omega", "x")
check(code == 2 and "parameters of G" in err, f"omega a stray symbol: {code} {err}")
code, out, err = run("freq", "1/(s+omega)")
check(code == 2 and "omega" in err, f"omega as a parameter: {code} {err}")
finish()
