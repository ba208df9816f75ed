#!/usr/bin/env python3
"""Generates the simulator worlds shipped in eval/worlds/ (PGM bitmap + YAML world file each).

Run once from the repository root:  python3 eval/tools/make_worlds.py
The output is committed; the program only reads it. Plain Python 3, no packages needed.
Every route segment is checked to stay at least the robot radius away from walls.
"""
import math
import os
import random

RES = 0.05
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "worlds")
ROBOT_RADIUS = 0.25


class Bitmap:
    """Cells of RES metres, origin (0, 0) at the bottom-left; True = wall."""

    def __init__(self, width_m, height_m, solid=False):
        self.w = int(round(width_m / RES))
        self.h = int(round(height_m / RES))
        self.cells = [[solid] * self.w for _ in range(self.h)]  # [iy][ix], iy from the bottom

    def _span(self, a, b, n):
        lo = max(0, int(math.ceil(a / RES - 0.5)))
        hi = min(n - 1, int(math.floor(b / RES - 0.5)))
        return range(lo, hi + 1)

    def rect(self, x0, y0, x1, y1, wall=True):
        for iy in self._span(min(y0, y1), max(y0, y1), self.h):
            row = self.cells[iy]
            for ix in self._span(min(x0, x1), max(x0, x1), self.w):
                row[ix] = wall

    def disc(self, cx, cy, r, wall=True):
        for iy in self._span(cy - r, cy + r, self.h):
            y = (iy + 0.5) * RES
            for ix in self._span(cx - r, cx + r, self.w):
                x = (ix + 0.5) * RES
                if (x - cx) ** 2 + (y - cy) ** 2 <= r * r:
                    self.cells[iy][ix] = wall

    def border(self, t):
        wm, hm = self.w * RES, self.h * RES
        self.rect(0, 0, wm, t)
        self.rect(0, hm - t, wm, hm)
        self.rect(0, 0, t, hm)
        self.rect(wm - t, 0, wm, hm)

    def wall_at(self, x, y):
        ix, iy = int(math.floor(x / RES)), int(math.floor(y / RES))
        if ix < 0 or iy < 0 or ix >= self.w or iy >= self.h:
            return True
        return self.cells[iy][ix]

    def clear(self, x, y, r):
        """No wall within r of (x, y) (checked on a ring of points and the centre)."""
        for k in range(24):
            for rr in (r, 0.5 * r):
                a = 2 * math.pi * k / 24
                if self.wall_at(x + rr * math.cos(a), y + rr * math.sin(a)):
                    return False
        return not self.wall_at(x, y)

    def write(self, path):
        with open(path, "wb") as f:
            f.write(b"P5\n# contextslam world bitmap, 0.05 m per pixel; made by eval/tools/make_worlds.py\n")
            f.write(b"%d %d\n255\n" % (self.w, self.h))
            for iy in range(self.h - 1, -1, -1):
                f.write(bytes(0 if c else 254 for c in self.cells[iy]))


def check_route(bm, name, start, route):
    pts = [start] + route
    for a, b in zip(pts, pts[1:]):
        n = max(1, int(math.ceil(math.dist(a, b) / (RES / 2))))
        for i in range(n + 1):
            x = a[0] + (b[0] - a[0]) * i / n
            y = a[1] + (b[1] - a[1]) * i / n
            if not bm.clear(x, y, ROBOT_RADIUS):
                raise SystemExit("%s: route segment %s -> %s too close to a wall at (%.2f, %.2f)" % (name, a, b, x, y))


def arc(cx, cy, r, a0_deg, a1_deg, step_deg=15):
    """Points on a circle from angle a0 to a1 (degrees, either direction), first point excluded."""
    n = max(1, int(round(abs(a1_deg - a0_deg) / step_deg)))
    return [(cx + r * math.cos(math.radians(a0_deg + (a1_deg - a0_deg) * i / n)),
             cy + r * math.sin(math.radians(a0_deg + (a1_deg - a0_deg) * i / n))) for i in range(1, n + 1)]


