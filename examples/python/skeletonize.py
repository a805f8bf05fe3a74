#!/usr/bin/env python3
"""Skeletonizes a point cloud with the Python module point_set_skeletonization.

Reads an XYZ file (x y z, or x y z nx ny nz, per line) or a PLY file (ASCII or binary; x y z
and, if present, nx ny nz of its vertex element), writes the skeleton as PLY in the format of
the program skeletonize_point_set (vertices x y z radius, edges vertex1 vertex2), and with
--plot draws the points and the skeleton with matplotlib.

    python3 examples/python/skeletonize.py examples/Point_set_skeletonization/data/hand.xyz -o skeleton.ply
    python3 examples/python/skeletonize.py scan.ply -s number_of_neighbors=10 -s frame=World_AABB --plot

Only numpy is needed (matplotlib for --plot). The module must be on the Python path, e.g.
PYTHONPATH=build/python after building the project.
"""

import argparse
import sys

import numpy as np

import point_set_skeletonization as pss

PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
             "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply(path):
    """The x y z (and nx ny nz) of the first element of a PLY file, which must be 'vertex'."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"ply":
            raise ValueError(f"{path}: not a PLY file")
        form, elements = None, []
        while True:
            line = f.readline()
            if not line:
                raise ValueError(f"{path}: no end_header")
            words = line.decode("ascii", "replace").split()
            if not words or words[0] in ("comment", "obj_info"):
                continue
            if words[0] == "end_header":
                break
            if words[0] == "format":
                form = words[1]
            elif words[0] == "element":
                elements.append((words[1], int(words[2]), []))
            elif words[0] == "property" and elements:
                if words[1] == "list":
                    elements[-1][2].append((words[-1], None))
                else:
                    elements[-1][2].append((words[2], words[1]))
        if not elements or elements[0][0] != "vertex":
            raise ValueError(f"{path}: the first element must be 'vertex'")
        _, count, properties = elements[0]
        names = [name for name, _ in properties]
        if any(kind is None for _, kind in properties) or not {"x", "y", "z"} <= set(names):
            raise ValueError(f"{path}: the vertex element needs x, y, z and no list property")
        if form == "ascii":
            table = np.loadtxt(f, max_rows=count, ndmin=2, usecols=range(len(names)))
            column = {name: table[:, i] for i, name in enumerate(names)}
        elif form in ("binary_little_endian", "binary_big_endian"):
            order = "<" if form == "binary_little_endian" else ">"
            dtype = np.dtype([(name, order + PLY_TYPES[kind]) for name, kind in properties])
            table = np.frombuffer(f.read(dtype.itemsize * count), dtype=dtype, count=count)
            column = {name: table[name] for name in names}
        else:
            raise ValueError(f"{path}: unknown PLY format {form!r}")
    points = np.column_stack([column[c] for c in "xyz"]).astype(np.float64)
    normals = None
    if {"nx", "ny", "nz"} <= set(names):
        normals = np.column_stack([column[c] for c in ("nx", "ny", "nz")]).astype(np.float64)
    return points, normals


def read_points(path):
    if path.lower().endswith(".ply"):
        return read_ply(path)
    table = np.loadtxt(path, ndmin=2)
    if table.shape[1] not in (3, 6):
        raise ValueError(f"{path}: expected 3 or 6 numbers per line, got {table.shape[1]}")
    return table[:, :3], (table[:, 3:] if table.shape[1] == 6 else None)


def write_ply(path, skeleton):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment Point_set_skeletonization curve skeleton\n"
                f"element vertex {len(skeleton.vertices)}\nproperty double x\nproperty double y\n"
                f"property double z\nproperty double radius\nelement edge {len(skeleton.edges)}\n"
                "property int vertex1\nproperty int vertex2\nend_header\n")
        for (x, y, z), r in zip(skeleton.vertices, skeleton.radii):
            f.write(f"{x!r} {y!r} {z!r} {r!r}\n")
        for a, b in skeleton.edges:
            f.write(f"{a} {b}\n")


def setting(text, defaults):
    """name=value, the value read as the type of the setting's default."""
    name, _, value = text.partition("=")
    if name not in defaults and name != "paper_mode":
        raise SystemExit(f"error: unknown setting {name!r} (known: {', '.join(defaults)}, paper_mode)")
    default = defaults.get(name, False)
    if isinstance(default, bool):
        if value not in ("true", "false", "True", "False", "1", "0"):
            raise SystemExit(f"error: {name}: expected true or false, got {value!r}")
        return name, value in ("true", "True", "1")
    try:
        return name, type(default)(value)
    except ValueError:
        raise SystemExit(f"error: {name}: expected {type(default).__name__}, got {value!r}")


def plot(points, skeleton):
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot", file=sys.stderr)
        return
    axes = plt.figure().add_subplot(projection="3d")
    axes.scatter(*points[::max(1, len(points) // 20000)].T, s=0.5, c="0.6", alpha=0.3)
    for a, b in skeleton.edges:
        axes.plot(*skeleton.vertices[[a, b]].T, c="crimson")
    axes.set_box_aspect(np.ptp(points, axis=0))
    plt.show()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("input", help="point cloud, .xyz or .ply")
    parser.add_argument("-o", "--output", default="skeleton.ply", help="skeleton PLY (default skeleton.ply)")
    parser.add_argument("-s", "--set", action="append", default=[], metavar="NAME=VALUE",
                        help="a setting of skeletonize(), e.g. pruning_threshold=0.05 (repeatable)")
    parser.add_argument("--ignore-normals", action="store_true", help="estimate the normals even when the file has some")
    parser.add_argument("--plot", action="store_true", help="draw the points and the skeleton with matplotlib")
    args = parser.parse_args()

    defaults = pss.default_settings()
    settings = dict(setting(text, defaults) for text in args.set)
    try:
        points, normals = read_points(args.input)
    except (OSError, ValueError) as e:
        sys.exit(f"error: cannot read {args.input}: {e}")
    if args.ignore_normals:
        normals = None

    def progress(fraction):
        print(f"\r{100 * fraction:5.1f}%", end="", file=sys.stderr, flush=True)

    terminal = sys.stderr.isatty()  # a progress line on terminals only
    try:
        skeleton = pss.skeletonize(points, normals, callback=progress if terminal else None, **settings)
    except (ValueError, TypeError) as e:
        sys.exit(("\n" if terminal else "") + f"error: {e}")
    if terminal:
        print(file=sys.stderr)
    for warning in skeleton.statistics["warnings"]:
        print(f"warning: {warning}", file=sys.stderr)
    write_ply(args.output, skeleton)
    print(f"{len(points)} points: {len(skeleton.vertices)} skeleton vertices, {len(skeleton.edges)} edges; wrote {args.output}")
    if args.plot:
        plot(points, skeleton)


if __name__ == "__main__":
    main()
