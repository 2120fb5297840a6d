"""``glslx translate``: legacy shaders -> modern GLSL.

``glslx translate a.vert a.frag --target "330 core" (-o DIR | --in-place | --diff)``

* ``-o DIR`` writes each translated stage under its file name (a generated
  stage too), each engine prelude (``--prelude``) translated with them
  under its file name (:mod:`glslx.translate.preludes`), and
  ``interface.json``, the manifest;
* ``--in-place`` replaces the input files (and the preludes the
  translation changed) all or nothing
  (:mod:`glslx.fileio`: every temporary file complete before the first
  rename; a file edited since it was read is refused; symbolic links are
  written through, hard links noted; modes kept);
* ``--diff`` prints a unified diff (and the generated stages in full);
* ``--format`` prints the translation through the normalising printer;
* ``--merge`` translates the shaders of a stage as one source, named like
  the first of them (always for ES targets, which link one shader per
  stage); ``--in-place`` cannot write a merge back (use ``-o DIR``);
* ``--1d-as-2d`` rewrites 1D samplers and lookups as 2D textures of
  height 1 (always for ES targets, which have no 1D textures);
* every configuration is translated and merged into one output
  (:mod:`glslx.translate.configurations`): by default every combination
  of the macros the sources test and never define (``--all-configurations``
  asks for it explicitly), else the ``--variant NAME=DEF,...`` given, else
  the configuration file's ``variants``; ``--one-configuration``
  translates only what ``-D``/``-U`` select.  A one-file program
  (:mod:`glslx.conventions`) is written as one file.

Exit status: 0 clean, 1 when some construct could not be translated (each
is reported; nothing is written), 2 usage or I/O error.
"""

from __future__ import annotations

import argparse
import difflib
import os
import sys

from ..diagnostics import render_concise
from ..fileio import FileChanged, write_files
from .target import TARGET_NAMES, canonical_target_name

EXIT_CLEAN, EXIT_UNTRANSLATED, EXIT_USAGE = 0, 1, 2


