"""Rendering: exact mesh ray casting (``raycast``) and template rendering.

Import submodules directly (``from pipeline.render.raycast import render_meshes``); this
package file stays import-light so that the weight-free path pulls in nothing extra.
"""
