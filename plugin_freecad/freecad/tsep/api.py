"""The workbench's computations, without the GUI: the solids of a FreeCAD document as tsep
parts, and the analysis of them (docs/freecad.md).

Geometry comes from FreeCAD's own tessellation (Part's `Shape.tessellate`), so no second
OpenCASCADE is loaded: every solid of the given objects, in the document's global coordinates
(placements of App::Part containers and App::Link objects composed), becomes one part named by
its object's Label (`Label#2`, ... when an object has several solids). The mesh vertices are
snapped to the STEP reader's grid (2^-10 mm, finer for a deflection below 1/16 mm), and the
contact tolerance is derived from the tessellation as there: twice the deflection plus twice the
grid, so that touching faces and
zero-clearance cylinders are contacts, not overlaps.
"""
import math
from dataclasses import dataclass, field
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

import FreeCAD

from . import _native

# The STEP reader's grid (core/src/io/cad_io.cpp, docs/step.md): 2^-10 mm, or 2^6 below the
# deflection when that is finer, at most 2^-60 mm.
GRID_BITS, GRID_BELOW_DEFLECTION, FINEST_GRID_BITS = 10, 6, 60
MIN_DEFLECTION, MAX_DEFLECTION = 1e-6, 1.0


def grid_bits(deflection: float) -> int:
    """The grid of the mesh vertices is 2^-grid_bits(deflection) mm."""
    if not (deflection > 0 and math.isfinite(deflection)):
        return GRID_BITS
    e = math.frexp(deflection)[1] - 1  # 2^e <= deflection < 2^(e+1), as std::ilogb
    return min(max(GRID_BELOW_DEFLECTION - e, GRID_BITS), FINEST_GRID_BITS)


def contact_tolerance(deflection: float) -> float:
    """The tolerance the STEP reader derives from a deflection (docs/step.md)."""
    return 2.0 * deflection + math.ldexp(2.0, -grid_bits(deflection))


def _snap(x: float, bits: int) -> float:
    return math.ldexp(round(math.ldexp(x, bits)), -bits)


@dataclass
class SolidPart:
    """One part: a solid of a document object, in global coordinates."""
    name: str
    obj: object                     # the FreeCAD document object it belongs to
    solid: object                   # Part.Solid, global coordinates
    fixed: bool = False


@dataclass
class Model:
    """The parts of a selection and how they were meshed."""
    parts: List[SolidPart] = field(default_factory=list)
    deflection: float = 0.0
    tolerance: float = 0.0

    def names(self) -> List[str]:
        return [p.name for p in self.parts]

    def objects_by_name(self) -> Dict[str, object]:
        return {p.name: p.obj for p in self.parts}


def _global_shape(obj):
    """obj's shape in the document's global coordinates, or None when it has none."""
    import Part
    try:
        # Links and objects inside App::Part containers: getShape composes the placements of the
        # object's parents when given the object alone, with transform=True.
        shape = Part.getShape(obj, "", needSubElement=False, transform=True)
    except Exception:
        shape = getattr(obj, "Shape", None)
    if shape is None or shape.isNull():
        return None
    shape = shape.copy()
    # getShape applies obj's own placement; the containers above it are added here.
    parents = obj.getParentGeoFeatureGroup() if hasattr(obj, "getParentGeoFeatureGroup") else None
    if parents is not None:
        shape.Placement = parents.getGlobalPlacement().multiply(shape.Placement)
    return shape


def _is_container(obj) -> bool:
    return obj.isDerivedFrom("App::Part") or obj.isDerivedFrom("App::DocumentObjectGroup")


def default_objects(doc) -> list:
    """The visible objects with solids of the document that are not containers (what the
    user sees: a container's children are taken themselves)."""
    out = []
    for obj in doc.Objects:
        if _is_container(obj) or not getattr(obj, "Visibility", True):
            continue
        shape = getattr(obj, "Shape", None)
        if obj.isDerivedFrom("App::Link") or (shape is not None and not shape.isNull()
                                               and shape.Solids):
            out.append(obj)
    return out


