#!/usr/bin/env python3
"""Holds the includes of granpipe's layers to the table of ARCHITECTURE.md.

The table is the block of ARCHITECTURE.md fenced as ```layers: one line per layer,

    name: public layers | private layers

public: the layers its headers include (its users need them too), private: the layers
only its sources include. CMake links the layer targets from the same lines
(cmake/GranpipeLayers.cmake). A layer's folder is src/<name>/, or <name>/ beside src/.

The check fails, naming the file and line, when
  - a file of a layer includes a layer the table does not give it (up the table, or
    sideways where nothing is drawn), or one of its headers includes a private layer;
  - the table gives a layer another that none of its files includes, or gives as private
    one that a header includes (the table draws an edge the code does not have);
  - the table has a cycle, names a layer twice or one without a folder, or a folder of
    src/ is not in it.

Usage: check_layers.py [ROOT]         ROOT: the source tree (default: this file's ../..)
       check_layers.py --graph [ROOT] prints the table the includes draw
"""

import pathlib
import re
import sys

BLOCK = re.compile(r"^```layers[ \t]*\n(.*?)^```", re.M | re.S)
LINE = re.compile(r"^([a-z_]+):([a-z_ ]*)(?:\|([a-z_ ]*))?$")
INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"([a-z_]+)/[^"]*"', re.M)


class TableError(Exception):
    pass


def read_table(architecture):
    """{layer: (public set, private set)} in the table's order, from ARCHITECTURE.md."""
    text = architecture.read_text()
    block = BLOCK.search(text)
    if not block:
        raise TableError(f"{architecture.name}: no block fenced as ```layers")
    first_line = text[: block.start(1)].count("\n") + 1
    table = {}
    for n, raw in enumerate(block.group(1).splitlines(), first_line):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        m = LINE.match(line)
        if not m:
            raise TableError(f"{architecture.name}:{n}: not 'name: public | private': {raw!r}")
        name, public, private = m.group(1), set(m.group(2).split()), set((m.group(3) or "").split())
        if name in table:
            raise TableError(f"{architecture.name}:{n}: layer {name} appears twice")
        table[name] = (public, private)
    return table


def layer_folder(root, name):
    inside = root / "src" / name
    return inside if inside.is_dir() else root / name


def layer_files(folder):
    return sorted(p for p in folder.iterdir() if p.suffix in (".hpp", ".cpp") and p.is_file())


def includes(path):
    """[(line, layer)] of the includes "layer/..." of a file."""
    text = path.read_text()
    return [(text[: m.start()].count("\n") + 1, m.group(1)) for m in INCLUDE.finditer(text)]


def cycle(table):
    """A cycle of the table as a list of layers, or None."""
    state = {}

    def visit(layer, path):
        state[layer] = "open"
        for dep in sorted(table[layer][0] | table[layer][1]):
            if dep not in table:
                continue
            if state.get(dep) == "open":
                return path[path.index(dep):] + [dep]
            if dep not in state:
                found = visit(dep, path + [dep])
                if found:
                    return found
        state[layer] = "done"
        return None

    for layer in table:
        if layer not in state:
            found = visit(layer, [layer])
            if found:
                return found
    return None


def used_layers(root, table):
    """{layer: {dep: [(file, line, from a header)]}} over the folders of the table."""
    used = {}
    for name in table:
        folder = layer_folder(root, name)
        uses = used.setdefault(name, {})
        if not folder.is_dir():
            continue
        for path in layer_files(folder):
            for line, dep in includes(path):
                if dep != name:
                    uses.setdefault(dep, []).append((path, line, path.suffix == ".hpp"))
    return used


def check(root):
    """The problems found, one message each (empty: the layers hold)."""
    root = pathlib.Path(root)
    architecture = root / "ARCHITECTURE.md"
    try:
        table = read_table(architecture)
    except TableError as e:
        return [str(e)]
    problems = []

    def rel(path):
        return path.relative_to(root)

    def drawn(name):
        public, private = table[name]
        line = f"{name}: {' '.join(sorted(public))}" + (f" | {' '.join(sorted(private))}" if private else "")
        return f"ARCHITECTURE.md, ```layers: '{line}'"

    for name, (public, private) in table.items():
        if not layer_folder(root, name).is_dir():
            problems.append(f"layer {name} has no folder (src/{name}/ or {name}/)")
        for dep in sorted((public | private) - set(table)):
            problems.append(f"layer {name} uses {dep}, which is not a layer ({drawn(name)})")
        for dep in sorted(public & private):
            problems.append(f"layer {name} gives {dep} as public and private ({drawn(name)})")
    for folder in sorted((root / "src").iterdir()):
        if folder.is_dir() and layer_files(folder) and folder.name not in table:
            problems.append(f"src/{folder.name}/ is not a layer of the table ({architecture.name})")
    loop = cycle(table)
    if loop:
        problems.append(f"the table has a cycle: {' -> '.join(loop)}")

    used = used_layers(root, table)
    for name, (public, private) in table.items():
        for dep, sites in sorted(used[name].items()):
            for path, line, header in sites:
                if dep not in table:
                    problems.append(f"{rel(path)}:{line}: includes {dep}/, which is not a layer")
                elif dep not in public | private:
                    problems.append(f"{rel(path)}:{line}: {name} may not use {dep} ({drawn(name)})")
                elif header and dep in private:
                    problems.append(
                        f"{rel(path)}:{line}: a header of {name} includes {dep}, a private layer "
                        f"of {name}: its users need it too, so the table must give it as public "
                        f"({drawn(name)})")
        for dep in sorted(public):
            if not any(header for _, _, header in used[name].get(dep, [])):
                problems.append(f"layer {name}: no header includes {dep}, given as public ({drawn(name)})")
        for dep in sorted(private):
            if dep not in used[name]:
                problems.append(f"layer {name}: no file includes {dep}, given as private ({drawn(name)})")
    return problems


def graph(root):
    """The table the includes draw, in the table's order, as lines of the block."""
    root = pathlib.Path(root)
    table = read_table(root / "ARCHITECTURE.md")
    lines = []
    for name, uses in used_layers(root, table).items():
        public = sorted(d for d, sites in uses.items() if any(h for _, _, h in sites))
        private = sorted(d for d in uses if d not in public)
        lines.append(f"{name + ':':<11} {' '.join(public)}" + (f" | {' '.join(private)}" if private else ""))
    return lines


def main(argv):
    args = argv[1:]
    if args and args[0] == "--graph":
        root = args[1] if len(args) > 1 else pathlib.Path(__file__).resolve().parents[2]
        print("\n".join(graph(root)))
        return 0
    root = args[0] if args else pathlib.Path(__file__).resolve().parents[2]
    problems = check(root)
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"check_layers: {len(problems)} problem(s); the layers and their table are in "
              f"ARCHITECTURE.md", file=sys.stderr)
        return 1
    print("check_layers: every include follows the table of ARCHITECTURE.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
