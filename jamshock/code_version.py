"""What a workflow rule's results depend on in the jamshock sources, as a hash (the rules'
`code` param): the stage function the rule runs (`jamshock.stages.<stage>_stage`), the helpers
of `jamshock.stages` it calls and the module-level names it uses, and every jamshock module
these import, transitively (imports read from the sources, not executed).

So a rule reruns when the code it runs changes and not when another stage's does: an edit of
`figures.py` reruns `figures` (and `report`, whose input changed), an edit of the force kernel
reruns everything from the packings on.  The hash covers file contents only, so a project
directory that is moved or copied, or a package installed elsewhere, reruns nothing.
"""

import ast
import hashlib
from pathlib import Path


def imported_modules(node):
    """Names of the jamshock modules an AST node imports anywhere: `from .x import ...`,
    `from . import x`, `from jamshock.x import ...`, `import jamshock.x`."""
    names = set()
    for child in ast.walk(node):
        if isinstance(child, ast.ImportFrom):
            if child.level == 1 and child.module:
                names.add(child.module.split(".")[0])
            elif child.level == 1:
                names.update(alias.name for alias in child.names)
            elif child.level == 0 and child.module and child.module.startswith("jamshock."):
                names.add(child.module.split(".")[1])
        elif isinstance(child, ast.Import):
            names.update(alias.name.split(".")[1] for alias in child.names
                         if alias.name.startswith("jamshock."))
    return names


def module_closure(names, package_dir):
    """The modules `names` and all jamshock modules they import, transitively.  A name that
    is not a module file (`from . import __version__`) stands for the package's __init__."""
    package_dir = Path(package_dir)
    seen, todo = set(), list(names)
    while todo:
        name = todo.pop()
        if not (package_dir / f"{name}.py").exists():
            name = "__init__"
        if name in seen:
            continue
        seen.add(name)
        todo.extend(imported_modules(ast.parse((package_dir / f"{name}.py").read_text())))
    return seen


def _names_used(node):
    return {child.id for child in ast.walk(node) if isinstance(child, ast.Name)}


def stage_dependencies(stage, package_dir):
    """What the rule running `stage` depends on: ({name: source} of the stage function, the
    jamshock.stages helpers and module-level names it uses, and that module's imports;
    the sorted jamshock modules it imports, transitively).  Raises ValueError if
    jamshock.stages has no `<stage>_stage`."""
    package_dir = Path(package_dir)
    source = (package_dir / "stages.py").read_text()
    tree = ast.parse(source)
    functions = {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}
    assigned = {target.id: node for node in tree.body if isinstance(node, ast.Assign)
                for target in node.targets if isinstance(target, ast.Name)}
    imports = [node for node in tree.body if isinstance(node, ast.ImportFrom | ast.Import)]
    entry = f"{stage}_stage"
    if entry not in functions:
        raise ValueError(f"stage {stage!r} is not allowed; jamshock.stages has no {entry}()")
    chosen, todo = {}, [entry]
    while todo:
        name = todo.pop()
        node = functions.get(name) or assigned.get(name)
        if name in chosen or node is None:
            continue
        chosen[name] = node
        todo.extend(_names_used(node))
    modules = set()
    for node in list(chosen.values()) + imports:
        modules |= imported_modules(node)
    parts = {name: ast.get_source_segment(source, node) for name, node in chosen.items()}
    parts["<imports>"] = "\n".join(ast.get_source_segment(source, node) for node in imports)
    return parts, sorted(module_closure(modules, package_dir))


def stage_code_version(stage, package_dir):
    """16-hex-digit hash of `stage_dependencies`: the rule's `code` param."""
    parts, modules = stage_dependencies(stage, package_dir)
    digest = hashlib.sha256()
    for name in sorted(parts):
        digest.update(name.encode())
        digest.update(parts[name].encode())
    for name in modules:
        digest.update(name.encode())
        digest.update((Path(package_dir) / f"{name}.py").read_bytes())
    return digest.hexdigest()[:16]
