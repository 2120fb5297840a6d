"""The pygls wiring of ``glslx server``.

Diagnostics are published on open and save at once and on change after a
debounce (:data:`DEBOUNCE_S`, or ``initializationOptions.debounce`` in
seconds), for every open file of the changed document's program.  The
configuration (``glslx.toml``/``[tool.glslx]``) is read again on every save.
"""

from __future__ import annotations

import asyncio

from lsprotocol import types as lsp
from pygls.lsp.server import LanguageServer

from ..about import __version__
from . import features
from .documents import Workspace
from .positions import Lines

DEBOUNCE_S = 0.15

_LANGUAGE_STAGES = {"vert": "vertex", "frag": "fragment", "geom": "geometry", "comp": "compute",
                    "tesc": "tess_control", "tese": "tess_evaluation"}


class GlslxServer(LanguageServer):
    def __init__(self) -> None:
        super().__init__("glslx", __version__, text_document_sync_kind=lsp.TextDocumentSyncKind.Incremental)
        self.glslx = Workspace()
        self.debounce = DEBOUNCE_S
        self.pending: dict[str, asyncio.TimerHandle] = {}
        self.last: dict[str, list] = {}  # path -> glslx diagnostics last published

    # -- diagnostics ----------------------------------------------------------
    def lines_of(self, path: str, text: str) -> Lines:
        return Lines(text)

    def publish(self, uri: str) -> None:
        self.pending.pop(uri, None)
        if uri not in self.glslx.documents:
            return
        found = self.glslx.diagnostics(uri)
        for path, diagnostics in found.items():
            document = self.glslx.by_path(path)
            if document is None:
                continue
            self.last[document.path] = diagnostics
            lines = Lines(document.text)
            items = [features.to_lsp_diagnostic(d, lines, self.lines_of) for d in diagnostics]
            self.text_document_publish_diagnostics(
                lsp.PublishDiagnosticsParams(document.uri, items, version=document.version))

    def schedule(self, uri: str) -> None:
        handle = self.pending.pop(uri, None)
        if handle is not None:
            handle.cancel()
        loop = asyncio.get_running_loop()
        self.pending[uri] = loop.call_later(self.debounce, self.publish, uri)

    def sync(self, uri: str) -> None:
        document = self.workspace.get_text_document(uri)
        self.glslx.change(uri, document.source, document.version)

    def view(self, uri: str):
        self.sync(uri)
        return self.glslx.program(uri), self.glslx.documents[uri].path


server = GlslxServer()


@server.feature(lsp.INITIALIZE)
def _initialize(ls: GlslxServer, params: lsp.InitializeParams) -> None:
    options = params.initialization_options or {}
    if isinstance(options, dict) and isinstance(options.get("debounce"), (int, float)):
        ls.debounce = max(0.0, float(options["debounce"]))


@server.feature(lsp.TEXT_DOCUMENT_DID_OPEN)
def _did_open(ls: GlslxServer, params: lsp.DidOpenTextDocumentParams) -> None:
    item = params.text_document
    ls.glslx.open(item.uri, item.text, item.version, _LANGUAGE_STAGES.get(item.language_id))
    ls.publish(item.uri)


@server.feature(lsp.TEXT_DOCUMENT_DID_CHANGE)
def _did_change(ls: GlslxServer, params: lsp.DidChangeTextDocumentParams) -> None:
    ls.sync(params.text_document.uri)
    ls.schedule(params.text_document.uri)


@server.feature(lsp.TEXT_DOCUMENT_DID_SAVE)
def _did_save(ls: GlslxServer, params: lsp.DidSaveTextDocumentParams) -> None:
    from ..cli import CheckSettings
    from .documents import _settings_args

    ls.glslx.settings = CheckSettings(_settings_args())  # the configuration may have changed
    ls.sync(params.text_document.uri)
    ls.publish(params.text_document.uri)


@server.feature(lsp.TEXT_DOCUMENT_DID_CLOSE)
def _did_close(ls: GlslxServer, params: lsp.DidCloseTextDocumentParams) -> None:
    uri = params.text_document.uri
    document = ls.glslx.documents.get(uri)
    ls.glslx.close(uri)
    if document is not None:
        ls.last.pop(document.path, None)
    ls.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, []))


def _offset(view, path: str, position: lsp.Position) -> int:
    return Lines(view.texts[path]).offset(position.line, position.character)


@server.feature(lsp.TEXT_DOCUMENT_HOVER)
def _hover(ls: GlslxServer, params: lsp.HoverParams):
    view, path = ls.view(params.text_document.uri)
    return features.hover(view, path, _offset(view, path, params.position))


@server.feature(lsp.TEXT_DOCUMENT_DEFINITION)
def _definition(ls: GlslxServer, params: lsp.DefinitionParams):
    view, path = ls.view(params.text_document.uri)
    return features.definition(view, path, _offset(view, path, params.position)) or None


@server.feature(lsp.TEXT_DOCUMENT_REFERENCES)
def _references(ls: GlslxServer, params: lsp.ReferenceParams):
    view, path = ls.view(params.text_document.uri)
    return features.references(view, path, _offset(view, path, params.position),
                               params.context.include_declaration if params.context else True)


@server.feature(lsp.TEXT_DOCUMENT_COMPLETION, lsp.CompletionOptions(trigger_characters=["."]))
def _completion(ls: GlslxServer, params: lsp.CompletionParams):
    view, path = ls.view(params.text_document.uri)
    return features.completion(view, path, _offset(view, path, params.position))


@server.feature(lsp.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
def _symbols(ls: GlslxServer, params: lsp.DocumentSymbolParams):
    view, path = ls.view(params.text_document.uri)
    return features.document_symbols(view, path)


@server.feature(lsp.TEXT_DOCUMENT_SEMANTIC_TOKENS_FULL,
                lsp.SemanticTokensLegend(token_types=features.TOKEN_TYPES, token_modifiers=features.TOKEN_MODIFIERS))
def _tokens(ls: GlslxServer, params: lsp.SemanticTokensParams):
    view, path = ls.view(params.text_document.uri)
    return features.semantic_tokens(view, path)


@server.feature(lsp.TEXT_DOCUMENT_CODE_ACTION,
                lsp.CodeActionOptions(code_action_kinds=[lsp.CodeActionKind.QuickFix,
                                                         lsp.CodeActionKind.RefactorRewrite]))
def _code_actions(ls: GlslxServer, params: lsp.CodeActionParams):
    uri = params.text_document.uri
    view, path = ls.view(uri)
    lines = Lines(view.texts[path])
    start = lines.offset(params.range.start.line, params.range.start.character)
    end = lines.offset(params.range.end.line, params.range.end.character)
    found = ls.glslx.diagnostics(uri)  # fresh: the published ones may be a debounce behind
    actions = features.fix_actions(found, path, ls.lines_of, start, end)
    translation = features.translate_action(view)
    if translation is not None:
        actions.append(translation)
    return actions


def serve() -> None:
    server.start_io()