def collect(objects: Optional[Iterable] = None, doc=None,
            fixed: Iterable = (), minimum: int = 2) -> Model:
    """The solids of `objects` (default: default_objects of `doc`, the active document), each a
    part. `fixed`: objects (or their Labels) whose solids never move. ValueError when fewer
    than `minimum` solids are found."""
    doc = doc or FreeCAD.ActiveDocument
    if objects is None:
        if doc is None:
            raise ValueError("no document is open")
        objects = default_objects(doc)
    fixed_labels = {f if isinstance(f, str) else f.Label for f in fixed}
    model = Model()
    for obj in objects:
        if _is_container(obj):
            # A selected container: its visible members with solids, in the container's order
            # (sub-containers in turn).
            members = [o for o in getattr(obj, "Group", []) if getattr(o, "Visibility", True)]
            if not members:
                continue
            inner = collect(members, doc, fixed, minimum=0)
            for p in inner.parts:
                p.fixed = p.fixed or obj.Label in fixed_labels
            model.parts.extend(inner.parts)
            continue
        shape = _global_shape(obj)
        if shape is None:
            continue
        solids = shape.Solids
        for k, solid in enumerate(solids):
            name = obj.Label if len(solids) == 1 else f"{obj.Label}#{k + 1}"
            model.parts.append(SolidPart(name, obj, solid, obj.Label in fixed_labels))
    if len(model.parts) < minimum:
        raise ValueError(f"{len(model.parts)} solid(s) selected: an assembly needs two or more")
    return model


def default_deflection(model: Model) -> float:
    """0.001 times the diagonal of the parts' box, within [1e-6, 1] mm (the STEP reader's)."""
    box = model.parts[0].solid.BoundBox
    for p in model.parts[1:]:
        box.add(p.solid.BoundBox)
    return min(max(0.001 * box.DiagonalLength, MIN_DEFLECTION), MAX_DEFLECTION)


def mesh_of(solid, deflection: float) -> Tuple[List[Tuple[float, float, float]],
                                                List[Tuple[int, int, int]]]:
    """The solid's closed triangle mesh: FreeCAD's tessellation, vertices snapped to the grid
    and welded, triangles that the snap made degenerate dropped."""
    points, facets = solid.tessellate(deflection)
    bits = grid_bits(deflection)
    index: Dict[Tuple[float, float, float], int] = {}
    vertices: List[Tuple[float, float, float]] = []
    remap = []
    for p in points:
        key = (_snap(p.x, bits), _snap(p.y, bits), _snap(p.z, bits))
        k = index.get(key)
        if k is None:
            k = index[key] = len(vertices)
            vertices.append(key)
        remap.append(k)
    triangles = []
    for a, b, c in facets:
        t = (remap[a], remap[b], remap[c])
        if len(set(t)) == 3:
            triangles.append(t)
    return vertices, triangles


def build(model: Model, tsep_module=None, deflection: Optional[float] = None,
          tolerance: Optional[float] = None):
    """(context, assembly) of the model, meshed at `deflection` (default: default_deflection)
    with the contact tolerance `tolerance` (default: contact_tolerance(deflection)). The
    caller closes the context."""
    tsep = tsep_module or _native.load()
    model.deflection = deflection if deflection is not None else default_deflection(model)
    if not model.deflection > 0:
        raise ValueError("the deflection must be > 0")
    model.tolerance = tolerance if tolerance is not None else contact_tolerance(model.deflection)
    ctx = tsep.Context()
    try:
        assembly = ctx.assembly(3)
        for p in model.parts:
            vertices, triangles = mesh_of(p.solid, model.deflection)
            assembly.add_mesh(p.name, vertices, triangles, fixed=p.fixed)
        assembly.tolerance = model.tolerance
    except BaseException:
        ctx.close()
        raise
    return ctx, assembly


def analyze(objects: Optional[Sequence] = None, query: str = "disassemble",
            tolerance: Optional[float] = None, time_limit: Optional[float] = None,
            fixed: Iterable = (), deflection: Optional[float] = None, progress=None,
            **options) -> dict:
    """The tsep-result document (CONTRACT.md section 4) of `query` on the solids of `objects`
    (default: the visible solids of the active document), part names = object Labels. Raises
    tsep.BadInputError when parts overlap beyond the tolerance (the message names the pairs),
    ValueError for fewer than two solids. Other options as tsep.Assembly.check."""
    model = collect(objects, fixed=fixed)
    ctx, assembly = build(model, deflection=deflection, tolerance=tolerance)
    with ctx:
        result = assembly.check(query, time_limit=time_limit, progress=progress, **options)
        doc = dict(result.document)
    doc["freecad"] = {"deflection": model.deflection, "tolerance": model.tolerance,
                      "objects": {p.name: p.obj.Name for p in model.parts}}
    return doc


# ---- Plans as placements ----------------------------------------------------------------------