def fmt(v):
    s = "%.3f" % v
    s = s.rstrip("0").rstrip(".")
    return s if s not in ("-0", "") else "0"


def pt(p):
    return "[%s, %s]" % (fmt(p[0]), fmt(p[1]))


def write_world(name, bm, header, start, routes, landmarks=(), signs=(), products=(), people=(),
                random_landmarks=None, random_people=None, sensors=None, home=None):
    for k, r in enumerate(routes):
        check_route(bm, "%s route %d" % (name, k), start[:2], r)
    bm.write(os.path.join(OUT, name + ".pgm"))
    write_yaml(name, name + ".pgm", header, start, routes, landmarks, signs, products, people,
               random_landmarks, random_people, sensors, home)


def write_yaml(name, image, header, start, routes, landmarks=(), signs=(), products=(), people=(),
               random_landmarks=None, random_people=None, sensors=None, home=None):
    lines = ["# " + l for l in header.strip().splitlines()]
    lines += ["version: 1", "image: %s" % image, "resolution: %s" % fmt(RES), "origin: [0.0, 0.0]", "robot:",
              "  start: [%s, %s, %s]" % tuple(fmt(v) for v in start)]
    if home:
        lines.append("  home: %s" % pt(home))
    lines += ["  radius: %s" % fmt(ROBOT_RADIUS), "  speed: 0.4", "routes:"]
    for r in routes:
        lines.append("  - [" + ", ".join(pt(p) for p in r) + "]")
    lines.append("landmarks:" + ("" if landmarks else " []"))
    for text, x, y, z in landmarks:
        lines.append('  - {text: "%s", x: %s, y: %s, z: %s}' % (text, fmt(x), fmt(y), fmt(z)))
    if random_landmarks:
        lines.append("random_landmarks: {count: %d, length: %d}" % random_landmarks)
    lines.append("signs:" + ("" if signs else " []"))
    for x, y, z, yaw, texts in signs:
        lines.append("  - {x: %s, y: %s, z: %s, yaw: %s, texts: [%s]}" % (
            fmt(x), fmt(y), fmt(z), fmt(yaw), ", ".join('"%s"' % t for t in texts)))
    lines.append("products:" + ("" if products else " []"))
    for pname, cat, tag, x, y in products:
        lines.append('  - {name: "%s", category: "%s", tag: %d, x: %s, y: %s}' % (pname, cat, tag, fmt(x), fmt(y)))
    lines.append("people:" + ("" if people else " []"))
    for p in people:
        if p[0] == "walker":
            lines.append("  - {type: walker, waypoints: [%s], speed: %s}" % (", ".join(pt(q) for q in p[1]), fmt(p[2])))
        else:
            lines.append("  - {type: circle, center: %s, radius: %s, speed: %s}" % (pt(p[1]), fmt(p[2]), fmt(p[3])))
    if random_people:
        lines.append("random_people: {count: %d, max_radius: %s, max_speed: %s}" % (
            random_people[0], fmt(random_people[1]), fmt(random_people[2])))
    if sensors:
        lines.append("sensors:")
        lines += ["  " + s for s in sensors]
    with open(os.path.join(OUT, name + ".yaml"), "w") as f:
        f.write("\n".join(lines) + "\n")


STUDY_W, STUDY_H = 19.6, 29.5
STUDY_RANDOM = dict(random_landmarks=(30, 6), random_people=(45, 1.0, 1.0))
STUDY_NOTE = """
Section 5.1 study world, 19.6 x 29.5 m: 30 random unique text landmarks on walls and 45 people
on circles of radius and speed uniform in (0, 1] (placed by --seed). Four routes that revisit
places. Generated by eval/tools/make_worlds.py.
"""


