"""The three scene styles that stand in for the paper's datasets.

- ``train``: MP3D-like homes. Warm domestic colours, wooden and carpeted floors,
  moderate clutter, fairly wide doors and some loops between rooms.
- ``val``: HM3D-like homes, the evaluation domain: layouts the policy never saw,
  a cooler tiled look, about twice the clutter, narrower doorways, fewer loops (so
  more dead ends) and longer paths, the ways in which HM3D is harder than MP3D.
- ``transfer``: a Stata-Center-like office floor: long corridors lined with
  offices, an atrium with columns, concrete and saturated accent colours unlike
  both homes.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Style:
    name: str
    layout: str  # "house" (binary space partition) or "office" (corridors and offices)
    width_range: tuple[float, float]
    depth_range: tuple[float, float]
    min_room: float  # shortest side of a room, metres
    max_room_area: float  # rooms larger than this are split further
    corridor_prob: float  # chance a split carves a corridor strip instead of a plain wall
    corridor_width: tuple[float, float]
    door_width: tuple[float, float]
    loop_prob: float  # chance of a door beyond the spanning tree (loops; fewer loops, more dead ends)
    open_prob: float  # chance a door is a wide opening instead
    clutter_per_m2: float
    wall_height: float
    wall_thickness: float
    wall_colors: tuple[str, ...]
    floor_colors: tuple[str, ...]
    ceiling_colors: tuple[str, ...]
    furniture_colors: tuple[str, ...]
    wall_textures: tuple[str, ...]  # texture kinds, "" for plain
    floor_textures: tuple[str, ...]
    texture_contrast: float  # how far the second texture colour departs from the first
    geodesic_range: tuple[float, float]
    furniture_kinds: tuple[str, ...]


STYLES: dict[str, Style] = {
    "train": Style(
        name="train", layout="house", width_range=(9.0, 14.0), depth_range=(7.0, 11.0), min_room=2.6,
        max_room_area=16.0, corridor_prob=0.2, corridor_width=(1.3, 1.7), door_width=(1.0, 1.3),
        loop_prob=0.35, open_prob=0.15, clutter_per_m2=0.08, wall_height=2.5, wall_thickness=0.15,
        # MP3D spans many homes: mostly warm, but also greys, whites and a few cool rooms, so
        # a policy trained here learns geometry rather than one palette.
        wall_colors=("#d9cbb0", "#e6d8c3", "#cdbb9e", "#e8e0d0", "#d7c4a8", "#c9b79c", "#efe4cf", "#c8c8c4",
                     "#e4e4e0", "#b9c2c8", "#cfd8cc", "#d8c0c0"),
        floor_colors=("#8b5a2b", "#9c6b3c", "#7a4e2d", "#a0785a", "#6e4b33", "#8a8a86", "#b5aa98", "#5d6166"),
        ceiling_colors=("#f2efe8", "#ece6da", "#f7f7f7"),
        furniture_colors=("#5c3b24", "#7b4a2a", "#4a3526", "#8c6d4f", "#6b4f3a", "#a67b5b", "#3f2f25", "#5a6270",
                          "#8f3b2e", "#3d5a40"),
        wall_textures=("", "", "noise", "stripes"), floor_textures=("planks", "planks", "noise", "checker"),
        texture_contrast=0.18,
        geodesic_range=(1.0, 12.0),
        furniture_kinds=("table", "sofa", "bed", "shelf", "chair", "plant"),
    ),
    "val": Style(
        name="val", layout="house", width_range=(12.0, 17.0), depth_range=(9.0, 13.0), min_room=2.4,
        max_room_area=13.0, corridor_prob=0.3, corridor_width=(1.1, 1.4), door_width=(0.8, 1.0),
        loop_prob=0.12, open_prob=0.05, clutter_per_m2=0.17, wall_height=2.6, wall_thickness=0.15,
        wall_colors=("#a9c3d1", "#b7cbbf", "#9fb0bd", "#c4ccd6", "#a7b9a5", "#b5aec6", "#8fa6b2"),
        floor_colors=("#c9c9c9", "#9aa5ad", "#b0b7a4", "#d2cfc6", "#7f8c8d"),
        ceiling_colors=("#fafafa", "#e9eef2"),
        furniture_colors=("#2e4a62", "#c0392b", "#27ae60", "#f1c40f", "#8e44ad", "#ecf0f1", "#34495e", "#16a085"),
        wall_textures=("stripes", "tiles", "", "checker"), floor_textures=("tiles", "checker", "tiles"),
        texture_contrast=0.25, geodesic_range=(2.0, 20.0),
        furniture_kinds=("table", "sofa", "bed", "shelf", "chair", "plant", "bin", "cabinet"),
    ),
    "transfer": Style(
        name="transfer", layout="office", width_range=(28.0, 34.0), depth_range=(14.0, 17.0), min_room=3.0,
        max_room_area=30.0, corridor_prob=0.0, corridor_width=(1.8, 2.4), door_width=(0.95, 1.15),
        loop_prob=0.1, open_prob=0.05, clutter_per_m2=0.09, wall_height=3.2, wall_thickness=0.2,
        wall_colors=("#8d8d8d", "#9a9590", "#7d7f82"),
        floor_colors=("#3b3f44", "#4a4d52", "#2f3236"),
        ceiling_colors=("#bfc3c7",),
        furniture_colors=("#e53935", "#fdd835", "#1e88e5", "#b0bec5", "#ff7043", "#cfd8dc"),
        wall_textures=("noise",), floor_textures=("tiles", "noise"), texture_contrast=0.3,
        geodesic_range=(3.0, 35.0),
        furniture_kinds=("desk", "desk", "chair", "cabinet", "column", "bin"),
    ),
}
