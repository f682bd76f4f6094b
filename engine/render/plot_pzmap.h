// The pole-zero map: poles (x) and zeros (o) of one or more transfer functions in the
// s-plane, with lines of constant damping ratio zeta (rays at angle acos(zeta) from the
// negative real axis) and circles of constant natural frequency wn on request.
#pragma once

#include "core/transfer_function.h"
#include "render/plot_figure.h"

#include <string>
#include <vector>

namespace sdomain::render::plot {

struct pzmap_system {
    std::string label;         ///< legend entry ("" when only one system is drawn)
    const core::tf_result* tf; ///< analysed with numeric coefficients
};

struct pzmap_options {
    std::vector<double> zeta; ///< constant-damping lines, each 0 <= zeta <= 1
    std::vector<double> wn;   ///< constant-wn circles, each > 0
    bool grid = false;        ///< default zeta lines and wn circles
    std::string title;
};

/// Throws input_error when a pole or zero is not a number (a parameter without a value).
figure pzmap_figure(const std::vector<pzmap_system>& systems, const pzmap_options& opt);

} // namespace sdomain::render::plot
