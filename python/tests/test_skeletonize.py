"""Tests of the Python module point_set_skeletonization.

Run by ctest (test python_module) with PYTHONPATH set to the built module and PSS_PROGRAM to the
program skeletonize_point_set, whose skeletons the module's must equal.
"""

import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import point_set_skeletonization as pss

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), os.pardir, os.pardir))
DATA = os.path.join(ROOT, "examples", "Point_set_skeletonization", "data")
EXAMPLE = os.path.join(ROOT, "examples", "python", "skeletonize.py")
PROGRAM = os.environ.get("PSS_PROGRAM")
needs_program = pytest.mark.skipif(not PROGRAM, reason="PSS_PROGRAM (the program skeletonize_point_set) is not set")


def load(name):
    return np.loadtxt(os.path.join(DATA, name))


@pytest.fixture(scope="module")
def tripod():
    return load("tripod.xyz")


@pytest.fixture(scope="module")
def torus_with_normals():
    # the bundled torus has its axis along z, major radius 3 and minor radius 1: its outward
    # normals point away from the circle of radius 3 in the plane z = 0
    points = load("torus.xyz")
    ring = points.copy()
    ring[:, 2] = 0
    ring *= 3 / np.linalg.norm(ring, axis=1)[:, None]
    normals = points - ring
    return points, normals / np.linalg.norm(normals, axis=1)[:, None]


@pytest.fixture(scope="module")
def tripod_skeleton(tripod):
    return pss.skeletonize(tripod)


def read_ply(path):
    """The elements of an ASCII PLY file written by the program: name -> 2-D array."""
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0] == "ply" and lines[1] == "format ascii 1.0"
    end = lines.index("end_header")
    elements = [line.split()[1:] for line in lines[:end] if line.startswith("element ")]
    rows, result = lines[end + 1:], {}
    for name, count in elements:
        count = int(count)
        result[name] = np.array([[float(v) for v in row.split()] for row in rows[:count]]).reshape(count, -1)
        rows = rows[count:]
    return result


def write_ply_with_normals(path, points, normals):
    with open(path, "w") as f:
        f.write(f"ply\nformat ascii 1.0\nelement vertex {len(points)}\n"
                + "".join(f"property double {c}\n" for c in ("x", "y", "z", "nx", "ny", "nz")) + "end_header\n")
        for row in np.hstack([points, normals]):
            f.write(" ".join(repr(float(v)) for v in row) + "\n")


def run_program(tmp_path, input_path, *options):
    skeleton_path, correspondence_path = tmp_path / "skeleton.ply", tmp_path / "correspondence.ply"
    subprocess.run([PROGRAM, input_path, "-o", str(skeleton_path), "--correspondence", str(correspondence_path),
                    *options], check=True, stdout=subprocess.DEVNULL)
    skeleton, correspondence = read_ply(skeleton_path), read_ply(correspondence_path)
    return skeleton["vertex"], skeleton["edge"].astype(np.int64), correspondence["vertex"]


def assert_same_as_program(result, program, points):
    vertices, edges, correspondence = program
    assert np.array_equal(result.vertices, vertices[:, :3])
    assert np.array_equal(result.radii, vertices[:, 3])
    assert np.array_equal(result.edges, edges)
    assert np.array_equal(correspondence[:, :3], points)  # the program read the same points
    assert np.array_equal(result.correspondence, correspondence[:, 3].astype(np.int64))


