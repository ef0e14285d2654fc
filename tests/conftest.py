"""Test-session set-up: headless rendering through EGL unless told otherwise."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
