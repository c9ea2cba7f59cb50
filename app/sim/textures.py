"""Procedural textures, so scenes get visual variety without any downloaded asset.

pybullet maps a texture once over each face of a primitive, so repetition is baked
into the image: ``repeats`` tiles of the pattern across the texture.
"""

from __future__ import annotations

import numpy as np


def hex_to_rgb(color: str) -> tuple[int, int, int]:
    c = color.lstrip("#")
    return int(c[0:2], 16), int(c[2:4], 16), int(c[4:6], 16)


def hex_to_rgba01(color: str, alpha: float = 1.0) -> list[float]:
    r, g, b = hex_to_rgb(color)
    return [r / 255.0, g / 255.0, b / 255.0, alpha]


def make_texture(kind: str, color: str, color2: str, repeats: int, size: int = 64, seed: int = 0) -> np.ndarray:
    """An RGB uint8 image of ``kind`` with ``repeats`` periods across it."""
    a = np.array(hex_to_rgb(color), dtype=np.float32)
    b = np.array(hex_to_rgb(color2), dtype=np.float32)
    repeats = max(1, int(repeats))
    u, v = np.meshgrid(np.linspace(0, repeats, size, endpoint=False), np.linspace(0, repeats, size, endpoint=False))
    if kind == "checker":
        mix = ((np.floor(u) + np.floor(v)) % 2).astype(np.float32)
    elif kind == "stripes":
        mix = (np.floor(u * 2) % 2).astype(np.float32)
    elif kind == "tiles":
        fu, fv = u % 1.0, v % 1.0
        mix = ((fu < 0.06) | (fv < 0.06)).astype(np.float32)
    elif kind == "planks":
        fv = (v * 3) % 1.0
        row = np.floor(v * 3)
        fu = (u + 0.37 * row) % 1.0
        mix = ((fv < 0.07) | (fu < 0.02)).astype(np.float32) * 0.9
    elif kind == "noise":
        rng = np.random.default_rng(seed)
        coarse = rng.random((repeats * 4 + 1, repeats * 4 + 1)).astype(np.float32)
        idx = np.linspace(0, repeats * 4, size).astype(int)
        mix = coarse[np.ix_(idx, idx)] * 0.6 + rng.random((size, size)).astype(np.float32) * 0.4
    else:
        raise ValueError(f"unknown texture kind {kind!r}")
    img = a[None, None, :] * (1 - mix[..., None]) + b[None, None, :] * mix[..., None]
    return np.clip(img, 0, 255).astype(np.uint8)
