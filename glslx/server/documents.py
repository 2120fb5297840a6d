"""The open documents and the programs they form.

A document's program is found as ``glslx check`` finds it
(:func:`glslx.link.grouping.group_files`: same stem, or the configuration's
``programs`` table); the program's other stages are taken from the open
documents when they are open (their unsaved text) and from disk otherwise.
Diagnostics come from the same :func:`glslx.checking.check_files` as the
command line, with the nearest ``glslx.toml``/``pyproject.toml`` deciding
the selection of each file.
"""

from __future__ import annotations

import argparse
import os
from urllib.parse import quote, unquote, urlparse

from ..records import field, record
from ..stages import stage_from_filename


def uri_to_path(uri: str) -> str:
    parsed = urlparse(uri)
    if parsed.scheme != "file":
        return uri
    return os.path.normpath(unquote(parsed.path))


def path_to_uri(path: str) -> str:
    return "file://" + quote(os.path.abspath(path))


@record(eq=False)
class Document:
    uri: str
    path: str
    text: str
    version: int | None = None
    stage: str | None = None


@record(eq=False)
class ProgramView:
    """One program as the features see it: a front end per stage, by path."""

    paths: list[str]
    fronts: dict = field(default_factory=dict)  # path -> FrontEnd
    texts: dict = field(default_factory=dict)   # path -> text
    lines: dict = field(default_factory=dict)   # path -> positions.Lines, made on first use

    @property
    def program(self):
        """The :class:`glslx.program.Program` of these front ends (each
        document's is read once and kept while its text is unchanged)."""
        from ..program import Program

        return Program.from_shaders(self.fronts.values(), align=False)


def _settings_args() -> argparse.Namespace:
    return argparse.Namespace(select=None, extend_select=[], ignore=[], per_file_ignores=[], isolated=False,
                              config=None)


class Workspace:
    """The open documents, their programs and their diagnostics."""

    def __init__(self) -> None:
        from ..cli import CheckSettings

        self.documents: dict[str, Document] = {}
        self.settings = CheckSettings(_settings_args())
        self._fronts: dict[tuple[str, str, str], object] = {}

    # -- documents --------------------------------------------------------
    def open(self, uri: str, text: str, version: int | None = None, language_stage: str | None = None) -> Document:
        path = uri_to_path(uri)
        stage = stage_from_filename(path) or language_stage or "fragment"
        document = Document(uri, path, text, version, stage)
        self.documents[uri] = document
        return document

    def change(self, uri: str, text: str, version: int | None = None) -> None:
        document = self.documents.get(uri)
        if document is None:
            self.open(uri, text, version)
        else:
            document.text, document.version = text, version

    def close(self, uri: str) -> None:
        self.documents.pop(uri, None)

    def by_path(self, path: str) -> Document | None:
        key = os.path.normcase(os.path.abspath(path))
        for document in self.documents.values():
            if os.path.normcase(os.path.abspath(document.path)) == key:
                return document
        return None

    # -- programs ---------------------------------------------------------
    def _config_for(self, path: str):
        from ..cli import UsageError

        try:
            return self.settings.config_for(path)
        except UsageError:
            from ..config import DEFAULT

            return DEFAULT

    def program_members(self, uri: str) -> list[tuple[str, str, str]]:
        """``(path, text, stage)`` of every stage of ``uri``'s program, ``uri`` first."""
        from ..link.grouping import group_files

        document = self.documents[uri]
        (group,) = group_files([(document.path, document.stage)], config_for=self._config_for) or [None]
        members = [(document.path, document.text, document.stage)]
        for path, stage in (group.partners if group is not None else []):
            if not stage:
                continue
            open_document = self.by_path(path)
            if open_document is not None:
                members.append((open_document.path, open_document.text, stage))
                continue
            try:
                with open(path, "rb") as handle:
                    members.append((path, handle.read().decode("utf-8", errors="surrogateescape"), stage))
            except OSError:
                continue
        return members

    def _front(self, path: str, text: str, stage: str):
        from ..program import read_shader_bytes

        key = (path, stage, text)
        front = self._fronts.get(key)
        if front is None:
            if len(self._fronts) > 64:
                self._fronts.clear()
            front = read_shader_bytes(path, text.encode("utf-8", errors="surrogateescape"), stage)
            self._fronts[key] = front
        return front

    def program(self, uri: str) -> ProgramView:
        members = self.program_members(uri)
        view = ProgramView([path for path, _, _ in members])
        for path, text, stage in members:
            view.fronts[path] = self._front(path, text, stage)
            view.texts[path] = text
        return view

    def diagnostics(self, uri: str) -> dict[str, list]:
        """The diagnostics of every file of ``uri``'s program, by path, as
        ``glslx check`` reports them on the program's files."""
        from ..checking import check_files
        from ..cli import UsageError

        members = self.program_members(uri)
        inputs = [(path, text.encode("utf-8", errors="surrogateescape"), stage) for path, text, stage in members]

        def selection_for(path: str):
            try:
                return self.settings.selection_for(path)
            except UsageError:
                from ..rules.selection import Selection

                return Selection.build().for_path(path)

        reports = check_files(inputs, selection_for, one_program=len(inputs) > 1)
        found: dict[str, list] = {path: [] for path, _, _ in members}
        for report in reports:
            found.setdefault(report.path, []).extend(report.diagnostics)
        return found
