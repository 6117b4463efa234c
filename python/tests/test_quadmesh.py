# Tests of the Python module quadmesh: remesh of numpy arrays (the fandisk), the result's arrays, stats and write; read, report, subdivide; errors; the GIL.
import os
import re
import threading
import time

import numpy as np
import pytest

import quadmesh
from meshes import SOURCE_DIR, cube, edge_face_counts, fandisk, read_obj, vertex_fans_are_disks

TABLE1 = ["input_faces", "input_vertices", "output_faces", "output_vertices", "regular_faces_percent",
          "regular_vertices_percent", "max_face_valence", "max_vertex_valence"]


@pytest.fixture(scope="module")
def fan():
    points, triangles = fandisk()
    return points, triangles, quadmesh.remesh(points, triangles, delta=0.05, regions=30)


def test_fandisk_is_a_closed_manifold_within_one_percent(fan):
    points, triangles, res = fan
    assert isinstance(res.points, np.ndarray) and res.points.dtype == np.float64
    assert res.points.ndim == 2 and res.points.shape[1] == 3
    n = res.points.shape[0]
    assert len(res.faces) > 100
    for f in res.faces:
        assert len(f) >= 3 and len(set(f.tolist())) == len(f)
        assert f.min() >= 0 and f.max() < n
    # Closed and manifold, consistently oriented: every edge has two faces, one in each direction; every vertex
    # is surrounded by one fan of faces.
    directed, undirected = edge_face_counts(res.faces)
    assert set(undirected.values()) == {2}
    assert set(directed.values()) == {1}
    assert vertex_fans_are_disks(res.faces)
    # The distance both ways, measured by the evaluation against the input as given.
    report = quadmesh.report(res, quadmesh.Mesh(points, triangles))
    assert report["distance"]["hausdorff_percent"] < 1.0
    assert report["topology"]["boundary_edges"] == 0 and report["topology"]["non_manifold_edges"] == 0


def test_stats_hold_the_table1_row_and_the_stage_times(fan):
    points, triangles, res = fan
    row = res.stats["table1"]
    assert list(row) == TABLE1
    assert row == quadmesh.report(res, quadmesh.Mesh(points, triangles))["table1"]
    # The row recounted here.
    used = {int(v) for f in res.faces for v in f}
    assert row["input_faces"] == len(triangles) and row["input_vertices"] == len(points)
    assert row["output_faces"] == len(res.faces) and row["output_vertices"] == len(used)
    quads = sum(1 for f in res.faces if len(f) == 4)
    assert row["regular_faces_percent"] == pytest.approx(100.0 * quads / len(res.faces))
    assert row["max_face_valence"] == max(len(f) for f in res.faces)
    assert res.stats["regions"] == 30 and res.stats["delta"] == pytest.approx(0.05) and res.delta == pytest.approx(0.05)
    stages = res.stats["stages"]
    assert set(stages) == {"segmentation_s", "constraints_s", "parametrization_s", "candidates_s", "selection_s",
                           "compose_s"}
    assert all(t >= 0 for t in stages.values())
    assert res.stats["total_s"] >= max(stages.values())


def test_result_arrays(fan):
    _, _, res = fan
    assert res.feature_edges.ndim == 2 and res.feature_edges.shape[1] == 2 and len(res.feature_edges) > 0
    edges = edge_face_counts(res.faces)[1]
    assert all((min(a, b), max(a, b)) in edges for a, b in res.feature_edges.tolist())
    assert res.face_region.shape == (len(res.faces),) and res.face_region.min() >= 0
    assert "faces" in repr(res)


def test_write_and_read_back(fan, tmp_path):
    _, _, res = fan
    path = tmp_path / "fan.obj"
    res.write(str(path))
    points, faces = read_obj(path)  # parsed here, not by the library
    assert points.shape == res.points.shape
    assert np.allclose(points, res.points, rtol=1e-6, atol=1e-6)
    assert faces == [f.tolist() for f in res.faces]
    again = quadmesh.read(path)  # os.PathLike works too
    assert len(again.faces) == len(res.faces)
    assert quadmesh.report(again)["table1"]["output_faces"] == res.stats["table1"]["output_faces"]


