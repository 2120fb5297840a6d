"""The ``glslx`` command line.

``glslx check FILE... [-]`` reports preprocessor, syntax, semantic, lint and
link diagnostics (files with one stem form a program, see
:mod:`glslx.link.grouping`; ``--program`` makes all files one program,
``--no-link`` checks each file alone); ``glslx rule CODE|NAME`` (or ``--all``) prints rule pages.
Exit status: 0 clean, 1 findings at or above ``--fail-on``, 2 usage,
configuration or I/O error.

Settings come from the command line, then from the nearest ``glslx.toml`` or
``pyproject.toml`` ``[tool.glslx]`` (see :mod:`glslx.config`): per file for
the selection, from the current directory for ``output-format`` and
``fail-on``.  A ``--select`` on the command line replaces the
configuration's ``select``, ``extend-select`` and ``ignore`` (as in ruff);
``--extend-select``, ``--ignore`` and ``--per-file-ignores`` add to them.
"""

from __future__ import annotations

import argparse
import gc
import os
import sys
from collections.abc import Sequence

from .about import __version__
from .config import OUTPUT_FORMATS
from .stages import ALIASES, stage_from_filename
from .usage import EXIT_CLEAN, EXIT_FINDINGS, EXIT_USAGE, UsageError  # noqa: F401 - re-exported


def _stage_arg(value: str) -> str:
    stage = ALIASES.get(value.lower())
    if stage is None:
        raise argparse.ArgumentTypeError(f"unknown stage {value!r}; use one of vert, frag, geom, tesc, tese, comp")
    return stage


def _stages_arg(value: str) -> list[str]:
    """``vert`` (every file) or ``vert,frag`` (one stage per file, in order)."""
    return [_stage_arg(item.strip()) for item in value.split(",") if item.strip()] or [_stage_arg(value)]


def _selectors(value: str) -> list[str]:
    return [item.strip() for item in value.split(",") if item.strip()]


def _add_check_parser(commands) -> None:
    check = commands.add_parser("check", help="report problems in shaders")
    check.add_argument("files", nargs="*", metavar="FILE", help="shader files; '-' reads standard input")
    check.add_argument("--stage", type=_stages_arg,
                       help="stage of every file, or a comma-separated stage per file (default: from the extension)")
    check.add_argument("--program", action="store_true",
                       help="link all the files given as one program (default: files with the same stem)")
    check.add_argument("--no-link", action="store_true", help="check each file alone, without linking")
    check.add_argument("--stdin-filename", help="file name to report for standard input (also sets the stage)")
    check.add_argument("--output-format", choices=OUTPUT_FORMATS, help="report format (default: full)")
    check.add_argument(
        "--fail-on", choices=("error", "warning", "note"),
        help="lowest severity that makes the exit status 1 (default: warning)",
    )
    check.add_argument("--select", type=_selectors, action="append", metavar="CODES",
                       help="report only these codes, prefixes or rule names (comma-separated; ALL for all)")
    check.add_argument("--extend-select", type=_selectors, action="append", default=[], metavar="CODES",
                       help="report these as well (opt-in rules, such as W007, need a selector)")
    check.add_argument("--ignore", type=_selectors, action="append", default=[], metavar="CODES",
                       help="do not report these (errors too)")
    check.add_argument("--per-file-ignores", action="append", default=[], metavar="GLOB:CODES",
                       help="do not report CODES in files matching GLOB (repeatable)")
    check.add_argument("--color", choices=("auto", "always", "never"), default="auto",
                       help="colour severities and codes (auto honours NO_COLOR and FORCE_COLOR)")
    check.add_argument("--statistics", action="store_true", help="print how often each code was reported instead")
    check.add_argument("--fix", action="store_true", help="apply the safe fixes and report what remains")
    check.add_argument("--unsafe-fixes", action="store_true", help="with --fix, --fix-only or --diff: apply the unsafe fixes too")
    check.add_argument("--fix-only", action="store_true", help="apply the fixes and report only how many were applied")
    check.add_argument("--watch", action="store_true", help="check again whenever a file of the programs changes")
    check.add_argument("--diff", action="store_true",
                       help="print the fixes as a unified diff instead of writing them (implies --fix-only)")
    check.add_argument("-o", "--output-file", metavar="FILE", help="write the report to FILE")
    check.add_argument("--config", metavar="FILE", help="use this glslx.toml or pyproject.toml for every file")
    check.add_argument("--isolated", action="store_true", help="ignore configuration files")
    check.add_argument("--no-summary", action="store_true", help="do not print the summary line")
    check.add_argument("--exclude", type=_selectors, action="append", metavar="GLOBS",
                       help="what a directory walk skips, replacing the default list (.git, .venv, node_modules ...)")
    check.add_argument("--extend-exclude", type=_selectors, action="append", default=[], metavar="GLOBS",
                       help="what a directory walk skips as well")
    from .source_cli import add_arguments as add_source_arguments

    add_source_arguments(check)
    add_speed_arguments(check)
    check.add_argument("--variant", action="append", default=[], metavar="NAME=MACRO[=VALUE],...",
                       help="also check under this macro set (repeatable); findings say which variants they occur in")
    check.add_argument("--all-configurations", action="store_true",
                       help="check every combination of the macros the #if conditions test but nothing defines "
                            "(at most 64), and report lines no derived configuration makes active")


