"""The package's base: the engine's errors as exceptions, `run` (a command in-process),
`Result` (a command's JSON fields as attributes), `Plot`, and one function per command.

Every command of the CLI is a function: positional arguments are the command's
arguments, keywords are its options (``assume=["K>0"]``, ``steps=True``, ``H="1/s"``,
``ic=["x(0)=1"]``). Results have the JSON fields as attributes, render themselves in
Jupyter (Markdown with math, SVG for plots), and convert to SymPy with ``.sympy()``.
Bad input raises ``ParseError`` (with ``.column``), unsupported input ``Unsupported``.
"""
import json as _json
import re as _re

from . import _sdomain

__all__ = ["Result", "Plot", "Error", "ParseError", "Unsupported", "InternalError", "run", "commands"]


class Error(Exception):
    """An error reported by the engine; ``column`` is where the input went wrong (or None)."""

    def __init__(self, message, column=None, status=None):
        super().__init__(message)
        self.message = message
        self.column = column
        self.status = status


class ParseError(Error):
    """Bad input (the CLI's exit status 2): ``message`` says what, ``column`` where (1-based).

        >>> try: sdomain.tf("(s+1))")
        ... except sdomain.ParseError as e: print(e.column)
        6
    """


class Unsupported(Error):
    """Valid input beyond what is supported, or over a limit (exit status 3)."""


class InternalError(Error):
    """A bug in the engine (the CLI's exit status 1): please report it with the input. The
    interpreter goes on; the engine is in a clean state for the next call."""


def _raise(status, err):
    line = err.strip().splitlines()[0] if err.strip() else "error: unknown failure"
    message = line[len("error: "):] if line.startswith("error: ") else line
    m = _re.search(r"\(column (\d+)\)\s*$", message)
    column = int(m.group(1)) if m else None
    cls = ParseError if status == 2 else Unsupported if status == 3 else InternalError
    raise cls(message, column, status)


def _argv(command, args, options):
    argv = [command] + [str(a) for a in args]
    for key, value in options.items():
        name = "--" + key.replace("_", "-")  # zeta_lines= is --zeta-lines
        if value is None or value is False:
            continue
        if value is True:
            argv.append(name)
        elif isinstance(value, (list, tuple)):
            for v in value:
                argv += [name, str(v)]
        else:
            argv += [name, str(value)]
    if "timeout" not in options:
        argv += ["--timeout", "0"]  # no limit unless asked; a deadline raises Unsupported
    return argv


def run(command, *args, format="json", **options):
    """Run a command and return its output text in `format` (raises on errors)."""
    argv = _argv(command, args, options) + ["--format", format]
    status, out, err = _sdomain.run(argv)
    if status != 0:
        _raise(status, err)
    return out


class Result:
    """A command's result: the JSON fields as attributes (``r.poles``, ``r.conditions``)."""

    def __init__(self, command, args, options, data):
        self._command, self._args, self._options = command, args, options
        self._data = data

    def __getattr__(self, name):
        data = self.__dict__.get("_data", {})
        if name in data:
            return data[name]
        command = self.__dict__.get("_command", "the")  # not self._command: no recursion when unpickling
        raise AttributeError(f"{command} result has no field {name!r}; fields: {', '.join(data)}")

    def __getitem__(self, key):
        return self._data[key]

    def __contains__(self, key):
        return key in self._data

    def __dir__(self):
        return list(super().__dir__()) + list(self._data)

    def keys(self):
        """The names of the fields (the JSON's keys): ``list(r.keys())``."""
        return self._data.keys()

    def json(self):
        """The result as a dict (the CLI's JSON)."""
        return self._data

    def text(self):
        """The command's text report (what the CLI prints), computed when asked."""
        return run(self._command, *self._args, format="text", **self._options)

    def markdown(self):
        """The derivation as Markdown with $...$ math (what Jupyter shows), computed when asked."""
        return run(self._command, *self._args, format="markdown", **self._options)

    def latex(self):
        """The derivation as LaTeX (align*, tables; a document with standalone=True)."""
        return run(self._command, *self._args, format="latex", **self._options)

    def _repr_markdown_(self):
        return self.markdown()

    def __repr__(self):
        return self.text()

    def sympy(self):
        """The result with every expression field converted to a SymPy object (needs SymPy)."""
        return _to_sympy(self._data)


