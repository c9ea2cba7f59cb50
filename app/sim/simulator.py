"""The pybullet world: a scene's bodies, the agent's pose, its moves and its camera.

This is the physics and rendering layer only. Episodes, success and rewards live in
:mod:`app.sim.env`; HTTP and policies never reach in here.

Collision follows Habitat's navmesh behaviour: every wall and obstacle blocks the
agent's whole height (a low table blocks like a high one), and a blocked
``move_forward`` slides along the surface it hit instead of stopping dead.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from app.scenarios.geometry import Circle, Rect, scene_footprints
from app.scenarios.schema import SceneSpec, Texture
from app.sim._pybullet import connect_direct, pb
from app.sim.config import Action, SimConfig
from app.sim.textures import hex_to_rgba01, make_texture

_SUBSTEP_M = 0.05  # longest straight move checked at once; thinner than any wall, so no tunnelling
_PUSH_ITERATIONS = 4
_AGENT_BODY_HEIGHT = 1.0  # collision cylinder spans z in [0.5, 1.5]; obstacles are extruded past it
_COLLISION_EXTRUSION = 2.0
_PRISM_SIDES = 12


DEPTH_NEAR, DEPTH_FAR = 0.05, 60.0
"""The camera's near and far clipping planes (metres)."""


@dataclass(frozen=True)
class MoveResult:
    collided: bool
    distance_moved: float


