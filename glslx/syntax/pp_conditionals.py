"""Conditional compilation: ``#if #ifdef #ifndef #elif #else #endif``.

GLSL 1.10 §3.3: "#if, #ifdef, #ifndef, #else, #elif, and #endif are defined
to operate as is standard for C++ preprocessors."  As in C, an ``#elif``
expression is evaluated only when no earlier group of its ``#if`` was taken
and the enclosing group is active; inside a skipped group only the nesting of
conditionals is tracked.
"""

from __future__ import annotations

from ..records import record
from ..source import Span
from .pp_lexer import Tok
from .pp_macros import LimitExceeded


@record
class _Group:
    span: Span  # the opening directive
    parent_active: bool
    taken: bool  # some group of this #if was (or, when skipped, counts as) taken
    seen_else: bool = False
    active: bool = False


class ConditionalStack:
    def __init__(self, pp):
        self.pp = pp
        self.groups: list[_Group] = []
        self.active = True

    def handle(self, tokens: list[Tok], span: Span) -> None:
        name = tokens[0].text
        getattr(self, "_" + name)(tokens, span)

    def _push(self, span: Span, value_fn) -> None:
        if len(self.groups) >= self.pp.limits.max_if_depth:
            raise LimitExceeded("P072", f"`#if` groups nest deeper than {self.pp.limits.max_if_depth}", span)
        if not self.active:
            self.groups.append(_Group(span, False, True))
            return
        value = bool(value_fn())
        self.groups.append(_Group(span, True, value, active=value))
        self.active = value

    def _if(self, tokens, span):
        self._push(span, lambda: self.pp.evaluate_condition(tokens[1:], span))

    def _ifdef(self, tokens, span):
        self._push(span, lambda: self._defined(tokens, span, "#ifdef"))

    def _ifndef(self, tokens, span):
        self._push(span, lambda: not self._defined(tokens, span, "#ifndef"))

    def _defined(self, tokens: list[Tok], span: Span, what: str) -> bool:
        if len(tokens) < 2 or tokens[1].kind != "id":
            self.pp.error("P010", span, f"{what} needs a macro name", help=f"write `{what} NAME`")
            return False
        if len(tokens) > 2:
            self._extra(tokens[2:], what)
        return tokens[1].text in self.pp.macros

    def _extra(self, extra: list[Tok], what: str) -> None:
        span = self.pp.span(extra[0].start, extra[-1].end)
        self.pp.warning("P021", span, f"extra tokens at the end of {what}", help="remove them or turn them into a comment")

    def _top(self, what: str, span: Span) -> _Group | None:
        if not self.groups:
            self.pp.error("P031", span, f"{what} without #if", help=f"remove the {what} or add the missing #if")
            return None
        return self.groups[-1]

    def _elif(self, tokens, span):
        group = self._top("#elif", span)
        if group is None:
            return
        if group.seen_else:
            self.pp.error("P032", span, "#elif after #else", help="move the #elif before the #else")
            group.active = False
        elif group.parent_active and not group.taken:
            value = self.pp.evaluate_condition(tokens[1:], span)
            group.taken = value
            group.active = value
        else:
            group.active = False
        self.active = group.active

    def _else(self, tokens, span):
        group = self._top("#else", span)
        if group is None:
            return
        if len(tokens) > 1 and group.parent_active:
            self._extra(tokens[1:], "#else")
        if group.seen_else:
            self.pp.error("P032", span, "#else after #else", help="remove the second #else")
            group.active = False
        else:
            group.seen_else = True
            group.active = group.parent_active and not group.taken
            group.taken = True
        self.active = group.active

    def _endif(self, tokens, span):
        group = self._top("#endif", span)
        if group is None:
            return
        if len(tokens) > 1 and group.parent_active:
            self._extra(tokens[1:], "#endif")
        self.groups.pop()
        self.active = group.parent_active

    def report_unterminated(self) -> None:
        for group in self.groups[:20]:
            self.pp.error("P030", group.span, "unterminated conditional: #if without #endif", help="add the missing #endif")
