"""Sampled data as numpy arrays: time responses, root-locus branches, frequency responses.

    >>> import numpy as np, sdomain
    >>> c, e = sdomain.response("1/(s^2+s+1)").samples(np.array([0.0, 1.0]))
    >>> np.round(c, 6)
    array([0.    , 0.3403])
    >>> L = sdomain.locus("K/(s*(s+1)*(s+2))")
    >>> L.points.shape, L.gains[0], L.branches[0][0]
    ((3, 401), 0.0, 0j)
    >>> sdomain.freq("1/(s+1)").evaluate(np.array([0.0, 1.0]))
    array([1. +0.j , 0.5-0.5j])

Each function keeps everything the command's generic result gives (the JSON fields as
attributes, ``.text()``, ``_repr_markdown_``, ...; the report is computed by the CLI
in-process the first time a field is asked for) and adds the numeric data, computed by
the engine once per object: the compiled modes of c(t) and e(t), the traced branches,
the coefficients and phase terms of G(jw). Sampling those does no symbolic work.
"""
import json as _json

import numpy as _np

from . import _sdomain
from ._core import Result, _expressions, _raise, run

__all__ = ["response", "locus", "freq", "Response", "Locus", "FrequencyResponse"]


def _check(d):
    """The dict of a _sdomain compile/trace call, or the package's error raised from it."""
    if "error_status" in d:
        _raise(d["error_status"], "error: " + d["error"])
    return d


def _system(G, assume):
    """(text of G, assumptions): G is a string or anything whose str() is a transfer
    function (a TransferFunction; its ``.assume`` list is added to ``assume``)."""
    text = G if isinstance(G, str) else str(G)
    extra = list(getattr(G, "assume", None) or [])
    if isinstance(assume, str):
        assume = [assume]
    return text, extra + list(assume or [])


def _listify(v):
    if v is None:
        return []
    return [v] if isinstance(v, str) else [str(x) for x in v]


def _subs_list(subs):
    """subs= as the CLI's --subs: "K=2", ["K=2", "T=1/2"] or {"K": 2}."""
    if isinstance(subs, dict):
        return [f"{k}={v}" for k, v in subs.items()]
    return _listify(subs)


class _LazyResult(Result):
    """A Result whose JSON is computed (by the CLI in-process) the first time it is needed."""

    def __init__(self, command, args, options):
        Result.__init__(self, command, args, options, None)
        del self.__dict__["_data"]

    def __getattr__(self, name):
        if name == "_data":
            data = _expressions(_json.loads(run(self._command, *self._args, format="json", **self._options)))
            self.__dict__["_data"] = data
            return data
        if name.startswith("__") or name in ("_command", "_args", "_options"):
            raise AttributeError(name)
        self._data  # noqa: B018 - loads the fields
        return Result.__getattr__(self, name)


# ---- time responses ------------------------------------------------------------------------


