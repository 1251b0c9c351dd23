"""anygeo: rule files of recursive polygon subdivision, compiled and run from Python.

The same compiler, runtime and writers as ``anygeo-run`` (the library API, through the native
extension ``anygeo._native``); meshes come out as numpy arrays::

    import anygeo
    program = anygeo.compile("rules/q12_t9_p2_o10.rules", defines={"w1": 0.5})
    mesh = program.run(6)
    mesh.positions.shape, len(mesh), mesh.rule_names
    mesh.save("g6.obj")

docs/python.md is the reference.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import FaceLimitError

__all__ = [
    "CheckReport",
    "CheckResult",
    "CompileError",
    "Diagnostic",
    "Facade",
    "FaceLimitError",
    "Mesh",
    "Panel",
    "Param",
    "Program",
    "Solid",
    "compile",
    "compile_file",
    "compile_text",
]

START_SHAPE = 0xFFFFFFFF
"""The ``rule`` of a start face that no rule replaced."""

DEFAULT_MAX_FACES = 10_000_000
"""The largest mesh ``run`` makes unless told otherwise, as ``anygeo-run --max-faces``: about 400 MB of
arrays. A larger run is refused before any work (FaceLimitError); ``stream`` holds a few chunks
at a time and has no such limit."""


@dataclass(frozen=True)
class Diagnostic:
    """An error, warning or note of the compiler, where the command line would print it."""

    file: str
    line: int  # 0: about the file as a whole
    column: int
    end_column: Optional[int]
    severity: str  # "error", "warning" or "note"
    message: str
    notes: Tuple["Diagnostic", ...] = ()
    imported_from: Tuple[Tuple[str, int, int], ...] = ()

    @staticmethod
    def _of(d: dict) -> "Diagnostic":
        return Diagnostic(d["file"], d["line"], d["column"], d["end_column"], d["severity"], d["message"],
                          tuple(Diagnostic._of(n) for n in d["notes"]),
                          tuple((at["file"], at["line"], at["column"]) for at in d["imported_from"]))

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}: {self.severity}: {self.message}"


class CompileError(Exception):
    """A rule file that does not compile. ``str(error)`` is what ``anygeo-run`` prints."""

    def __init__(self, text: str, diagnostics: Sequence[Diagnostic]):
        super().__init__(text.rstrip("\n"))
        self.text = text
        self.diagnostics: List[Diagnostic] = list(diagnostics)


@dataclass(frozen=True)
class Param:
    """A ``param`` of the file: its value as run, its default, and the range a slider spans."""

    name: str
    value: float
    default: float
    min: float
    max: float
    range_declared: bool  # ``param w1 = 0.66 in 0 .. 1``; otherwise the default range
    line: int


@dataclass(frozen=True)
class CheckResult:
    label: str  # "rule Q12 (lib/q12.rules)", "generation 2"
    expected: str  # "4 triangles, 1 octagon, 12 nodes"
    passed: bool
    failures: Tuple[Diagnostic, ...]


@dataclass(frozen=True)
class CheckReport:
    """The file's ``expect`` blocks verified, as ``anygeo-run --check`` verifies them."""

    passed: int
    failed: int
    results: Tuple[CheckResult, ...]
    text: str  # as --check prints it

    def __bool__(self) -> bool:
        return self.failed == 0


StartMesh = Union["Mesh", Tuple[object, object, object]]


def _run_arguments(generations: int, start: Optional[StartMesh], frame: str, direction: Sequence[float],
                   unmatched: str, threads: Optional[int], max_faces: Optional[int],
                   seed: int) -> "_native.RunArguments":
    if isinstance(start, Mesh):
        start = (start.positions, start.face_sizes, start.face_corners)
    return _native.RunArguments(int(generations), start, frame, tuple(float(d) for d in direction), unmatched,
                                int(threads or 0), max_faces, int(seed))


