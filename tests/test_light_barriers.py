"""Tests of light barriers (rays cast from sites), on a tiny model built in code."""

import mujoco
import pytest

from perception.errors import UnknownSensorError
from perception.light_barriers import LightBarriers

MODEL = """
<mujoco>
  <worldbody>
    <site name="near" pos="0 0 0.05" zaxis="0 1 0"/>
    <site name="far" pos="1 0 0.05" zaxis="0 1 0"/>
    <body name="box" pos="0 0.05 0.05"><freejoint/><geom type="box" size="0.02 0.02 0.02"/></body>
  </worldbody>
</mujoco>
"""


def test_a_beam_is_broken_by_a_body_within_reach_and_clear_without_one() -> None:
    model = mujoco.MjModel.from_xml_string(MODEL)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    barriers = LightBarriers(model, ["near", "far"], reach=0.1)
    assert barriers.broken(data) == (True, False)
    assert LightBarriers(model, ["near"], reach=0.02).broken(data) == (False,)


def test_a_barrier_the_model_lacks_is_named_in_the_error() -> None:
    model = mujoco.MjModel.from_xml_string(MODEL)
    with pytest.raises(UnknownSensorError, match="'middle'"):
        LightBarriers(model, ["near", "middle"], reach=0.1)