def _to_sympy(value):
    from ._expr import Expr
    from ._expr import _convert as convert  # the one text -> SymPy reader

    def walk(v, key=""):
        if isinstance(v, Expr):
            v = v.text
        if isinstance(v, dict):
            return {k: walk(x, k) for k, x in v.items()}
        if isinstance(v, list):
            return [walk(x, key) for x in v]
        if isinstance(v, str) and not key.endswith("_latex") and key not in (
                "command", "kind", "class", "note", "text", "title", "condition_latex", "verify_method"):
            try:
                if _re.search(r"(<|>|==|!=)", v):
                    return _relation(v, convert)
                return convert(v)
            except Exception:  # noqa: BLE001 - not an expression: keep the text
                return v
        return v

    return walk(value)


def _relation(text, convert):
    import sympy
    parts = _re.split(r"(<=|>=|<|>|==|!=)", text)
    ops = {"<": sympy.Lt, ">": sympy.Gt, "<=": sympy.Le, ">=": sympy.Ge, "==": sympy.Eq, "!=": sympy.Ne}
    rels = [ops[parts[i]](convert(parts[i - 1]), convert(parts[i + 1])) for i in range(1, len(parts), 2)]
    return sympy.And(*rels)


class Plot:
    """A picture (SVG). Jupyter shows it through ``_repr_svg_``; ``_repr_html_`` (an ``<img>``
    with the SVG as a data URI) and ``_repr_png_`` (through rsvg-convert, when installed) keep
    it visible where SVG markup is stripped, as in nbconvert's HTML export. ``.svg`` is the
    text, ``.png()`` the PNG bytes, ``.save(path)`` writes .svg, .png or .pdf."""

    def __init__(self, svg, data=None):
        self.svg = svg
        self.data = data
        self._png = {}  # width -> PNG bytes: Jupyter asks for every form on each display

    def _repr_svg_(self):
        return self.svg

    def _repr_html_(self):
        import base64

        b64 = base64.b64encode(self.svg.encode("utf-8")).decode("ascii")
        title = ""
        if isinstance(self.data, dict) and self.data.get("title"):
            import html

            title = html.escape(self.data["title"], quote=True)
        return f'<img src="data:image/svg+xml;base64,{b64}" alt="{title}"/>'

    def _repr_png_(self):
        try:
            return self.png()
        except (OSError, RuntimeError):
            return None  # no rsvg-convert: the SVG and HTML forms remain

    def _convert(self, fmt, width=None):
        import subprocess

        argv = ["rsvg-convert", "-f", fmt]
        if fmt == "png":
            argv += ["-b", "white"] + (["-w", str(int(width))] if width else [])
        p = subprocess.run(argv, input=self.svg.encode("utf-8"), capture_output=True)
        if p.returncode != 0 or not p.stdout:
            raise RuntimeError(f"rsvg-convert could not convert the plot: {p.stderr.decode()[:200]}")
        return p.stdout

    def png(self, width=None):
        """The picture as PNG bytes (needs rsvg-convert, Debian package librsvg2-bin)."""
        if width is None and isinstance(self.data, dict):
            width = self.data.get("width")
        if width not in self._png:
            self._png[width] = self._convert("png", width)
        return self._png[width]

    def save(self, path):
        """Write the picture: ``path`` ending in .png or .pdf converts it (rsvg-convert)."""
        if path.endswith(".png") or path.endswith(".pdf"):
            data = self.png() if path.endswith(".png") else self._convert("pdf")
            with open(path, "wb") as f:
                f.write(data)
            return
        with open(path, "w") as f:
            f.write(self.svg)


def _with_assumptions(args, options):
    """A TransferFunction argument passes as its text (str) and brings its assumptions."""
    extra = [a for x in args for a in (getattr(x, "assume", None) or [])]
    if not extra:
        return options
    given = options.get("assume") or []
    given = [given] if isinstance(given, str) else list(given)
    return dict(options, assume=given + [a for a in extra if a not in given])


# Fields whose text is no expression although it has a LaTeX twin (relations, prose).
_NOT_EXPRESSIONS = ("condition", "conditions", "note", "notes", "text", "title", "label", "kind", "class")


def _expressions(value):
    """The JSON with every expression field (a string with a LaTeX twin, X beside X_latex, or
    a list of them) as an sdomain.Expr that keeps the twin: exact values, not text."""
    from ._expr import Expr

    def expr(text, latex):
        if not isinstance(text, str) or _re.search(r"[<>=!&|]", text):  # relations stay text
            return text
        return Expr._canonical(text, latex if isinstance(latex, str) else None)

    if isinstance(value, list):
        return [_expressions(v) for v in value]
    if not isinstance(value, dict):
        return value
    out = {}
    for key, v in value.items():
        twin = value.get(key + "_latex")
        if key.endswith("_latex") or key in _NOT_EXPRESSIONS or twin is None:
            out[key] = _expressions(v)
        elif isinstance(v, list) and isinstance(twin, list) and len(twin) == len(v):
            out[key] = [expr(x, y) for x, y in zip(v, twin)]
        else:
            out[key] = expr(v, twin)
    return out