def test_polygons_as_a_list_of_arrays_and_a_mesh():
    points, quads = cube(6)
    as_list = quadmesh.remesh(points, [np.array(q) for q in quads], delta=0.2, seed=3)
    as_array = quadmesh.remesh(points, np.array(quads, dtype=np.int32), delta=0.2, seed=3)
    as_mesh = quadmesh.remesh(quadmesh.Mesh(points, quads), delta=0.2, seed=3)
    assert np.array_equal(as_list.points, as_array.points) and np.array_equal(as_list.points, as_mesh.points)
    assert set(edge_face_counts(as_list.faces)[1].values()) == {2}
    assert as_list.stats["table1"]["input_faces"] == 6 * 36


def test_unknown_option_is_a_type_error_listing_the_options():
    points, quads = cube(2)
    with pytest.raises(TypeError) as e:
        quadmesh.remesh(points, quads, delt=0.05)
    message = str(e.value)
    assert "'delt'" in message
    for name in ("delta", "regions", "faces", "seed", "threads", "strict"):
        assert re.search(r"\b%s\b" % name, message)
    with pytest.raises(TypeError, match="delta"):
        quadmesh.remesh(points, quads, delta="5%")
    with pytest.raises(TypeError, match="samples"):
        quadmesh.report(quadmesh.Mesh(points, quads), sample=10)


def test_bad_input_is_a_value_error_with_the_library_message():
    points, quads = cube(2)
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        quadmesh.remesh(points[:, :2], quads)
    with pytest.raises(ValueError, match="out of range"):
        quadmesh.remesh(points, [[0, 1, len(points)]])
    with pytest.raises(ValueError, match="3 or more"):
        quadmesh.remesh(points, [[0, 1]])
    with pytest.raises(TypeError, match="integers"):
        quadmesh.remesh(points, np.array(quads, dtype=float))
    nan = points.copy()
    nan[0, 0] = np.nan
    with pytest.raises(ValueError, match="non-finite"):  # remesh::InvalidInput of the repair
        quadmesh.remesh(nan, quads)
    with pytest.raises(ValueError):
        quadmesh.remesh(points, np.zeros((0, 3), dtype=int))
    # Two cubes touching at one corner, welded there by the repair: a non-manifold vertex, refused with strict
    # (remesh::TopologyError).
    two = np.vstack([points, points + 1.0])
    with pytest.raises(ValueError, match="manifold"):
        quadmesh.remesh(two, quads + [[v + len(points) for v in q] for q in quads], strict=True)


def test_files_that_cannot_be_read_are_os_errors(tmp_path):
    with pytest.raises(OSError):
        quadmesh.read(tmp_path / "missing.obj")
    garbage = tmp_path / "garbage.ply"
    garbage.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(OSError):
        quadmesh.read(garbage)
    points, quads = cube(2)
    with pytest.raises(OSError):
        quadmesh.Mesh(points, quads).write(tmp_path / "no" / "such" / "folder.obj")


def test_quads_only_gives_a_closed_mesh_of_quads():
    points, triangles = fandisk()
    res = quadmesh.remesh(points, triangles, delta=0.08, quads_only=True)
    assert len(res.faces) > 50 and all(len(f) == 4 for f in res.faces)
    directed, undirected = edge_face_counts(res.faces)
    assert set(undirected.values()) == {2} and set(directed.values()) == {1}


def test_subdivide_refines_every_face_into_quads():
    points, quads = cube(2)
    cage = quadmesh.Mesh(points, quads)
    fine = quadmesh.subdivide(cage, levels=2)
    assert len(fine.faces) == 16 * len(quads) and all(len(f) == 4 for f in fine.faces)
    assert set(edge_face_counts(fine.faces)[1].values()) == {2}
    limit = quadmesh.subdivide(cage, levels=1, limit=True, creases=False)
    assert limit.normals.shape == limit.points.shape
    assert np.allclose(np.linalg.norm(limit.normals, axis=1), 1.0)
    with pytest.raises(TypeError, match="levels"):
        quadmesh.subdivide(cage, level=1)


def test_progress_is_called_and_its_exception_raised():
    points, quads = cube(4)
    calls = []
    quadmesh.remesh(points, quads, delta=0.2, progress=lambda stage, fraction: calls.append((stage, fraction)))
    assert calls and all(isinstance(s, str) and 0.0 <= f <= 1.0 for s, f in calls)

    def fail(stage, fraction):
        raise KeyError("stop")

    with pytest.raises(KeyError, match="stop"):
        quadmesh.remesh(points, quads, delta=0.2, progress=fail)