def make_mixed():
    bm = Bitmap(STUDY_W, STUDY_H)
    bm.border(0.2)
    # Lower half: two blocks with corridors all round (closed paths).
    bm.rect(1.8, 1.8, 9.0, 10.4)
    bm.rect(10.6, 1.8, 17.8, 10.4)
    # Upper half: shelves 0.6 m thick with 1.6 m aisles; a cross corridor above them.
    for x0 in (1.8, 4.0, 6.2, 8.4, 10.6, 12.8, 15.0, 17.2):
        bm.rect(x0, 12.0, x0 + 0.6, 27.0)
    bm.rect(2.4, 26.4, 6.2, 27.0)    # aisles at x 3.2 and 5.4 end at the top: dead ends
    bm.rect(13.4, 12.0, 17.2, 12.6)  # aisles at x 14.2 and 16.4 end at the bottom: dead ends
    start = (1.0, 1.0, 0.0)
    top = 28.2
    routes = [
        [(18.6, 1.0), (18.6, 11.2), (1.0, 11.2), (1.0, 1.0), (9.8, 1.0), (9.8, 11.2), (18.6, 11.2), (18.6, 1.0),
         (9.8, 1.0)],
        [(1.0, 11.2), (1.0, top), (9.8, top), (9.8, 11.2), (3.2, 11.2), (3.2, 25.8), (3.2, 11.2), (1.0, 11.2),
         (1.0, 1.0)],
        [(9.8, 1.0), (9.8, 11.2), (12.0, 11.2), (12.0, top), (16.4, top), (16.4, 13.3), (16.4, top), (18.6, top),
         (18.6, 11.2), (9.8, 11.2), (9.8, 1.0), (1.0, 1.0)],
        [(1.0, 11.2), (5.4, 11.2), (5.4, 25.8), (5.4, 11.2), (9.8, 11.2), (9.8, top), (1.0, top), (1.0, 11.2),
         (18.6, 11.2), (18.6, 1.0), (1.0, 1.0)],
    ]
    write_world("mixed", bm, "mixed: aisles, dead ends and closed paths (Figure 5a)." + STUDY_NOTE, start, routes,
                **STUDY_RANDOM)


def make_dead_ends():
    bm = Bitmap(STUDY_W, STUDY_H)
    bm.border(0.2)
    # A spine corridor (x 9.0-10.6) with dead-end aisles to both sides; a corridor along the bottom.
    bm.rect(0.2, 28.2, 9.0, 29.5)
    bm.rect(10.6, 27.0, 19.6, 29.5)
    bm.rect(10.6, 1.8, 19.6, 3.8)
    for k in range(11):  # left shelves between aisles centred at y = 3.4 + 2.4 k
        y0 = 1.8 + 2.4 * k
        bm.rect(0.2, y0, 9.0, y0 + 0.8)
    for k in range(10):  # right shelves between aisles centred at y = 4.6 + 2.4 k
        y0 = 5.4 + 2.4 * k
        bm.rect(10.6, y0, 19.6, y0 + 0.8)
    for k in (2, 4, 6, 8):  # some right aisles are shorter
        yc = 4.6 + 2.4 * k
        bm.rect(15.0, yc - 0.8, 19.6, yc + 0.8)
    start = (1.0, 1.0, 0.0)
    routes = [
        [(9.8, 1.0), (9.8, 3.4), (1.2, 3.4), (9.8, 3.4), (9.8, 7.0), (18.4, 7.0), (9.8, 7.0), (9.8, 1.0), (1.0, 1.0)],
        [(9.8, 1.0), (9.8, 13.0), (1.2, 13.0), (9.8, 13.0), (9.8, 16.6), (18.4, 16.6), (9.8, 16.6), (9.8, 1.0),
         (18.4, 1.0), (9.8, 1.0), (1.0, 1.0)],
        [(9.8, 1.0), (9.8, 27.4), (1.2, 27.4), (9.8, 27.4), (9.8, 21.4), (18.4, 21.4), (9.8, 21.4), (9.8, 1.0),
         (1.0, 1.0)],
        [(9.8, 1.0), (9.8, 8.2), (1.2, 8.2), (9.8, 8.2), (9.8, 11.8), (18.4, 11.8), (9.8, 11.8), (9.8, 22.6),
         (1.2, 22.6), (9.8, 22.6), (9.8, 1.0), (1.0, 1.0)],
    ]
    write_world("dead-ends", bm, "dead-ends: aisles that end in dead ends off one spine corridor (Figure 5b)." +
                STUDY_NOTE, start, routes, **STUDY_RANDOM)


