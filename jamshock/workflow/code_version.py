"""What a workflow rule's results depend on in the jamshock sources, as a hash (the rules'
`code` param): the job function the rule runs (`jamshock.workflow.jobs.<rule>_job`), the
helpers of `jamshock.workflow.jobs` it calls and the module-level names it uses, and every
jamshock module these import, transitively (imports read from the sources, not executed).

So a rule reruns when the code it runs changes and not when another rule's does: an edit of
`output/figures.py` reruns `figures` (and `report`, whose input changed), an edit of the force
kernel reruns everything from the packings on.  The hash covers file contents only, so a
project directory that is moved or copied, or a package installed elsewhere, reruns nothing.

Modules are named by their dotted path below the package (`md.forces`); a package's
`__init__` counts only where the package itself or a name defined in it is imported
(`from .. import __version__`, `import jamshock.md`): the subpackages' hold nothing but their
docstrings.
"""

import ast
import functools
import hashlib
import io
from pathlib import Path

JOBS = "workflow.jobs"


def module_file(name, package_dir):
    """The source file of module `name` ('md.forces', or 'md.__init__' for a package)."""
    return Path(package_dir, *name.split(".")).with_suffix(".py")


def _module(parts, package_dir):
    """The module the dotted path `parts` names: a module file, or a package's __init__
    ([] is the top package); None if neither exists."""
    name = ".".join(parts)
    if parts and module_file(name, package_dir).exists():
        return name
    init = ".".join(parts + ["__init__"])
    return init if module_file(init, package_dir).exists() else None


def _resolve(parts, names, package_dir):
    """Modules that `from <parts> import <names>` reads: the module `parts`, or, for a package,
    each name that is a module or subpackage of it and the package's __init__ for names
    defined there."""
    if parts and module_file(".".join(parts), package_dir).exists():
        return {".".join(parts)}
    found = set()
    for name in names:
        found.add(_module(parts + [name], package_dir) or _module(parts, package_dir))
    return found - {None}


def imported_modules(node, here, package_dir):
    """The jamshock modules an AST node of a module in package `here` ('' for the top level,
    'workflow' for jamshock/workflow) imports anywhere: `from .x import ...`,
    `from ..md import forces`, `from .. import __version__`, `from jamshock.md.forces import
    ...`, `from jamshock import units`, `import jamshock.md.forces`."""
    package = here.split(".") if here else []
    found = set()
    for child in ast.walk(node):
        if isinstance(child, ast.ImportFrom):
            names = [alias.name for alias in child.names]
            if child.level:
                base = package[:len(package) - (child.level - 1)]
                parts = base + (child.module.split(".") if child.module else [])
            elif child.module == "jamshock" or (child.module or "").startswith("jamshock."):
                parts = child.module.split(".")[1:]
            else:
                continue
            found |= _resolve(parts, names, package_dir)
        elif isinstance(child, ast.Import):
            for alias in child.names:
                if alias.name.startswith("jamshock."):
                    found.add(_module(alias.name.split(".")[1:], package_dir))
    return found - {None}


@functools.lru_cache(maxsize=None)
def _parsed(source):
    """The AST of a module's source.  Keyed by the text itself, so an edited file is parsed
    again; a workflow hashes 20 or more rules, each reading the same modules."""
    return ast.parse(source)


@functools.lru_cache(maxsize=None)
def _module_imports(name, source, package_dir):
    """imported_modules of the whole module `name` whose text is `source`."""
    return frozenset(imported_modules(_parsed(source), name.rpartition(".")[0], package_dir))


def module_closure(names, package_dir):
    """The modules `names` and all jamshock modules they import, transitively."""
    seen, todo = set(), list(names)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        source = module_file(name, package_dir).read_text()
        todo.extend(_module_imports(name, source, str(package_dir)))
    return seen


def _source_segments(source, nodes):
    """ast.get_source_segment(source, node) of each node, the source split into lines once
    (ast splits it again for every node: seconds over the jobs module's helpers)."""
    # lines end at \n, \r or \r\n only, as ast's own splitter has them (str.splitlines also
    # splits at form feeds and other separators)
    lines = io.StringIO(source, newline="").readlines()
    segments = []
    for node in nodes:
        first, last = node.lineno - 1, node.end_lineno - 1
        if first == last:
            segments.append(lines[first].encode()[node.col_offset:node.end_col_offset].decode())
            continue
        head = lines[first].encode()[node.col_offset:].decode()
        tail = lines[last].encode()[:node.end_col_offset].decode()
        segments.append("".join([head, *lines[first + 1:last], tail]))
    return segments


def _names_used(node):
    return {child.id for child in ast.walk(node) if isinstance(child, ast.Name)}


def job_dependencies(rule, package_dir):
    """What the rule's job depends on: ({name: source} of the job function, the
    jamshock.workflow.jobs helpers and module-level names it uses, and that module's imports;
    the sorted jamshock modules it imports, transitively).  Raises ValueError if
    jamshock.workflow.jobs has no `<rule>_job`."""
    source = module_file(JOBS, package_dir).read_text()
    tree = _parsed(source)
    functions = {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}
    assigned = {target.id: node for node in tree.body if isinstance(node, ast.Assign)
                for target in node.targets if isinstance(target, ast.Name)}
    imports = [node for node in tree.body if isinstance(node, ast.ImportFrom | ast.Import)]
    entry = f"{rule}_job"
    if entry not in functions:
        raise ValueError(f"rule {rule!r} is not allowed; jamshock.{JOBS} has no {entry}()")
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
        modules |= imported_modules(node, JOBS.rpartition(".")[0], package_dir)
    parts = dict(zip(chosen, _source_segments(source, chosen.values()), strict=True))
    parts["<imports>"] = "\n".join(_source_segments(source, imports))
    return parts, sorted(module_closure(modules, package_dir))


def job_code_version(rule, package_dir):
    """16-hex-digit hash of `job_dependencies`: the rule's `code` param."""
    parts, modules = job_dependencies(rule, package_dir)
    digest = hashlib.sha256()
    for name in sorted(parts):
        digest.update(name.encode())
        digest.update(parts[name].encode())
    for name in modules:
        digest.update(name.encode())
        digest.update(module_file(name, package_dir).read_bytes())
    return digest.hexdigest()[:16]
