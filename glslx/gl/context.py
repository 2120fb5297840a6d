"""A headless OpenGL core context through EGL (moderngl).

``moderngl.create_standalone_context(backend="egl", require=330)`` needs no
display: on a plain machine it is Mesa llvmpipe, on a GPU machine the
vendor's EGL driver.  One context serves a whole process
(:func:`shared_context`): creating one costs tens of milliseconds and
drivers limit how many may exist.
"""

from __future__ import annotations

import os

#: The lowest core version the translations target (GLSL 3.30 core).
REQUIRED_VERSION = 330

_SHARED = {}


class NoGLContext(RuntimeError):
    """No headless GL context could be created here."""


def create_context(require: int = REQUIRED_VERSION):
    """A new standalone EGL context of at least GL ``require`` (330 = 3.3)."""
    import moderngl

    backend = os.environ.get("GLSLX_GL_BACKEND", "egl")
    try:
        return moderngl.create_standalone_context(backend=backend, require=require)
    except Exception as error:  # moderngl raises plain Exceptions for EGL failures
        raise NoGLContext(f"cannot create a headless GL {require // 100}.{require // 10 % 10} context "
                          f"({backend}): {error}") from error


def shared_context(require: int = REQUIRED_VERSION):
    """The process's one context (created on first use)."""
    ctx = _SHARED.get("ctx")
    if ctx is None or ctx.version_code < require:
        ctx = _SHARED["ctx"] = create_context(require)
    return ctx


def renderer(ctx) -> str:
    """``GL_RENDERER`` (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)")."""
    return str(ctx.info.get("GL_RENDERER", "unknown"))


def describe(ctx) -> str:
    """One line naming the driver: renderer, vendor and GL version."""
    info = ctx.info
    return f"{info.get('GL_RENDERER')} / {info.get('GL_VENDOR')} / GL {info.get('GL_VERSION')}"


def glsl_target(ctx) -> str:
    """The translation target for this context: "330 core", "410 core" or
    "450 core" (the highest the context supports)."""
    code = ctx.version_code
    if code >= 450:
        return "450 core"
    if code >= 410:
        return "410 core"
    return "330 core"