def add_speed_arguments(parser, cache: bool = True) -> None:
    """``-j/--jobs`` (and for ``check``, the cache's options: :mod:`glslx.cache`)."""
    parser.add_argument("-j", "--jobs", type=_jobs_arg, metavar="N",
                        help="check in N processes (default: the number of CPUs); the output does not depend on it")
    if cache:
        parser.add_argument("--no-cache", action="store_true",
                            help="neither read nor write the results cache (also GLSLX_NO_CACHE=1)")
        parser.add_argument("--cache-dir", metavar="DIR",
                            help="where the results cache lies (default: .glslx_cache; also GLSLX_CACHE_DIR, "
                                 "`cache-dir` in the configuration)")


def _jobs_arg(value: str) -> int:
    try:
        jobs = int(value)
    except ValueError:
        jobs = 0
    if jobs < 1:
        raise argparse.ArgumentTypeError(f"--jobs takes a number of processes (1 or more), not {value!r}")
    return jobs


#: Commands whose parser lives with their implementation: (name, module, help).
#: Only the command being run imports its module, so ``glslx check`` (the
#: pre-commit hook) does not pay for the translator, the renderers or numpy.
_COMMAND_MODULES = (
    ("shader-test", "glslx.shader_test.cli", "run piglit .shader_test files"),
    ("translate", "glslx.translate.cli", "translate legacy shaders to modern GLSL"),
    ("verify", "glslx.verify.cli", "render a program on the interpreter and its translation on GL"),
    ("bench", "glslx.bench.cli", "speed against accuracy of flat, Gouraud, Phong and Blinn-Phong shading"),
    ("server", "glslx.server.cli", "run the Language Server (LSP over stdio)"),
)


def _terminal_width() -> int:
    """The width ``shutil.get_terminal_size`` gives (``COLUMNS``, else the
    terminal of standard output, else 80), without importing shutil (and
    with it bz2, lzma and fnmatch) on every start."""
    try:
        columns = int(os.environ.get("COLUMNS", "0"))
    except ValueError:
        columns = 0
    if columns <= 0:
        try:
            columns = os.get_terminal_size(sys.__stdout__.fileno()).columns
        except (AttributeError, ValueError, OSError):
            columns = 0
    return columns if columns > 0 else 80


class _HelpFormatter(argparse.HelpFormatter):
    """argparse's formatter, as wide as argparse makes it (the terminal's
    width less 2); argparse looks the width up through shutil for every
    option added, this once per process."""

    _width_found: int | None = None

    def __init__(self, prog, indent_increment=2, max_help_position=24, width=None):
        if width is None:
            if _HelpFormatter._width_found is None:
                _HelpFormatter._width_found = _terminal_width() - 2
            width = _HelpFormatter._width_found
        super().__init__(prog, indent_increment, max_help_position, width)