def assert_same_skeleton(a, b):
    for name in ("vertices", "radii", "edges", "correspondence"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


# --- the same skeleton as the program ---------------------------------------------------

@needs_program
def test_same_skeleton_as_the_program(tmp_path, tripod, tripod_skeleton):
    program = run_program(tmp_path, os.path.join(DATA, "tripod.xyz"))
    assert len(tripod_skeleton.vertices) > 10
    assert_same_as_program(tripod_skeleton, program, tripod)


@needs_program
def test_same_skeleton_as_the_program_with_input_normals(tmp_path, torus_with_normals):
    points, normals = torus_with_normals
    path = tmp_path / "torus_normals.ply"
    write_ply_with_normals(path, points, normals)
    result = pss.skeletonize(points, normals)
    assert result.statistics["normals_from_input"]
    assert_same_as_program(result, run_program(tmp_path, str(path)), points)
    # a torus: one loop, every vertex of degree 2
    assert len(result.edges) == len(result.vertices)
    assert np.all(np.bincount(result.edges.ravel(), minlength=len(result.vertices)) == 2)


@needs_program
def test_same_skeleton_as_the_program_with_settings(tmp_path, tripod):
    result = pss.skeletonize(tripod, paper_mode=True, number_of_neighbors=10, pruning_threshold=0.05,
                             surface_fallback=True, centroid_rule="Midpoint", random_seed=3)
    program = run_program(tmp_path, os.path.join(DATA, "tripod.xyz"), "--paper-mode", "--number-of-neighbors", "10",
                          "--pruning-threshold", "0.05", "--surface-fallback", "true", "--centroid-rule", "midpoint",
                          "--random-seed", "3")
    assert_same_as_program(result, program, tripod)
    assert not np.array_equal(result.correspondence, pss.skeletonize(tripod).correspondence)  # the settings took effect


@needs_program
def test_the_settings_are_those_of_the_program():
    text = subprocess.run([PROGRAM, "--help"], check=True, capture_output=True, text=True).stdout
    section = text[text.index("Algorithm settings"):]
    options = {word[2:].replace("-", "_") for word in section.split() if word.startswith("--")}
    assert options == set(pss.default_settings())


def test_default_settings():
    defaults, paper = pss.default_settings(), pss.default_settings(paper_mode=True)
    assert defaults["number_of_neighbors"] == 8 and defaults["pruning_threshold"] == 0.1
    assert defaults["frame"] == "Principal_axes" and paper["frame"] == "World_AABB"
    assert defaults["surface_fallback"] is True and paper["surface_fallback"] is False


# --- the result -------------------------------------------------------------------------

def test_every_input_point_has_a_vertex(tripod, tripod_skeleton):
    s = tripod_skeleton
    m = len(s.vertices)
    assert s.vertices.dtype == np.float64 and s.vertices.shape == (m, 3)
    assert s.radii.dtype == np.float64 and s.radii.shape == (m,) and np.all(s.radii > 0)
    assert s.edges.dtype == np.int64 and s.edges.shape[1] == 2
    assert np.all((s.edges >= 0) & (s.edges < m))
    assert s.correspondence.dtype == np.int64 and s.correspondence.shape == (len(tripod),)
    assert np.all((s.correspondence >= 0) & (s.correspondence < m))
    # each vertex stands for points near it: within the extent of the cloud, closer than a radius
    # of the cloud on average
    distances = np.linalg.norm(tripod - s.vertices[s.correspondence], axis=1)
    assert distances.mean() < 0.25 * np.linalg.norm(np.ptp(tripod, axis=0))


def test_statistics(tripod, tripod_skeleton):
    st = tripod_skeleton.statistics
    assert st["input_points"] == len(tripod)
    assert st["skeleton_vertices"] == len(tripod_skeleton.vertices)
    assert st["skeleton_edges"] == len(tripod_skeleton.edges)
    assert st["normals_from_input"] is False
    assert list(st["stage_seconds"])[0] == "input" and all(t >= 0 for t in st["stage_seconds"].values())
    assert isinstance(st["warnings"], list)
    assert "skeleton" in repr(tripod_skeleton).lower()


def test_a_thin_shape_gives_a_warning():
    # a plate 30 x 30 x 0.4 spacings: thinner than the reach of the normal orientation
    g = np.arange(30.0)
    x, y, z = np.meshgrid(g, g, [0.0, 0.4], indexing="ij")
    result = pss.skeletonize(np.column_stack([x.ravel(), y.ravel(), z.ravel()]))
    assert result.statistics["thin_part_warning"]
    assert any("thin" in w for w in result.statistics["warnings"])


def test_any_float_dtype_and_layout(tripod, tripod_skeleton):
    fortran = np.asfortranarray(tripod)
    strided = np.repeat(tripod, 2, axis=1)[:, ::2]
    assert not strided.flags.c_contiguous
    for points in (fortran, strided, tripod.tolist()):
        assert_same_skeleton(pss.skeletonize(points), tripod_skeleton)
    single = tripod.astype(np.float32)
    assert_same_skeleton(pss.skeletonize(single), pss.skeletonize(single.astype(np.float64)))


def test_parallel_and_sequential_agree(tripod, tripod_skeleton):
    assert_same_skeleton(pss.skeletonize(tripod, parallel=False), tripod_skeleton)


# --- errors -----------------------------------------------------------------------------

@pytest.mark.parametrize("points", [np.zeros((500, 2)), np.zeros(1500), np.zeros((500, 3, 1))])
def test_wrong_shape(points):
    with pytest.raises(ValueError, match=r"points: expected an array of shape \(n, 3\)"):
        pss.skeletonize(points)


def test_not_numbers():
    with pytest.raises(TypeError, match="points: expected an array of real numbers"):
        pss.skeletonize(np.array([["a", "b", "c"]] * 500))
    with pytest.raises(TypeError, match="points: expected an array of real numbers"):
        pss.skeletonize(np.ones((500, 3), dtype=complex))


def test_non_finite_coordinate(tripod):
    points = tripod.copy()
    points[7, 1] = np.nan
    with pytest.raises(pss.InvalidInput, match="1 point\\(s\\) with a non-finite coordinate, the first at index 7"):
        pss.skeletonize(points)
    assert issubclass(pss.InvalidInput, ValueError)


def test_too_few_points(tripod):
    with pytest.raises(ValueError, match=r"too few points: 40 \(at least 50 are needed\)"):
        pss.skeletonize(tripod[:40])
    with pytest.raises(ValueError, match="too few points: 0"):
        pss.skeletonize(np.zeros((0, 3)))


def test_flat_cloud():
    rng = np.random.default_rng(1)
    points = np.column_stack([rng.random((1000, 2)), np.zeros(1000)])
    with pytest.raises(ValueError, match="coplanar or collinear"):
        pss.skeletonize(points)


def test_bad_normals(tripod):
    with pytest.raises(ValueError, match="normals: 6453 rows for 6454 points"):
        pss.skeletonize(tripod, tripod[1:])
    with pytest.raises(ValueError, match=r"normals: expected an array of shape \(n, 3\)"):
        pss.skeletonize(tripod, tripod[:, :2])
    normals = tripod.copy()
    normals[3, 0] = np.inf
    with pytest.raises(ValueError, match="normals: row 3 is not finite"):
        pss.skeletonize(tripod, normals)


def test_bad_settings(tripod):
    with pytest.raises(TypeError, match="unexpected keyword argument 'number_of_neighbours'"):
        pss.skeletonize(tripod, number_of_neighbours=10)
    with pytest.raises(ValueError, match="frame: unknown value 'world_aabb' .*'World_AABB'"):
        pss.skeletonize(tripod, frame="world_aabb")
    with pytest.raises(TypeError, match="frame: expected one of"):
        pss.skeletonize(tripod, frame=1)
    with pytest.raises(TypeError, match="number_of_neighbors: expected an integer, got float"):
        pss.skeletonize(tripod, number_of_neighbors=8.5)
    with pytest.raises(TypeError, match="number_of_neighbors: expected an integer, got bool"):
        pss.skeletonize(tripod, number_of_neighbors=True)
    with pytest.raises(ValueError, match="number_of_neighbors: -1 is out of range"):
        pss.skeletonize(tripod, number_of_neighbors=-1)
    with pytest.raises(ValueError, match="random_seed: 4294967296 is out of range"):
        pss.skeletonize(tripod, random_seed=2**32)
    with pytest.raises(TypeError, match="pruning_threshold: expected a number, got str"):
        pss.skeletonize(tripod, pruning_threshold="0.1")
    with pytest.raises(TypeError, match="close_loops: expected True or False, got int"):
        pss.skeletonize(tripod, close_loops=1)
    with pytest.raises(ValueError, match="min_points: at least 20, got 10"):
        pss.skeletonize(tripod, min_points=10)
    with pytest.raises(TypeError, match="callback: expected a callable or None, got int"):
        pss.skeletonize(tripod, callback=3)


def test_numpy_scalars_as_settings(tripod):
    # numpy scalars pass as settings; min_points above the size proves that the value arrived
    with pytest.raises(ValueError, match=r"too few points: 6454 \(at least 7000 are needed\)"):
        pss.skeletonize(tripod, min_points=np.int64(7000), pruning_threshold=np.float32(0.5),
                        close_loops=np.bool_(False))


# --- progress and cancelling ------------------------------------------------------------

@pytest.mark.parametrize("parallel", [True, False])
def test_progress(tripod, tripod_skeleton, parallel):
    fractions = []
    result = pss.skeletonize(tripod, parallel=parallel, callback=fractions.append)  # None: go on
    assert_same_skeleton(result, tripod_skeleton)
    assert fractions[-1] == 1.0 and all(0 <= f <= 1 for f in fractions)
    assert fractions == sorted(fractions) and len(fractions) < 1100
    assert any(0.03 < f < 0.2 for f in fractions)  # from inside the normal estimation


@pytest.mark.parametrize("parallel", [True, False])
@pytest.mark.parametrize("stop_at", [0.0, 0.05, 0.5, 0.99])
def test_cancel(tripod, parallel, stop_at):
    fractions = []

    def callback(fraction):
        fractions.append(fraction)
        return fraction < stop_at

    with pytest.raises(pss.Cancelled, match="cancelled by the callback"):
        pss.skeletonize(tripod, parallel=parallel, callback=callback)
    assert fractions[-1] >= stop_at and all(f < stop_at for f in fractions[:-1])  # not called again


@pytest.mark.parametrize("parallel", [True, False])
def test_an_exception_of_the_callback_stops_the_run(tripod, parallel):
    calls = []

    def callback(fraction):
        calls.append(fraction)
        if fraction > 0.1:
            raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        pss.skeletonize(tripod, parallel=parallel, callback=callback)
    assert calls[-1] > 0.1 and all(f <= 0.1 for f in calls[:-1])


# --- threads ----------------------------------------------------------------------------

def test_two_threads_at_once(tripod, tripod_skeleton, torus_with_normals):
    # Two skeletonizations run in two threads while this one keeps running Python code: with
    # the GIL held during a computation, this thread would stop for all of it.
    torus = pss.skeletonize(*torus_with_normals)
    barrier, results, spans = threading.Barrier(3), {}, {}

    def work(name, *args, **kwargs):
        barrier.wait()
        start = time.perf_counter()
        results[name] = pss.skeletonize(*args, **kwargs)
        spans[name] = (start, time.perf_counter())

    threads = [threading.Thread(target=work, args=("tripod", tripod), kwargs={"parallel": False}),
               threading.Thread(target=work, args=("torus", *torus_with_normals))]
    for t in threads:
        t.start()
    barrier.wait()
    ticks = []
    while any(t.is_alive() for t in threads):
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    for t in threads:
        t.join()
    assert_same_skeleton(results["tripod"], tripod_skeleton)
    assert_same_skeleton(results["torus"], torus)
    start, end = min(s[0] for s in spans.values()), max(s[1] for s in spans.values())
    inside = [start] + [t for t in ticks if start < t < end] + [end]
    assert max(np.diff(inside)) < 0.5 * (end - start), (end - start, max(np.diff(inside)))
    assert max(s[0] for s in spans.values()) < min(s[1] for s in spans.values())  # the two overlapped


# --- the example ------------------------------------------------------------------------

@needs_program
def test_the_example_writes_the_program_s_skeleton(tmp_path, tripod, torus_with_normals):
    env = dict(os.environ, PYTHONPATH=os.path.dirname(pss.__file__))
    output = tmp_path / "example.ply"
    subprocess.run([sys.executable, EXAMPLE, os.path.join(DATA, "tripod.xyz"), "-o", str(output)],
                   check=True, env=env, stdout=subprocess.DEVNULL)
    vertices, edges, _ = run_program(tmp_path, os.path.join(DATA, "tripod.xyz"))
    written = read_ply(output)
    assert np.array_equal(written["vertex"], vertices) and np.array_equal(written["edge"], edges)

    # a binary PLY with normals reads as the same array
    points, normals = torus_with_normals
    binary = tmp_path / "torus.ply"
    with open(binary, "wb") as f:
        f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex %d\n" % len(points)
                + b"".join(b"property float %s\n" % c for c in (b"x", b"y", b"z"))
                + b"".join(b"property double %s\n" % c for c in (b"nx", b"ny", b"nz")) + b"end_header\n")
        table = np.zeros(len(points), dtype=[("p", "<f4", 3), ("n", "<f8", 3)])
        table["p"], table["n"] = points, normals
        f.write(table.tobytes())
    subprocess.run([sys.executable, EXAMPLE, str(binary), "-o", str(output), "-s", "smoothing_passes=2"],
                   check=True, env=env, stdout=subprocess.DEVNULL)
    expected = pss.skeletonize(points.astype(np.float32), normals, smoothing_passes=2)
    written = read_ply(output)
    assert np.array_equal(written["vertex"][:, :3], expected.vertices)
    assert np.array_equal(written["vertex"][:, 3], expected.radii)
    assert np.array_equal(written["edge"], expected.edges)

    bad = subprocess.run([sys.executable, EXAMPLE, str(binary), "-s", "smoothing_passes=two"],
                         env=env, capture_output=True, text=True)
    assert bad.returncode != 0 and "smoothing_passes: expected int, got 'two'" in bad.stderr
