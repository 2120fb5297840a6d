"""``glslx bench``: the speed and the accuracy of shading methods.

The lecture's three ways to light a tessellated surface trade speed for
accuracy: flat shading ("a normal for each facet ... an angular, gem-like
appearance, unless we use a very large number of very small polygons"),
Gouraud / smooth shading ("lighting computations at each vertex ... then
interpolate colors") and Phong interpolation ("we interpolate normals, and
then do the lighting computations at the fragment level").  This package
renders each of them, with a Blinn-Phong specular model as a fourth, over
the lecture's shapes at several tessellations on several back ends, and
measures each image against the exact surface lit per pixel:

* :mod:`.methods` -- the four methods as GLSL 1.10 programs;
* :mod:`.shapes` -- analytic shapes and their tessellations, bench scenes;
* :mod:`.reference` -- the exact image (ray casting in float64);
* :mod:`.metrics` -- error metrics, the Pareto front, the tolerance answer;
* :mod:`.run` -- the benchmark loop, CSV / JSON;
* :mod:`.charts` -- the matplotlib charts (Agg);
* :mod:`.stability` -- scenes where a method is known to break;
* :mod:`.cli` -- ``glslx bench``.

Importing this package imports nothing heavy; the modules import numpy.
"""