class _ArgumentParser(argparse.ArgumentParser):
    """An argument parser (and, through ``add_subparsers``, its commands'
    parsers) with :class:`_HelpFormatter` unless told otherwise."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _HelpFormatter)
        super().__init__(*args, **kwargs)


def _command_word(argv: Sequence[str] | None) -> str | None:
    words = list(sys.argv[1:] if argv is None else argv)
    return next((w for w in words if not w.startswith("-")), None)


def _parser(command: str | None = None, alone: bool = False) -> argparse.ArgumentParser:
    """The argument parser; the full parser of ``command`` (None: every
    command's), and a one-line entry for the others so ``--help`` lists them.

    ``alone`` (``check`` only): the command line starts with the command
    word, so nothing but the command's own parser reads it (the top level
    takes its options only before the word, and ``check`` is a valid
    choice): the entries of the other commands are left out, as building
    them takes about 1.5 ms of a cold check."""
    import importlib

    parser = _ArgumentParser(prog="glslx", description="Check, link and translate legacy GLSL.")
    parser.add_argument("--version", action="version", version=f"glslx {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    _add_check_parser(commands)
    if alone and command == "check":
        parser.commands = commands.choices
        return parser
    for name, module, help_text in _COMMAND_MODULES:
        if command is None or command == name:
            importlib.import_module(module).add_parser(commands)
        else:
            commands.add_parser(name, help=help_text)
    clean = commands.add_parser("clean", help="remove the results cache of `glslx check`")
    clean.add_argument("--cache-dir", metavar="DIR", help="the cache to remove (default: the one `glslx check` uses here)")
    rule = commands.add_parser("rule", help="explain a diagnostic code or lint rule")
    rule.add_argument("rule", nargs="?", metavar="CODE|NAME",
                      help="any code (E070, L002, W007) or its name (no-matching-overload, bool-uniform)")
    rule.add_argument("--all", action="store_true", help="print every rule's page")
    parser.commands = commands.choices  # name -> the command's parser, for its usage on errors
    return parser


def _read(name: str, stdin_filename: str | None) -> tuple[str, bytes]:
    if name == "-":
        return stdin_filename or "<stdin>", sys.stdin.buffer.read()
    try:
        with open(name, "rb") as handle:
            return name, handle.read()
    except OSError as error:
        raise UsageError(f"cannot read {name}: {error.strerror or error}") from None


def _severity_floor(name: str):
    from .diagnostics import Severity

    return {"error": Severity.ERROR, "warning": Severity.WARNING, "note": Severity.NOTE}[name]


def _summary(counts: dict[str, int], files: int) -> str:
    parts = [f"{n} {kind}{'s' if n != 1 else ''}" for kind, n in counts.items() if n]
    checked = f"{files} file{'s' if files != 1 else ''} checked"
    return f"{checked}: {', '.join(parts)}" if parts else f"{checked}: no problems found"


def _flatten(groups) -> list[str]:
    return [item for group in groups or [] for item in group]


class _Settings:
    """Configuration lookup and the selection of each file, cached per configuration."""

    def __init__(self, args: argparse.Namespace):
        from .config import DEFAULT, ConfigError, ConfigFinder, load

        self.args = args
        self.finder = ConfigFinder()
        self._selections: dict = {}
        self.fixed = None
        try:
            if args.isolated:
                self.fixed = DEFAULT
            elif args.config:
                self.fixed = load(args.config)
        except ConfigError as error:
            raise UsageError(str(error)) from None
        self._config_error = ConfigError

    def config_for(self, path: str):
        if self.fixed is not None:
            return self.fixed
        try:
            return self.finder.for_file(path)
        except self._config_error as error:
            raise UsageError(str(error)) from None

    def global_config(self):
        return self.config_for(os.path.join(os.curdir, "-"))

    def selection_for(self, path: str):
        from .rules.selection import Selection, SelectionError, parse_per_file_ignore, per_file_ignore
        from .rules.selection import code_table as full_code_table  # without the runner: a cached run needs none

        table = full_code_table()
        config = self.config_for(path)
        selection = self._selections.get(id(config))
        if selection is None:
            args = self.args
            cli_select = _flatten(args.select) if args.select is not None else None
            try:
                ignores = [per_file_ignore(glob, codes, table, base=config.directory)
                           for glob, codes in config.per_file_ignores]
                ignores += [parse_per_file_ignore(text, table) for text in args.per_file_ignores]
                if cli_select is not None:
                    select, extend, ignore = cli_select, [], []
                else:
                    select, extend, ignore = config.select, list(config.extend_select), list(config.ignore)
                selection = Selection.build(
                    select=select,
                    extend_select=extend + _flatten(args.extend_select),
                    ignore=ignore + _flatten(args.ignore),
                    per_file_ignores=ignores,
                    table=table,
                )
            except SelectionError as error:
                where = f" (in {config.path})" if config.path else ""
                raise UsageError(f"{error}{where}") from None
            self._selections[id(config)] = selection
        return selection.for_path(path)


#: the settings of a check run, by its public name (the API, the language server and --watch use it)
CheckSettings = _Settings


def _exclusion_globs(args: argparse.Namespace, settings: "_Settings"):
    """``globs_for(directory)`` for :func:`glslx.discover.shader_files`."""
    from .discover import DEFAULT_EXCLUDE

    here = os.path.abspath(os.curdir)
    cli_exclude = _flatten(args.exclude) if getattr(args, "exclude", None) is not None else None
    cli_extend = [(here, glob) for glob in _flatten(getattr(args, "extend_exclude", []))]

    def globs_for(directory: str) -> list[tuple[str, str]]:
        config = settings.config_for(os.path.join(directory, "-"))
        base = os.path.abspath(config.directory)
        if cli_exclude is not None:
            globs = [(here, glob) for glob in cli_exclude]
        elif config.exclude is not None:
            globs = [(base, glob) for glob in config.exclude]
        else:
            globs = [(here, glob) for glob in DEFAULT_EXCLUDE]
        return globs + [(base, glob) for glob in config.extend_exclude] + cli_extend

    return globs_for


def _expand(names: list[str], args: argparse.Namespace, settings: "_Settings | None") -> list[str]:
    """The files named, each directory replaced by the shaders below it (:mod:`glslx.discover`)."""
    if not any(name != "-" and os.path.isdir(name) for name in names):
        return names
    from .discover import shader_files

    settings = settings or _Settings(args)
    if args.stage:
        raise UsageError("--stage cannot be used with a directory: a directory walk takes the files "
                         "whose extension names their stage")
    expanded, empty = [], []
    for name in names:
        if name != "-" and os.path.isdir(name):
            found = shader_files(name, _exclusion_globs(args, settings))
            expanded += found
            if not found:
                empty.append(name)
        else:
            expanded.append(name)
    if not expanded:
        raise UsageError(f"no shader files found below {', '.join(empty)} (extensions: .vert, .frag, ...; "
                         f"see also .gitignore and --exclude)")
    for name in empty:
        print(f"glslx: warning: no shader files found below {name}", file=sys.stderr)
    return expanded


def _inputs(args: argparse.Namespace, settings: "_Settings | None" = None,
            strays: list | None = None) -> list[tuple[str, bytes, str]]:
    """``(path, data, stage)`` of every file to check.  A file given whose
    stage cannot be told is added to ``strays`` (when given) to be reported
    as X020, instead of stopping the run."""
    names = args.files or []
    if not names:
        raise UsageError("no files given (use '-' for standard input)")
    if names.count("-") > 1:
        raise UsageError("'-' may be given only once")
    stages = args.stage or []
    if len(stages) > 1 and len(stages) != len(names):
        raise UsageError(f"--stage names {len(stages)} stages for {len(names)} files; give one, or one per file")
    names = _expand(names, args, settings)
    inputs = []
    for index, name in enumerate(names):
        path, data = _read(name, args.stdin_filename)
        given = stages[index] if len(stages) > 1 else (stages[0] if stages else None)
        stage = given or stage_from_filename(path)
        if stage is None:
            stage = _convention_stage(path, data)
        if stage is None:
            if strays is None:
                raise UsageError(f"cannot tell the stage of {path}; name it *.vert/*.frag/... or pass --stage")
            strays.append(path)
            continue
        inputs.append((path, data, stage))
    return inputs


def _convention_stage(path: str, data: bytes) -> str | None:
    """``convention:NAME`` for a whole program in one file (see
    :mod:`glslx.conventions`), else None."""
    from .checking import CONVENTION_PREFIX
    from .conventions import convention_for

    convention = convention_for(path, data.decode("utf-8", errors="surrogateescape"))
    return CONVENTION_PREFIX + convention.name if convention else None


def _variants(args, config, inputs, source_options) -> tuple[list, list]:
    """The variants to check (``--variant``, the configuration's ``variants``,
    ``--all-configurations``) and the macros the bound cut."""
    from .source_options import OptionError
    from .variants import derive, parse_variant

    try:
        variants = [parse_variant(text) for text in args.variant]
    except OptionError as error:
        raise UsageError(str(error)) from None
    if not variants and not args.all_configurations:
        variants = list(config.variants)
    cut: list = []
    if args.all_configurations:
        texts = [data.decode("utf-8", errors="surrogateescape") for _, data, _ in inputs]
        given = {name for path, _, _ in inputs for name, _ in source_options.for_path(path).defines}
        from .checking import CONVENTION_PREFIX
        from .conventions import named

        given |= {name for _, _, stage in inputs if stage.startswith(CONVENTION_PREFIX)
                  for build in named(stage[len(CONVENTION_PREFIX):]).builds for name, _ in build.defines}
        derived, cut = derive(texts, given | {n for v in variants for n, _ in v.defines})
        variants = variants + derived
    return variants, cut


def _stray_diagnostics(strays: list[str], settings: "_Settings"):
    from .diagnostics import Diagnostic, Severity
    from .source import SourceFile, Span

    found = []
    for path in strays:
        diagnostic = Diagnostic(
            "X020", Severity.ERROR, f"cannot tell the stage of {path}: it has no shader extension",
            Span(0, 0), SourceFile(path, ""),
            help="name it *.vert, *.frag, ... (see `glslx check --help`), pass --stage, or leave it out")
        found += settings.selection_for(path).filter([diagnostic])
    return found


def check_inputs(inputs: list[tuple[str, bytes, str]], args: argparse.Namespace, settings: "_Settings | None" = None,
                 options_for=None):
    """The diagnostics of ``glslx check`` on ``inputs`` (``(path, data,
    stage)``) under the options ``args``, in report order: the one path the
    command line and :func:`glslx.check` share."""
    settings = settings or _Settings(args)
    for path, _, _ in inputs:
        settings.selection_for(path)  # a bad selector is a usage error before any work
    if not inputs:
        return []
    options = _check_options(args, settings)
    if options_for is not None:  # the API's SourceOptions, instead of the command line's
        options["common"]["options_for"] = options_for
    _resume_collector()  # the start-up is over: the inputs' work begins
    variants, cut = _variants(args, settings.config_for(inputs[0][0]), inputs, options["source_options"])
    if variants:
        from .checking import check_variants

        reports = check_variants(inputs, settings.selection_for, variants, report_never_active=args.all_configurations,
                                 cut=cut, **options["common"])
    else:
        from .jobs import check_in_units

        reports = check_in_units(inputs, args, settings, options["common"])
    return [d for report in reports for d in report.diagnostics]


def _check_options(args: argparse.Namespace, settings: "_Settings") -> dict:
    """The source options (``-D``, ``-I``, ``--default-version`` ..., and the
    configuration's) and the keywords every check of this run passes."""
    from .source_cli import SourceOptionsFor

    config_for = None if args.isolated else settings.config_for
    source_options = SourceOptionsFor(args, config_for)
    return {"source_options": source_options,
            "common": dict(link=not args.no_link, one_program=args.program, config_for=config_for,
                           options_for=source_options.for_path)}


def check_arguments(argv: Sequence[str]) -> argparse.Namespace:
    """``glslx check`` options parsed from ``argv`` (no files needed)."""
    return _parser("check", alone=True).parse_args(["check", *argv])


def run_check(args: argparse.Namespace, out=None) -> int:
    from . import output
    from .rules.selection import code_table as full_code_table  # without the runner: a cached run needs none

    out = out or sys.stdout
    settings = _Settings(args)
    if not (args.fix or args.fix_only or args.diff or args.variant or args.all_configurations):
        from .jobs import use_cached_code_table

        args.results_cache = True  # the command line reads and writes the cache (glslx.cache); the API does not
        use_cached_code_table(args, settings)
    strays: list[str] = []
    inputs = _inputs(args, settings, strays)
    global_config = settings.global_config()
    output_format = args.output_format or global_config.output_format or "full"
    floor = _severity_floor(args.fail_on or global_config.fail_on or "warning")
    fix_outcome = None
    if args.fix or args.fix_only or args.diff:
        from .checking import check_files
        from .fix.cli import apply_and_write

        _resume_collector()

        common = _check_options(args, settings)["common"]

        def check(current):
            return check_files(current, settings.selection_for, **common)

        fix_outcome, done, out = apply_and_write(args, inputs, check, out)
        if done is not None:
            return done
        diagnostics = [d for report in fix_outcome.reports for d in report.diagnostics]
    else:
        diagnostics = check_inputs(inputs, args, settings)
    diagnostics = _stray_diagnostics(strays, settings) + diagnostics

    target = None if args.output_file is None else args.output_file
    color = False if target else output.use_color(args.color, out)
    context = output.OutputContext(table=full_code_table(), color=color)
    if args.statistics:
        report = output.statistics(output_format, diagnostics, context)
    else:
        report = output.render(output_format, diagnostics, context)
    if target is None:
        out.write(report)
        out.flush()
    else:
        try:
            for note in output.write_atomically(target, report):
                print(f"glslx: note: {note}", file=sys.stderr)
        except OSError as error:
            raise UsageError(f"cannot write {target}: {error.strerror or error}") from None

    counts = {"error": 0, "warning": 0, "note": 0}
    for diagnostic in diagnostics:
        counts[str(diagnostic.severity)] += 1
    if not args.no_summary:
        summary = _summary(counts, len(inputs) + len(strays))
        if fix_outcome is not None:
            from .fix.cli import fixed_summary

            summary += fixed_summary(fix_outcome, diagnostics, args.unsafe_fixes)
        else:
            from .fix.cli import fixable_summary

            summary += fixable_summary(diagnostics, args.unsafe_fixes)
        print(summary, file=sys.stderr)
    return EXIT_FINDINGS if any(d.severity >= floor for d in diagnostics) else EXIT_CLEAN


def run_clean(args: argparse.Namespace) -> int:
    """``glslx clean``: remove the results cache (:mod:`glslx.cache`) that
    ``glslx check`` uses from here, and any ``.glslx_cache`` below the
    current directory (as ``ruff clean`` does)."""
    from .cache import CACHE_DIR_NAME, cache_directory, clean

    settings = _Settings(check_arguments([]))
    candidates = [cache_directory(args.cache_dir, settings.global_config())]
    if not args.cache_dir:
        for directory, names, _ in os.walk(os.curdir):
            if CACHE_DIR_NAME in names:
                candidates.append(os.path.normpath(os.path.join(directory, CACHE_DIR_NAME)))
            names[:] = [n for n in names if n not in (CACHE_DIR_NAME, ".git", ".venv", "node_modules")]
    for path in clean(list(dict.fromkeys(candidates))):
        print(f"Removing cache at: {path}", file=sys.stderr)
    return EXIT_CLEAN


def run_rule(args: argparse.Namespace, out=None) -> int:
    """``glslx rule CODE|NAME``: the page of any code glslx reports (a lint
    rule's from its module, every other code's from
    :mod:`glslx.code_pages`); ``--all`` prints every page."""
    from . import code_pages
    from .checking import full_code_table
    from .rules.registry import all_rules, rule_for
    from .rules.selection import unknown_message

    out = out or sys.stdout
    table = full_code_table()
    if args.all:
        if args.rule:
            raise UsageError("give a rule or --all, not both")
        pages = [rule.page() for rule in all_rules()]
        pages += [code_pages.page(code) for code in table if rule_for(code) is None and code_pages.page(code)]
        out.write("\n".join(pages))
        return EXIT_CLEAN
    if not args.rule:
        raise UsageError("name a code (`glslx rule E070`, `glslx rule W007`) or pass --all")
    rule = rule_for(args.rule)
    if rule is not None:
        out.write(rule.page())
        return EXIT_CLEAN
    key = args.rule.strip()
    code = key.upper() if key.upper() in table else next(
        (c for c, (name, _) in table.items() if name == key.lower()), None)
    page = code_pages.page(code) if code else None
    if page is None:
        raise UsageError(unknown_message("code", args.rule, table))
    out.write(page)
    return EXIT_CLEAN


#: Modules of the ``render`` extra (``pip install 'glslx[render]'``).
_RENDER_MODULES = frozenset({"numpy", "moderngl", "glcontext", "PIL", "matplotlib"})


def _missing_extra(error: ModuleNotFoundError, command: str | None) -> str | None:
    """The message for a command that needs the render extra, or None for
    any other missing module (a bug, which must surface)."""
    missing = (error.name or "").split(".")[0]
    if missing not in _RENDER_MODULES:
        return None
    return (f"`glslx {command or ''}` needs the render extra (module {missing} is not installed): "
            f"pip install 'glslx[render]'")


def _silence_stdout() -> None:
    """The reader of standard output went away (``glslx check | head``):
    point stdout at the null device so the interpreter's final flush does
    not print ``[Errno 32] Broken pipe`` (the Python documentation's advice
    for SIGPIPE)."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


#: Whether :func:`main` paused the cycle collector for the start-up.
_COLLECTOR_PAUSED = False


def _pause_collector() -> None:
    """The start-up of a command (its modules, classes, tables and the code
    table) allocates objects that live as long as the process, and the cycle
    collector's passes over them find nothing to free: it is paused until
    the work on the inputs begins (:func:`_resume_collector`).  Only when
    ``main`` runs the process's own command line (the ``glslx`` script,
    ``python -m glslx``): a caller that passes ``argv`` keeps its collector
    as it is."""
    global _COLLECTOR_PAUSED
    if gc.isenabled():
        gc.disable()
        _COLLECTOR_PAUSED = True


def _resume_collector() -> None:
    """Resume the collector paused by :func:`_pause_collector` (nothing else:
    the API's callers keep theirs as they set it), with what the start-up built
    frozen, so that later passes do not walk it again."""
    global _COLLECTOR_PAUSED
    if _COLLECTOR_PAUSED:
        _COLLECTOR_PAUSED = False
        gc.freeze()
        gc.enable()


def main(argv: Sequence[str] | None = None) -> int:
    command = _command_word(argv)
    if argv is None:  # the process's own command line: glslx is the program, not a library in it
        _pause_collector()
    try:
        return _main(argv, command)
    except ModuleNotFoundError as error:
        message = _missing_extra(error, command)
        if message is None:
            raise
        print(f"glslx: error: {message}", file=sys.stderr)
        return EXIT_USAGE
    finally:
        _resume_collector()


def _main(argv: Sequence[str] | None, command: str | None) -> int:
    words = sys.argv[1:] if argv is None else argv
    parser = _parser(command, alone=bool(words) and words[0] == command)
    try:
        args, unknown = parser.parse_known_args(argv)
        if unknown:
            # An option the command does not take: its usage, not the top level's.
            owner = parser.commands.get(args.command) if args.command else None
            (owner or parser).error(f"unrecognized arguments: {' '.join(unknown)}")
    except SystemExit as exit_:
        return int(exit_.code or 0) and EXIT_USAGE
    if args.command is None:
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    if args.command != "check" or args.watch:
        _resume_collector()  # a plain check resumes it when its inputs' work begins
    try:
        if args.command in ("shader-test", "translate", "verify", "bench", "server"):
            return args.run(args)
        if args.command == "check" and args.watch:
            from .watch import watch

            return watch(args, run_check, _Settings)
        if args.command == "check":
            return run_check(args)
        if args.command == "rule":
            return run_rule(args)
        if args.command == "clean":
            return run_clean(args)
    except UsageError as error:
        print(f"glslx: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:
        _silence_stdout()
        return EXIT_CLEAN
    except KeyboardInterrupt:
        return 130
    return EXIT_USAGE