def make_loops():
    bm = Bitmap(STUDY_W, STUDY_H)
    bm.border(0.2)
    # A 3 x 4 grid of blocks with 1.6 m corridors between them: many closed paths.
    xs = [1.0 + i * (1.6 + (STUDY_W - 0.4 - 4 * 1.6) / 3) for i in range(4)]
    ys = [1.0 + j * (1.6 + (STUDY_H - 0.4 - 5 * 1.6) / 4) for j in range(5)]
    for i in range(3):
        for j in range(4):
            bm.rect(xs[i] + 0.8, ys[j] + 0.8, xs[i + 1] - 0.8, ys[j + 1] - 0.8)
    # Pillars in two corridor crossings make the loops differ a little.
    bm.disc(xs[1] + 2.1, ys[2] + 0.55, 0.25)
    bm.disc(xs[2] + 0.55, ys[3] - 2.6, 0.25)
    start = (xs[0], ys[0], 0.0)
    P = lambda i, j: (xs[i], ys[j])
    routes = [
        [P(3, 0), P(3, 4), P(0, 4), P(0, 0), P(0, 2), P(3, 2), P(3, 0), P(0, 0)],
        [P(1, 0), P(1, 2), P(2, 2), P(2, 0), P(1, 0), P(1, 2), P(0, 2), P(0, 0)],
        [P(0, 3), P(2, 3), P(2, 1), P(0, 1), P(0, 3), P(1, 3), P(1, 4), P(3, 4), P(3, 3), P(1, 3), P(1, 1), P(0, 1),
         P(0, 0)],
        [P(2, 0), P(2, 4), P(1, 4), P(1, 0), P(3, 0), P(3, 2), P(2, 2), P(2, 0), P(0, 0)],
    ]
    write_world("loops", bm, "loops: a grid of blocks with many closed paths (Figure 5c)." + STUDY_NOTE, start,
                routes, **STUDY_RANDOM)


def make_circles():
    bm = Bitmap(STUDY_W, STUDY_H, solid=True)
    rooms = {"A": (5.0, 5.2), "B": (14.6, 5.2), "C": (5.0, 14.75), "D": (14.6, 14.75), "E": (5.0, 24.3),
             "F": (14.6, 24.3)}
    room_r, pillar_r, path_r, half = 3.5, 1.5, 2.55, 0.7
    for c in rooms.values():
        bm.disc(c[0], c[1], room_r, wall=False)
    for a, b in (("A", "B"), ("C", "D"), ("E", "F"), ("A", "C"), ("C", "E"), ("B", "D"), ("D", "F")):
        (x0, y0), (x1, y1) = rooms[a], rooms[b]
        bm.rect(min(x0, x1) - half, min(y0, y1) - half, max(x0, x1) + half, max(y0, y1) + half, wall=False)
    bm.rect(14.6, 5.2 - half, 19.1, 5.2 + half, wall=False)   # dead end off room B
    bm.rect(9.8 - half, 9.9, 9.8 + half, 14.75, wall=False)   # dead end below the C-D corridor
    bm.rect(9.8 - half, 24.3, 9.8 + half, 29.0, wall=False)   # dead end above the E-F corridor
    for name in "ACDF":  # rooms with a round pillar: a closed circular path around it
        bm.disc(rooms[name][0], rooms[name][1], pillar_r)
    ring = lambda n, a0, a1: arc(rooms[n][0], rooms[n][1], path_r, a0, a1)
    R = lambda n, a: (rooms[n][0] + path_r * math.cos(math.radians(a)), rooms[n][1] + path_r * math.sin(math.radians(a)))
    start = R("A", 0) + (math.pi / 2,)
    routes = [
        ring("A", 0, 360) + [R("B", 180), rooms["B"], R("D", -90)] + ring("D", -90, 270) + ring("D", 270, 180) +
        [R("C", 0)] + ring("C", 0, -90) + [R("A", 90)] + ring("A", 90, 0),
        ring("A", 0, 90) + [R("C", -90)] + ring("C", -90, 0) + [R("D", 180)] + ring("D", 180, 90) + [R("F", -90)] +
        ring("F", -90, -180) + [rooms["E"], R("C", 90)] + ring("C", 90, 450 - 180) + [R("A", 90)] + ring("A", 90, 0),
        [R("B", 180), rooms["B"], (18.7, 5.2), rooms["B"], R("D", -90)] + ring("D", -90, -180) +
        [(9.8, 14.75), (9.8, 10.4), (9.8, 14.75), R("C", 0)] + ring("C", 0, -90) + [R("A", 90)] + ring("A", 90, 0),
        ring("A", 0, 90) + [R("C", -90)] + ring("C", -90, 90) + [rooms["E"], (9.8, 24.3), (9.8, 28.5), (9.8, 24.3),
                                                                 R("F", 180)] + ring("F", 180, 540) +
        [rooms["E"], R("C", 90)] + ring("C", 90, 270) + [R("A", 90)] + ring("A", 90, 360),
    ]
    write_world("circles", bm, "circles: circular spaces with closed paths and dead ends (Figure 5d)." + STUDY_NOTE,
                start, routes, **STUDY_RANDOM)