class Response(_LazyResult):
    """``sdomain.response(G, input="step", ...)``: the closed-form c(t) and e(t) (the report's
    fields as attributes, as the generic result) plus numpy sampling.

        >>> r = sdomain.response("1/((s+1)*(s^2+s+1))", input="ramp")
        >>> c, e = r.samples(np.linspace(0, 20, 10**6))   # float64 arrays, e = r - c

    ``.samples(t, **values)`` -> (c, e); ``.grid(n, tmax=None)`` a uniform time grid (the CLI's
    default span); ``.c_text`` / ``.e_text`` the closed forms compiled; ``.parameters`` the
    names the response depends on (give them to ``.samples`` as keywords).
    """

    def __init__(self, G, input, subs, assume, options):
        text, assume = _system(G, assume)
        self._input, self._subs, self._assume = str(input), _subs_list(subs), assume
        compiled = _check(_sdomain.compile_response(text, self._input, self._subs, assume))
        cli_options = dict(options, input=self._input)
        if assume:
            cli_options["assume"] = assume
        # the report of the substituted G (the CLI's response has no --subs)
        _LazyResult.__init__(self, "response", (compiled["G"],), cli_options)
        self._compiled = {(): compiled}
        self._modes = {}

    @property
    def parameters(self):
        """The names of the parameters c(t) depends on (values go to ``.samples``)."""
        return list(self._compiled[()]["parameters"])

    @property
    def c_text(self):
        """c(t) as text (the canonical form), when it has no parameters."""
        return self._compiled[()].get("c_text")

    @property
    def e_text(self):
        """e(t) = r(t) - c(t) as text, when it has no parameters."""
        return self._compiled[()].get("e_text")

    def grid(self, n=1000, tmax=None):
        """``r.grid(n=1000, tmax=None)`` -> np.linspace(0, tmax, n); tmax defaults to the CLI's
        span (8 time constants of the slowest pole)."""
        return _np.linspace(0.0, float(self._compiled[()]["tmax"]) if tmax is None else float(tmax), n)

    def _compiled_for(self, values):
        key = tuple(sorted((k, str(v)) for k, v in values.items()))
        if key not in self._compiled:
            subs = self._subs + [f"{k}={v}" for k, v in key]
            text = self._compiled[()]["G"]
            self._compiled[key] = _check(_sdomain.compile_response(text, self._input, subs, self._assume))
        return key, self._compiled[key]

    def _mode_pair(self, values, impulses):
        key, d = self._compiled_for(values)
        if d["parameters"]:
            names = ", ".join(d["parameters"])
            raise TypeError(f"the response depends on {names}: give values, e.g. "
                            f".samples(t, {', '.join(p + '=1' for p in d['parameters'])})")
        if d["cases"]:
            _raise(3, "error: the response is split into parameter cases; add assumptions "
                      "(assume=[...]) that select one before sampling")
        if "compile_error" in d:
            _raise(3, "error: " + d["compile_error"])
        if d["c_impulses"] and impulses != "omit":
            raise _unsupported("c(t) has impulses (DiracDelta terms: G is improper for this "
                               "input) that no sample can hold; .samples(t, impulses=\"omit\") "
                               "gives the smooth part")
        if key not in self._modes:
            self._modes[key] = _sdomain.ModePair(d["c"], d["e"])
        return self._modes[key]

    @property
    def samples(self):
        """``r.samples(t, impulses="raise", **values)`` -> (c, e): c(t) and e(t) = r(t) - c(t)
        at the times t (numpy array of any shape, list or scalar) as float64 arrays of t's
        shape (floats for a scalar t).

            >>> c, e = sdomain.response("K/(s+1)").samples(np.arange(0, 5, 0.01), K=2)

        A uniform t (np.linspace, np.arange: every t[i] equal to t[0] + i*dt within a few ulps,
        checked point by point) is sampled by the engine's mode recurrence straight into the
        arrays, with the GIL released; any other t evaluates the closed form per point. Both
        equal the closed form to ~1e-15 of the response's size. Parameters left in G take
        their values from the keywords (compiled once per set of values); without them a
        TypeError names them. Impulses of c(t) (an improper G(s)R(s)) raise Unsupported;
        ``impulses="omit"`` samples the smooth part.

        Indexed, ``r.samples["t"]`` / ``["c"]`` / ``["e"]`` are the report's own samples (the
        JSON field ``samples`` of the CLI's ``samples=N`` option), as before.
        """
        return _Samples(self)

    def _sample(self, t, impulses="raise", **values):
        """The samples (c, e) at t: r.samples(t, ...) calls this."""
        pair = self._mode_pair(values, impulses)
        ta = _np.asarray(t, dtype=_np.float64)
        c, e, _ = pair.samples(ta)
        if ta.ndim == 0:
            return float(c), float(e)
        return c, e


class _Samples:
    """``r.samples``: called with times, the numpy samples ``(c, e)``; indexed with "t", "c" or
    "e", the samples of the report (the JSON field ``samples`` of the CLI's ``samples=N``)."""

    def __init__(self, response):
        self._response = response
        self.__doc__ = Response.samples.__doc__

    def __call__(self, t, impulses="raise", **values):
        return self._response._sample(t, impulses, **values)

    def _field(self):
        data = self._response._data.get("samples")
        if data is None:
            raise KeyError("the report has no samples: give samples=N to sdomain.response, or call "
                           "r.samples(t) with the times")
        return data

    def __getitem__(self, key):
        return self._field()[key]

    def __contains__(self, key):
        return "samples" in self._response._data and key in self._field()

    def keys(self):
        return self._field().keys()

    def __repr__(self):
        return "<samples of the response: call with times t -> (c, e)>"


def _unsupported(message):
    from ._core import Unsupported

    return Unsupported(message, None, 3)


def response(G, input="step", subs=None, assume=None, **options):
    """``sdomain.response(G, input="step", subs=None, assume=None, **options)`` -> Response.

    G is a string or a TransferFunction (``str(G)``; its ``.assume`` is passed on). The
    keywords are the CLI's options (``samples=``, ``tmax=``, ``steps=True``, ...) plus
    ``subs="K=2"`` (or a list / dict) substituted into G first.

        >>> r = sdomain.response("6000/((s^2+12*s+100)*(s+0.6))")
        >>> r.final_value                           # the report's field, as the CLI's JSON
        Expr('100')
        >>> c, e = r.samples(np.linspace(0, 30, 10**6))
        >>> round(float(c[-1]), 3), c.dtype
        (100.0, dtype('float64'))
    """
    return Response(G, input, subs, assume, options)


