"""The map aid on the operator's frame: the robot's own map beside the view, sensed after
each frame is out, and nothing of it when a protocol turns it off."""

from __future__ import annotations

import numpy as np

from app.console.drawing.camera import DisplayCamera
from app.console.drawing.frame import FrameSettings
from app.console.drawing.sensed_map import draw_robot, draw_sensed_map, map_column, panel_size
from app.scenarios.bundled import pooled_episodes, split_path
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from app.studies.aids import OperatorAids


def _camera():
    ep = pooled_episodes(split_path("val"))[3]
    env = PointNavEnv([ep], SimConfig())
    env.reset(seed=0, options={"episode": ep})
    return env, DisplayCamera(env, FrameSettings())


def test_the_frame_carries_the_robots_map_beside_the_view_and_it_grows_as_the_robot_moves():
    env, cam = _camera()
    try:
        s = FrameSettings()
        cam.map_aid(False)
        cam.show("help", None)
        plain = cam.frame()[1]
        assert plain.shape == (s.display_height, 640, 3)
        cam.map_aid(True)
        cam.show("help", None)
        first = cam.frame()[1]
        side = panel_size(s.display_height)
        assert first.shape == (s.display_height, 640 + side, 3)
        assert np.array_equal(first[:, :640], plain)  # the view itself is untouched
        known = cam.mapper.map.counts()
        for _ in range(6):
            env.step(int(Action.TURN_LEFT))
            cam.show("help", None)
            cam.sense()  # as the robot does once the frame is out
        env.step(int(Action.MOVE_FORWARD))
        cam.show("help", None)
        shown = cam.frame()[1]
        # the panel is the map sensed up to the last pose, with the robot drawn where it is now
        m = cam.mapper.map
        centre = cam._sensed_at  # noqa: SLF001 (the pose the panel was drawn around)
        panel = draw_sensed_map(m, centre, size_px=side, robot=False)
        from app.sensing.mapper import odometry

        now = odometry(cam._start, env.sim.position, env.sim.heading)  # noqa: SLF001
        draw_robot(panel, now, centre[:2], m.resolution, side)
        assert np.array_equal(shown[:, 640:], map_column(panel, s.display_height))
        assert m.counts()["free"] > known["free"] and len(m.trail) == 7  # the start and six turns
    finally:
        env.close()


def test_the_map_aid_is_recorded_and_old_recordings_had_it_off():
    assert OperatorAids().map is True and "map" in OperatorAids().on()
    assert OperatorAids.from_record('{"bearing": true, "sound": true, "title": true, "notification": false}').map is False
    assert OperatorAids.from_record(OperatorAids(map=False).model_dump_json()) == OperatorAids(map=False)
    assert OperatorAids().columns()["aid_map"] is True


def test_a_still_robot_shows_its_view_rendered_sharp_and_a_moved_one_does_not():
    from app.console.drawing.frame import decorate

    env, cam = _camera()
    try:
        s = FrameSettings()
        cam.map_aid(False)
        cam.show("help", (3.0, 0.4))
        fast = cam.frame()
        assert not cam.shown_sharp and cam.sharpen() and cam.shown_sharp
        seq, sharp = cam.frame()
        assert seq == fast[0] + 1 and sharp.shape == fast[1].shape
        direct = env.sim.render(s.sharp_width, s.sharp_height)  # a render at that size, straight from the sim
        assert direct.shape[:2] == (360, 480)
        assert np.array_equal(sharp, decorate(direct, "help", s, (3.0, 0.4)))
        assert not np.array_equal(sharp, fast[1])
        assert not cam.sharpen()  # once a pose
        env.step(int(Action.MOVE_FORWARD))
        assert not cam.sharpen() and not cam.shown_sharp  # the view shown is not of where the robot is
        cam.show("help", (3.0, 0.4))
        assert cam.sharpen()
    finally:
        env.close()