class Mesh:
    """The last generation of a run: welded vertices and faces, as numpy arrays.

    ``positions`` (V x 3 float32), ``face_sizes`` (uint8), ``face_corners`` (uint32 indices into
    positions, face after face), ``face_starts`` (uint64: each face's first entry in face_corners),
    ``rule`` (uint32 index into ``rule_names``; ``START_SHAPE`` for a start face), ``root`` (uint32:
    the start face it descends from), ``material`` (uint32 index into ``materials``; 0, "", for a
    face of no material, and every face of a program without materials), ``generation_made`` (uint8: the
    generation each face was made in, ``generation`` but for a face carried since an earlier one:
    kept, refused by its guards, or of a size no rule takes; a start face 0). The vertices are those,
    in the order, of the OBJ that ``anygeo-run -o`` writes of the same run.
    """

    def __init__(self, arrays: dict, rule_names: List[str], generation: int,
                 program: Optional["Program"] = None, arguments=None, weld: str = "unit",
                 materials: Optional[List[str]] = None):
        self.positions: np.ndarray = arrays["positions"]
        self.face_sizes: np.ndarray = arrays["face_sizes"]
        self.face_corners: np.ndarray = arrays["face_corners"]
        self.face_starts: np.ndarray = arrays["face_starts"]
        self.rule: np.ndarray = arrays["rule"]
        self.root: np.ndarray = arrays["root"]
        self.material: np.ndarray = arrays["material"]
        self.generation_made: np.ndarray = arrays["generation_made"]
        self.rule_names: List[str] = rule_names
        self.materials: List[str] = materials or []
        self.generation: int = generation
        self._program = program
        self._arguments = arguments
        self._weld = weld

    def __len__(self) -> int:
        return len(self.face_sizes)

    def __repr__(self) -> str:
        return f"<anygeo.Mesh generation {self.generation}: {len(self)} faces, {len(self.positions)} vertices>"

    def save(self, path: Union[str, os.PathLike], weld: Optional[str] = None, color_by: str = "size",
             thickness: Optional[float] = None, frame: Optional[float] = None, base: Optional[float] = None,
             units: str = "mm", scale: float = 1.0, min_feature: float = 0.4, ascii_stl: bool = False) -> str:
        """Writes the run that made this mesh through the command line's writers, by the path's
        extension: .obj, .ply, .dxf, .glb, .svg, .png, or, for solids to print, .stl and .3mf
        (``thickness`` or ``base``, and ``frame``, ``units``, ``scale``, ``min_feature`` and
        ``ascii_stl`` as ``--solid``, ``--base``, ``--frame-width``, ... say; docs/fabrication.md).
        The run is made again (the writers stream faces as they come), so the file is byte for byte
        what ``anygeo-run -o`` writes; the arrays are not read. Returns the writer's summary
        ("wrote g6.obj: ...")."""
        if self._program is None:
            raise ValueError("a chunk of a stream cannot be saved on its own: save the run (program.run(...).save)")
        solid = None
        if thickness is not None or base is not None:
            solid = _solid_keywords(thickness, frame, base, units, scale, min_feature, ascii_stl)
        return _native.save(self._program._native, self._arguments, os.fspath(path), weld or self._weld, color_by,
                            solid, None)

    def cut_sheet(self, path: Union[str, os.PathLike], frame: Optional[float] = None,
                  sheet_size: Tuple[float, float] = (600, 400), units: str = "mm", scale: float = 1.0,
                  min_feature: float = 0.4) -> str:
        """Writes the run that made this mesh as a laser's cut sheets, .svg or .dxf in millimetres,
        as ``anygeo-run --cut-sheet`` does (``frame``, ``sheet_size``, ``units``, ``scale`` and
        ``min_feature`` as ``--frame-width``, ``--sheet-size``, ...; docs/fabrication.md): each
        panel's outline, its holes and its faces' frame openings. Returns the writer's summary."""
        if self._program is None:
            raise ValueError("a chunk of a stream cannot be saved on its own: save the run (program.run(...).save)")
        keywords = {"frame": frame, "units": units, "scale": scale, "min_feature": min_feature,
                    "width": float(sheet_size[0]), "height": float(sheet_size[1])}
        return _native.save(self._program._native, self._arguments, os.fspath(path), self._weld, "size", None,
                            keywords)

    def solid(self, thickness: Optional[float] = None, frame: Optional[float] = None, base: Optional[float] = None,
              units: str = "mm", scale: float = 1.0, min_feature: float = 0.4) -> "Solid":
        """Each face as the closed shell an STL or 3MF of this mesh holds: ``thickness`` behind the
        face (or down to the plane z = ``base``), a frame at least ``frame`` wide around an opening
        where given (faces carried from an earlier generation stay whole), after ``scale``. Faces
        with no shell (no area, crossing themselves) are left out and counted."""
        made = _native.solid(self.positions, self.face_sizes, self.face_corners,
                             self.generation_made != self.generation,
                             _solid_keywords(thickness, frame, base, units, scale, min_feature, False))
        return Solid(made)

    def _repr_png_(self) -> bytes:
        """The command line's PNG of this run, for Jupyter."""
        if self._program is None:
            raise ValueError("a chunk of a stream has no picture of its own")
        return _native.png(self._program._native, self._arguments, "size")


