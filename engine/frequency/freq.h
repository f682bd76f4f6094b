// G(jω) exactly (DESIGN.md §3 freq): the real and imaginary parts as rational functions of
// ω, |G(jω)|², the continuous phase (phase.h), and values at given frequencies, exact where
// the value is (|G| = √2/2 and −45° for 1/(s+1) at ω = 1).
#pragma once

#include "core/derivation.h"
#include "core/verification.h"
#include "frequency/open_loop.h"
#include "frequency/phase.h"

#include <string>
#include <vector>

namespace sdomain::frequency {

struct freq_point {
    GiNaC::ex omega; ///< as given (exact)
    double omega_value = 0;
    GiNaC::ex value;     ///< G(jω), exact where possible
    GiNaC::ex magnitude; ///< |G(jω)|
    GiNaC::ex phase;     ///< radians (exact where the atan terms are)
    GiNaC::ex phase_deg; ///< degrees (exact where the phase is a rational multiple of π)
    std::complex<double> value_approx;
    double magnitude_value = 0, magnitude_db = 0, phase_deg_value = 0;
    bool exact = true;    ///< value, magnitude and phase all exact
    bool at_pole = false; ///< ω is a pole on the axis: |G| infinite
};

struct freq_result {
    open_loop loop;
    GiNaC::ex omega;              ///< the symbol
    GiNaC::ex G_jw;               ///< G(jω) by substitution (GiNaC may hold −N/−D)
    GiNaC::ex G_jw_num, G_jw_den; ///< its numerator and denominator as written: N(jω), D(jω)
    GiNaC::ex real, imag;         ///< Re and Im as rational functions of ω
    GiNaC::ex magnitude_squared;
    phase_function phase;
    bool phase_known = true; ///< false: a factor's angle needs signs not assumed
    std::string phase_note;  ///< why not (prose)
    bool symbolic = false;   ///< parameters other than one gain (no numeric values)
    std::vector<freq_point> at;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< filled by --verify
};

/// G_jw_num and G_jw_den of r from r.loop.L: N(jω) and D(jω) expanded, the delay on the
/// numerator (a fixed form to print: the quotient GiNaC holds may carry either sign).
void substituted_parts(freq_result& r, const core::context& ctx);

/// `omegas`: the frequencies asked for (non-negative numbers, checked by the caller).
freq_result analyze_freq(const GiNaC::ex& G, const std::vector<GiNaC::ex>& omegas,
                         core::context& ctx, bool steps);

} // namespace sdomain::frequency
