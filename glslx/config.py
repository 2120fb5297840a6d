"""Configuration files: ``glslx.toml`` or ``[tool.glslx]`` in ``pyproject.toml``.

For each checked file the nearest configuration walking up from the file's
directory wins; in one directory ``glslx.toml`` comes before
``pyproject.toml``, and a ``pyproject.toml`` without ``[tool.glslx]`` is
passed over.  Keys (``glslx.toml`` at the top level)::

    select = ["ALL"]                  # codes, prefixes, names (see glslx.rules.selection)
    extend-select = ["W007"]          # added (W007 is opt-in: only a selector turns it on)
    ignore = ["W007"]
    output-format = "full"            # full concise json json-lines sarif github
    fail-on = "warning"               # error warning note
    programs = [{ name = "lambert", files = ["lambert.vert", "lambert.frag"] }]
    exclude = [".git", "node_modules"]  # what `glslx check DIR` skips (replaces the default list)
    extend-exclude = ["generated/"]     # skipped as well (see glslx.discover)
    default-version = "110"           # files without #version (see glslx.source_options)
    defines = ["USE_MAP", "NUM_LIGHTS=3"]   # or a table: { NUM_LIGHTS = 3 }
    include-dirs = ["shaders/include"]
    prelude = ["shaders/prefix.glsl"]

    [per-file-ignores]
    "legacy/*.frag" = ["W001", "bool-uniform"]

    [per-file-options]
    "webgl/*" = { default-version = "100", defines = ["WEBGL"] }

    [variants]                        # check every file under each macro set
    plain = []
    mapped = ["USE_MAP", "NUM_LIGHTS=2"]

Globs in ``per-file-ignores`` and files in ``programs`` are relative to the
configuration's directory.  A configuration that cannot be read or breaks
these rules raises :class:`ConfigError` (the command line exits 2).
"""

from __future__ import annotations

import os

from .records import record

OUTPUT_FORMATS = ("full", "concise", "json", "json-lines", "sarif", "github")
FAIL_ON = ("error", "warning", "note")
FILE_NAMES = ("glslx.toml", "pyproject.toml")
KEYS = ("select", "extend-select", "ignore", "per-file-ignores", "output-format", "fail-on", "programs",
        "exclude", "extend-exclude")
#: How sources are read (glslx.source_options), also per glob in ``per-file-options``.
SOURCE_KEYS = ("default-version", "defines", "include-dirs", "prelude")
KEYS += SOURCE_KEYS + ("per-file-options", "variants")
KEYS += ("cache-dir",)


class ConfigError(Exception):
    """A configuration file that cannot be used (exit 2)."""


@record(frozen=True)
class Program:
    """A program: shader files linked together (paths relative to the configuration)."""

    name: str
    files: tuple[str, ...]


@record(frozen=True)
class Config:
    """One configuration file's settings; ``path`` None is the built-in default."""

    path: str | None = None
    select: tuple[str, ...] | None = None
    extend_select: tuple[str, ...] = ()
    ignore: tuple[str, ...] = ()
    per_file_ignores: tuple[tuple[str, tuple[str, ...]], ...] = ()
    output_format: str | None = None
    fail_on: str | None = None
    programs: tuple[Program, ...] = ()
    exclude: tuple[str, ...] | None = None
    extend_exclude: tuple[str, ...] = ()
    #: the SOURCE_KEYS settings, validated (see :func:`source_settings`)
    sources: dict | None = None
    #: (glob, source settings) of ``per-file-options``
    per_file_options: tuple[tuple[str, dict], ...] = ()
    #: ``variants``: glslx.variants.Variant records
    variants: tuple = ()
    #: ``cache-dir``: where ``glslx check`` keeps its results (glslx.cache), relative to the configuration
    cache_dir: str | None = None

    @property
    def directory(self) -> str:
        """Where relative globs and program files start from."""
        return os.path.dirname(self.path) if self.path else os.curdir

    def program_paths(self, program: Program) -> list[str]:
        """The files of ``program`` as paths usable from the current directory."""
        return [os.path.normpath(os.path.join(self.directory, name)) for name in program.files]


DEFAULT = Config()


def _toml():
    """The TOML reader, imported when a configuration file is found."""
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib
    return tomllib


def _read_toml(path: str) -> dict:
    tomllib = _toml()
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle)
    except OSError as error:
        raise ConfigError(f"cannot read {path}: {error.strerror or error}") from None
    except tomllib.TOMLDecodeError as error:
        raise ConfigError(f"{path} is not valid TOML: {error}") from None


