#!/usr/bin/env python3
"""Fit the plate clouds of skills/tests/fixtures/perception with open3d's RANSAC plane
segmentation, an implementation independent of ours, and write the planes to
open3d_planes.json beside them; the Rust test `perception::open3d::plane_agrees_with_open3d`
compares hoist's fit_plate against them without Python.

Dev-only (open3d is never a project dependency):

    pip install open3d
    cargo test -p hoist-skills --test perception -- --ignored write_open3d_fixtures
    python3 scripts/check_ransac_open3d.py
    cargo test -p hoist-skills --test perception open3d

The clouds are the points fit_plate searches for faces (above the table, in the plate's
region), in metres, one "x y z" per line. open3d's segment_plane finds the plane with the most
inliers within the same 6 mm and refits it to them by least squares.
"""

import json
import pathlib
import sys

import numpy as np
import open3d as o3d

FIXTURES = pathlib.Path(__file__).resolve().parent.parent / "skills/tests/fixtures/perception"
DISTANCE_M = 0.006
ITERATIONS = 5000
SEED = 1


def main() -> int:
    files = sorted(FIXTURES.glob("plate_*.xyz"))
    if not files:
        print(f"no plate_*.xyz in {FIXTURES}: write them first (see the docstring)", file=sys.stderr)
        return 2
    o3d.utility.random.seed(SEED)
    planes = {}
    for path in files:
        points = np.loadtxt(path, ndmin=2)
        cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
        (a, b, c, d), inliers = cloud.segment_plane(
            distance_threshold=DISTANCE_M, ransac_n=3, num_iterations=ITERATIONS
        )
        norm = float(np.linalg.norm([a, b, c]))
        normal = [a / norm, b / norm, c / norm]
        planes[path.name] = {"normal": normal, "d": d / norm, "inliers": len(inliers), "points": len(points)}
        print(f"{path.name}: {len(points)} points, normal {np.round(normal, 5)}, {len(inliers)} inliers")
    out = FIXTURES / "open3d_planes.json"
    out.write_text(
        json.dumps(
            {
                "open3d_version": o3d.__version__,
                "distance_threshold_m": DISTANCE_M,
                "ransac_n": 3,
                "num_iterations": ITERATIONS,
                "seed": SEED,
                "planes": planes,
            },
            indent=2,
        )
        + "\n"
    )
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
