"""The Kairos robot description and its loaders (pinocchio, MuJoCo, PyBullet)."""