def _solid_keywords(thickness, frame, base, units, scale, min_feature, ascii_stl):
    return {"thickness": thickness, "frame": frame, "base": base, "units": units, "scale": scale,
            "min_feature": min_feature, "ascii_stl": ascii_stl}


class Solid:
    """``Mesh.solid``'s shells: ``positions`` (N x 3 float32, each shell's own vertices),
    ``triangles`` (M x 3 uint32, counter-clockwise seen from outside), ``face`` (uint64 per
    triangle: the mesh's face it is of), and what was made: ``shells``, ``degenerate`` (faces left
    out), ``frames_whole``, ``narrow`` (narrower than the minimum feature), ``volume`` and the
    ``warnings`` the command line prints."""

    def __init__(self, made: dict):
        self.positions: np.ndarray = made["positions"]
        self.triangles: np.ndarray = made["triangles"]
        self.face: np.ndarray = made["face"]
        report = made["report"]
        self.shells: int = report["shells"]
        self.degenerate: int = report["degenerate"]
        self.frames_whole: int = report["frames_whole"]
        self.narrow: int = report["narrow"]
        self.volume: float = report["volume"]
        self.warnings: List[str] = list(report["warnings"])

    def __repr__(self) -> str:
        return f"<anygeo.Solid: {self.shells} shells, {len(self.triangles)} triangles, volume {self.volume:.7g}>"


class Counts(list):
    """``Program.count``'s list, one ``dict`` per generation; ``exact`` is False where the numbers
    are upper bounds, as ``--count`` says "depends on ...; at most N". Where chance alone decides
    (guards on ``random``, ``generation`` and constants), ``expected`` is a list of the same shape
    with each generation's mean over seeds (floats), as ``--count``'s "about N"; else None."""

    def __init__(self, by_generation, exact: bool, expected=None):
        super().__init__(by_generation)
        self.exact = bool(exact)
        self.expected = expected


class _Compiled:
    """What a compiled file names: the rules and materials its meshes' arrays refer to."""

    def __init__(self, native):
        self._native = native

    @property
    def name(self) -> str:
        return self._native.name

    @property
    def rule_names(self) -> List[str]:
        """By rule index: the names the ``rule`` arrays refer to (a facade's, named after their
        files: "q3_t5.Q3")."""
        return self._native.rule_names

    @property
    def materials(self) -> List[str]:
        """By material index (0 is "", no material): the names the ``material`` arrays refer to;
        empty where no face statement names a material (a facade's: every panel's, merged by name)."""
        return self._native.materials