# ---- root locus ----------------------------------------------------------------------------


class Locus(_LazyResult):
    """``sdomain.locus(G, ...)``: the root-locus report (the JSON fields as attributes) plus the
    engine's traced branches as numpy arrays.

    ``.gains``: float64 array of the gains K of the trace (signed: K <= 0 for negative=True),
    |K| increasing from 0. ``.points``: complex128 array (n_branches, n_gains), the closed-loop
    poles at each gain, branch by branch (never swapped). ``.branches``: the rows of
    ``.points`` as a list of complex128 arrays (each also indexable by the report's branch
    fields, ``br["points"]``; the JSON branches are ``L["branches"]``). ``.from_pole`` /
    ``.to_zero`` (index or -1) / ``.to_infinity`` per branch; ``.open_loop_poles``, ``.open_loop_zeros``; ``.A``, ``.B``
    the coefficients of A(s) + K B(s) (highest power first, A monic).

        >>> L = sdomain.locus("K/(s*(s+1)*(s+2))")
        >>> L.points.shape, L.open_loop_poles
        ((3, 401), array([ 0.+0.j, -1.+0.j, -2.+0.j]))
    """

    def __init__(self, G, gain, negative, samples, kmax, assume, options):
        text, assume = _system(G, assume)
        steps = 400 if samples is None else int(samples)
        d = _check(_sdomain.trace_locus(text, gain, bool(negative), steps,
                                        "" if kmax is None else str(kmax), assume))
        cli_options = dict(options, gain=gain if gain != "K" else None, negative=bool(negative),
                           samples=samples, kmax=kmax)
        cli_options = {k: v for k, v in cli_options.items() if v is not None}
        if assume:
            cli_options["assume"] = assume
        _LazyResult.__init__(self, "locus", (text,), cli_options)
        self.gains = d["gains"]
        self.points = d["points"]
        self.branches = [_Branch.of(row, self, i) for i, row in enumerate(self.points)]
        self.from_pole, self.to_zero, self.to_infinity = d["from_pole"], d["to_zero"], d["to_infinity"]
        self.open_loop_poles, self.open_loop_zeros = d["poles"], d["zeros"]
        self.A, self.B = d["A"][::-1].copy(), d["B"][::-1].copy()
        self.traced, self.complete, self.max_residual = d["traced"], d["complete"], d["max_residual"]


class _Branch(_np.ndarray):
    """One traced branch: a complex128 array (the closed-loop pole at each of ``Locus.gains``).
    Indexed with a string it is the report's branch (the JSON field ``branches[i]``:
    ``br["points"]`` as [re, im] pairs, ``br["from"]``, ...), as the notebooks read it."""

    @classmethod
    def of(cls, row, owner, index):
        b = _np.asarray(row).view(cls)
        b._owner, b._index = owner, index
        return b

    def __array_finalize__(self, obj):
        self._owner = getattr(obj, "_owner", None)
        self._index = getattr(obj, "_index", None)

    def __getitem__(self, key):
        if isinstance(key, str):
            if self._owner is None:
                raise KeyError(key)
            return self._owner._data["branches"][self._index][key]
        return _np.ndarray.__getitem__(self, key)


def locus(G, gain="K", negative=False, samples=None, kmax=None, assume=None, **options):
    """``sdomain.locus(G, gain="K", negative=False, samples=None, kmax=None, assume=None,
    **options)`` -> Locus: the CLI's ``locus`` (same options: ``samples`` gain steps,
    ``kmax`` the end of the range, ``at=``, ``steps=True``) with ``.gains``, ``.points`` and
    ``.branches`` as numpy arrays (see Locus).

        >>> L = sdomain.locus("K*(s+2)/(s^2+2*s+3)")
        >>> L.to_zero, L.to_infinity  # branch 1 ends at the zero -2, branch 0 leaves to -oo
        ([-1, 0], [True, False])
        >>> round(L.branches[1][-1].real, 1)
        -2.0
    """
    return Locus(G, gain, negative, samples, kmax, assume, options)


# ---- frequency response --------------------------------------------------------------------

_PHASE_GAIN, _PHASE_ORIGIN, _PHASE_REAL, _PHASE_PAIR, _PHASE_AXIS, _PHASE_DELAY = range(6)


