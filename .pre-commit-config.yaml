# pre-commit hooks for glslx's own sources: `pre-commit install` once, then
# every commit is linted (and its imports sorted) as CI does before the tests.
# The ruff version matches the one pinned in pyproject.toml's test extra.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff
        args: [--fix]
  - repo: local
    hooks:
      # the bundled shaders stay clean of glslx's own errors
      - id: glslx-corpus
        name: glslx check (corpus/lambert)
        entry: glslx check corpus/lambert/lambert.vert corpus/lambert/lambert.frag
        language: system
        pass_filenames: false
        files: ^(glslx|grammar|corpus/lambert)/