class Program(_Compiled):
    """A compiled rule file. Made by :func:`compile`."""

    @property
    def params(self) -> List[Param]:
        return [Param(**p) for p in _native.params(self._native)]

    def __repr__(self) -> str:
        return f"<anygeo.Program {self.name}: rules {', '.join(self.rule_names)}>"

    def run(self, generations: int, start: Optional[StartMesh] = None, frame: str = "face",
            threads: Optional[int] = None, weld: str = "unit", direction: Sequence[float] = (0, 0, 1),
            unmatched: str = "keep", max_faces: Optional[int] = DEFAULT_MAX_FACES, seed: int = 0) -> Mesh:
        """Runs ``generations`` generations and returns the last as a :class:`Mesh`.

        start: a mesh ``(positions, face_sizes, face_corners)`` or a Mesh, whose faces replace the
            file's start shape; frame: "face" (each start face in its own frame, relief along its
            normal, as ``--start`` does), "world" or "direction" (z along ``direction``);
            threads: None for every core; weld: "unit" (the command line's default), "global", or
            "none" (every face's corners vertices of their own: positions has one row per corner);
            unmatched: "keep" faces no rule takes, or "drop" them; max_faces: refuse a larger run
            (FaceLimitError) before any work; None for no limit; seed: what ``random`` draws from
            (``--seed``): the same seed gives the same mesh.
        """
        arguments = _run_arguments(generations, start, frame, direction, unmatched, threads, max_faces, seed)
        return _run(self, arguments, weld, int(generations))

    def stream(self, generations: int, chunk_faces: int = 1 << 20, start: Optional[StartMesh] = None,
               frame: str = "face", threads: Optional[int] = None, weld: str = "unit",
               direction: Sequence[float] = (0, 0, 1), unmatched: str = "keep",
               max_faces: Optional[int] = None, seed: int = 0) -> Iterator[Mesh]:
        """The mesh of :meth:`run`, in chunks of about ``chunk_faces`` faces, for runs too large
        to hold: at most a few chunks are held at a time. Each chunk's face_corners index the
        positions of every chunk so far, so the chunks concatenated are ``run``'s mesh. Closing
        the generator early cancels the run."""
        arguments = _run_arguments(generations, start, frame, direction, unmatched, threads, max_faces, seed)
        return _stream(self, arguments, weld, int(chunk_faces), int(generations))

    def count(self, generations: int, unmatched: str = "keep") -> "Counts":
        """Faces by corner count of each generation 0..generations, without running: exact, or
        upper bounds where guards on the geometry or on ``random`` decide (``.exact`` says which),
        with the means over seeds where only chance decides (``.expected``)."""
        by_generation, exact, expected = _native.counts(self._native, int(generations), unmatched)
        return Counts(by_generation, exact, expected)

    def stats(self, generations: int, start: Optional[StartMesh] = None, frame: str = "face",
              threads: Optional[int] = None, direction: Sequence[float] = (0, 0, 1),
              unmatched: str = "keep", max_faces: Optional[int] = None, seed: int = 0) -> List[dict]:
        """``--stats`` of each generation, with the keys of ``--stats --format json``."""
        arguments = _run_arguments(generations, start, frame, direction, unmatched, threads, max_faces, seed)
        generations = _native.stats(self._native, arguments)
        for g in generations:  # JSON's object keys are text; Python's sizes are ints
            g["faces_by_size"] = {int(size): n for size, n in g["faces_by_size"].items()}
        return generations

    def check(self, threads: Optional[int] = None) -> CheckReport:
        """The file's ``expect`` blocks, verified."""
        r = _native.check(self._native, int(threads or 0))
        results = tuple(CheckResult(x["label"], x["expected"], x["passed"],
                                    tuple(Diagnostic._of(d) for d in x["failures"])) for x in r["results"])
        return CheckReport(r["passed"], r["failed"], results, r["text"])

    def disassemble(self) -> str:
        """Each rule's bytecode, as ``anygeo-run --dump`` prints it."""
        return self._native.disassemble()


def _run(compiled: Union["Program", "Facade"], arguments, weld: str, generation: int) -> Mesh:
    arrays = _native.run(compiled._native, arguments, weld)
    return Mesh(arrays, compiled.rule_names, generation, compiled, arguments, weld, compiled.materials)


def _stream(compiled: Union["Program", "Facade"], arguments, weld: str, chunk_faces: int,
            generation: int) -> Iterator[Mesh]:
    stream = _native.MeshStream(compiled._native, arguments, weld, chunk_faces)
    try:
        while True:
            arrays = stream.next()
            if arrays is None:
                return
            yield Mesh(arrays, compiled.rule_names, generation, materials=compiled.materials)
    finally:
        stream.close()