def target_name(text: str) -> str:
    """``--target``'s value as a target's name (:func:`canonical_target_name`)."""
    name = canonical_target_name(text)
    if name is None:
        raise argparse.ArgumentTypeError(f"unknown target {text!r}: use one of {', '.join(TARGET_NAMES)}")
    return name


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("translate", help="translate legacy shaders to modern GLSL")
    parser.add_argument("files", nargs="+", metavar="FILE",
                        help="shaders; grouped into programs as `glslx check` does ('-' reads standard input)")
    parser.add_argument("--program", action="store_true",
                        help="translate all the files given as one program (default: the grouping rule)")
    parser.add_argument("--stdin-filename", metavar="NAME",
                        help="file name (and so stage) of standard input (default: <stdin>.frag)")
    parser.add_argument("--target", default="330 core", type=target_name, metavar="VER",
                        help=f"target language: {', '.join(TARGET_NAMES)} (default: 330 core; "
                             "also written 330, 330core, 300es)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("-o", "--output-dir", metavar="DIR", help="write the translation and interface.json to DIR")
    where.add_argument("--in-place", action="store_true", help="replace the input files (atomically)")
    where.add_argument("--diff", action="store_true", help="print a unified diff")
    parser.add_argument("--format", action="store_true", help="normalise the output with the printer")
    parser.add_argument("--no-clamp-colors", action="store_true",
                        help="do not clamp vertex colour outputs to [0, 1] (GL_CLAMP_VERTEX_COLOR off)")
    parser.add_argument("--no-synthesize", action="store_true", help="do not generate a missing vertex/fragment stage")
    parser.add_argument("--merge", action="store_const", const=True, default=None,
                        help="merge the shaders of each stage into one source (always for ES targets)")
    parser.add_argument("--1d-as-2d", dest="textures_1d_as_2d", action="store_true",
                        help="rewrite 1D textures as 2D textures of height 1 (always for ES targets)")
    geometry = parser.add_argument_group(
        "geometry stage", "GL_EXT_geometry_shader4 takes these from glProgramParameteriEXT; the translation writes "
                          "them as layout(...) lines (not given: assumed, and the manifest's `geometry` says so)")
    geometry.add_argument("--geometry-input", metavar="PRIMITIVE",
                          help="points, lines, lines_adjacency, triangles or triangles_adjacency (default: triangles)")
    geometry.add_argument("--geometry-output", metavar="PRIMITIVE",
                          help="points, line_strip or triangle_strip (default: triangle_strip)")
    geometry.add_argument("--geometry-vertices-out", metavar="N",
                          help="the most vertices one invocation emits (default: 3)")
    configurations = parser.add_argument_group("configurations")
    configurations.add_argument(
        "--variant", action="append", default=[], metavar="NAME=DEF,...",
        help="translate under this macro set (repeatable); the translations are merged into one output")
    configurations.add_argument(
        "--all-configurations", action="store_true",
        help="translate every combination of the macros the sources test and never define, and merge them "
             "(the default when they test such macros)")
    configurations.add_argument(
        "--one-configuration", action="store_true",
        help="translate only the configuration the options give (inactive branches are M002)")
    from ..source_cli import add_arguments as add_source_arguments

    add_source_arguments(parser)
    from ..cli import add_speed_arguments

    add_speed_arguments(parser, cache=False)
    parser.set_defaults(run=run)
    return parser


def run(args: argparse.Namespace, out=None, err=None) -> int:
    from .api import translate
    from .manifest import dumps
    from .programs import group_sources, translate_programs

    out = out or sys.stdout
    err = err or sys.stderr
    sources = []
    if args.files.count("-") > 1:
        print("glslx: error: '-' may be given only once", file=err)
        return EXIT_USAGE
    if "-" in args.files and args.in_place:
        print("glslx: error: standard input cannot be translated in place; use -o DIR or --diff", file=err)
        return EXIT_USAGE
    read: dict[str, bytes] = {}
    for path in args.files:
        try:
            if path == "-":
                path = getattr(args, "stdin_filename", None) or "<stdin>.frag"
                read[path] = sys.stdin.buffer.read()
            else:
                with open(path, "rb") as f:
                    read[path] = f.read()
        except OSError as error:
            print(f"glslx: error: cannot read {path}: {error.strerror or error}", file=err)
            return EXIT_USAGE
        sources.append((path, read[path].decode("utf-8", errors="surrogateescape")))
    programs = group_sources(sources, one_program=getattr(args, "program", False))
    from ..source_cli import options_for_args

    try:
        configurations = _configurations(args)
    except ValueError as error:
        print(f"glslx: error: {error}", file=err)
        return EXIT_USAGE
    try:
        geometry_layout = _geometry_layout(args)
    except ValueError as error:
        print(f"glslx: error: {error}", file=err)
        return EXIT_USAGE
    options = dict(configurations=configurations, format=args.format, clamp_colors=not args.no_clamp_colors, synthesize=not args.no_synthesize,
                   merge_stages=args.merge, textures_1d_as_2d=args.textures_1d_as_2d,
                   options=options_for_args(args).for_path)
    if geometry_layout is not None:
        options["geometry_layout"] = geometry_layout
    if len(programs) == 1:
        result, manifests = translate(programs[0][1], args.target, **options), None
    else:
        from ..jobs import default_jobs

        jobs = getattr(args, "jobs", None) or default_jobs()
        result, manifests = translate_programs(programs, args.target, jobs=jobs, **options)
    for diagnostic in result.diagnostics:
        print(render_concise(diagnostic), file=err)
    if not result.ok:
        return EXIT_UNTRANSLATED
    if args.in_place and result.merged:
        for output, inputs in result.merged.items():
            print(f"glslx: error: cannot translate in place: {', '.join(inputs)} were merged into one source "
                  f"({output}); write the translation with -o DIR", file=err)
        return EXIT_USAGE
    originals = dict(sources)
    try:
        if args.output_dir:
            os.makedirs(args.output_dir, exist_ok=True)
            files = [(os.path.join(args.output_dir, os.path.basename(name)), text)
                     for name, text in result.sources.items()]
            taken = {path for path, _ in files}
            for name, text in result.preludes.items():
                path = os.path.join(args.output_dir, os.path.basename(name))
                if path in taken:
                    print(f"glslx: error: the translated prelude {name} and a translated source are both "
                          f"named {os.path.basename(name)}; nothing was written", file=err)
                    return EXIT_USAGE
                files.append((path, text))
            if manifests is None:
                files.append((os.path.join(args.output_dir, "interface.json"), dumps(result.manifest)))
            else:
                files += [(os.path.join(args.output_dir, f"{name}.interface.json"), dumps(manifest))
                          for name, manifest in manifests.items()]
            _notes(write_files(files), err)
        elif args.in_place:
            files = []
            for name, text in result.sources.items():
                target_path = name if name in originals else os.path.join(
                    os.path.dirname(args.files[0]), os.path.basename(name))
                if originals.get(name) != text:
                    files.append((target_path, text))
            # the engine's preludes too: the translated sources need theirs
            files += [(name, text) for name, text in result.preludes.items() if _text_of(name) != text]
            # every file of the program or none, and none edited since it was read
            _notes(write_files(files, expected=read), err)
        elif args.diff:
            for name, text in result.sources.items():
                before = originals.get(name, "")
                out.writelines(difflib.unified_diff(
                    before.splitlines(keepends=True), text.splitlines(keepends=True),
                    fromfile=name if name in originals else "/dev/null", tofile=name))
            for name, text in result.preludes.items():
                out.writelines(difflib.unified_diff(
                    (_text_of(name) or "").splitlines(keepends=True), text.splitlines(keepends=True),
                    fromfile=name, tofile=name))
        else:
            for name, text in result.sources.items():
                if len(result.sources) > 1 or result.preludes:
                    out.write(f"// ==== {name}\n")
                out.write(text)
            for name, text in result.preludes.items():
                out.write(f"// ==== {name} (prelude)\n")
                out.write(text)
    except BrokenPipeError:
        raise  # the reader went away (| head): glslx.cli ends quietly
    except FileChanged as error:
        print(f"glslx: error: {error}", file=err)
        return EXIT_USAGE
    except OSError as error:
        print(f"glslx: error: cannot write: {error.strerror or error}; nothing was written", file=err)
        return EXIT_USAGE
    return EXIT_CLEAN


def _geometry_layout(args):
    """The ``--geometry-*`` options as a GeometryLayout (None: none given)."""
    from ..geometry_layout import layout_from

    given = (getattr(args, "geometry_input", None), getattr(args, "geometry_output", None),
             getattr(args, "geometry_vertices_out", None))
    if all(value is None for value in given):
        return None
    return layout_from(*given)


def _configurations(args):
    """``--variant`` list, ``"all"``, None (``--one-configuration``), the
    configuration file's ``variants``, or ``"auto"`` (every configuration
    when the sources test macros they never define:
    :mod:`glslx.translate.configurations`)."""
    from ..variants import parse_variant

    if getattr(args, "one_configuration", False):
        if args.variant or args.all_configurations:
            raise ValueError("--one-configuration does not go with --variant or --all-configurations")
        return None
    if args.variant:
        return [parse_variant(text) for text in args.variant]  # OptionError is a ValueError
    if args.all_configurations:
        return "all"
    from ..config import ConfigError, ConfigFinder

    try:  # the nearest configuration's `variants` table, as `glslx check` reads it
        config = ConfigFinder().for_file(args.files[0]) if args.files and args.files[0] != "-" else None
    except ConfigError as error:
        raise ValueError(str(error)) from None
    return list(config.variants) if config is not None and config.variants else "auto"


def _text_of(path: str) -> str | None:
    """A prelude's text on disk (None: unreadable)."""
    try:
        with open(path, encoding="utf-8", errors="surrogateescape", newline="") as f:
            return f.read()
    except OSError:
        return None


def _notes(notes: list[str], err) -> None:
    for note in notes:
        print(f"glslx: note: {note}", file=err)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="glslx")
    commands = parser.add_subparsers(dest="command")
    add_parser(commands)
    args = parser.parse_args(["translate", *(argv if argv is not None else sys.argv[1:])])
    return run(args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