class FrequencyResponse(_LazyResult):
    """``sdomain.freq(G, ...)``: the report of the CLI's ``freq`` (JSON fields as attributes)
    plus numpy evaluation of G(jw) = k N(jw)/D(jw) e^(-jwT).

        >>> F = sdomain.freq("10/(s*(s+1))")
        >>> w = np.array([1.0])
        >>> F.evaluate(w)                             # complex128
        array([-5.-5.j])
        >>> F.magnitude_db(w).round(4), F.phase_deg(w)  # float64 (phase continuous, as Bode)
        (array([16.9897]), array([-135.]))

    ``.num``, ``.den``: the coefficients of N and D (highest power first, float64);
    ``.delay``: T; ``.gain``: the name of a symbolic gain K (then give ``K=`` to the methods)
    or None.
    """

    def __init__(self, G, subs, assume, options):
        text, assume = _system(G, assume)
        subs = _subs_list(subs)
        d = _check(_sdomain.compile_freq(text, subs, assume))
        cli_options = dict(options)
        if subs:
            cli_options["subs"] = subs
        if assume:
            cli_options["assume"] = assume
        _LazyResult.__init__(self, "freq", (text,), cli_options)
        self._num_low, self._den_low = d["num"], d["den"]
        self.num = _np.array(d["num"][::-1], dtype=_np.float64)
        self.den = _np.array(d["den"][::-1], dtype=_np.float64)
        self.delay = float(d["delay"])
        self.gain = d["gain"]
        self._phase_terms = d["phase_terms"]
        self._phase_known = d["phase_known"]
        self._phase_note = d["phase_note"]

    def _k(self, values):
        if self.gain is None:
            if values:
                raise TypeError(f"G has no parameter {', '.join(values)}")
            return 1.0
        if set(values) != {self.gain}:
            raise TypeError(f"G(jw) depends on {self.gain}: give its value, e.g. "
                            f".evaluate(omega, {self.gain}=1)")
        return float(values[self.gain])

    def evaluate(self, omega, **values):
        """``F.evaluate(omega, **values)`` -> complex128 array G(j*omega) (omega a numpy array,
        list or scalar in rad/s; a complex for a scalar), by Horner's rule in the engine
        (GIL released). A symbolic gain takes its value from the keyword (``K=2``). At a
        pole on the axis the value is inf or nan."""
        k = self._k(values)
        w = _np.asarray(omega, dtype=_np.float64)
        g = _sdomain.freq_values(self._num_low, self._den_low, self.delay, k, w)
        return complex(g) if w.ndim == 0 else g

    def magnitude_db(self, omega, **values):
        """``F.magnitude_db(omega, **values)`` -> 20 log10 |G(j omega)| (float64 array)."""
        with _np.errstate(divide="ignore"):
            return 20 * _np.log10(_np.abs(self.evaluate(omega, **values)))

    def phase_deg(self, omega, **values):
        """``F.phase_deg(omega, **values)`` -> the phase of G(j omega) in degrees, continuous
        in omega as the Bode plot draws it (the exact sum of each factor's angle, never
        unwrapped from samples: -90 per pole at the origin, -atan(w/a) per real pole, the
        right branch for right-half-plane roots, -wT for a delay; a symbolic gain taken
        positive). Raises Unsupported when the phase needs signs not assumed."""
        if not self._phase_known:
            raise _unsupported("the phase is not known: " + (self._phase_note or "signs not assumed"))
        k = self._k(values)
        w = _np.asarray(omega, dtype=_np.float64)
        ph = _np.zeros_like(w)
        for kind, m, root, constant in self._phase_terms:
            if kind == _PHASE_GAIN:
                ph = ph + constant
            elif kind == _PHASE_ORIGIN:
                ph = ph + m * _np.pi / 2
            elif kind == _PHASE_DELAY:
                ph = ph - w * root.real
            elif kind == _PHASE_REAL:
                r = root.real
                ph = ph + m * (_np.arctan(w / -r) if r < 0 else _np.pi - _np.arctan(w / r))
            elif kind == _PHASE_PAIR:
                a, b = abs(2 * root.real), abs(root) ** 2
                turn = _np.arctan2(a * w, b - w * w)
                ph = ph + m * (turn if root.real < 0 else -turn)
            elif kind == _PHASE_AXIS:
                w0 = abs(root.imag)
                ph = ph + m * _np.where(w > w0, _np.pi, _np.where(w == w0, _np.pi / 2, 0.0))
        if k < 0:
            ph = ph - _np.pi  # a negative value of the gain: -180 more
        deg = _np.degrees(ph)
        return float(deg) if w.ndim == 0 else deg


def freq(G, subs=None, assume=None, **options):
    """``sdomain.freq(G, subs=None, assume=None, **options)`` -> FrequencyResponse: the CLI's
    ``freq`` (options ``omega=[...]``, ``steps=True``) with ``.evaluate(omega)``,
    ``.magnitude_db(omega)`` and ``.phase_deg(omega)`` on numpy arrays.

        >>> F = sdomain.freq("1/(s+1)")
        >>> F.evaluate([0.0, 1.0])
        array([1. +0.j , 0.5-0.5j])
    """
    return FrequencyResponse(G, subs, assume, options)