@dataclass(frozen=True)
class Panel:
    """A panel of a facade, in the order its faces come (its index is their ``root``): the rule
    file it subdivides with, its generation, and the faces and corners of that generation (upper
    bounds where ``exact`` is False: guards decide in the run)."""

    file: str
    generation: int
    faces: int
    corners: int
    exact: bool


class Facade(_Compiled):
    """A compiled ``.facade`` file: panels of rule files, each at its own generation, laid out on a
    grid or on a building's faces. Made by :func:`compile`. A run gives one :class:`Mesh` of every
    panel's faces, placed in the world, as ``anygeo-run FACADE -o`` writes them."""

    def __init__(self, native: "_native.Facade"):
        super().__init__(native)
        panels, generation = native.panels()
        self._panels = [Panel(**p) for p in panels]
        self._generation = int(generation)

    @property
    def panels(self) -> List[Panel]:
        return list(self._panels)

    @property
    def params(self) -> List[Param]:
        """A facade's own ``param`` lines are not listed yet (they are set with ``defines``, as
        ``-D``): empty, so that a front end asking every file for its parameters gets none."""
        return []

    @property
    def generation(self) -> int:
        """The deepest panel's generation, which labels the mesh (every panel's faces carry it)."""
        return self._generation

    def __repr__(self) -> str:
        return f"<anygeo.Facade {self.name}: {len(self._panels)} panels>"

    def run(self, threads: Optional[int] = None, weld: str = "unit", max_faces: Optional[int] = DEFAULT_MAX_FACES,
            seed: int = 0) -> Mesh:
        """Runs every panel to its own generation and returns their faces as one :class:`Mesh`
        (``root`` is each face's panel). The arguments are :meth:`Program.run`'s; each panel draws
        its chances from its own seed, derived from ``seed``."""
        return _run(self, _run_arguments(0, None, "face", (0, 0, 1), "keep", threads, max_faces, seed), weld,
                    self._generation)

    def stream(self, chunk_faces: int = 1 << 20, threads: Optional[int] = None, weld: str = "unit",
               max_faces: Optional[int] = None, seed: int = 0) -> Iterator[Mesh]:
        """The mesh of :meth:`run` in chunks, as :meth:`Program.stream` gives a program's."""
        return _stream(self, _run_arguments(0, None, "face", (0, 0, 1), "keep", threads, max_faces, seed), weld,
                       int(chunk_faces), self._generation)


def _compiled(result) -> Union[Program, Facade]:
    native, diagnostics, text = result
    if native is None:
        raise CompileError(text, [Diagnostic._of(d) for d in diagnostics])
    return Facade(native) if isinstance(native, _native.Facade) else Program(native)


def _defines(defines: Optional[Mapping[str, float]]) -> Dict[str, float]:
    return {str(k): float(v) for k, v in (defines or {}).items()}


def compile_file(path: Union[str, os.PathLike],
                 defines: Optional[Mapping[str, float]] = None) -> Union[Program, Facade]:
    """Compiles a rule file, or a ``.facade`` file into a :class:`Facade`; imports and panels'
    files resolve relative to it. Raises CompileError, or OSError when the file cannot be read."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(path)
    if _native.is_facade_file(path):
        return _compiled(_native.compile_facade_file(path, _defines(defines)))
    return _compiled(_native.compile_file(path, _defines(defines)))


def compile_text(text: str, name: str = "<text>", defines: Optional[Mapping[str, float]] = None) -> Program:
    """Compiles rule text; diagnostics name it ``name``, imports resolve relative to the current folder."""
    return _compiled(_native.compile_text(name, text, _defines(defines)))


def compile(source: Union[str, os.PathLike],
            defines: Optional[Mapping[str, float]] = None) -> Union[Program, Facade]:
    """Compiles a rule file or a facade (a path) or rule text (a str holding a newline or a ``{``)."""
    if isinstance(source, str) and ("\n" in source or "{" in source):
        return compile_text(source, defines=defines)
    return compile_file(source, defines)
