"""The names and texts the Python driver shares with the C++ plugin agree on both sides."""

from __future__ import annotations

import re
from pathlib import Path

from engine import plugin_abi
from engine.contact_law import Contacts, LawParameters
from engine.params import _CHOICES

PLUGIN = Path(plugin_abi.__file__).with_name("plugin")
SOURCE = (PLUGIN / "pair_hertz_mindlin_2d.cpp").read_text() + (PLUGIN / "pair_hertz_mindlin_2d.h").read_text()
LAW = (PLUGIN / "contact_law.h").read_text()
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


def test_the_options_of_the_law_are_the_same_words_on_both_sides():
    """Every value engine.yaml may give model, coulomb_cap and rolling is parsed by the
    plugin's pair_style, into one enumerator each of contact_law.h."""
    for key, enum in (("model", "Model"), ("coulomb_cap", "Cap"), ("rolling", "Rolling")):
        (members,) = re.findall(rf"enum class {enum} {{([^}}]*)}}", LAW)
        assert len(members.split(",")) == len(_CHOICES[key]), key
        for word in _CHOICES[key]:
            assert f'== "{word}"' in SOURCE, (key, word)


def test_the_header_mirrors_the_numpy_law_name_for_name():
    """contact_law.h's parameter and result fields are contact_law.py's (the C++ side holds
    one contact, so its fields are the singular of the NumPy arrays)."""
    law_fields = set(re.search(r"struct LawParameters {(.*?)};", LAW, re.S).group(1).split())
    for name in LawParameters.__dataclass_fields__:
        assert any(token.strip(",;") in (name, {"coulomb_cap": "cap"}.get(name, name)) for token in law_fields), name
    contact = re.search(r"struct Contact {(.*?)};", LAW, re.S).group(1)
    for name in ("overlap", "normal_force", "tangential_force", "tangential_displacement", "sliding", "lever_i",
                 "lever_j"):
        assert name in Contacts.__dataclass_fields__ and re.search(rf"\b{name}\b", contact), name
    assert "inline Contact evaluate_contact(" in LAW and "hm2d::evaluate_contact(" in SOURCE
