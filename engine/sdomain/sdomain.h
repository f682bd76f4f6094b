// sdomain: the umbrella header of the C++ API. Include this, link sdomain::engine.
//
//   #include <sdomain/sdomain.h>
//   sdomain::core::context ctx;
//   auto g = sdomain::core::parse("(s+3)/((s+1)*(s+2))", ctx).value;
//   auto tf = sdomain::core::analyze_tf(g, ctx);   // poles, zeros, DC gain, type
//   auto st = sdomain::stability::analyze_stability(...);  // see stability/routh.h
//
// Every area is a namespace with free functions returning plain result structs; the
// writers in sdomain::render turn results into text, Markdown, LaTeX or JSON.
#pragma once

#include "core/assumptions.h"
#include "core/context.h"
#include "core/delta.h"
#include "core/derivation.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/poly.h"
#include "core/print.h"
#include "core/qpoly.h"
#include "core/roots.h"
#include "core/sign.h"
#include "core/transfer_function.h"
#include "core/verify.h"
#include "blocks/blocks.h"
#include "laplace/forward.h"
#include "laplace/inverse.h"
#include "laplace/modes.h"
#include "laplace/ode.h"
#include "locus/locus.h"
#include "stability/fast_count.h"
#include "stability/root_count.h"
#include "stability/routh.h"
#include "render/blocks_render.h"
#include "render/hurwitz_render.h"
#include "render/laplace_render.h"
#include "render/locus_render.h"
#include "render/options.h"
#include "render/report.h"
#include "render/stability_render.h"
#include "render/svg_plot.h"
#include "render/tf_render.h"
