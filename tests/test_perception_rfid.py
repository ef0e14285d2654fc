"""The emulated RFID reader."""

from __future__ import annotations

import mujoco
import pytest

from perception.errors import UnknownSensorError
from perception.rfid import RfidReader

SCENE = """
<mujoco>
  <worldbody>
    <site name="rfid_tag_T1" pos="0 0 0"/>
    <site name="rfid_tag_T2" pos="1 0 0"/>
    <body name="cart" pos="0 0 0.05">
      <joint name="slide" type="slide" axis="1 0 0"/>
      <geom type="box" size=".05 .05 .02" mass="1"/>
      <site name="reader" pos="0 0 -0.03"/>
    </body>
  </worldbody>
</mujoco>
"""


@pytest.mark.parametrize(("x", "tag"), [(0.0, "T1"), (0.95, "T2"), (0.5, None), (0.1, "T1")])
def test_the_reader_reports_the_tag_within_range_only(x: float, tag: str | None) -> None:
    model = mujoco.MjModel.from_xml_string(SCENE)
    data = mujoco.MjData(model)
    data.qpos[0] = x
    mujoco.mj_forward(model, data)
    assert RfidReader(model, "reader", read_range=0.15).read(data) == tag


def test_a_missing_reader_site_is_an_error() -> None:
    model = mujoco.MjModel.from_xml_string(SCENE)
    with pytest.raises(UnknownSensorError, match="no reader site 'hand'"):
        RfidReader(model, "hand")
