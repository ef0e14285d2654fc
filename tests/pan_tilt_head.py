"""A bare pan-tilt RGB-D head on a base over a grey table, with coloured free boxes."""

import mujoco

from perception.objects import spread_colours

TABLE_TOP = 0.4
NAMES = ("A", "B", "C", "D")
COLOURS = dict(zip(NAMES, spread_colours(len(NAMES)), strict=True))


def pan_tilt_scene(boxes, base_quat=(1.0, 0.0, 0.0, 0.0), pan=0.0, tilt=0.8) -> tuple:
    """A bare pan-tilt head on a base, a grey table and coloured free boxes."""
    bodies = "".join(
        f'<body name="{name}" pos="{x} {y} {z}" euler="0 0 {yaw}"><freejoint/>'
        f'<geom type="box" size="{h} {h} {h}" rgba="{" ".join(map(str, COLOURS[name]))} 1"/>'
        "</body>"
        for name, (x, y, z, yaw, h) in boxes.items()
    )
    xml = f"""
    <mujoco>
      <visual><quality shadowsize="0"/></visual>
      <worldbody>
        <light pos="0 0 3" dir="0 0 -1" directional="true"/>
        <geom type="plane" size="3 3 0.1" rgba="0.6 0.6 0.6 1"/>
        <geom type="box" pos="0.45 0 {TABLE_TOP / 2}" size="0.2 0.4 {TABLE_TOP / 2}"
              rgba="0.5 0.5 0.5 1"/>
        <body name="base" quat="{" ".join(map(str, base_quat))}">
          <site name="imu" pos="0 0 0.2"/>
          <body name="neck" pos="0 0 0.9">
            <joint name="head_pan" type="hinge" axis="0 0 1"/>
            <geom type="sphere" size="0.01" mass="0.1" contype="0" conaffinity="0"/>
            <body name="head">
              <joint name="head_tilt" type="hinge" axis="0 1 0"/>
              <camera name="head_rgbd" pos="0.05 0 0" xyaxes="0 -1 0 0 0 1" fovy="58"/>
              <geom type="sphere" size="0.01" mass="0.1" contype="0" conaffinity="0"/>
            </body>
          </body>
        </body>
        {bodies}
      </worldbody>
      <sensor>
        <framequat name="imu_orientation" objtype="site" objname="imu"/>
        <jointpos name="head_pan_encoder" joint="head_pan"/>
        <jointpos name="head_tilt_encoder" joint="head_tilt"/>
      </sensor>
    </mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[model.joint("head_pan").qposadr[0]] = pan
    data.qpos[model.joint("head_tilt").qposadr[0]] = tilt
    mujoco.mj_forward(model, data)
    return model, data
