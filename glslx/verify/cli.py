"""``glslx verify a.vert a.frag [--scene FILE]... [--out DIR] [--tolerance STEPS[,SHARE]] [--size WxH]``.

Renders the original program on the interpreter and its translation on
GL over the scene (the lecture's four objects unless ``--scene`` names a
TOML file), writes ``original.png``, ``translated.png`` and ``diff.png`` into
``--out`` (default ``verify-out``) and prints the numbers.  The default
tolerance — 3/255 per channel on all but 0.5 % of the pixels — allows
the transcendental-precision differences of two float32 implementations (a
few 1/255 steps) and rasterization differences at silhouette edges (a
small share of pixels); see :mod:`glslx.verify.compare`.

``--scene`` may be given several times: each scene is verified in turn,
its PNGs under ``--out``/<scene file stem>, and a summary line ends the run.

Uniforms and samplers the scene does not set get ``--sets`` seeded
sets of values (default 3, from ``--seed``, default 0), each printed,
rendered and compared (:mod:`glslx.verify.uniform_sets`).  The verdict is
inconclusive when the interpreter's run of the original computes NaN or an
infinity (the output names the operation, where it is, and the uniforms
and attributes involved; an attribute no scene stream feeds is named with
the ``[attributes]`` entry that fixes it); a FAIL says where the images differ (objects, pixel region,
uniform set).

Exit status: 0 within tolerance, 1 outside it on any scene (or a program
either back end cannot run), 2 usage or I/O error, 3 inconclusive (no
scene failed, but the original's result is undefined in one: NaN or an
infinity).  Progress goes to
stderr, one line per object and back end (prefixed ``[scene n/N]`` when
there are several scenes).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

EXIT_PASS, EXIT_FAIL, EXIT_USAGE, EXIT_INCONCLUSIVE = 0, 1, 2, 3


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser("verify", help="render a program on the interpreter and its translation on GL")
    parser.add_argument("vertex", metavar="VERT", help="vertex shader of the legacy program")
    parser.add_argument("fragment", metavar="FRAG", nargs="?",
                        help="fragment shader of the legacy program (left out: VERT is a one-file program, "
                             "libretro style, built once per stage)")
    parser.add_argument("--scene", metavar="FILE", action="append",
                        help="scene TOML (default: the lecture's four objects); repeat for several scenes")
    parser.add_argument("--out", metavar="DIR", default="verify-out", help="where the PNGs go (default verify-out)")
    parser.add_argument("--tolerance", metavar="STEPS[,SHARE]", default=None,
                        help="per-channel 0..255 steps, and the share of pixels allowed over them (default 3,0.5%%)")
    parser.add_argument("--size", metavar="WxH", help="image size (overrides the scene's)")
    parser.add_argument("--seed", type=int, default=0,
                        help="seed of the values given to uniforms the scene does not set (default 0)")
    parser.add_argument("--sets", type=int, default=None, metavar="N",
                        help="how many seeded uniform sets to try when the scene leaves uniforms unset (default 3)")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    from ..source_cli import add_arguments as add_source_arguments

    add_source_arguments(parser)
    parser.set_defaults(run=run)


def _size(text: str) -> tuple[int, int]:
    w, sep, h = text.lower().partition("x")
    if not sep or not w.isdigit() or not h.isdigit() or not (0 < int(w) <= 8192 and 0 < int(h) <= 8192):
        raise ValueError(f"--size {text!r}: write WIDTHxHEIGHT in pixels, e.g. 512x512")
    return int(w), int(h)


def _order_by_extension(args) -> str | None:
    """Put the vertex shader first when the extensions say the files came
    swapped (``verify a.frag a.vert``); a message when they name stages that
    are not one vertex and one fragment shader."""
    from ..stages import stage_from_filename

    stages = (stage_from_filename(args.vertex), stage_from_filename(args.fragment))
    if "geometry" in stages:
        return ("M067 geometry shaders are not executed: neither the interpreter nor the GL back end runs a "
                "geometry stage, so verify cannot render this program (check and translate it instead)")
    if stages == ("fragment", "vertex"):
        args.vertex, args.fragment = args.fragment, args.vertex
    elif None not in stages and stages != ("vertex", "fragment"):
        return (f"verify takes one vertex and one fragment shader; {args.vertex} is a {stages[0]} shader and "
                f"{args.fragment} a {stages[1]} shader by their extensions")
    return None


def _stage_macros(path: str, text: str) -> dict:
    from ..conventions import convention_for

    return {b.stage: b.defines for b in convention_for(path, text).builds}


def _compile_errors(program) -> list[str]:
    """The errors of the program's shaders as ``glslx check`` words them
    (concise), so a program that does not compile is reported, not a
    ``ValueError``."""
    from ..diagnostics import relocate, render_concise

    return [render_concise(relocate(d)) for front in program.shaders for d in front.diagnostics if d.is_error]


def _one_file_program(args) -> tuple[list[str], tuple[str, str]] | str:
    """A one-file program (:mod:`glslx.conventions`) as the texts and names
    of the two stages (the same file twice); or a message when the file is
    not one."""
    from ..conventions import convention_for

    path = args.vertex
    try:
        text = Path(path).read_text()
    except OSError as error:
        return f"cannot read {path}: {error.strerror}"
    convention = convention_for(path, text)
    if convention is None:
        return (f"{path} is not a one-file program (no `#if defined(VERTEX)` ... `defined(FRAGMENT)`); "
                "give a vertex and a fragment shader")
    # the same file and text as both stages: the interpreter reads it once per stage build, the GL back end
    # translates it as one file (glslx.gl.backend.one_file_program)
    return [text, text], (path, path)


def run(args, out=None) -> int:
    out = out or sys.stdout
    one_file = None
    if args.fragment is None:
        one_file = _one_file_program(args)
        if isinstance(one_file, str):
            print(f"glslx: error: {one_file}", file=sys.stderr)
            return EXIT_USAGE
    wrong = None if one_file else _order_by_extension(args)
    if wrong:
        print(f"glslx: error: {wrong}", file=sys.stderr)
        return EXIT_USAGE
    try:
        texts = one_file[0] if one_file else [Path(p).read_text() for p in (args.vertex, args.fragment)]
    except OSError as error:
        print(f"glslx: error: cannot read {error.filename}: {error.strerror}", file=sys.stderr)
        return EXIT_USAGE
    from ..program import Program
    from ..source_cli import options_for_args

    source_options = options_for_args(args)
    # the paths as given: #include "file" is found next to them; read once, with
    # the source options (-D, -I ...) verify renders with; the interpreter
    # renders this program and the GL back end translates its sources
    names = one_file[1] if one_file else (args.vertex, args.fragment)
    options = source_options.for_path(args.vertex)
    same = options == source_options.for_path(args.fragment or args.vertex)
    program = Program.from_sources(list(zip(names, texts, ("vertex", "fragment"))),
                                   options=options if same else source_options.for_path,
                                   stage_defines=_stage_macros(args.vertex, texts[0]) if one_file else None)
    errors = _compile_errors(program)
    if errors:
        print("\n".join(errors), file=sys.stderr)
        print(f"glslx: error: {' + '.join(names)} does not compile; nothing to verify", file=sys.stderr)
        return EXIT_FAIL
    from .compare import Tolerance
    from .engine import bind
    from .scene import SceneError, default_scene, load_scene

    try:
        tolerance = Tolerance.parse(args.tolerance) if args.tolerance else Tolerance()
        size = _size(args.size) if args.size else None
        if args.sets is not None and not 1 <= args.sets <= 100:
            raise ValueError(f"--sets {args.sets}: give 1 to 100 sets")
        scenes = [(Path(p).stem, load_scene(p)) for p in args.scene] if args.scene else [("lecture", default_scene())]
        # the user attributes and engine matrices each scene feeds the program (:mod:`.engine`)
        scenes = [(stem, bind(scene, program)) for stem, scene in scenes]
    except (ValueError, SceneError) as error:
        print(f"glslx: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    from ..conventions import parameters
    from .run import stderr_progress, verify

    shared = program if same else None  # else each back end reads each file with its own options
    several = len(scenes) > 1
    verdicts = []
    for number, (stem, scene) in enumerate(scenes, 1):
        if one_file:  # the `#pragma parameter` values the frontend starts with, unless the scene sets them
            for parameter in parameters(texts[0]):
                scene.uniforms.setdefault(parameter.name, [parameter.initial])
        if size:
            scene.width, scene.height = size
        progress = None
        if not args.quiet:
            progress = (lambda text, n=number: stderr_progress(f"[scene {n}/{len(scenes)}] {text}")) \
                if several else stderr_progress
        out_dir = Path(args.out) / stem if several else args.out
        result = verify(texts[0], texts[1], scene, out_dir, tolerance, progress, names=names, seed=args.seed,
                        sets=args.sets, options=options if same else source_options.for_path, program=shared)
        verdicts.append("fail" if result.error else result.verdict)
        _write_result(out, args, scene, result)
    if several:
        undecided = verdicts.count("inconclusive")
        print(f"glslx verify: {verdicts.count('pass')} of {len(scenes)} scenes within tolerance"
              + (f", {undecided} inconclusive" if undecided else ""), file=sys.stderr)
    if "fail" in verdicts:
        return EXIT_FAIL
    return EXIT_INCONCLUSIVE if "inconclusive" in verdicts else EXIT_PASS


def engine_inputs(scene) -> str:
    """The user attributes and engine uniforms bound (:mod:`.engine`), and
    the attributes the program reads that no stream feeds, in words; ""
    when none."""
    parts = [f"attribute {name} = {stream}" for name, stream in (scene.bound_attributes or {}).items()]
    words = {"camera": "camera position", "viewport": "viewport size", "texel": "1 / viewport size"}
    parts += [f"uniform {name} = " + words.get(kind, f"{kind} matrix")
              for name, kind in (scene.bound_uniforms or {}).items()]
    parts += [f"attribute {name} has no stream (reads (0, 0, 0, 1); map it under [attributes])"
              for name in scene.unbound_attributes or ()]
    return "; ".join(parts)


def _write_result(out, args, scene, result) -> None:
    if args.json:
        payload = {"passed": result.passed, "verdict": result.verdict, "error": result.error,
                   "renderer": result.renderer,
                   "uniform_sets": [{"set": u.index, "seed": u.seed, "uniforms": u.uniforms,
                                     "texture_units": [t.unit for t in u.textures], "unset": u.unset,
                                     "samplers": {name: {"unit": unit, "texture": texture}
                                                  for name, (unit, texture) in u.samplers.items()}}
                                    for u in result.uniform_sets],
                   "decided_by_set": result.decided_by.index if result.decided_by is not None else None,
                   "nonfinite": list(result.nonfinite.values()), "where": result.where or None,
                   "covered_pixels": result.covered, "never_assigned": result.never_assigned,
                   "scene": scene.name, "size": [scene.width, scene.height],
                   "engine_inputs": {"attributes": scene.bound_attributes or {},
                                     "uniforms": scene.bound_uniforms or {},
                                     "unbound_attributes": list(scene.unbound_attributes or [])},
                   "nonfinite_unbound_attributes": result.unbound_involved,
                   "comparison": result.comparison.as_dict() if result.comparison else None,
                   "images": {k: str(v) for k, v in result.images.items()},
                   "seconds": {k: round(v, 3) for k, v in result.seconds.items()}}
        out.write(json.dumps(payload) + "\n")
    else:
        program = args.vertex if args.fragment is None else f"{args.vertex} + {args.fragment}"
        out.write(f"{program} on {scene.name} ({scene.width}x{scene.height}), "
                  f"GL: {result.renderer or 'n/a'}\n")
        inputs = engine_inputs(scene)
        if inputs:
            out.write(f"engine inputs: {inputs}\n")
        for uset in result.uniform_sets:
            out.write(f"uniform set {uset.index} (--seed {uset.seed}): {uset.describe()}\n")
        if result.decided_by is not None:
            out.write(f"images and numbers of uniform set {result.decided_by.index}\n")
        out.write(f"{result.summary()}\n")
        for kind, path in result.images.items():
            out.write(f"  {kind}: {path}\n")


def main(argv=None) -> int:
    """Run as ``python -m glslx.verify.cli`` (the same arguments)."""
    import argparse

    parser = argparse.ArgumentParser(prog="glslx")
    add_parser(parser.add_subparsers(dest="command", required=True))
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(["verify"] + argv if argv[:1] != ["verify"] else argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