STORE_SIGNS = [
    ["TEA", "COFFEE", "CEREAL", "JUICE", "SNACKS", "CANDY"],
    ["PASTA", "RICE", "SAUCE", "SOUP", "BEANS", "SPICES"],
    ["HOUSEHOLD", "CLEANING", "PAPER", "LAUNDRY", "PET FOOD", "BABY"],
]
STORE_PRODUCTS = {
    "TEA": ("tea", "green tea"), "COFFEE": ("coffee", "espresso"), "CEREAL": ("cereal", "oats"),
    "JUICE": ("juice", "apple juice"), "SNACKS": ("chips", "pretzels"), "CANDY": ("chocolate", "gum"),
    "PASTA": ("pasta", "spaghetti"), "RICE": ("rice", "basmati"), "SAUCE": ("tomato sauce", "pesto"),
    "SOUP": ("soup", "broth"), "BEANS": ("beans", "lentils"), "SPICES": ("pepper", "salt"),
    "HOUSEHOLD": ("household", "light bulbs"), "CLEANING": ("soap", "bleach"), "PAPER": ("paper towels", "tissues"),
    "LAUNDRY": ("detergent", "softener"), "PET FOOD": ("cat food", "dog food"), "BABY": ("diapers", "baby food"),
}


def make_store_like():
    bm = Bitmap(10.0, 7.0)
    bm.border(0.1)
    # Shelves (along x) between three 1.8 m aisles; aisles end at the back wall.
    bm.rect(2.0, 0.1, 9.9, 0.4)
    bm.rect(2.0, 2.2, 9.9, 2.6)
    bm.rect(1.0, 4.4, 9.9, 4.8)
    bm.rect(1.0, 6.6, 9.9, 6.9)
    aisles = [(1.3, 0.4, 2.2, 2.0), (3.5, 2.6, 4.4, 2.0), (5.7, 4.8, 6.6, 1.0)]  # centre y, faces, shelf start x
    signs, products, tag = [], [], 0
    for (yc, lo, hi, x_start), cats in zip(aisles, STORE_SIGNS):
        signs.append((5.9, yc, 2.7, 0.0, cats))
        for k, cat in enumerate(cats):
            x = x_start + 0.8 + k * (9.3 - x_start - 0.8) / 5
            for side, y in enumerate((lo + 0.02, hi - 0.02)):
                products.append((STORE_PRODUCTS[cat][side], cat, tag, x + 0.3 * side, y))
                tag += 1
    landmarks = [("EXIT", 0.12, 1.0, 2.2), ("WELCOME", 0.12, 3.0, 1.8)]
    start, home = (1.0, 2.0, 0.0), (1.0, 2.0)
    a1 = [(1.0, 1.3), (9.4, 1.3), (1.0, 1.3)]
    a2 = [(1.0, 3.5), (9.4, 3.5), (1.0, 3.5)]
    a3 = [(0.55, 4.0), (0.55, 5.7), (9.4, 5.7), (0.55, 5.7), (0.55, 4.0), (1.0, 3.5)]
    routes = [a1 + a2 + a3 + [home], a2 + a3 + a1 + [home], a1 + a2 + a1 + [home], a3 + a2 + a3 + a1 + [home]]
    header = """
store-like (Section 5.2): 7 x 10 m. An open front area of about 2 x 4 m (x < 2, y < 4.4) holds the
home location; three parallel 1.8 m wide aisles run about 9 m to the back wall (dead ends). A
two-sided 0.9 x 0.6 m sign hangs 2.7 m high over the middle of each aisle and lists its six
product categories; products sit on the shelf faces, each with an AprilTag id. No people here:
store-like-walkers.yaml is the same store with three walkers. Generated by eval/tools/make_worlds.py.
"""
    write_world("store-like", bm, header, start, routes, landmarks=landmarks, signs=signs, products=products,
                home=home)
    walkers = [("walker", [(2.5, 1.1), (9.0, 1.1)], 0.7), ("walker", [(9.0, 5.9), (1.6, 5.9), (0.55, 5.2)], 0.9),
               ("walker", [(0.6, 0.8), (1.6, 3.9)], 0.5)]
    for k, r in enumerate(routes):
        check_route(bm, "store-like-walkers route %d" % k, start[:2], r)
    write_yaml("store-like-walkers", "store-like.pgm", header.replace("No people here:\nstore-like-walkers.yaml is "
                                                                        "the same store with three walkers.",
                                                                        "With three walkers."),
               start, routes, landmarks=landmarks, signs=signs, products=products, people=walkers, home=home)


