"""The names and texts the Python driver shares with the C++ plugin agree on both sides."""

from __future__ import annotations

import re
from pathlib import Path

from engine import plugin_abi

PLUGIN = Path(plugin_abi.__file__).with_name("plugin")
SOURCE = (PLUGIN / "pair_hertz_mindlin_2d.cpp").read_text() + (PLUGIN / "pair_hertz_mindlin_2d.h").read_text()
INIT = (PLUGIN / "plugin_init.cpp").read_text()


def test_history_names_and_size():
    assert f'fix_id_("{plugin_abi.HISTORY_FIX}")' in SOURCE
    assert f'find_custom("{plugin_abi.PARTNER_ARRAY}"' in SOURCE
    assert f'find_custom("{plugin_abi.TANGENTIAL_ARRAY}"' in SOURCE
    assert re.search(rf"MAXCONTACT = {plugin_abi.MAXCONTACT};", SOURCE)


def test_style_name_variable_and_messages():
    assert f'"{plugin_abi.PAIR_STYLE}"' in INIT
    assert f'find("{plugin_abi.COLLISION_TIME_VARIABLE}")' in SOURCE
    assert plugin_abi.TIMESTEP_REFUSAL in SOURCE
    for cause in plugin_abi.BLOW_UP_CAUSES:
        if cause != "Lost atoms":  # LAMMPS's own message, not the plugin's
            assert cause in SOURCE, cause