def tree_moves(node: dict, out=None) -> List[Tuple[List[str], List[dict]]]:
    """The steps of a disassembly tree in the order they happen: (group, moves) per step, a
    node's plan before its children's (each group goes on from where its parent left it)."""
    out = [] if out is None else out
    for step in (node.get("plan") or {}).get("steps", []):
        out.append((node["parts"], step["moves"]))
    for child in node.get("children", []):
        tree_moves(child, out)
    return out


def plan_steps(doc: dict) -> List[List[dict]]:
    """Every step of a result in order: the whole tree for a disassembly, else the plan."""
    if doc.get("disassembly"):
        return [moves for _group, moves in tree_moves(doc["disassembly"])]
    return [step["moves"] for step in (doc.get("plan") or {}).get("steps", [])]


def offsets_after(doc: dict, steps: Optional[int] = None) -> Dict[str, Tuple[float, float, float]]:
    """Each part's total translation after the first `steps` steps (default: all)."""
    total = {name: (0.0, 0.0, 0.0) for name in doc["parts"]}
    for moves in plan_steps(doc)[:steps]:
        for m in moves:
            x, y, z = total[m["part"]]
            t = m["translation"]
            total[m["part"]] = (x + t[0], y + t[1], z + t[2])
    return total


# ---- Removability of single parts -------------------------------------------------------------

def removability(model: Model, names: Optional[Sequence[str]] = None,
                 time_limit: Optional[float] = None, tsep_module=None,
                 should_stop=None) -> Dict[str, dict]:
    """Per part (default: every part): whether it comes off alone in one straight motion now
    (query single with the part as target), in which direction (the part's own translation),
    and when it does not, the parts that block it along each axis direction. Values:
    {"removable": True/False/None (undecided), "translation": [x, y, z] or None,
     "blocking": {"+x": [names], ...} (stuck parts), "reason": why undecided or None}.
    should_stop(), when given, is asked before each part: once true, the parts left are
    undecided, reason "cancelled"."""
    ctx, assembly = build(model, tsep_module, model.deflection or None, model.tolerance or None)
    out = {}
    with ctx:
        for name in names or model.names():
            if should_stop is not None and should_stop():
                out[name] = {"removable": None, "translation": None, "blocking": {},
                             "reason": "cancelled"}
                continue
            r = assembly.check("single", target=name, time_limit=time_limit)
            entry = {"removable": None, "translation": None, "blocking": {}, "reason": r.reason}
            if r.verdict == "separable":
                entry["removable"] = True
                # The part moves, or all the others do together (when it is the one held):
                # the part's own motion is the relative one.
                (moves,) = r.plan
                by_part = {m["part"]: m["translation"] for m in moves}
                t = by_part.get(name)
                if t is None:
                    t = [-c for c in next(iter(by_part.values()))]
                entry["translation"] = list(t)
            elif r.verdict == "not_separable":
                entry["removable"] = False
                entry["blocking"] = r.axis_blocking.get(name, {})
            out[name] = entry
    return out


def blockers_of(entry: dict) -> List[str]:
    """Every part that blocks a part along some axis direction (removability entry)."""
    seen = []
    for names in entry.get("blocking", {}).values():
        for n in names:
            if n not in seen:
                seen.append(n)
    return seen


def stuck_group(doc: dict) -> Optional[List[str]]:
    """The first group of a result that did not come apart (a disassembly tree's first stuck or
    undecided group of two or more parts; the whole assembly for other queries), or None."""
    tree = doc.get("disassembly")
    if tree is None:
        return None if doc["verdict"] == "separable" else list(doc["parts"])

    def walk(node):
        if not node.get("children"):
            return node["parts"] if len(node["parts"]) > 1 and node["verdict"] != "separable" \
                else None
        for c in node["children"]:
            found = walk(c)
            if found:
                return found
        return None
    return walk(tree)


# ---- What would have to change: the overlap query (docs/overlap.md) ---------------------------

def overlap(model: Model, names: Optional[Sequence[str]] = None,
            max_overlap: Optional[float] = None, time_limit: Optional[float] = None,
            tsep_module=None, progress=None) -> dict:
    """The overlap query on the parts `names` of the model (default: all; the others left
    out): the tsep-result document, whose "overlap" names the pairs, contacts and features
    that would have to change. Parts are meshed as the model was."""
    names = list(names or model.names())
    sub = Model([p for p in model.parts if p.name in names])
    if len(sub.parts) < 2:
        raise ValueError("the overlap query needs two or more parts")
    # As the model was meshed (a tolerance of 0 included), else with the defaults.
    meshed = model.deflection > 0
    ctx, assembly = build(sub, tsep_module, model.deflection if meshed else None,
                          model.tolerance if meshed else None)
    with ctx:
        result = assembly.check("overlap", max_overlap=max_overlap, time_limit=time_limit,
                                progress=progress)
        return dict(result.document)


