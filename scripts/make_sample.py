#!/usr/bin/env python3
"""Writes examples/Point_set_skeletonization/data/ring_with_arms.xyz, the bundled sample of the
Quick start: the surface of a ring (a torus) with three arms of different lengths, sampled
uniformly by area (points only, x y z). Its skeleton has a loop, three junctions and three
limbs. Deterministic: the same file on every run.
Usage: scripts/make_sample.py [output] [number of points]"""
import math
import random
import sys

R, r = 3.0, 0.6                     # the ring: major and minor radius, in the xy plane
ARMS = [(90.0, 4.0), (210.0, 3.0), (330.0, 2.0)]  # direction (degrees) and length of each arm
ARM_RADIUS = 0.45


def arm_segment(angle, length):
    a = math.radians(angle)
    d = (math.cos(a), math.sin(a), 0.0)
    return tuple(R * c for c in d), tuple((R + length) * c for c in d)


def distance_to_segment(p, a, b):
    ab = [b[i] - a[i] for i in range(3)]
    ap = [p[i] - a[i] for i in range(3)]
    t = max(0.0, min(1.0, sum(ab[i] * ap[i] for i in range(3)) / sum(c * c for c in ab)))
    return math.dist(p, [a[i] + t * ab[i] for i in range(3)])


def distance_to_core_circle(p):
    return math.hypot(math.hypot(p[0], p[1]) - R, p[2])


def torus_point(rng):
    while True:  # rejection on the minor angle keeps the density uniform by area
        u, v = rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)
        if rng.uniform(0, R + r) <= R + r * math.cos(v):
            w = R + r * math.cos(v)
            return (w * math.cos(u), w * math.sin(u), r * math.sin(v))


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def capsule_point(rng, a, b, cylinder_share):
    axis = [b[i] - a[i] for i in range(3)]
    d = unit(axis)
    e1 = unit([-d[1], d[0], 0.0]) if abs(d[2]) < 0.9 else unit([0.0, -d[2], d[1]])
    e2 = [d[1] * e1[2] - d[2] * e1[1], d[2] * e1[0] - d[0] * e1[2], d[0] * e1[1] - d[1] * e1[0]]
    if rng.random() < cylinder_share:
        t, phi = rng.random(), rng.uniform(0, 2 * math.pi)
        return [a[i] + t * axis[i] + ARM_RADIUS * (math.cos(phi) * e1[i] + math.sin(phi) * e2[i]) for i in range(3)]
    while True:  # a point of the sphere about one end, uniform by area
        s = [rng.gauss(0, 1) for _ in range(3)]
        if sum(c * c for c in s) > 1e-12:
            break
    s = unit(s)
    end = a if sum(s[i] * d[i] for i in range(3)) < 0 else b
    return [end[i] + ARM_RADIUS * s[i] for i in range(3)]


def main():
    output = sys.argv[1] if len(sys.argv) > 1 else "examples/Point_set_skeletonization/data/ring_with_arms.xyz"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 8000
    rng = random.Random(2026)
    segments = [arm_segment(*arm) for arm in ARMS]
    torus_area = 4 * math.pi ** 2 * R * r
    arm_areas = [2 * math.pi * ARM_RADIUS * length + 4 * math.pi * ARM_RADIUS ** 2 for _, length in ARMS]
    total = torus_area + sum(arm_areas)
    points = []
    # each part gets its share of the samples by area; samples inside another part are dropped
    for _ in range(round(n * torus_area / total)):
        p = torus_point(rng)
        if all(distance_to_segment(p, a, b) >= ARM_RADIUS for a, b in segments):
            points.append(p)
    for (a, b), (_, length), area in zip(segments, ARMS, arm_areas):
        share = 2 * math.pi * ARM_RADIUS * length / area
        for _ in range(round(n * area / total)):
            p = capsule_point(rng, a, b, share)
            if distance_to_core_circle(p) >= r and all(
                    distance_to_segment(p, c, e) >= ARM_RADIUS for c, e in segments if (c, e) != (a, b)):
                points.append(p)
    with open(output, "w") as f:
        for p in points:
            f.write("%.7g %.7g %.7g\n" % tuple(p))
    print("wrote %d points to %s" % (len(points), output))


if __name__ == "__main__":
    main()
