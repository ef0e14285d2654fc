"""The emulated RFID reader."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from perception.errors import UnknownSensorError
from perception.rfid import AreaReader, RfidReader
from robot_model import noise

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


# A bin turned a quarter turn about z, its reader at the floor's centre; tags in it, above
# it, beside it and below it.
BIN = """
<mujoco>
  <worldbody>
    <body name="bin" pos="1 1 0.2" euler="0 0 1.5707963">
      <site name="bin_reader"/>
      <site name="rfid_tag_in_a" pos="0.05 0.02 0.03"/>
      <site name="rfid_tag_in_b" pos="-0.09 0.0 0.14"/>
      <site name="rfid_tag_over" pos="0 0 0.2"/>
      <site name="rfid_tag_beside" pos="0 0.08 0.03"/>
      <site name="rfid_tag_under" pos="0 0 -0.01"/>
    </body>
  </worldbody>
</mujoco>
"""


def test_the_area_reader_reports_every_tag_inside_its_box_in_the_sites_frame() -> None:
    model = mujoco.MjModel.from_xml_string(BIN)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    reader = AreaReader(model, "bin_reader", (0.1, 0.05), 0.15)
    assert reader.read(data) == ("in_a", "in_b")


def test_a_misread_changes_one_report_of_the_area_reader() -> None:
    model = mujoco.MjModel.from_xml_string(BIN)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    reader = AreaReader(model, "bin_reader", (0.1, 0.05), 0.15)
    faulty = noise.SensorNoise(np.random.default_rng(0))
    faulty.misread_next_tag()
    with noise.sensing(faulty):
        first, second = reader.read(data), reader.read(data)
    assert first != ("in_a", "in_b") and second == ("in_a", "in_b")


def test_an_area_reader_of_no_size_is_refused() -> None:
    model = mujoco.MjModel.from_xml_string(BIN)
    with pytest.raises(ValueError, match="must be positive"):
        AreaReader(model, "bin_reader", (0.1, 0.0), 0.15)
