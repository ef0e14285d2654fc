"""The ``deictic`` application: the command line, the backend choice, run folders.

The top layer: it picks a backend (symbolic or MuJoCo), hands the learner an Env, and
writes what a run produced. ``learner/`` never imports it or the physics stack.
"""
