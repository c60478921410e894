"""The names and error codes the Python driver shares with the C++ plugin agree on both
sides, and each side defines them once."""

from __future__ import annotations

import re
from pathlib import Path

from engine import plugin_abi
from engine.build_plugin import PLUGIN_HEADERS, PLUGIN_SOURCES
from engine.contact_law import Contacts, LawParameters
from engine.params import _CHOICES

PLUGIN = Path(plugin_abi.__file__).with_name("plugin")
SHARED = (PLUGIN / "shared_names.h").read_text()
OTHER_SOURCES = {name: (PLUGIN / name).read_text() for name in PLUGIN_SOURCES + PLUGIN_HEADERS
                 if name != "shared_names.h"}
SOURCE = (PLUGIN / "pair_hertz_mindlin_2d.cpp").read_text() + (PLUGIN / "pair_hertz_mindlin_2d.h").read_text()
LAW = (PLUGIN / "contact_law.h").read_text()


def shared_cpp_names() -> dict[str, str | int]:
    """Every ``inline constexpr`` of shared_names.h, name -> value."""
    strings = dict(re.findall(r'inline constexpr char (\w+)\[\] = "([^"]*)";', SHARED))
    integers = {name: int(value) for name, value in re.findall(r"inline constexpr int (\w+) = (\d+);", SHARED)}
    assert SHARED.count("inline constexpr") == len(strings) + len(integers), "an entry the test cannot read"
    return strings | integers


def test_the_two_sides_define_the_same_names_with_the_same_values():
    cpp = shared_cpp_names()
    python = {name: getattr(plugin_abi, name) for name in cpp if hasattr(plugin_abi, name)}
    assert python == cpp  # a name missing on the Python side, or a value typed differently
    assert len(cpp) >= 10


def test_no_other_plugin_source_spells_a_shared_string_out():
    for value in (v for v in shared_cpp_names().values() if isinstance(v, str)):
        for name, text in OTHER_SOURCES.items():
            assert f'"{value}"' not in text, (name, value)


def test_every_refusal_the_driver_matches_starts_with_its_code():
    """The codes open the plugin's messages ("{} hertz/mindlin/2d: ..." with the code as the
    first argument), so the driver's match does not depend on the prose."""
    for code in ("TIMESTEP_REFUSAL", "RUNAWAY_OVERLAP", "NONFINITE_FORCE"):
        call = rf'error->all\(FLERR, "\{{\}} hertz/mindlin/2d: (?:(?!error->).)*?names::{code}\b'
        assert re.search(call, SOURCE, re.S), code
    assert set(plugin_abi.BLOW_UP_CAUSES) == {plugin_abi.RUNAWAY_OVERLAP, plugin_abi.NONFINITE_FORCE,
                                              plugin_abi.LAMMPS_LOST_ATOMS}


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