def make_grocery_store():
    bm = Bitmap(8.0, 14.0)
    bm.border(0.1)
    # x: wall shelf | aisle 1 | shelf | aisle 2 | shelf | aisle 3 | wall shelf; shelves from y 5 to 12.9.
    cx = [1.467, 4.0, 6.533]
    bm.rect(0.1, 5.0, 0.45, 12.9)
    bm.rect(2.483, 5.0, 2.983, 12.9)
    bm.rect(5.017, 5.0, 5.517, 12.9)
    bm.rect(7.55, 5.0, 7.9, 12.9)
    bm.rect(6.2, 0.1, 7.9, 0.6)  # checkout counter
    faces = [(0.45, 2.483), (2.983, 5.017), (5.517, 7.55)]
    cats = [["DAIRY", "EGGS", "CHEESE"], ["BREAD", "CRACKERS", "CEREAL", "JAM", "HONEY"],
            ["FROZEN", "ICE CREAM", "PIZZA", "MEAT", "FISH"]]
    names = {"DAIRY": ("milk", "yogurt"), "EGGS": ("eggs", "egg whites"), "CHEESE": ("cheddar", "brie"),
             "BREAD": ("bread", "bagels"), "CRACKERS": ("crackers", "rice cakes"), "CEREAL": ("cereal", "granola"),
             "JAM": ("jam", "marmalade"),
             "HONEY": ("honey", "maple syrup"), "FROZEN": ("frozen peas", "frozen fries"),
             "ICE CREAM": ("ice cream", "sorbet"), "PIZZA": ("pizza", "calzone"), "MEAT": ("chicken", "beef"),
             "FISH": ("salmon", "tuna")}
    signs, products, tag = [], [], 100
    for x, (lo, hi), cs in zip(cx, faces, cats):
        signs.append((x, 8.95, 2.7, math.pi / 2, cs))
        for k, cat in enumerate(cs):
            y = 5.6 + k * 6.6 / max(1, len(cs) - 1)
            for side, fx in enumerate((lo + 0.02, hi - 0.02)):
                products.append((names[cat][side], cat, tag, fx, y + 0.3 * side))
                tag += 1
    # Clutter: posters on walls and packaging text on shelves, the same strings in several places.
    clutter = [("SALE", 0.12, 2.5, 1.8), ("SALE", 7.88, 3.0, 1.8), ("SALE", 2.96, 7.0, 1.2), ("SALE", 5.04, 11.5, 1.2),
               ("ORGANIC", 0.47, 6.5, 1.0), ("ORGANIC", 5.54, 10.0, 1.0), ("ORGANIC", 4.0, 13.88, 2.0),
               ("FRESH", 2.0, 0.12, 2.0), ("FRESH", 2.5, 7.0, 1.4), ("FRESH", 7.53, 9.0, 1.4),
               ("2 FOR 1", 3.0, 13.88, 1.9), ("2 FOR 1", 5.0, 8.0, 1.1), ("NEW", 0.47, 11.0, 1.5),
               ("NEW", 7.53, 6.0, 1.5), ("HONEY", 2.96, 11.8, 1.0), ("BREAD", 5.0, 0.12, 2.0),
               ("EXIT", 4.0, 0.12, 2.3)]
    start, home = (4.0, 1.2, math.pi / 2), (4.0, 1.2)
    b = 13.4
    up = lambda i: [(cx[i], 3.6), (cx[i], b)]
    down = lambda i: [(cx[i], b), (cx[i], 3.6)]
    routes = [
        up(0) + [(cx[1], b)] + down(1)[1:] + [(cx[2], 3.6)] + up(2)[1:] + [(cx[0], b)] + down(0)[1:] + [home],
        [(cx[1], 3.6)] + up(1)[1:] + [(cx[2], b)] + down(2)[1:] + [(cx[1], 3.6)] + up(1)[1:] + [(cx[0], b)] +
        down(0)[1:] + [home],
        up(0) + [(cx[2], b)] + down(2)[1:] + [(cx[0], 3.6)] + up(0)[1:] + [(cx[2], b)] + down(2)[1:] + [home],
        [(cx[2], 3.6)] + up(2)[1:] + [(cx[1], b)] + down(1)[1:] + [(cx[0], 3.6)] + up(0)[1:] + [(cx[1], b)] +
        down(1)[1:] + [home],
    ]
    walkers = [("walker", [(1.0, 3.0), (6.0, 3.0), (6.0, 1.5)], 0.8), ("walker", [(4.2, 5.5), (4.2, 13.2), (6.5, 13.2)], 0.6)]
    header = """
grocery-store (Section 5.2): 8 x 14 m. A 5 x 7 m open area and three 2.5 x 12 m aisles
do not both fit in 8 x 14 m; here the open front area is 7.8 x 4.9 m (y < 5, with a checkout
counter), and three aisles 2.5 m apart (2 m between shelves) run 7.9 m from it to a 1 m back
cross aisle, so they form closed paths. Two-sided signs 2.7 m high over each aisle list 3-5
categories (the real signs use a smaller font than store-like's). Clutter text (SALE, ORGANIC,
FRESH, 2 FOR 1, NEW, and sign words on packaging) repeats across the store. Two walkers.
Generated by eval/tools/make_worlds.py.
"""
    write_world("grocery-store", bm, header, start, routes, landmarks=clutter, signs=signs, products=products,
                people=walkers, home=home)


