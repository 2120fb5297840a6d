"""One rewrite per module; :data:`glslx.translate.pipeline.PIPELINE` orders them.

A rewrite is ``rewrite(stage: StageContext, program: ProgramContext) -> None``:
it reads ``stage.unit`` and ``stage.analysis`` and records edits on the
original text, header declarations and manifest entries in the contexts
(it needs to do more than return edits: declarations and interface entries
come with most replacements).
"""
