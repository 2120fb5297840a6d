# pre-commit hook: check GLSL shaders with glslx (stage from the file extension,
# settings from glslx.toml or [tool.glslx] in pyproject.toml).
- id: glslx
  name: glslx
  description: Check legacy GLSL shaders (preprocessor, syntax, semantics, lint rules).
  entry: glslx check
  language: python
  files: '(?i)\.((vert|vs|frag|fs|geom|gs|tesc|tese|comp)(\.glsl)?|vsh|vp|fsh|fp|gsh)$'
  types: [text]
  require_serial: false
