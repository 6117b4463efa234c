"""What the Python scripts share: the data folder, the paper's Table 1, the quadmesh executable (built when
missing), one-line errors instead of tracebacks, and a reader of the binary PLY files of data/."""
import csv
import os
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
# The meshes: the environment's REMESH_DATA_DIR, else the repository's data/ (the same default as CMake's).
DATA = os.environ.get("REMESH_DATA_DIR") or os.path.join(ROOT, "data")
# The paper's Table 1 and the peer measurements are files of the repository.
REFERENCE = os.path.join(ROOT, "data", "reference")
# The paper's models among the meshes of data/.
PAPER_MODELS = {"fandisk": "fandisk.ply", "rocker-arm": "rockerarm_40k.ply", "feline": "feline.ply"}


def data_path(name):
    return os.path.join(DATA, name)


def paper_table():
    """The rows of data/reference/paper-table1.tsv (comment lines skipped), as dicts of strings."""
    with open(os.path.join(REFERENCE, "paper-table1.tsv")) as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines, delimiter="\t"))


def quadmesh(name, build_dir):
    """The path of build_dir/bin/quadmesh, built by scripts/build when missing (scripts/ensure-quadmesh)."""
    r = subprocess.run([os.path.join(HERE, "ensure-quadmesh"), name, build_dir], stdout=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(1)  # ensure-quadmesh printed the reason
    return r.stdout.strip()


def main_guard(name, main):
    """Runs main() and exits with its status; any error becomes one line on stderr, not a traceback."""
    try:
        status = main()
    except KeyboardInterrupt:
        print(f"{name}: interrupted", file=sys.stderr)
        status = 130
    except SystemExit:
        raise
    except Exception as e:  # noqa: BLE001 -- every failure is reported in one line
        print(f"{name}: {type(e).__name__}: {e}", file=sys.stderr)
        status = 1
    sys.exit(status or 0)


def read_ply(path):
    """Points and faces of a binary little-endian PLY with a vertex (x y z) and a face (vertex_indices) element."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    if "format binary_little_endian 1.0" not in header:
        raise ValueError(f"{path}: not a binary little-endian PLY")
    types = {"float": "f", "double": "d", "uchar": "B", "ushort": "H", "uint": "I", "int": "i"}
    elements, current = [], None
    for line in header:
        t = line.split()
        if t[0] == "element":
            current = (t[1], int(t[2]), [])
            elements.append(current)
        elif t[0] == "property":
            current[2].append(t[1:])
    pos, points, faces = end, [], []
    for name, count, props in elements:
        if name == "vertex":
            fmt = "<" + "".join(types[p[0]] for p in props)
            size = struct.calcsize(fmt)
            axes = [i for i, p in enumerate(props) if p[-1] in ("x", "y", "z")]
            for _ in range(count):
                v = struct.unpack_from(fmt, data, pos)
                points.append(tuple(v[i] for i in axes))
                pos += size
        elif name == "face":
            (_, count_type, index_type, _), = props
            count_fmt, index_fmt = "<" + types[count_type], types[index_type]
            count_size, index_size = struct.calcsize(count_fmt), struct.calcsize(index_fmt)
            for _ in range(count):
                (n,) = struct.unpack_from(count_fmt, data, pos)
                pos += count_size
                faces.append(list(struct.unpack_from(f"<{n}{index_fmt}", data, pos)))
                pos += n * index_size
        else:
            raise ValueError(f"{path}: unexpected element {name}")
    return points, faces
