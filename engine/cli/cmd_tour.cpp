// sdomain tour: a guided run through bundled worked examples of what the engine does.
#include "cli/common.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <sstream>

namespace sdomain::cli {
namespace {

struct stop {
    const char* title;
    const char* why;
    std::vector<std::string> argv;
};

// The tour grows with every capability: one entry per thing worth seeing.
const std::vector<stop>& stops() {
    static const std::vector<stop> s = {
        {"A transfer function, normalised",
         "Poles, zeros, DC gain and system type of (s+3)/((s+1)(s+2)).",
         {"tf", "(s+3)/((s+1)*(s+2))"}},
        {"Common factors cancel exactly",
         "(s^2-1)/((s+1)(s+4)(s-2)): the factor s+1 cancels before anything else is computed.",
         {"tf", "(s^2-1)/((s+1)*(s+4)*(s-2))"}},
        {"A symbolic gain",
         "K/(s(s+1)(s+2)) keeps K as a symbol: type 1, order 3.",
         {"tf", "K/(s*(s+1)*(s+2))"}},
        {"Closing a loop",
         "feedback(G, H) computes G/(1+GH) exactly: the closed loop of 10/(s(s+2)).",
         {"tf", "feedback(10/(s*(s+2)), 1)"}},
        {"A symbolic second-order system",
         "With 0<zeta<1 assumed, the poles come out in the underdamped form.",
         {"tf", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "0<zeta<1", "--assume", "wn>0"}},
        {"Exact roots",
         "s^3+2s^2+s+2 = (s+2)(s^2+1): the roots -2 and +-I exactly.",
         {"roots", "s^3+2*s^2+s+2"}},
        {"Exact where possible, numeric where not",
         "s^5+s+1 = (s^2+s+1)(s^3-s^2+1): two exact roots, three numeric ones (30 digits).",
         {"roots", "s^5+s+1"}},
        {"Multiplicities",
         "(s+1)^3 (s^2+4): -1 three times and +-2I.",
         {"roots", "(s+1)^3*(s^2+4)"}},
        {"Routh: a row of zeros",
         "s^5+2s^4+24s^3+48s^2-25s-50: the auxiliary polynomial 2s^4+48s^2-50, its roots +-1, "
         "+-5j, and verified counts (1 right, 2 left, 2 on the axis).",
         {"routh", "s^5+2*s^4+24*s^3+48*s^2-25*s-50"}},
        {"For which gains is the loop stable?",
         "K/(s(s+1)(s+2)): exactly 0 < K < 6; at K = 6 the poles cross the axis at +-j*sqrt(2).",
         {"stability", "K/(s*(s+1)*(s+2))"}},
        {"Two gains at once",
         "s^4+2s^2+(K2 s+K1)(s^2+1): the minimal exact conditions K1 > 0 and K2 > 0, from a cell "
         "decomposition of the gain plane.",
         {"routh", "s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)"}},
        {"The inverse Laplace transform, exactly",
         "3/(s(s^2+2s+5)): residue 3/5 at s = 0, the complex pair in real form, f(oo) = 3/5.",
         {"ilaplace", "3/(s*(s^2+2*s+5))"}},
        {"Impulses from an improper fraction",
         "(s^3+5s^2+9s+7)/((s+1)(s+2)): the polynomial part gives delta'(t) + 2 delta(t).",
         {"ilaplace", "(s^3+5*s^2+9*s+7)/((s+1)*(s+2))"}},
        {"A parameter splits the answer",
         "The underdamped, critical and overdamped cases of wn^2/(s^2+2 zeta wn s+wn^2), all "
         "listed, no questions asked.",
         {"ilaplace", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "--assume", "zeta>0", "--assume", "wn>0"}},
        {"An ODE by Laplace",
         "x''+3x'+2x=0, x(0)=a, x'(0)=b: transform, solve for X(s), partial fractions, invert.",
         {"ode", "x'' + 3*x' + 2*x = 0", "--ic", "x(0)=a", "--ic", "x'(0)=b", "--steps"}},
        {"A step response and its dominant pole",
         "c(t) of 6000/((s^2+12s+100)(s+0.6)) in closed form; the pole at -0.6 is 10 times "
         "nearer the jw axis than the pair, so 60/(s+0.6) has the same DC gain and shape.",
         {"response", "6000/((s^2+12*s+100)*(s+0.6))"}},
        {"Transient specifications, exactly",
         "4/(s^2+2s+4): zeta = 1/2, wn = 2; tp = pi/wd, Mp = exp(-zeta*pi/sqrt(1-zeta^2)) and "
         "the values td, tr, ts found on the exact c(t), beside the course's approximations.",
         {"specs", "4/(s^2+2*s+4)"}},
        {"Steady-state error with a symbolic gain",
         "Type 1, Kv = K/2, e_ss = 2/K for a ramp -- valid while the loop is stable, 0 < K < 6 "
         "(from the Routh array).",
         {"sserror", "K/(s*(s+1)*(s+2))"}},
        {"Root locus, every rule exact",
         "K/(s(s+1)(s+2)): centroid -1, break-away at -1+sqrt(3)/3 with K = 2*sqrt(3)/9, "
         "jw crossing at sqrt(2) with K = 6.",
         {"locus", "K/(s*(s+1)*(s+2))"}},
        {"Departure from complex poles",
         "K(s+2)/(s^2+2s+3): the branches leave -1+j*sqrt(2) at 144.74 deg and break in at "
         "-2-sqrt(3) with K = 2+2*sqrt(3).",
         {"locus", "K*(s+2)/(s^2+2*s+3)"}},
        {"Disturbance rejection by superposition",
         "One command gives every transfer function of a two-input loop: Y/R = CG/(1+CGH), "
         "Y/D = G/(1+CGH), with the course's elimination.",
         {"blocks", "E = R - H*Y; U = C*E; F = D + U; Y = G*F", "--inputs", "R,D", "--outputs", "Y"}},
        {"Mason's gain formula on a nested multi-loop graph",
         "Loops, Delta and Delta_k exactly, no hand reduction.",
         {"blocks",
          "R -> E1 : 1\nC -> E1 : -1\nE1 -> E2 : 1\nX2 -> E2 : H1\nE2 -> X1 : G1\nX1 -> E3 : 1\n"
          "C -> E3 : -H2\nE3 -> X2 : G2\nX2 -> C : G3",
          "--outputs", "C"}},
        {"Is this point on the locus?",
         "The angle criterion at j*sqrt(2) holds, and the magnitude criterion gives K = 6.",
         {"locus", "K/(s*(s+1)*(s+2))", "--at", "I*sqrt(2)"}},
        {"The frequency response, exactly",
         "1/(s+1) at w = 1: Re and Im as rational functions of w, |G| = sqrt(2)/2 and -45 deg "
         "exactly; the phase is a continuous sum of atan terms, never unwrapped samples.",
         {"freq", "1/(s+1)", "--omega", "1"}},
        {"Gain margin as a function of K",
         "K/(s(s+1)(s+2)): the phase crossover w = sqrt(2) does not depend on K, GM = 6/K -- "
         "the Routh critical gain 6 again.",
         {"margins", "K/(s*(s+1)*(s+2))"}},
        {"Margins exactly",
         "MATLAB's allmargin example 25/(s^3+10s^2+10s+10): GM = 18/5 at w = sqrt(10), PM = "
         "29.11 deg, delay margin 0.2847 s.",
         {"margins", "25/(s^3+10*s^2+10*s+10)", "--steps"}},
        {"The Nyquist criterion without sampling",
         "K(s+1)/(s(s-1)): P = 1; N from the exact crossing at w = 1 and the indentation at the "
         "origin; Z = N + P = 0 for K > 1, as Routh says.",
         {"nyquist", "K*(s+1)/(s*(s-1))"}},
        {"The gain for a damping ratio",
         "K/(s(s+1)(s+2)) with zeta = 1/2: the zeta-ray meets the locus at K = 28/27, poles "
         "-1/3 +- j*sqrt(3)/3 and -7/3 -- exactly, not by clicking on a plot.",
         {"design", "K/(s*(s+1)*(s+2))", "--zeta", "1/2", "--steps"}},
        {"The compromise of K, stated exactly",
         "K/(s(s+2)): e_ss <= 0.2 for a ramp needs K >= 10, Mp <= 10 % needs K <= 1 + "
         "pi^2/ln^2(10) = 2.86 -- no gain does both.",
         {"design", "K/(s*(s+2))", "--mp", "10%", "--ess-ramp", "0.2", "--steps"}},
        {"Ziegler-Nichols from the exact critical gain",
         "K/(s(s+1)(s+2)): the s^1 row vanishes at Ku = 6, the auxiliary polynomial gives "
         "w_u = sqrt(2), Pu = sqrt(2)*pi, and the PID row Kp = 18/5, Ti = Pu/2, Td = Pu/8.",
         {"design", "zn", "K/(s*(s+1)*(s+2))", "--steps"}},
        {"A lead compensator by the angle deficiency",
         "Ogata's 4/(s(s+2)) for zeta = 1/2, wn = 4: a deficiency of 30 deg, the bisector's zero "
         "and pole, K = 3 + sqrt(3); s0 is a closed-loop pole exactly.",
         {"design", "lead", "4/(s*(s+2))", "--zeta", "1/2", "--wn", "4", "--steps"}},
        {"The PID gains that stabilise a plant",
         "1/((s+1)(s+2)(s+3)) with Kd = 1: 0 < Ki < (66 - Kp)(Kp + 6)/36, a bounded region.",
         {"design", "pid", "1/((s+1)*(s+2)*(s+3))", "--kd", "1"}},
        {"The Bode construction",
         "100(s+1)/(s(s^2+4s+100)): the Bode form, corners at 1 and 10 (zeta = 1/5), the slopes "
         "added segment by segment, the resonance peak.",
         {"bode", "100*(s+1)/(s*(s^2+4*s+100))", "--steps"}},
    };
    return s;
}

// --list: each stop's command line as a JSON array, one per line (for scripts and for the
// tests that typeset every tour example).
int list_tour(std::ostream& os) {
    for (const auto& st : stops()) os << nlohmann::json(st.argv).dump() << "\n";
    return 0;
}

int run_tour(invocation& inv) {
    std::ostream& os = *inv.os;
    if (inv.has("list")) return list_tour(os);
    os << "sdomain tour: exact s-domain analysis, one worked example at a time.\n";
    int k = 1;
    int failures = 0;
    for (const auto& st : stops()) {
        std::string cmdline = "sdomain";
        for (const auto& a : st.argv)
            cmdline += " " + (a.find_first_of(" *()^<>|;") != std::string::npos ? "\"" + a + "\"" : a);
        os << "\n" << k++ << ". " << st.title << "\n   " << st.why << "\n\n$ " << cmdline << "\n";
        std::ostringstream out, err;
        int status = run(st.argv, out, err);
        os << out.str();
        if (status != 0) {
            os << err.str();
            ++failures;
        }
    }
    os << "\nEvery command also takes --format json|latex|markdown and --steps (the derivation).\n"
       << "Pictures: sdomain plot step \"4/(s^2+2*s+4)\" -o step.svg (specs marked), plot locus,\n"
       << "plot pzmap, plot region \"s^4 + K2*s^3 + (2+K1)*s^2 + K2*s + K1\" --x K1 --y K2 -o region.png.\n"
          "See sdomain --help for all commands.\n";
    return failures == 0 ? 0 : 1;
}

const bool registered = register_command({
    "tour",
    "a guided run through worked examples of what sdomain does",
    "tour [--list]",
    "",
    {{"list", "", "print each example's command line as a JSON array, one per line"}},
    0,
    0,
    run_tour,
});

} // namespace
} // namespace sdomain::cli