def _mentions_glslx(path: str) -> bool:
    """Whether the file's text contains ``glslx`` at all: a ``[tool.glslx]``
    table, dotted ``tool.glslx`` keys or a ``glslx = {...}`` inline table."""
    try:
        with open(path, "rb") as handle:
            return b"glslx" in handle.read()
    except OSError:
        return True  # let the reader report it


def settings_in(path: str) -> dict | None:
    """The glslx table of a configuration file; None for a ``pyproject.toml`` without one."""
    if os.path.basename(path) == "pyproject.toml" and not _mentions_glslx(path):
        return None  # not ours: no need to parse (or to import the TOML reader)
    data = _read_toml(path)
    if os.path.basename(path) == "pyproject.toml":
        tool = data.get("tool", {})
        if not isinstance(tool, dict) or "glslx" not in tool:
            return None
        settings = tool["glslx"]
        if not isinstance(settings, dict):
            raise ConfigError(f"{path}: [tool.glslx] must be a table")
        return settings
    return data


def load(path: str) -> Config:
    """Read and validate one configuration file (``pyproject.toml`` without
    ``[tool.glslx]`` gives the defaults)."""
    settings = settings_in(path)
    return parse(settings or {}, path)


def parse(settings: dict, path: str = "<config>") -> Config:
    """Validate the glslx table ``settings`` read from ``path``."""
    where = "[tool.glslx]" if os.path.basename(path) == "pyproject.toml" else ""
    prefix = f"{path}{' ' + where if where else ''}"
    for key in settings:
        if key not in KEYS:
            import difflib

            close = difflib.get_close_matches(key, KEYS, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else f"; known keys: {', '.join(KEYS)}"
            raise ConfigError(f"{prefix}: unknown key {key!r}{hint}")

    def strings(key: str) -> tuple[str, ...] | None:
        if key not in settings:
            return None
        value = settings[key]
        if not isinstance(value, list) or not all(isinstance(item, str) for item in value):
            raise ConfigError(f"{prefix}: {key} must be a list of strings")
        return tuple(value)

    def choice(key: str, allowed: tuple[str, ...]) -> str | None:
        if key not in settings:
            return None
        value = settings[key]
        if value not in allowed:
            raise ConfigError(f"{prefix}: {key} must be one of {', '.join(allowed)}, not {value!r}")
        return value

    per_file = settings.get("per-file-ignores", {})
    if not isinstance(per_file, dict):
        raise ConfigError(f"{prefix}: per-file-ignores must be a table of glob = [codes]")
    ignores = []
    for glob, codes in per_file.items():
        if not isinstance(codes, list) or not all(isinstance(code, str) for code in codes):
            raise ConfigError(f"{prefix}: per-file-ignores.{glob!r} must be a list of codes")
        ignores.append((glob, tuple(codes)))
    return Config(
        path=path,
        select=strings("select"),
        extend_select=strings("extend-select") or (),
        ignore=strings("ignore") or (),
        per_file_ignores=tuple(ignores),
        output_format=choice("output-format", OUTPUT_FORMATS),
        fail_on=choice("fail-on", FAIL_ON),
        programs=_programs(settings.get("programs", []), prefix),
        exclude=strings("exclude"),
        extend_exclude=strings("extend-exclude") or (),
        sources=source_settings(settings, prefix),
        per_file_options=_per_file_options(settings.get("per-file-options", {}), prefix),
        variants=_variants(settings.get("variants", {}), prefix),
        cache_dir=_cache_dir(settings.get("cache-dir"), prefix),
    )


def _cache_dir(value: object, prefix: str) -> str | None:
    if value is not None and (not isinstance(value, str) or not value):
        raise ConfigError(f"{prefix}: cache-dir must be a directory name (a non-empty string)")
    return value


def _variants(value: object, prefix: str) -> tuple:
    from .source_options import OptionError
    from .variants import from_table

    try:
        return tuple(from_table(value, prefix))
    except OptionError as error:
        raise ConfigError(str(error)) from None


def source_settings(table: dict, prefix: str) -> dict:
    """The SOURCE_KEYS of ``table``, checked: ``default-version`` a string
    or integer, ``defines`` a list of ``NAME[=VALUE]`` strings or a table
    of values, ``include-dirs`` and ``prelude`` lists of paths."""
    out: dict = {}
    if "default-version" in table:
        value = table["default-version"]
        if not isinstance(value, (str, int)) or isinstance(value, bool):
            raise ConfigError(f"{prefix}: default-version must be a version such as \"100\" or \"120\"")
        out["default-version"] = str(value)
    if "defines" in table:
        value = table["defines"]
        if isinstance(value, dict):
            items = []
            for name, item in value.items():
                if isinstance(item, bool) or not isinstance(item, (str, int, float)):
                    raise ConfigError(f"{prefix}: defines.{name} must be a string or a number")
                items.append(f"{name}={item}")
            out["defines"] = tuple(items)
        elif isinstance(value, list) and all(isinstance(item, str) for item in value):
            out["defines"] = tuple(value)
        else:
            raise ConfigError(f"{prefix}: defines must be a list of \"NAME[=VALUE]\" or a table NAME = VALUE")
    for key in ("include-dirs", "prelude"):
        if key in table:
            value = table[key]
            if not isinstance(value, list) or not all(isinstance(item, str) and item for item in value):
                raise ConfigError(f"{prefix}: {key} must be a list of paths")
            out[key] = tuple(value)
    return out


def _per_file_options(value: object, prefix: str) -> tuple[tuple[str, dict], ...]:
    if not isinstance(value, dict):
        raise ConfigError(f"{prefix}: per-file-options must be a table of glob = {{ default-version = ..., ... }}")
    out = []
    for glob, table in value.items():
        where = f"{prefix}: per-file-options.{glob!r}"
        if not isinstance(table, dict):
            raise ConfigError(f"{where} must be a table of {', '.join(SOURCE_KEYS)}")
        unknown = sorted(set(table) - set(SOURCE_KEYS))
        if unknown:
            raise ConfigError(f"{where}: unknown key {unknown[0]!r} (use {', '.join(SOURCE_KEYS)})")
        out.append((glob, source_settings(table, where)))
    return tuple(out)


def _programs(value: object, prefix: str) -> tuple[Program, ...]:
    if not isinstance(value, list):
        raise ConfigError(f"{prefix}: programs must be a list of tables {{ name = ..., files = [...] }}")
    programs: list[Program] = []
    names: set[str] = set()
    for index, item in enumerate(value):
        where = f"{prefix}: programs[{index}]"
        if not isinstance(item, dict):
            raise ConfigError(f"{where} must be a table {{ name = ..., files = [...] }}")
        unknown = sorted(set(item) - {"name", "files"})
        if unknown:
            raise ConfigError(f"{where}: unknown key {unknown[0]!r} (a program has `name` and `files`)")
        name, files = item.get("name"), item.get("files")
        if not isinstance(name, str) or not name.strip():
            raise ConfigError(f"{where}: `name` must be a non-empty string")
        if name in names:
            raise ConfigError(f"{where}: the program name {name!r} is used twice")
        if not isinstance(files, list) or not files or not all(isinstance(f, str) and f for f in files):
            raise ConfigError(f"{where} ({name}): `files` must be a non-empty list of file names")
        if len(set(files)) != len(files):
            raise ConfigError(f"{where} ({name}): a file is listed twice")
        names.add(name)
        programs.append(Program(name, tuple(files)))
    return tuple(programs)


class ConfigFinder:
    """Finds (and caches) the nearest configuration of each directory."""

    def __init__(self) -> None:
        self._by_directory: dict[str, Config] = {}
        self._loaded: dict[str, Config] = {}

    def for_file(self, path: str) -> Config:
        """The configuration that governs ``path`` (a file that may not exist)."""
        return self.for_directory(os.path.dirname(os.path.abspath(path)))

    def for_directory(self, directory: str) -> Config:
        directory = os.path.abspath(directory)
        visited: list[str] = []
        config = DEFAULT
        current = directory
        while True:
            if current in self._by_directory:
                config = self._by_directory[current]
                break
            visited.append(current)
            found = self._config_in(current)
            if found is not None:
                config = found
                break
            parent = os.path.dirname(current)
            if parent == current:
                break
            current = parent
        for seen in visited:
            self._by_directory[seen] = config
        return config

    def _config_in(self, directory: str) -> Config | None:
        for name in FILE_NAMES:
            candidate = os.path.join(directory, name)
            if not os.path.isfile(candidate):
                continue
            if candidate not in self._loaded:
                settings = settings_in(candidate)
                if settings is None:
                    continue
                self._loaded[candidate] = parse(settings, _shown(candidate))
            return self._loaded[candidate]
        return None


def _shown(path: str) -> str:
    """``path`` relative to the current directory when it is below it."""
    relative = os.path.relpath(path)
    return path if relative.startswith("..") else relative