def room_band(bm, x0, y0, x1, y1, door_side, pitch, door=1.0, wall=0.2):
    """Fills [x0, x1] x [y0, y1] with a row of rooms along its long side, each with a door of
    'door' metres in the wall on 'door_side' ("north", "south", "east", "west"); pitch 0: solid."""
    bm.rect(x0, y0, x1, y1)
    if pitch <= 0:
        return
    along_x = door_side in ("north", "south")
    lo, hi = (x0, x1) if along_x else (y0, y1)
    n = max(1, int((hi - lo) // pitch))
    step = (hi - lo) / n
    for i in range(n):
        a, b = lo + i * step + wall / 2, lo + (i + 1) * step - wall / 2
        mid = (a + b) / 2
        if along_x:
            bm.rect(a, y0 + wall, b, y1 - wall, wall=False)
            dy = (y1 - wall, y1) if door_side == "north" else (y0, y0 + wall)
            bm.rect(mid - door / 2, dy[0], mid + door / 2, dy[1], wall=False)
        else:
            bm.rect(x0 + wall, a, x1 - wall, b, wall=False)
            dx = (x1 - wall, x1) if door_side == "east" else (x0, x0 + wall)
            bm.rect(dx[0], mid - door / 2, dx[1], mid + door / 2, wall=False)


def make_hospital_floor():
    """A building-scale floor for developing loop closure at scale (not a study world)."""
    w, h = 120.0, 60.0
    bm = Bitmap(w, h)
    bm.border(0.2)
    c = 4.5          # the ring corridor's centre line is c from the outer walls
    half = 1.2       # half its width
    edge_out, edge_in = c - half, c + half
    # Outer rooms between the outer walls and the ring; stretches of blank wall keep parts of the
    # corridors long and featureless, as real ones are.
    room_band(bm, 0, 0, w, edge_out, "north", 6.0)
    room_band(bm, 0, h - edge_out, 60.0, h, "south", 8.0)
    room_band(bm, 60.0, h - edge_out, w, h, "south", 0)
    room_band(bm, 0, edge_out, edge_out, h - edge_out, "east", 5.0)
    room_band(bm, w - edge_out, edge_out, w, 30.0, "west", 0)
    room_band(bm, w - edge_out, 30.0, w, h - edge_out, "west", 7.0)
    # Two inner blocks either side of a cross corridor at x = 60, each ringed by rooms 4 m deep
    # opening onto the corridors, solid inside.
    cross = w / 2
    for bx0, bx1 in ((edge_in, cross - half), (cross + half, w - edge_in)):
        by0, by1 = edge_in, h - edge_in
        bm.rect(bx0, by0, bx1, by1)
        room_band(bm, bx0, by0, bx1, by0 + 4.0, "south", 6.5)
        room_band(bm, bx0, by1 - 4.0, bx1, by1, "north", 6.5 if bx0 < cross else 0)
        room_band(bm, bx0, by0 + 4.0, bx0 + 4.0, by1 - 4.0, "west", 5.5)
        room_band(bm, bx1 - 4.0, by0 + 4.0, bx1, by1 - 4.0, "east", 0 if bx0 < cross else 5.5)
    start = (c, c, 0.0)
    x1, y1 = w - c, h - c
    routes = [
        # The ring once, then 35 m again past the start: a 324 m loop closed after 324 m of drift.
        [(x1, c), (x1, y1), (c, y1), (c, c), (40.0, c)],
        # The left loop through the cross corridor, then the right loop: two loops sharing the cross.
        [(cross, c), (cross, y1), (c, y1), (c, c), (cross, c), (x1, c), (x1, y1), (cross, y1), (cross, 30.0)],
    ]
    header = """
hospital-floor: a building-scale floor, 120 x 60 m, for developing loop closure at scale.
A 2.4 m ring corridor 4.5 m in from the outer walls (a 324 m loop) and a cross corridor at
x = 60, lined with rooms whose doors open onto them; some stretches are blank wall. The laser
reaches 30 m, so the far end of a corridor is out of sight. 80 random room-number texts on
walls and 8 people. Two routes: the ring and 35 m past the start (359 m), and the two loops
through the cross corridor (456 m). Generated by eval/tools/make_worlds.py.
"""
    write_world("hospital-floor", bm, header, start, routes, random_landmarks=(80, 4),
                random_people=(8, 1.0, 1.0), sensors=["lidar: {max_range: 30}"])


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    make_store_like()
    make_mixed()
    make_dead_ends()
    make_loops()
    make_circles()
    make_grocery_store()
    make_hospital_floor()
    print("worlds written to", os.path.normpath(OUT))
