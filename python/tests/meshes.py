# Meshes for the Python module's tests, made or parsed in plain Python (no quadmesh): the fandisk sample, a cube.
import os

import numpy as np

SOURCE_DIR = os.environ.get("REMESH_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def read_obj(path):
    """The vertices ((n, 3) float64) and faces (list of index lists) of an OBJ's v and f lines."""
    points, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                points.append([float(x) for x in parts[1:4]])
            elif parts[0] == "f":
                faces.append([int(p.split("/")[0]) - 1 for p in parts[1:]])
    return np.array(points, dtype=np.float64), faces


def fandisk():
    """The paper's Fan model: (6475, 3) points and (12946, 3) triangles."""
    points, faces = read_obj(os.path.join(SOURCE_DIR, "samples", "fandisk.obj"))
    return points, np.array(faces, dtype=np.int64)


def cube(n):
    """The surface of the unit cube, each side an n x n grid of quads (outward, counter-clockwise)."""
    index, points, quads = {}, [], []

    def vertex(p):
        key = tuple(int(round(c * n)) for c in p)
        if key not in index:
            index[key] = len(points)
            points.append(p)
        return index[key]

    sides = [((0, 0, 0), (0, 1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
             ((0, 0, 0), (1, 0, 0), (0, 0, 1)), ((0, 1, 0), (0, 0, 1), (1, 0, 0)),
             ((0, 0, 0), (0, 0, 1), (0, 1, 0)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
    for o, u, v in sides:
        o, u, v = np.array(o, float), np.array(u, float), np.array(v, float)
        for i in range(n):
            for j in range(n):
                corners = [o + (u * a + v * b) / n for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1))]
                quads.append([vertex(c) for c in corners])
    return np.array(points, dtype=np.float64), quads


def edge_face_counts(faces):
    """Directed edge -> number of faces that have it, and undirected edge -> number of faces."""
    directed, undirected = {}, {}
    for f in faces:
        f = [int(v) for v in f]
        for a, b in zip(f, f[1:] + f[:1]):
            directed[(a, b)] = directed.get((a, b), 0) + 1
            key = (min(a, b), max(a, b))
            undirected[key] = undirected.get(key, 0) + 1
    return directed, undirected


def vertex_fans_are_disks(faces):
    """Whether the faces around every vertex of a closed mesh form one cycle (no pinched vertex)."""
    # Around vertex v each face (.., a, v, b, ..) links a to b; a disk is one cycle through all of them.
    links = {}
    for f in faces:
        f = [int(v) for v in f]
        k = len(f)
        for i, v in enumerate(f):
            links.setdefault(v, {})[f[i - 1]] = f[(i + 1) % k]
    for v, nxt in links.items():
        start = next(iter(nxt))
        a, steps = start, 0
        while True:
            a = nxt.get(a)
            steps += 1
            if a is None or steps > len(nxt):
                return False
            if a == start:
                break
        if steps != len(nxt):
            return False
    return True
