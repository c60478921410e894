"""The import picture: engine (plain data, LAMMPS layer, protocol) <- formats <- analysis
<- scripts; no module imports upward, formats and analysis use only the engine's plain
data, and nothing but the engine reaches LAMMPS."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"
# the engine's modules below the LAMMPS layer: all that formats and analysis may import of it
ENGINE_PLAIN = {"engine.state", "engine.params", "engine.contact_law", "engine.cell", "engine.plugin_abi"}


def imports(path: Path) -> list[tuple[str, list[str]]]:
    """(module, names) of every import anywhere in a module (function bodies too), with
    relative imports resolved; ``import a.b`` gives ("a.b", [])."""
    package = ".".join(path.relative_to(SRC).with_suffix("").parts[:-1])
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found += [(alias.name, []) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level else ""
            found.append((".".join(part for part in (base, node.module or "") if part), [a.name for a in node.names]))
    return found


def engine_modules_used(path: Path) -> set[str]:
    """The engine modules a module imports (``from engine import cell`` counts as engine.cell)."""
    used = set()
    for module, names in imports(path):
        if module == "engine":
            used |= {f"engine.{name}" for name in names if name != "__version__"}
        elif module.split(".")[0] == "engine":
            used.add(module)
    return used


def packages(path: Path) -> set[str]:
    return {module.split(".")[0] for module, _ in imports(path)}


def modules(package: str) -> list[Path]:
    return sorted(p for p in (SRC / package).rglob("*.py") if "__pycache__" not in p.parts)


def test_engine_imports_neither_formats_nor_analysis_except_its_command_line():
    for path in modules("engine"):
        allowed = {"formats"} if path.name == "simulate.py" else set()
        assert not (packages(path) & ({"formats", "analysis"} - allowed)), path


def test_formats_sit_below_the_analysis_on_the_engines_plain_data():
    for path in modules("formats"):
        assert not (packages(path) & {"analysis", "lammps"}), path
        assert engine_modules_used(path) <= ENGINE_PLAIN, (path, engine_modules_used(path) - ENGINE_PLAIN)


def test_the_analysis_uses_only_the_engines_plain_data_and_no_lammps():
    for path in modules("analysis"):
        assert "lammps" not in packages(path), path
        assert engine_modules_used(path) <= ENGINE_PLAIN, (path, engine_modules_used(path) - ENGINE_PLAIN)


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
