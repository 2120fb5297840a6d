"""The source options of every subcommand: ``--default-version``, ``-D``,
``-U``, ``-I``, ``--prelude``, and the configuration keys behind them.

Each file's :class:`~glslx.source_options.SourceOptions` are, in order: the
nearest configuration's ``default-version``, ``defines``, ``include-dirs``
and ``prelude`` (paths relative to the configuration's directory), then
those of every ``per-file-options`` glob that matches the file, then the
command line (its ``--default-version`` wins, its ``-D`` come after the
configuration's, its ``-U`` remove either, its ``-I`` and ``--prelude`` are
searched and prepended after the configuration's).
"""

from __future__ import annotations

import argparse
import os


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the source options to one subcommand's parser."""
    group = parser.add_argument_group("sources")
    group.add_argument("--default-version", metavar="VER",
                       help="GLSL version of files without #version: 110, 120, 100 (ES 1.00) ... "
                            "(default: 110, or 100 when the file uses precision qualifiers)")
    group.add_argument("-D", "--define", dest="source_defines", action="append", default=[], metavar="NAME[=VALUE]",
                       help="define a macro before the first line (repeatable; VALUE defaults to 1)")
    group.add_argument("-U", "--undefine", dest="source_undefines", action="append", default=[], metavar="NAME",
                       help="undefine a macro defined by -D or the configuration (repeatable)")
    group.add_argument("-I", "--include-dir", dest="source_include_dirs", action="append", default=[], metavar="DIR",
                       help="search DIR for #include files (repeatable; after the including file's directory)")
    group.add_argument("--prelude", dest="source_preludes", action="append", default=[], metavar="FILE",
                       help="process FILE before each source (after its #version), as an engine prepends it "
                            "(repeatable)")


def _usage(message: str):
    from .usage import UsageError

    return UsageError(message)


def _read_text(path: str, what: str) -> str:
    try:
        with open(path, "rb") as handle:
            data = handle.read()
    except OSError as error:
        raise _usage(f"cannot read {what} {path}: {error.strerror or error}") from None
    if b"\0" in data:
        raise _usage(f"{what} {path} is binary data, not GLSL source")
    return data.decode("utf-8", errors="surrogateescape")


class SourceOptionsFor:
    """``for_path(path)``: the :class:`SourceOptions` of one file (cached)."""

    def __init__(self, args: argparse.Namespace, config_for=None):
        from .source_options import OptionError, SourceOptions

        self.config_for = config_for
        self._cache: dict = {}
        self._texts: dict[str, str] = {}
        try:
            self.cli = SourceOptions.build(
                default_version=getattr(args, "default_version", None),
                defines=getattr(args, "source_defines", []) or [],
                include_dirs=tuple(getattr(args, "source_include_dirs", []) or []),
                preludes=tuple((p, self._prelude(p)) for p in getattr(args, "source_preludes", []) or []))
            self.cli_undefines = tuple(getattr(args, "source_undefines", []) or [])
            SourceOptions.build(undefines=self.cli_undefines)
        except OptionError as error:
            raise _usage(str(error)) from None

    def _prelude(self, path: str) -> str:
        if path not in self._texts:
            self._texts[path] = _read_text(path, "prelude")
        return self._texts[path]

    def _from_settings(self, settings: dict, base: str, where: str):
        from .source_options import OptionError, SourceOptions

        def located(name: str) -> str:
            return name if os.path.isabs(name) else os.path.normpath(os.path.join(base, name))

        try:
            return SourceOptions.build(
                default_version=settings.get("default-version"),
                defines=settings.get("defines", ()),
                include_dirs=tuple(located(d) for d in settings.get("include-dirs", ())),
                preludes=tuple((located(p), self._prelude(located(p))) for p in settings.get("prelude", ())))
        except OptionError as error:
            raise _usage(f"{where}: {error}") from None

    def for_path(self, path: str):
        config = self.config_for(path) if self.config_for is not None else None
        matched: tuple = ()
        if config is not None and config.per_file_options:
            from .rules.selection import PerFileIgnore

            matched = tuple(i for i, (glob, _) in enumerate(config.per_file_options)
                            if PerFileIgnore(glob, (), config.directory).matches(path))
        key = (id(config), matched)
        options = self._cache.get(key)
        if options is None:
            from .source_options import SourceOptions

            options = SourceOptions()
            if config is not None and config.sources:
                options = self._from_settings(config.sources, config.directory, config.path or "configuration")
            for index in matched:
                glob, settings = config.per_file_options[index]
                options = options.merged(self._from_settings(settings, config.directory,
                                                             f"{config.path}: per-file-options {glob!r}"))
            options = options.merged(self.cli).without(self.cli_undefines)
            self._cache[key] = options
        return options


def options_for_args(args: argparse.Namespace) -> "SourceOptionsFor":
    """The source options of a subcommand without its own configuration
    lookup (translate, verify, shader-test): the nearest configuration of
    each file, as ``glslx check`` finds it."""
    from .config import ConfigError, ConfigFinder

    finder = ConfigFinder()

    def config_for(path: str):
        try:
            return finder.for_file(path)
        except ConfigError as error:
            raise _usage(str(error)) from None

    return SourceOptionsFor(args, config_for)


__all__ = ["SourceOptionsFor", "add_arguments", "options_for_args"]