def _command(name):
    def call(*args, **options):
        options = _with_assumptions(args, options)
        out = run(name, *args, format="json", **options)
        return Result(name, args, options, _expressions(_json.loads(out)))

    call.__name__ = name
    call.__doc__ = _command_doc(name)
    return call


def _python_example(line):
    """`sdomain routh "s^3 + K" --steps` as the Python call sdomain.routh("s^3 + K", steps=True)."""
    import shlex

    try:
        words = shlex.split(line)
    except ValueError:
        return None
    if len(words) < 2 or words[0] != "sdomain":
        return None
    command, rest = words[1], words[2:]
    args, keywords, k = [], {}, 0
    while k < len(rest):
        w = rest[k]
        if w.startswith("--") and len(w) > 2:
            key, _, value = w[2:].partition("=")
            key = key.replace("-", "_")
            if not value and k + 1 < len(rest) and not rest[k + 1].startswith("--"):
                value, k = rest[k + 1], k + 1
            keywords.setdefault(key, []).append(value if value else True)
        elif keywords:
            return None  # a positional after an option: not a call the converter reads
        else:
            args.append(repr(w))
        k += 1
    keys = [f"{key}={v[0]!r}" if len(v) == 1 else f"{key}={v!r}" for key, v in keywords.items()]
    return f"sdomain.{command}({', '.join(args + keys)})"


def _command_doc(name):
    """The function's docstring: the command's own help, its example as a Python call."""
    status, text, _ = _sdomain.run([name, "--help"])
    if status != 0 or not text.strip():
        return f"sdomain {name}: see `sdomain {name} --help` (keywords are its options)."
    lines = text.rstrip().splitlines()
    usage = lines[0].replace("usage: sdomain ", "")
    summary = next((l for l in lines[1:] if l.strip()), "")
    examples = [_python_example(l.split("example:", 1)[1].strip()) for l in lines if l.startswith("example:")]
    doc = [f"{name}({usage.split(' ', 1)[1] if ' ' in usage else ''}, **options) -> Result: {summary}", "",
           "Positional arguments are the command's arguments; keywords are its options (--shift SIGMA",
           "is shift=SIGMA, a flag is flag=True, a repeated option takes a list). Returns a Result:",
           "the command's JSON fields as attributes (expressions as sdomain.Expr), displayed in",
           "Jupyter as the derivation; .text(), .markdown(), .latex() give the other formats.",
           "Raises ParseError (with .column) for bad input, Unsupported beyond what is supported.", ""]
    doc += [f"    >>> {e}" for e in examples if e]
    doc += ["", "The command's help:", ""] + ["    " + l for l in lines]
    return "\n".join(doc)


def plot(kind, *args, **options):
    """plot(kind, G, ..., **options) -> Plot: a picture of the command ``sdomain plot KIND``.

    ``kind`` is step, impulse, ramp, pzmap, locus, bode, nyquist or region; the other
    positional arguments are the systems (strings or TransferFunctions), keywords the plot
    options (``zeta=0.5``, ``mp="10%"``, ``subs=["K=2"]``). The Plot shows itself in Jupyter
    (SVG, with PNG and an <img> for exported notebooks), ``.save("fig.png")`` writes it and
    ``.data`` holds the figure's curves and marks.

        >>> sdomain.plot("step", "4/(s^2+2*s+4)")
        >>> sdomain.plot("locus", "K/(s*(s+1)*(s+2))", zeta=0.5)
    """
    options = _with_assumptions(args, options)
    import os
    import tempfile

    fd, path = tempfile.mkstemp(suffix=".svg")
    os.close(fd)
    try:
        argv = _argv("plot", (kind,) + args, dict(options, o=path))
        status, out, err = _sdomain.run(argv + ["--format", "json"])
        if status != 0:
            _raise(status, err)
        with open(path) as f:
            svg = f.read()
        return Plot(svg, _json.loads(out) if out.strip().startswith("{") else None)
    finally:
        os.unlink(path)


for _name in _sdomain.commands():
    if _name in ("tour", "batch", "plot"):
        continue
    globals()[_name] = _command(_name)
    __all__.append(_name)
if "plot" in _sdomain.commands():
    __all__.append("plot")
else:
    del plot


def commands():
    """The commands this build of the engine has."""
    return [c for c in _sdomain.commands() if c not in ("tour", "batch")]
