"""The Python API behind ``glslx.parse`` and ``glslx.check``."""

from __future__ import annotations

from .diagnostics import Diagnostic, relocate
from .frontend import FrontEnd
from .program import read_shader, read_shader_bytes


def parse(text: str, path: str = "<string>", stage: str | None = None, options=None) -> FrontEnd:
    """Preprocess and parse ``text``.

    >>> result = parse("void main() { gl_FragColor = vec4(1.0); }", stage="fragment")
    >>> result.has_errors
    False
    >>> type(result.unit).__name__
    'TranslationUnit'

    ``options`` is a :class:`glslx.source_options.SourceOptions` (dialect,
    macros, include directories, preludes).
    """
    return read_shader(text, stage, path=path, options=options)


def check_bytes(path: str, data: bytes, stage: str | None, options=None) -> list[Diagnostic]:
    """Every diagnostic glslx reports for one shader file (spans inside
    included files and preludes named after those files)."""
    return [relocate(d) for d in read_shader_bytes(path, data, stage, options).diagnostics]


def check(sources, path: str | None = None, stage: str | None = None, options=None, *, select=None, extend_select=None,
          ignore=None, link: bool = True, program: bool = False, config: str | None = None,
          isolated: bool = False, default_version: str | None = None, defines=(), undefines=(),
          include_dirs=(), preludes=(), variants=(), all_configurations: bool = False) -> list[Diagnostic]:
    """Every diagnostic ``glslx check`` reports for the same inputs, in the
    same order: front end, lint rules and, unless ``link=False``, the link
    checks over the programs the files form (the grouping rule of
    :mod:`glslx.link.grouping`, partners on disk included).

    ``sources`` is the text of one shader (named ``path``, stage ``stage``
    or from the name), a dict name -> text, or a list of ``(name, text[,
    stage])`` or a :class:`glslx.program.Program` (its sources), as
    :func:`glslx.translate` takes.  ``select``/``extend_select``/
    ``ignore`` take codes as ``--select`` does (the opt-in W007 is reported
    only where one of them selects it); ``program``, ``config`` and
    ``isolated`` are ``--program``, ``--config`` and ``--isolated``;
    ``default_version``, ``defines`` (``"NAME"`` or ``"NAME=VALUE"``),
    ``undefines``, ``include_dirs``, ``preludes``, ``variants``
    (``"NAME=MACRO,..."``) and ``all_configurations`` are
    ``--default-version``, ``-D``, ``-U``, ``-I``, ``--prelude``,
    ``--variant`` and ``--all-configurations``; ``options`` (a
    :class:`glslx.source_options.SourceOptions`) replaces all of those at
    once.  A problem the command line would call a usage error raises
    ``ValueError``.

    >>> [d.code for d in check("void main() { gl_FragColor = vec4(1.0) }", stage="fragment")]
    ['S001']
    >>> program = {"a.vert": "varying vec2 uv;\\nvoid main() { uv = vec2(0.0); gl_Position = ftransform(); }",
    ...            "a.frag": "varying vec3 uv;\\nvoid main() { gl_FragColor = vec4(uv, 1.0); }"}
    >>> [d.code for d in check(program)]
    ['L002']
    >>> [d.code for d in check("precision mediump float; void main() { gl_FragColor = vec4(1.0); }", stage="fragment")]
    ['P080']
    """
    from .cli import CheckSettings, UsageError, check_arguments, check_inputs
    from .stages import ALIASES, stage_from_filename

    if isinstance(sources, str):
        items = [(path or "<string>", sources, stage)]
    elif hasattr(sources, "shaders"):  # a glslx.program.Program
        items = [(s.source.path, s.source.text, s.stage) for s in sources.shaders]
    else:
        items = [(item[0], item[1], item[2] if len(item) > 2 else None)
                 for item in (sources.items() if hasattr(sources, "items") else sources)]
    inputs = []
    for name, text, given in items:
        found = ALIASES.get(given.lower(), given) if given else stage_from_filename(name)
        if found is None:
            raise ValueError(f"cannot tell the stage of {name}; name it *.vert/*.frag/... or pass stage=")
        data = text if isinstance(text, bytes) else text.encode("utf-8", errors="surrogateescape")
        inputs.append((name, data, found))
    argv = ["--isolated"] if isolated else []
    argv += ["--config", config] if config else []
    argv += ["--select", ",".join(select)] if select is not None else []
    argv += ["--extend-select", ",".join(extend_select)] if extend_select else []
    argv += ["--ignore", ",".join(ignore)] if ignore else []
    argv += ["--no-link"] if not link else []
    argv += ["--program"] if program else []
    argv += ["--default-version", str(default_version)] if default_version else []
    for flag, values in (("-D", defines), ("-U", undefines), ("-I", include_dirs), ("--prelude", preludes),
                         ("--variant", variants)):
        for value in values:
            argv += [flag, str(value)]
    argv += ["--all-configurations"] if all_configurations else []
    try:
        args = check_arguments(argv)
        return check_inputs(inputs, args, CheckSettings(args),
                            options_for=(lambda _path: options) if options is not None else None)
    except UsageError as error:
        raise ValueError(str(error)) from None
