"""engine.code_digest: the digest every packing records of the engine code that made it."""

import shutil
from pathlib import Path

import engine
from engine.code_digest import code_files, engine_code_digest

PACKAGE = Path(engine.__file__).resolve().parent


def copy_of_engine(tmp_path: Path) -> Path:
    copy = tmp_path / "engine"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("build", "__pycache__"))
    return copy


def test_the_digest_covers_the_python_modules_and_the_plugin_sources():
    names = {path.relative_to(PACKAGE).as_posix() for path in code_files()}
    assert {"protocol.py", "timestep.py", "plugin/pair_hertz_mindlin_2d.cpp", "plugin/contact_law.h"} <= names
    assert not any(name.startswith("plugin/build/") or "__pycache__" in name for name in names)
    assert "engine.yaml" not in names  # the settings are recorded one by one, not as code


def test_a_copy_has_the_same_digest_and_any_edit_changes_it(tmp_path):
    copy = copy_of_engine(tmp_path)
    assert engine_code_digest(copy) == engine_code_digest()
    law = copy / "plugin" / "contact_law.h"
    law.write_bytes(law.read_bytes() + b"\n")
    edited = engine_code_digest(copy)
    assert edited != engine_code_digest()
    law.rename(copy / "plugin" / "contact_law_renamed.h")  # the path counts, not only the bytes
    assert engine_code_digest(copy) != edited
    (copy / "plugin" / "build").mkdir(exist_ok=True)
    (copy / "plugin" / "build" / "stale.cpp").write_text("// a build product")
    assert engine_code_digest(copy) != engine_code_digest()  # still the renamed header's digest
    renamed = engine_code_digest(copy)
    (copy / "plugin" / "build" / "other.cpp").write_text("// another")
    assert engine_code_digest(copy) == renamed  # build products are not code


def test_the_workflows_plugin_digest_changes_with_every_plugin_source(tmp_path):
    """build_plugin.source_digest, the packing rule's ``plugin`` parameter: any edit of a
    C++ source or header, or a new header, changes it (so Snakemake reruns the packings)."""
    from engine.build_plugin import PLUGIN_SOURCES, SOURCE_DIR, source_digest

    copy = copy_of_engine(tmp_path) / "plugin"
    original = source_digest(copy)
    assert original == source_digest() and source_digest(SOURCE_DIR) == original
    for path in [copy / name for name in PLUGIN_SOURCES] + sorted(copy.glob("*.h")):
        text = path.read_bytes()
        path.write_bytes(text + b"// edited\n")
        assert source_digest(copy) != original, path.name
        path.write_bytes(text)
    assert source_digest(copy) == original
    (copy / "extra_law.h").write_text("// a new header\n")
    assert source_digest(copy) != original
