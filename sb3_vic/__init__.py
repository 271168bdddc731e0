"""sb3_vic: variable impedance control for Stable-Baselines3 (Bogdanovic et al., RA-L 2020).

Importing the package registers its env ids, e.g. ``sb3_vic/Hopper-VariableGain-v0``.
"""

from sb3_vic._quiet import import_pybullet_quietly

import_pybullet_quietly()

from sb3_vic.registration import register_envs, registered_ids  # noqa: E402

__version__ = "0.2.0.dev0"  # semantic versioning; what changed is in docs/changelog.md

register_envs()

__all__ = ["__version__", "registered_ids"]
