"""The files the stages hand to each other, one module per artifact: what is in them.

- ``onboarding_masks``: the onboarding masks PNGs (``onboard_masks`` -> ``fit_gaussians``);
- ``gaussians``: the 3DGS ``.ply`` of a fitted object (``fit_gaussians`` ->
  ``render_templates``);
- ``templates``: template views + ``poses.json`` (``render_templates`` ->
  ``describe_templates``);
- ``descriptors``: the template descriptor parquet (``describe_templates`` -> ``match``);
- ``proposals``: the proposals parquet per scene (``propose`` -> ``match``, ``compare``).

The BOP files (datasets, results) are ``pipeline.bop.io``'s and ``pipeline.metrics.results``';
the scores are ``pipeline.metrics.evaluate``'s. Import the submodules directly: this package
imports nothing, so that a reader of one format does not load the others' dependencies.
"""
