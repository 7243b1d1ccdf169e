#!/usr/bin/env python3
"""Checks the include graph of the core library (docs/reference/ARCHITECTURE.md, "Layers").

A module is a file stem: include/drift_seakeeping/NAME.hpp and src/core/NAME.cpp are module NAME
(also inside a method's folder, include/drift_seakeeping/methods/M/ and src/core/methods/M/);
a .cpp without a header of its stem (asm_method.cpp, ...) is a module of its own. Every
`#include "drift_seakeeping/X.hpp"` (or "drift_seakeeping/methods/M/X.hpp") of a module's files
is an arrow from it to module X.

Fails (exit 1) when
  * the arrows form a cycle (each strongly connected set of modules is printed with one cycle
    through it),
  * a module is missing from LAYERS (every core module has a declared layer) or LAYERS names a
    module that does not exist, or
  * an arrow points from a lower layer to a higher one.

Usage: check_layers.py [--root DIR] [--graph]   (--graph prints every module's arrows)
"""
import argparse
import pathlib
import re
import sys

# The layers, lowest first: a module includes only modules of its own layer or of lower ones.
LAYER_ORDER = [
    "foundation",       # types, units, numerics, the ship condition and the method ids
    "hull",             # the hull description, its surface, section contours and cuts, hydrostatics
    "panels",           # the solver's panels of a section
    "solver",           # the 2D section solver and its Green function
    "database",         # the frequency lattice of solved sections and its files
    "synthesis",        # sectional forces and their integration over the strips; the equations
    "method-terms",     # the terms one method adds: oblique cuts, O(tau) cross flow, drift lattice
    "options",          # the model options, their schema and the request limits
    "methods",          # the DriftMethod objects (frame, cuts, terms, limits) and their registry
    "model",            # the SeakeepingModel facade and its results
    "post-processing",  # what builds on the results: sea states, criteria, exports
]