def feature_faces(model: Model, doc: dict) -> Dict[str, List[int]]:
    """Per document object (its Name), the indices (from 0, in its Shape.Faces) of the faces
    that carry the features of an overlap result: the face nearest each feature triangle's
    centroid, in the object's global shape."""
    objects = model.objects_by_name()
    shapes: Dict[str, object] = {}
    out: Dict[str, List[int]] = {}
    for pair in (doc.get("overlap") or {}).get("pairs", []):
        for f in pair["features"]:
            obj = objects.get(f["part"])
            if obj is None or f["kind"] != "triangle" or not f["points"]:
                continue
            if obj.Name not in shapes:
                shapes[obj.Name] = _global_shape(obj)
            shape = shapes[obj.Name]
            if shape is None:
                continue
            import Part
            c = [sum(p[k] for p in f["points"]) / len(f["points"]) for k in range(3)]
            here = Part.Vertex(FreeCAD.Vector(*c))
            best = min(range(len(shape.Faces)),
                       key=lambda k: here.distToShape(shape.Faces[k])[0])
            faces = out.setdefault(obj.Name, [])
            if best not in faces:
                faces.append(best)
    return out


# ---- Moving document objects along a plan -----------------------------------------------------

def _parent_placement(obj):
    parent = obj.getParentGeoFeatureGroup() if hasattr(obj, "getParentGeoFeatureGroup") else None
    return parent.getGlobalPlacement() if parent is not None else FreeCAD.Placement()


def moved_placement(obj, base, t) -> "FreeCAD.Placement":
    """The local placement that moves obj (at local placement `base`) by the global
    translation t, through the placements of its containers."""
    parent = _parent_placement(obj)
    shift = FreeCAD.Placement(FreeCAD.Vector(*t), FreeCAD.Rotation())
    return parent.inverse().multiply(shift).multiply(parent).multiply(base)


class PlanMotion:
    """A plan replayed on the document: set(s) puts every object where the plan has it after
    s steps (fractions interpolate within a step), restore() puts everything back. An object
    with several solids follows its first solid's part."""

    def __init__(self, model: Model, doc: dict):
        self.doc = doc
        self.steps = plan_steps(doc)
        self.objects = []
        seen = set()
        for p in model.parts:
            if p.obj.Name not in seen:
                seen.add(p.obj.Name)
                self.objects.append((p.obj, p.name, p.obj.Placement.copy()))

    def offsets(self, s: float) -> Dict[str, Tuple[float, float, float]]:
        whole = int(math.floor(s))
        total = offsets_after(self.doc, whole)
        if whole < len(self.steps) and s > whole:
            f = s - whole
            for m in self.steps[whole]:
                x, y, z = total[m["part"]]
                t = m["translation"]
                total[m["part"]] = (x + f * t[0], y + f * t[1], z + f * t[2])
        return total

    def set(self, s: float) -> None:
        offsets = self.offsets(s)
        for obj, name, base in self.objects:
            obj.Placement = moved_placement(obj, base, offsets[name])

    def restore(self) -> None:
        for obj, _name, base in self.objects:
            obj.Placement = base


def exploded_view(model: Model, doc: dict, fc_doc=None, label: str = "Exploded view"):
    """A new group in the document with a copy of every part's solid moved by its total
    translation in the plan (one undo step). Returns the group."""
    fc_doc = fc_doc or FreeCAD.ActiveDocument
    offsets = offsets_after(doc)
    fc_doc.openTransaction(label)
    try:
        group = fc_doc.addObject("App::DocumentObjectGroup", "ExplodedView")
        group.Label = label
        for p in model.parts:
            shape = p.solid.copy()
            shape.translate(FreeCAD.Vector(*offsets[p.name]))
            copy = fc_doc.addObject("Part::Feature", "Exploded")
            copy.Label = f"{p.name} (exploded)"
            copy.Shape = shape
            group.addObject(copy)
        fc_doc.recompute()
    except BaseException:
        fc_doc.abortTransaction()
        raise
    fc_doc.commitTransaction()
    return group
