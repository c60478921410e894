"""Names and texts shared by the Python driver and the C++ plugin
(``plugin/pair_hertz_mindlin_2d.{h,cpp}``), defined once on this side.

``tests/test_plugin_abi.py`` reads the C++ sources and checks that both sides agree.
"""

from __future__ import annotations

PAIR_STYLE = "hertz/mindlin/2d"
HISTORY_FIX = "HM2D_HISTORY"  # ID of the fix property/atom holding the contact history
PARTNER_ARRAY = "hm2d_partner"  # per-atom array: partner tags of a grain's contacts
TANGENTIAL_ARRAY = "hm2d_shear"  # per-atom array: Delta^(t) of each of those contacts
MAXCONTACT = 16  # contacts per grain kept in the history
# internal variable where the plugin stores the Hertz collision time at each check passed
COLLISION_TIME_VARIABLE = "hm2d_collision_time"
# the plugin's refusal of a timestep too large for the current overlaps
TIMESTEP_REFUSAL = "timestep too large"
# what LAMMPS or the plugin says when the dynamics blew up (too large a timestep)
BLOW_UP_CAUSES = ("Lost atoms", "runaway overlap", "non-finite contact force")
