"""``glslx server`` latency: first diagnostics of a cold server, and a change round trip.

On the lecture program (``corpus/lambert/lambert.vert``, its ``lambert.frag``
found on disk and linked), with pygls's client over stdio:

* **cold**: a new ``python -m glslx server`` process; the time from starting
  the process to the first ``publishDiagnostics`` for the opened file (the
  process start-up, ``initialize`` and the first check), and from
  ``didOpen`` to it; median of ``COLD_RUNS`` processes;
* **change**: on a warm server, ``didChange`` (the whole text, one comment
  edited) to the ``publishDiagnostics`` of that version, with the default
  debounce (the server waits that long for more typing) and with the
  debounce off; median and max of ``CHANGES`` changes.

Compiled bytecode is allowed and kept in a temporary ``PYTHONPYCACHEPREFIX``
for the server processes, with one warm-up process not counted, as for an
installed package (pip compiles on install); otherwise each cold start would
also compile every module from source.

No timing is asserted anywhere; the numbers go to the ``server`` section of
RESULTS.md:

    .venv/bin/python benchmarks/server_latency.py
"""

from __future__ import annotations

import asyncio
import os
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

from lsprotocol import types as lsp
from pygls.lsp.client import LanguageClient

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).parent))

from parse import write_results_section  # noqa: E402

from glslx.server.documents import path_to_uri  # noqa: E402
from glslx.server.lsp import DEBOUNCE_S  # noqa: E402

PROGRAM = ROOT / "corpus" / "lambert" / "lambert.vert"
COLD_RUNS = 5
CHANGES = 20


ENV = dict(os.environ)
ENV.pop("PYTHONDONTWRITEBYTECODE", None)
ENV["PYTHONPATH"] = str(ROOT)


async def session(debounce: float | None, changes: int) -> dict:
    client = LanguageClient("glslx-bench", "1")
    published: dict[int | None, float] = {}
    waiting: dict = {}

    @client.feature(lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
    def _published(params: lsp.PublishDiagnosticsParams):
        published[params.version] = time.perf_counter()
        event = waiting.pop(params.version, None)
        if event is not None:
            event.set()

    uri = path_to_uri(str(PROGRAM))
    text = PROGRAM.read_text()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    await client.start_io(sys.executable, "-m", "glslx", "server", cwd=str(ROOT), env=ENV)
    options = {} if debounce is None else {"debounce": debounce}
    await client.initialize_async(lsp.InitializeParams(capabilities=lsp.ClientCapabilities(),
                                                       initialization_options=options))
    client.initialized(lsp.InitializedParams())
    event = waiting[1] = asyncio.Event()
    opened = time.perf_counter()
    client.text_document_did_open(lsp.DidOpenTextDocumentParams(lsp.TextDocumentItem(uri, "glsl", 1, text)))
    await asyncio.wait_for(event.wait(), 30)
    result = {"cold_s": published[1] - started, "open_s": published[1] - opened, "changes": []}
    for version in range(2, 2 + changes):
        event = waiting[version] = asyncio.Event()
        sent = time.perf_counter()
        client.text_document_did_change(lsp.DidChangeTextDocumentParams(
            lsp.VersionedTextDocumentIdentifier(version=version, uri=uri),
            [lsp.TextDocumentContentChangeWholeDocument(text.replace("// lambert.vert", f"// edit {version}"))]))
        await asyncio.wait_for(event.wait(), 30)
        result["changes"].append(published[version] - sent)
    await client.shutdown_async(None)
    client.exit(None)
    await client.stop()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    result["cpu_s"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return result


def ms(seconds: float) -> str:
    return f"{seconds * 1000:.0f}"


async def measure() -> dict:
    await session(None, 0)  # warm-up: writes the bytecode cache
    cold = [await session(None, 0) for _ in range(COLD_RUNS)]
    warm_default = await session(None, CHANGES)
    warm_zero = await session(0.0, CHANGES)
    return {
        "cold": statistics.median(r["cold_s"] for r in cold),
        "cold_max": max(r["cold_s"] for r in cold),
        "open": statistics.median(r["open_s"] for r in cold),
        "cold_cpu": statistics.median(r["cpu_s"] for r in cold),
        "change_default": statistics.median(warm_default["changes"]),
        "change_default_max": max(warm_default["changes"]),
        "change_zero": statistics.median(warm_zero["changes"]),
        "change_zero_max": max(warm_zero["changes"]),
    }


#: What a cold start imports, each measured alone in a new process (CPU, min of IMPORT_RUNS).
IMPORTS = (("bare Python (`-c pass`)", "pass"), ("`import lsprotocol.types`", "import lsprotocol.types"),
           ("`import pygls.lsp.server`", "import pygls.lsp.server"),
           ("`import glslx.server.lsp` (all the server imports)", "import glslx.server.lsp"))
IMPORT_RUNS = 5


def import_costs() -> list[tuple[str, float]]:
    import subprocess

    out = []
    for label, code in IMPORTS:
        subprocess.run([sys.executable, "-c", code], env=ENV, check=True)  # byte code written
        times = []
        for _ in range(IMPORT_RUNS):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            subprocess.run([sys.executable, "-c", code], env=ENV, check=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            times.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
        out.append((label, min(times)))
    return out


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="glslx-pycache-") as cache:
        ENV["PYTHONPYCACHEPREFIX"] = cache
        r = asyncio.run(measure())
        imports = import_costs()
    body = (
        "## Language server latency (`benchmarks/server_latency.py`)\n\n"
        f"The lecture program (`corpus/lambert/lambert.vert`, `lambert.frag` linked from disk), pygls's client "
        f"over stdio, this machine (2 shared cores; load average {os.getloadavg()[0]:.1f} at the end), "
        f"bytecode cached as for an installed package.\n\n"
        "| measurement | median (ms) | max (ms) |\n|---|---:|---:|\n"
        f"| cold: process start to first diagnostics ({COLD_RUNS} processes) | {ms(r['cold'])} | {ms(r['cold_max'])} |\n"
        f"| cold: `didOpen` to first diagnostics | {ms(r['open'])} | |\n"
        f"| cold: CPU time of the whole server process (start, first check, shutdown) | {ms(r['cold_cpu'])} | |\n"
        f"| change round trip, debounce {DEBOUNCE_S * 1000:.0f} ms ({CHANGES} changes) | "
        f"{ms(r['change_default'])} | {ms(r['change_default_max'])} |\n"
        f"| change round trip, debounce off ({CHANGES} changes) | {ms(r['change_zero'])} | {ms(r['change_zero_max'])} |\n\n"
        "\nWhere a cold start's CPU goes: each import alone in a new process, CPU time (user + system), "
        f"min of {IMPORT_RUNS}:\n\n| import | CPU (ms) |\n|---|---:|\n"
        + "".join(f"| {label} | {ms(seconds)} |\n" for label, seconds in imports)
        + "\nGoals (issue 16): first diagnostics of a cold server within 1 s, a change within 200 ms. "
        "Most of a cold start is importing lsprotocol's types: pygls needs them to read the first message, "
        "and building its attrs classes is the cost (byte code is already cached), so neither lazy imports "
        "in glslx nor precompiled glslx data reach it; glslx's own imports are the difference between the "
        "last two rows. Wall times on a loaded machine are several times the CPU time.\n"
    )
    write_results_section("server", body)
    print(body)


if __name__ == "__main__":
    main()