class Simulator:
    """One pybullet DIRECT client holding one scene at a time.

    Rebuilding a scene costs tens of milliseconds, so :meth:`load_scene` is a no-op
    when asked for the scene already loaded (same content hash).
    """

    def __init__(self, config: SimConfig | None = None) -> None:
        self.config = config or SimConfig()
        self._cid = connect_direct()
        self._texdir = Path(tempfile.mkdtemp(prefix="askhelp-textures-"))
        self._textures: dict[tuple, int] = {}
        self._scene_key: str | None = None
        self._scene: SceneSpec | None = None
        self._static: list[int] = []
        self._static_xy = np.zeros((0, 3))  # centre x, y, bounding radius per static body
        self._agent = -1
        self._x = self._y = self._heading = 0.0
        self._proj_cache: dict[tuple[int, int], list[float]] = {}

    # -- scene ------------------------------------------------------------------
    @property
    def scene(self) -> SceneSpec | None:
        return self._scene

    def load_scene(self, scene: SceneSpec, key: str) -> None:
        if key == self._scene_key:
            return
        pb.resetSimulation(physicsClientId=self._cid)
        self._textures.clear()
        self._static = []
        self._collision_only: list[int] = []
        bounds: list[tuple[float, float, float]] = []
        sx, sy = scene.size
        hcol = max(scene.wall_height, _COLLISION_EXTRUSION)

        # The floor's edge blocks like a wall, invisibly (no boundary wall is drawn implicitly).
        for cx, cy, hx, hy in ((sx / 2, -0.5, sx / 2 + 1, 0.5), (sx / 2, sy + 0.5, sx / 2 + 1, 0.5),
                               (-0.5, sy / 2, 0.5, sy / 2 + 1), (sx + 0.5, sy / 2, 0.5, sy / 2 + 1)):
            self._static.append(self._body_box((cx, cy, hcol / 2), (hx, hy, hcol / 2), None, collide=True))
            self._collision_only.append(self._static[-1])
            bounds.append((cx, cy, math.hypot(hx, hy)))

        n_walls = len(scene.walls)
        for i, fp in enumerate(scene_footprints(scene)):
            is_wall = i < n_walls
            ob = None if is_wall else scene.obstacles[i - n_walls]
            if isinstance(fp, Rect):
                vis_h = scene.wall_height if is_wall else fp.height
                color = scene.wall_color if is_wall else ob.color  # type: ignore[union-attr]
                tex = scene.wall_texture if is_wall else ob.texture  # type: ignore[union-attr]
                body = self._body_box((fp.cx, fp.cy, vis_h / 2), (fp.hx, fp.hy, vis_h / 2), color, collide=True,
                                      yaw=fp.yaw, collision_height=hcol, texture=tex, texture_span=2 * fp.hx)
                bounds.append((fp.cx, fp.cy, math.hypot(fp.hx, fp.hy)))
            else:
                assert isinstance(fp, Circle)
                body = self._body_cylinder(fp, ob.color, hcol, ob.texture)  # type: ignore[union-attr]
                bounds.append((fp.cx, fp.cy, fp.r))
            self._static.append(body)
        self._static_xy = np.array(bounds, dtype=np.float64)
        # Floor and ceiling last: TinyRenderer draws bodies in creation order and shades only
        # fragments that pass the depth test, so drawing the walls first skips shading the floor
        # and ceiling behind them. Visual only, never in the agent's way.
        self._body_quad(sx, sy, 0.0, scene.floor_color, facing_up=True, texture=scene.floor_texture)
        if scene.ceiling_color:
            self._body_quad(sx, sy, scene.wall_height, scene.ceiling_color, facing_up=False)

        shape = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=self.config.agent_radius_m,
                                        height=_AGENT_BODY_HEIGHT, physicsClientId=self._cid)
        self._agent = pb.createMultiBody(0, shape, -1, basePosition=[0, 0, 1.0], physicsClientId=self._cid)
        self._hide_collision_only_bodies()
        self._scene_key, self._scene = key, scene

    def _hide_collision_only_bodies(self) -> None:
        """pybullet's TinyRenderer draws the collision shape of a body that has no visual
        shape. The agent's cylinder encloses the camera and the floor-edge guards are
        huge, so both would be rasterised every frame; a fully transparent colour makes
        the renderer skip them (measured: about 0.8 ms of a 3.3 ms 64x64 frame)."""
        for body in (self._agent, *self._collision_only):
            pb.changeVisualShape(body, -1, rgbaColor=[0, 0, 0, 0], physicsClientId=self._cid)

    def _texture_id(self, tex: Texture, base_color: str, span: float) -> int:
        repeats = max(1, round(tex.scale * span))
        k = (tex.kind, base_color, tex.color2, repeats)
        if k not in self._textures:
            img = make_texture(tex.kind, base_color, tex.color2, repeats)
            path = self._texdir / f"tex{len(self._textures)}-{abs(hash(k)) % 10**8}.png"
            cv2.imwrite(str(path), img[:, :, ::-1])
            self._textures[k] = pb.loadTexture(str(path), physicsClientId=self._cid)
        return self._textures[k]

    def _body_box(self, center, half, color: str | None, collide: bool, yaw: float = 0.0,
                  collision_height: float | None = None, texture: Texture | None = None,
                  texture_span: float = 1.0) -> int:
        cid = self._cid
        vis = -1
        if color is not None:
            vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=list(half), rgbaColor=hex_to_rgba01(color),
                                       physicsClientId=cid)
        col = -1
        z = center[2]
        if collide:
            hz = (collision_height or 2 * half[2]) / 2
            col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[half[0], half[1], hz],
                                          collisionFramePosition=[0, 0, hz - z], physicsClientId=cid)
        body = pb.createMultiBody(0, col, vis, basePosition=list(center),
                                  baseOrientation=pb.getQuaternionFromEuler([0, 0, yaw]), physicsClientId=cid)
        if texture is not None and color is not None:
            pb.changeVisualShape(body, -1, textureUniqueId=self._texture_id(texture, color, texture_span),
                                 rgbaColor=[1, 1, 1, 1], physicsClientId=cid)
        return body

    def _body_quad(self, sx: float, sy: float, z: float, color: str, facing_up: bool,
                   texture: Texture | None = None) -> int:
        """A floor or ceiling as one two-triangle quad: a box would add four sides and an
        underside that the rasteriser still has to reject pixel by pixel."""
        verts = [[0, 0, z], [sx, 0, z], [sx, sy, z], [0, sy, z]]
        idx = [0, 1, 2, 0, 2, 3] if facing_up else [0, 2, 1, 0, 3, 2]
        normal = [0, 0, 1] if facing_up else [0, 0, -1]
        vis = pb.createVisualShape(pb.GEOM_MESH, vertices=verts, indices=idx, uvs=[[0, 0], [1, 0], [1, 1], [0, 1]],
                                   normals=[normal] * 4, rgbaColor=hex_to_rgba01(color), physicsClientId=self._cid)
        body = pb.createMultiBody(0, -1, vis, physicsClientId=self._cid)
        if texture is not None:
            pb.changeVisualShape(body, -1, textureUniqueId=self._texture_id(texture, color, max(sx, sy)),
                                 rgbaColor=[1, 1, 1, 1], physicsClientId=self._cid)
        return body

    def _prism_visual(self, radius: float, height: float, color: str) -> int:
        """A cylinder drawn as a 12-sided prism with a top cap and no bottom.

        pybullet's own cylinder mesh has several times the triangles and dominated the
        frame time in column-lined corridors; the 12-gon stays within 3.5 % of the true
        radius, and collisions still use the exact cylinder."""
        n = _PRISM_SIDES
        h = height / 2
        ang = [2 * math.pi * k / n for k in range(n)]
        ring = [[radius * math.cos(a), radius * math.sin(a)] for a in ang]
        verts, normals, uvs, idx = [], [], [], []
        for k in range(n):
            a, b = ring[k], ring[(k + 1) % n]
            mid = (ang[k] + math.pi / n)
            nrm = [math.cos(mid), math.sin(mid), 0.0]
            base = len(verts)
            verts += [[a[0], a[1], -h], [b[0], b[1], -h], [b[0], b[1], h], [a[0], a[1], h]]
            normals += [nrm] * 4
            uvs += [[k / n, 0], [(k + 1) / n, 0], [(k + 1) / n, 1], [k / n, 1]]
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
        top = len(verts)
        verts += [[p[0], p[1], h] for p in ring]
        normals += [[0.0, 0.0, 1.0]] * n
        uvs += [[0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a)] for a in ang]
        for k in range(1, n - 1):
            idx += [top, top + k, top + k + 1]
        return pb.createVisualShape(pb.GEOM_MESH, vertices=verts, indices=idx, normals=normals, uvs=uvs,
                                    rgbaColor=hex_to_rgba01(color), physicsClientId=self._cid)

    def _body_cylinder(self, fp: Circle, color: str, collision_height: float, texture: Texture | None) -> int:
        cid = self._cid
        vis = self._prism_visual(fp.r, fp.height, color)
        z = fp.height / 2
        col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=fp.r, height=collision_height,
                                      collisionFramePosition=[0, 0, collision_height / 2 - z], physicsClientId=cid)
        body = pb.createMultiBody(0, col, vis, basePosition=[fp.cx, fp.cy, z], physicsClientId=cid)
        if texture is not None:
            pb.changeVisualShape(body, -1, textureUniqueId=self._texture_id(texture, color, 2 * math.pi * fp.r),
                                 rgbaColor=[1, 1, 1, 1], physicsClientId=cid)
        return body

    # -- pose -------------------------------------------------------------------
    @property
    def position(self) -> tuple[float, float]:
        return self._x, self._y

    @property
    def heading(self) -> float:
        """Radians counter-clockwise from +x, wrapped to (-pi, pi]."""
        return self._heading

    def set_pose(self, x: float, y: float, heading_rad: float) -> None:
        self._x, self._y = float(x), float(y)
        self._heading = _wrap(heading_rad)

    def penetration(self, x: float, y: float) -> list[tuple[float, float, float]]:
        """Contacts of the agent's body placed at (x, y): (normal x, normal y, depth > 0)."""
        self._require_scene()
        cid = self._cid
        pb.resetBasePositionAndOrientation(self._agent, [x, y, 1.0], [0, 0, 0, 1], physicsClientId=cid)
        r = self.config.agent_radius_m
        d = np.hypot(self._static_xy[:, 0] - x, self._static_xy[:, 1] - y) - self._static_xy[:, 2]
        out = []
        for idx in np.nonzero(d < r + 0.02)[0]:
            for pt in pb.getClosestPoints(self._agent, self._static[idx], 0.0, physicsClientId=cid):
                depth = -pt[8]
                if depth <= 1e-6:
                    continue
                nx, ny = pt[7][0], pt[7][1]
                norm = math.hypot(nx, ny)
                if norm < 1e-9:
                    continue
                out.append((nx / norm, ny / norm, depth))
        return out

    def is_free(self, x: float, y: float) -> bool:
        return not self.penetration(x, y)

    def step(self, action: Action) -> MoveResult:
        """Apply one action. ``stop`` does not move; the task layer ends the episode."""
        self._x, self._y, self._heading, result = self._outcome(action)
        return result

    def peek(self, action: Action) -> tuple[float, float, float]:
        """The pose ``action`` would lead to, without taking it (the pose others read
        never changes). Lets a display render the views an operator may ask for next
        while they are still deciding."""
        x, y, heading, _ = self._outcome(action)
        return x, y, heading

    def _outcome(self, action: Action) -> tuple[float, float, float, MoveResult]:
        cfg = self.config
        x, y, heading = self._x, self._y, self._heading
        if action == Action.TURN_LEFT:
            heading = _wrap(heading + math.radians(cfg.turn_angle_deg))
        elif action == Action.TURN_RIGHT:
            heading = _wrap(heading - math.radians(cfg.turn_angle_deg))
        elif action == Action.MOVE_FORWARD:
            step = cfg.forward_step_m
            x, y, result = self._move(x, y, step * math.cos(heading), step * math.sin(heading))
            return x, y, heading, result
        return x, y, heading, MoveResult(False, 0.0)

    def _move(self, x0: float, y0: float, dx: float, dy: float) -> tuple[float, float, MoveResult]:
        # Fast path: a step shorter than any wall plus the agent's diameter cannot jump
        # through it, so a free end point and a free midpoint mean a free step.
        if math.hypot(dx, dy) <= 0.3 and self.is_free(x0 + dx / 2, y0 + dy / 2) and self.is_free(x0 + dx, y0 + dy):
            return x0 + dx, y0 + dy, MoveResult(False, math.hypot(dx, dy))
        n = max(1, math.ceil(math.hypot(dx, dy) / _SUBSTEP_M))
        collided = False
        x, y = x0, y0
        for _ in range(n):
            tx, ty = x + dx / n, y + dy / n
            contacts = self.penetration(tx, ty)
            if contacts:
                collided = True
                if not self.config.allow_sliding:
                    break
                for _ in range(_PUSH_ITERATIONS):
                    for nx, ny, depth in contacts:
                        tx += nx * (depth + 1e-4)
                        ty += ny * (depth + 1e-4)
                    contacts = self.penetration(tx, ty)
                    if not contacts:
                        break
                if contacts:
                    break  # wedged in a corner: stay at the last free point
            x, y = tx, ty
        return x, y, MoveResult(collided, math.hypot(x - x0, y - y0))

    # -- camera -------------------------------------------------------------------
    def _projection(self, width: int, height: int) -> list[float]:
        k = (width, height)
        if k not in self._proj_cache:
            # pybullet takes the vertical field of view; the spec fixes the horizontal one.
            vfov = math.degrees(2 * math.atan(math.tan(math.radians(self.config.hfov_deg) / 2) * height / width))
            self._proj_cache[k] = pb.computeProjectionMatrixFOV(vfov, width / height, DEPTH_NEAR, DEPTH_FAR,
                                                                physicsClientId=self._cid)
        return self._proj_cache[k]

    def render(self, width: int | None = None, height: int | None = None,
               pose: tuple[float, float, float] | None = None) -> np.ndarray:
        """Egocentric RGB (H, W, 3) uint8 from the camera at ``camera_height_m``, at the
        agent's pose or at ``pose`` = (x, y, heading)."""
        w, h, view = self._camera(width, height, pose)
        _, _, rgba, _, _ = pb.getCameraImage(w, h, view, self._projection(w, h), renderer=pb.ER_TINY_RENDERER,
                                             flags=pb.ER_NO_SEGMENTATION_MASK, shadow=0,
                                             lightDirection=list(self.config.light_direction),
                                             physicsClientId=self._cid)
        return np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3].copy()

    def _camera(self, width: int | None, height: int | None,
                pose: tuple[float, float, float] | None) -> tuple[int, int, list[float]]:
        """The image size and the view matrix of the egocentric camera at the agent's pose
        (or ``pose``): the RGB and the depth camera are one camera."""
        self._require_scene()
        w = width or self.config.rgb_width
        h = height or self.config.rgb_height
        z = self.config.camera_height_m
        x, y, heading = pose if pose is not None else (self._x, self._y, self._heading)
        c, s = math.cos(heading), math.sin(heading)
        return w, h, pb.computeViewMatrix([x, y, z], [x + c, y + s, z], [0, 0, 1], physicsClientId=self._cid)

    def render_depth(self, width: int | None = None, height: int | None = None,
                     pose: tuple[float, float, float] | None = None) -> np.ndarray:
        """Egocentric depth (H, W) float32, metres along the optical axis, from the same
        camera as :meth:`render` (its near and far planes: 0.05 and 60 m; nothing seen
        reads as the far plane). A depth camera beside the RGB one: the policies keep their
        inputs, an operator's map is built from this (app.sensing.occupancy)."""
        w, h, view = self._camera(width, height, pose)
        _, _, _, buf, _ = pb.getCameraImage(w, h, view, self._projection(w, h), renderer=pb.ER_TINY_RENDERER,
                                            flags=pb.ER_NO_SEGMENTATION_MASK, shadow=0,
                                            physicsClientId=self._cid)
        d = np.asarray(buf, dtype=np.float64).reshape(h, w)
        return (DEPTH_FAR * DEPTH_NEAR / (DEPTH_FAR - (DEPTH_FAR - DEPTH_NEAR) * d)).astype(np.float32)

    def render_display(self) -> np.ndarray:
        """The high-resolution frame for a human display."""
        return self.render(self.config.display_width, self.config.display_height)

    def _require_scene(self) -> None:
        if self._scene_key is None:
            raise RuntimeError("no scene loaded: call load_scene() first")

    def close(self) -> None:
        if self._cid >= 0:
            try:
                pb.disconnect(physicsClientId=self._cid)
            except pb.error:
                pass
            self._cid = -1
        shutil.rmtree(self._texdir, ignore_errors=True)

    def __del__(self) -> None:  # best effort; explicit close() is preferred
        try:
            self.close()
        except Exception:
            pass


def _wrap(angle: float) -> float:
    a = math.fmod(angle + math.pi, 2 * math.pi)
    if a <= 0:
        a += 2 * math.pi
    return a - math.pi