LAYERS = {
    "types": "foundation",
    "conventions": "foundation",
    "config_node": "foundation",
    "cancellation": "foundation",
    "parallel": "foundation",
    "interpolation": "foundation",
    "quadrature": "foundation",
    "exponential_integral": "foundation",
    "ship_condition": "foundation",
    "hull_description": "hull",
    "section_contour": "hull",
    "hull": "hull",
    "mesh_hull": "hull",
    "mesh_import": "hull",
    "mesh_export": "hull",
    "reference_point": "hull",
    "strip_sections": "hull",
    "hydrostatics": "hull",
    "hull_checks": "hull",
    "section_panelling": "panels",
    "section_geometry": "panels",
    "longitudinal_slope": "panels",
    "green_function": "solver",
    "line_source_interaction": "solver",
    "section_solver": "solver",
    "section_surge": "solver",
    "drift_correction_terms": "solver",
    "section_database": "database",
    "section_cache": "database",
    "section_excitation": "synthesis",
    "strip_synthesis": "synthesis",
    "motion_solver": "synthesis",
    "energy_relation": "synthesis",
    "unified_section_flow": "synthesis",
    "ikeda_roll_damping": "synthesis",
    "viscous_roll_damping": "synthesis",
    "oblique_cuts": "method-terms",
    "drift_correction": "method-terms",
    "drift_correction_synthesis": "method-terms",
    "drift_lattice": "method-terms",
    "seakeeping_options": "options",
    "method_options": "options",
    "model_options": "options",
    "request_limits": "options",
    "drift_method": "methods",
    "method_limits": "methods",
    "strip_method": "methods",
    "asm_method": "methods",
    "drift_correction_method": "methods",
    "seakeeping_model": "model",
    "seakeeping_results": "model",
    "radiation_limits": "post-processing",
    "motion_spread": "post-processing",
    "wave_spectrum": "post-processing",
    "irregular_sea": "post-processing",
    "motion_raos": "post-processing",
    "point_motions": "post-processing",
    "seakeeping_criteria": "post-processing",
    "operability": "post-processing",
    "welch_spectra": "post-processing",
    "sea_state_simulation": "post-processing",
    "sea_state_forward_model": "post-processing",
    "sea_state_estimator": "post-processing",
    "sea_state_partitions": "post-processing",
    "sea_state_parametric_fit": "post-processing",
    "simulator_constants": "post-processing",
    "wamit_export": "post-processing",
    "yaml_config": "post-processing",
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"drift_seakeeping/(?:methods/[A-Za-z0-9_]+/)?([A-Za-z0-9_]+)\.hpp"')


def core_files(root):
    """The core's headers (not those of include/drift_seakeeping/ros/) and sources, with those of
    the method folders (include/drift_seakeeping/methods/NAME/, src/core/methods/NAME/)."""
    include, source = root / "include" / "drift_seakeeping", root / "src" / "core"
    return (sorted(include.glob("*.hpp")) + sorted(include.glob("methods/*/*.hpp")) +
            sorted(source.glob("*.cpp")) + sorted(source.glob("methods/*/*.cpp")))


def include_graph(root):
    """module -> set of included core modules (the headers under ros/ are not core modules)."""
    files = core_files(root)
    modules = {path.stem for path in files}
    graph = {module: set() for module in modules}
    for path in files:
        for line in path.read_text(encoding="utf-8").splitlines():
            match = INCLUDE.match(line)
            if match and match.group(1) in modules and match.group(1) != path.stem:
                graph[path.stem].add(match.group(1))
    return graph


def strongly_connected(graph):
    """Tarjan's strongly connected components with more than one module, each sorted."""
    index, low, stack, on_stack, components = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in sorted(graph[node]):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                components.append(sorted(component))

    sys.setrecursionlimit(10000)
    for node in sorted(graph):
        if node not in index:
            visit(node)
    return components


def cycle_through(graph, component):
    """A shortest cycle from the component's first module back to it, inside the component."""
    start, members = component[0], set(component)
    previous, frontier = {start: None}, [start]
    while frontier:
        following = []
        for node in frontier:
            for target in sorted(graph[node] & members):
                if target == start:
                    path = [start]
                    while node is not None:
                        path.append(node)
                        node = previous[node]
                    return list(reversed(path))
                if target not in previous:
                    previous[target] = node
                    following.append(target)
        frontier = following
    return [start]


def layer_violations(graph):
    """Arrows from a lower layer to a higher one, as (module, its layer, target, target's layer)."""
    rank = {layer: i for i, layer in enumerate(LAYER_ORDER)}
    out = []
    for module in sorted(graph):
        for target in sorted(graph[module]):
            if module in LAYERS and target in LAYERS and rank[LAYERS[module]] < rank[LAYERS[target]]:
                out.append((module, LAYERS[module], target, LAYERS[target]))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=pathlib.Path, default=pathlib.Path(__file__).resolve().parent.parent)
    parser.add_argument("--graph", action="store_true", help="print every module's arrows")
    args = parser.parse_args()
    graph = include_graph(args.root)
    if args.graph:
        for module in sorted(graph):
            print(f"{module} [{LAYERS.get(module, '?')}] -> {' '.join(sorted(graph[module]))}")
    failed = False
    components = strongly_connected(graph)
    for component in components:
        print(f"include cycle among {len(component)} modules ({', '.join(component)}): "
              + " -> ".join(cycle_through(graph, component)))
    failed |= bool(components)
    unlayered = sorted(set(graph) - set(LAYERS))
    for module in unlayered:
        print(f"module {module} has no layer in scripts/check_layers.py's LAYERS")
    failed |= bool(unlayered)
    stale = sorted(set(LAYERS) - set(graph))
    for module in stale:
        print(f"LAYERS names {module}, which is no core module")
    failed |= bool(stale)
    violations = layer_violations(graph)
    for module, layer, target, target_layer in violations:
        print(f"layer violation: {module} ({layer}) includes {target} ({target_layer})")
    failed |= bool(violations)
    arrows = sum(len(targets) for targets in graph.values())
    print(f"{len(graph)} core modules, {arrows} include arrows: {len(components)} cycles, "
          f"{len(unlayered) + len(stale)} table mismatches, {len(violations)} layer violations")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
