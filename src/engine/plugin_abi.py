"""Names and error codes shared by the Python driver and the C++ plugin, defined once on
this side.  The C++ side defines them once in ``plugin/shared_names.h`` (same names);
``tests/test_plugin_abi.py`` reads that header and checks that the two agree entry for entry.
"""

from __future__ import annotations

PAIR_STYLE = "hertz/mindlin/2d"
HISTORY_FIX_STYLE = "hm2d/history"  # the companion fix that moves the history to the atoms
HISTORY_FIX = "HM2D_HISTORY"  # ID of the fix property/atom holding the contact history
PARTNER_ARRAY = "hm2d_partner"  # per-atom array: partner tags of a grain's contacts
TANGENTIAL_ARRAY = "hm2d_tangential_displacement"  # per-atom array: Delta^(t) of those contacts
MAXCONTACT = 16  # contacts per grain kept in the history
# internal variable where the plugin stores the Hertz collision time at each check passed
COLLISION_TIME_VARIABLE = "hm2d_collision_time"

# Error codes: the first word of the plugin's refusals (the prose after it may change)
TIMESTEP_REFUSAL = "HM2D-TIMESTEP"  # dt too large for the current overlaps
RUNAWAY_OVERLAP = "HM2D-OVERLAP"  # overlap / radius above max_overlap
NONFINITE_FORCE = "HM2D-NONFINITE"  # a contact force became inf or nan

# what says the dynamics blew up (too large a timestep): the plugin's two codes, and the
# message of LAMMPS itself when atoms leave the cell between neighbour-list builds
LAMMPS_LOST_ATOMS = "Lost atoms"
BLOW_UP_CAUSES = (RUNAWAY_OVERLAP, NONFINITE_FORCE, LAMMPS_LOST_ATOMS)
