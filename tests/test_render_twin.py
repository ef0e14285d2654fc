"""scenes.render_twin: the physics model without the ink pixels steps and looks the same."""

import copy

import mujoco
import numpy as np
import pytest

from perception.camera import CameraRenderer
from robot_model.home import ROBOT_PREFIX
from scenes.ink_board import InkBoard, is_ink_pixel
from scenes.render_twin import RenderTwin
from tests.arm_helpers import board_scene


def test_the_physics_without_the_ink_pixels_is_bit_identical_and_renders_the_same() -> None:
    workbench = board_scene()
    physics, render = workbench.model, workbench.render_model
    assert not any(is_ink_pixel(physics.geom(i).name) for i in range(physics.ngeom))
    pixels = sum(is_ink_pixel(render.geom(i).name) for i in range(render.ngeom))
    assert pixels == render.ngeom - physics.ngeom > 0
    board = workbench.mechanism(InkBoard)
    ink = np.zeros_like(board.ink)
    ink[::3, ::2] = True
    board.set_ink(ink)
    whole = copy.deepcopy(render)  # the pixels in its physics, as before the twin
    whole.eq_data[:] = physics.eq_data  # the tools' grips
    data, twin = workbench.data, mujoco.MjData(whole)
    for name in ("qpos", "qvel", "act", "ctrl", "eq_active", "qacc_warmstart"):
        getattr(twin, name)[:] = getattr(data, name)
    mujoco.mj_forward(physics, data)
    mujoco.mj_forward(whole, twin)
    rng = np.random.default_rng(0)
    camera = f"{ROBOT_PREFIX}head_rgbd"
    mine, theirs = CameraRenderer(render, 160, 120), CameraRenderer(whole, 160, 120)
    for _ in range(5):
        data.ctrl[:] = twin.ctrl[:] = data.ctrl + rng.normal(0.0, 0.02, physics.nu)
        mujoco.mj_step(physics, data, nstep=20)
        mujoco.mj_step(whole, twin, nstep=20)
        for name in ("qpos", "qvel", "sensordata", "qacc_warmstart"):
            assert np.array_equal(getattr(data, name), getattr(twin, name)), name
        for image, expected in zip(
            mine.render_rgbd(workbench.render_data(), camera),
            theirs.render_rgbd(twin, camera),
            strict=True,
        ):
            assert np.array_equal(image, expected)
    mine.close()
    theirs.close()


def test_models_that_differ_in_more_than_render_only_world_geoms_are_refused() -> None:
    workbench = board_scene()
    with pytest.raises(ValueError, match="render-only"):
        RenderTwin(workbench.model, workbench.render_model, lambda name: False)
