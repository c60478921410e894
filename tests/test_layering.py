"""The import picture: engine (plain data, LAMMPS layer, protocol) <- formats <- analysis
<- scripts; no module imports upward, and nothing but the engine's LAMMPS layer and its
command line reaches LAMMPS."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"


def imported_packages(path: Path) -> set[str]:
    """Top-level packages a module imports (relative imports count as its own package)."""
    tree = ast.parse(path.read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            found.add(path.relative_to(SRC).parts[0] if node.level else node.module.split(".")[0])
    return found


def modules(package: str) -> list[Path]:
    return sorted(p for p in (SRC / package).rglob("*.py") if "__pycache__" not in p.parts)


def test_engine_imports_neither_formats_nor_analysis_except_its_command_line():
    for path in modules("engine"):
        allowed = {"formats"} if path.name == "simulate.py" else set()
        assert not (imported_packages(path) & ({"formats", "analysis"} - allowed)), path


def test_formats_sit_below_the_analysis_and_need_no_lammps():
    for path in modules("formats"):
        assert not (imported_packages(path) & {"analysis", "lammps"}), path


def test_the_analysis_never_reaches_lammps():
    for path in modules("analysis"):
        assert "lammps" not in imported_packages(path), path


def test_importing_every_analysis_and_format_module_loads_no_lammps():
    """Transitively too: a spectrum, ensemble or figure job never loads LAMMPS or the protocol."""
    import subprocess
    import sys

    names = [".".join(p.relative_to(SRC).with_suffix("").parts) for pkg in ("formats", "analysis")
             for p in modules(pkg) if p.name != "__init__.py"]
    code = ("import importlib, sys\n"
            f"for name in {names!r}: importlib.import_module(name)\n"
            "bad = sorted(m for m in sys.modules if m.split('.')[0] == 'lammps' or m in "
            "('engine.protocol', 'engine.lammps_system', 'engine.runtime'))\n"
            "print(bad); sys.exit(1 if bad else 0)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
