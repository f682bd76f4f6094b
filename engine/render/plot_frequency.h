// Frequency-response pictures of open loops L(s) = G(s)H(s), laid out from the engine's
// results (frequency/*.h): the magnitude |L(jω)| sampled by the loop's evaluator, the phase
// from the exact continuous phase (never unwrapped samples), the margins and crossovers from
// analyze_margins, the real-axis crossings, indentations and N, P, Z from analyze_nyquist.
//   bode:    |L| in dB over ∠L in degrees, two panels sharing a logarithmic ω axis, the
//            0 dB and −180° guides, GM at each phase crossover, PM at each gain crossover;
//   nyquist: L(jω) for ω > 0 (arrows for increasing ω) and its mirror image for ω < 0
//            (dashed), the −1 point, the unit circle, the crossings of the real axis with
//            their values, the arcs at infinity of the indentations around jω-axis poles
//            (drawn at the figure's radius, turning clockwise by 180°·multiplicity);
//   nichols: dB against the phase in degrees, with the critical point (−180°, 0 dB).
#pragma once

#include "frequency/margins.h"
#include "frequency/nyquist.h"
#include "frequency/open_loop.h"
#include "frequency/phase.h"
#include "render/plot_figure.h"

#include <cmath>
#include <string>
#include <vector>

namespace sdomain::render::plot {

/// A straight-line piece of a Bode asymptote on [omega0, omega1] (0 and infinity allowed):
/// value(ω) = value_ref + slope·log10(ω/omega_ref), slope per decade (dB or degrees).
/// Consecutive pieces are drawn as one line (a jump: a vertical step).
struct asymptote_piece {
    double omega0 = 0, omega1 = 0;
    double omega_ref = 1, value_ref = 0, slope = 0;
    double at(double omega) const { return value_ref + slope * std::log10(omega / omega_ref); }
};

/// One open loop of the picture.
struct frequency_system {
    std::string label;      ///< legend entry
    std::string expression; ///< L in canonical text
    const frequency::open_loop* loop = nullptr;
    const frequency::phase_function* phase = nullptr;
    const frequency::margins_result* margins = nullptr; ///< null: no margins marked
    const frequency::nyquist_result* nyquist = nullptr; ///< null: no count
    /// The straight-line asymptotes (magnitude in dB, phase in degrees) when known.
    std::vector<asymptote_piece> magnitude_asymptotes, phase_asymptotes;
    std::vector<std::string> notes; ///< why something is not marked
};

struct frequency_plot_options {
    std::string title;
    double omega_min = 0, omega_max = 0; ///< 0: chosen from the corners and crossovers
    /// Nyquist: the radius of the disc the curve is drawn in, the arcs at infinity on its
    /// edge (0: 2.5 times the largest crossing, or the whole curve when it stays finite).
    double radius = 0;
    bool asymptotes = true;
    bool margins = true;
};

/// A sample of L(jω) (a NaN omega: a break, at a pole on the axis).
struct frequency_sample {
    double omega = 0;
    std::complex<double> value;
    double db = 0, phase_deg = 0;
};

/// L(jω) on [lo, hi], refined where the curve bends (in dB, phase and the complex plane),
/// with breaks at the poles on the axis.
std::vector<frequency_sample> sample_loop(const frequency_system& s, double lo, double hi);

/// The ω range drawn: about two decades either side of the corners and crossovers of all
/// the systems, at whole decades.
void frequency_range(const std::vector<frequency_system>& systems,
                     const frequency_plot_options& opt, double& lo, double& hi);

figure bode_figure(const std::vector<frequency_system>& systems, const frequency_plot_options& opt);
figure nyquist_figure(const std::vector<frequency_system>& systems,
                      const frequency_plot_options& opt);
figure nichols_figure(const std::vector<frequency_system>& systems,
                      const frequency_plot_options& opt);

} // namespace sdomain::render::plot