def test_the_gil_is_released_while_remeshing():
    points, triangles = fandisk()
    ticks = []
    done = threading.Event()

    def work():
        try:
            quadmesh.remesh(points, triangles, delta=0.05, regions=30, threads=1)
        finally:
            done.set()

    thread = threading.Thread(target=work)
    thread.start()
    while not done.is_set():  # runs only while the remesh lets go of the GIL
        ticks.append(time.monotonic())
        time.sleep(0.005)
    thread.join()
    assert len(ticks) > 20


def test_the_readme_example_runs_as_shown(tmp_path, monkeypatch):
    with open(os.path.join(SOURCE_DIR, "README.md")) as f:
        readme = f.read()
    section = readme[readme.index("\n## Python\n"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    os.symlink(os.path.join(SOURCE_DIR, "samples"), tmp_path / "samples")
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md", "exec"), {})
    assert os.path.getsize(tmp_path / "fandisk-quads.obj") > 0


def test_options_reach_the_library():
    points, quads = cube(6)
    one = quadmesh.remesh(points, quads, delta=0.2, threads=1, w_tri=40.0, seed=1)
    two = quadmesh.remesh(points, quads, delta=0.2, threads=2, w_tri=40.0, seed=1)
    assert np.array_equal(one.points, two.points)  # the result does not depend on the thread count
    sized = quadmesh.remesh(points, quads, faces=150)  # RemeshOptions::target_faces chooses delta
    assert sized.delta == sized.stats["delta"] and sized.delta != pytest.approx(0.05)
    assert 75 <= len(sized.faces) <= 300
    assert quadmesh.remesh(points, quads, regions=6, delta=0.2).stats["regions"] == 6
    report = quadmesh.report(one, quadmesh.Mesh(points, quads), samples=500, seed=2, feature_angle_deg=30.0)
    assert report["distance"]["result_to_reference"]["samples"] == 500
    assert report["features"]["angle_deg"] == 30.0


def test_a_mesh_keeps_its_feature_edges_and_regions_through_a_file(tmp_path):
    points, quads = cube(2)
    regions = [i // 4 for i in range(len(quads))]  # cube() makes the sides one after the other
    mesh = quadmesh.Mesh(points, quads, feature_edges=[[0, 1], [1, 2]], face_region=regions)
    mesh.write(tmp_path / "cube.obj")
    back = quadmesh.read(tmp_path / "cube.obj")
    assert back.feature_edges.tolist() == [[0, 1], [1, 2]]
    assert back.face_region.tolist() == regions
    with pytest.raises(ValueError, match="out of range"):
        quadmesh.Mesh(points, quads, feature_edges=[[0, len(points)]])
    with pytest.raises(ValueError, match="one label per face"):
        quadmesh.Mesh(points, quads, face_region=[1, 2])


def test_threads_of_python_remesh_at_once():
    from concurrent.futures import ThreadPoolExecutor

    meshes = [cube(n) for n in (4, 5, 6)]
    alone = [quadmesh.remesh(p, q, delta=0.2, threads=1).points for p, q in meshes]
    with ThreadPoolExecutor(3) as pool:
        together = list(pool.map(lambda m: quadmesh.remesh(m[0], m[1], delta=0.2, threads=1).points, meshes))
    assert all(np.array_equal(a, b) for a, b in zip(alone, together))


def test_fit_brings_the_limit_surface_closer_to_the_input():
    # A coarse quad cage of a sphere: its limit surface shrinks inside; fitted, it lies closer to the sphere.
    points, quads = cube(2)
    sphere = points - 0.5
    sphere /= np.linalg.norm(sphere, axis=1)[:, None]
    fine_points, fine_quads = cube(12)
    fine = fine_points - 0.5
    fine /= np.linalg.norm(fine, axis=1)[:, None]
    target = quadmesh.Mesh(fine, fine_quads)
    cage = quadmesh.Mesh(sphere, quads)
    fitted = quadmesh.fit(cage, target, iterations=5)
    assert len(fitted.faces) == len(cage.faces) and fitted.points.shape == cage.points.shape

    def radius_error(mesh):
        limit = quadmesh.subdivide(mesh, levels=3, limit=True, creases=False)
        return np.abs(np.linalg.norm(limit.points, axis=1) - 1.0).max()

    assert radius_error(fitted) < 0.5 * radius_error(cage)
    unguarded = quadmesh.fit(cage, target, iterations=2, prevent_folds=False, min_scaled_jacobian=0.2)
    assert unguarded.points.shape == cage.points.shape
    with pytest.raises(TypeError, match="iterations"):
        quadmesh.fit(cage, target, iteration=5)
