"""Built-in synthetic BOP-H3-like datasets (``synth_hopev2``, ``synth_handal``, ``synth_hot3d``).

``pipeline.synth.generate.build_dataset(synth_cfg, root)`` writes a full BOP scenewise dataset
rendered by exact ray casting (``pipeline.render.raycast``); ``procedural`` makes the objects
and textures, ``gt`` computes masks / scene_gt_info / COCO GT the way the BOP toolkit does.
"""
