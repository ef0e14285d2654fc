"""The ``deictic`` application: the command line, the backend choice, run folders.

The top layer: it picks a backend (symbolic or MuJoCo), hands the learner an Env, and
writes what a run produced. ``learner/`` never imports it or the physics stack.

Importing the package sets ``OPENBLAS_NUM_THREADS`` to :data:`BLAS_THREADS` unless the
user set it: the CLI (``python -m deictic.cli``) and the benchmarks (whose package
imports this one first) import it before numpy, so numpy's OpenBLAS starts one thread
per process, and the process pool's workers (spawned with this environment) do too;
their threads would otherwise fight over the cores the workers already fill.

It also sets ``MUJOCO_GL`` to :data:`HEADLESS_GL` when the user set none and there is no
display (no ``DISPLAY`` or ``WAYLAND_DISPLAY``): MuJoCo's default, GLFW, needs a display
and warns on every import without one, while EGL renders headless.
"""

import os

BLAS_THREADS = "1"
"""OpenBLAS threads per process unless the user's environment says otherwise."""

HEADLESS_GL = "egl"
"""The rendering backend of a machine without a display, unless the user chose one."""

os.environ.setdefault("OPENBLAS_NUM_THREADS", BLAS_THREADS)
if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
    os.environ.setdefault("MUJOCO_GL", HEADLESS_GL)
