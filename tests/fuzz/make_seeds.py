#!/usr/bin/env python3
"""Writes the seed corpora whose inputs are not readable text:

- tests/fuzz/corpus/proto_handlers/: one file per request, byte 0 = the message kind (the
  order of kKinds in fuzz_proto_handlers.cc), then the message's wire encoding made by
  `protoc --encode` from the text format below;
- tests/fuzz/corpus/point_cloud/: FuzzedDataProvider inputs of fuzz_point_cloud.cc, encoded
  from the values the fuzzer consumes (see PointCloudSeed), so each seed is a scene one can read
  here.

Run from anywhere (needs protoc); rewrites both folders.
"""
import math
import pathlib
import struct
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests/fuzz/corpus/proto_handlers"
OCTOMAP = ROOT / "tests/fuzz/corpus/octomap"
KINDS = ["UploadMapRequest", "UploadMapChunk", "PointCloudChunk", "PlanRequest",
         "TranslateRequest", "ExecuteRequest"]


def text_bytes(data: bytes) -> str:
    return '"' + "".join(f"\\{b:03o}" for b in data) + '"'


GRID = (ROOT / "tests/fuzz/corpus/map_json/issue_example.json").read_text().strip()
CLASSES = 'classes { id: 1 name: "chair" radius: 0.5 } classes { id: 2 name: "null" }'
SEEDS = {
    "upload_grid_json": ("UploadMapRequest",
                         f'session_id: "s1" grid_json: {text_bytes(GRID.encode())} '
                         "safety_margin_m: 0.25"),
    "upload_octomap_color": ("UploadMapRequest",
                             'session_id: "s1" octomap { data: '
                             + text_bytes((OCTOMAP / "color.ot").read_bytes())
                             + " format: MAP_FORMAT_OCTOMAP_OT projection { z_ground: -10 "
                             "z_ceiling: 10 resolution: 0.2 palette { r: 255 class_id: 1 } "
                             'classes { id: 1 name: "chair" } } }'),
    "stream_octomap_bt": ("UploadMapChunk",
                          'header { session_id: "s1" format: MAP_FORMAT_OCTOMAP_BT total_bytes: '
                          + str(len((OCTOMAP / "small.bt").read_bytes()))
                          + " projection { z_ground: -5 z_ceiling: 5 } } data: "
                          + text_bytes((OCTOMAP / "small.bt").read_bytes())),
    "point_cloud_room": ("PointCloudChunk",
                         'session_id: "s1" options { voxel_size: 0.25 max_range: 6 '
                         f"projection {{ z_ground: 0.1 z_ceiling: 2 {CLASSES} }} }} "
                         "scans { origin { x: 0 y: 0 z: 1 } "
                         "points { x: 2 y: 0 z: 0.5 class_id: 1 } "
                         "points { x: 2 y: 0.25 z: 0.5 class_id: 1 } "
                         "points { x: 0 y: 2 z: 1.5 class_id: 2 } "
                         "points { x: -2 y: -1 z: 0 class_id: 0 } } "
                         "scans { origin { x: 1 y: 1 z: 1 } "
                         "points { x: 3 y: 1 z: 1 class_id: 1 } }"),
    "point_cloud_bad_point": ("PointCloudChunk",
                              'session_id: "s1" options { voxel_size: 0.1 '
                              f"projection {{ {CLASSES} }} }} "
                              "scans { origin { x: 0 y: 0 z: 1 } "
                              "points { x: 1 y: 0 z: 0.5 class_id: 1 } } "
                              "scans { origin { x: 0 y: 0 z: 1 } "
                              "points { x: nan y: 0 z: 0.5 class_id: 1 } "
                              "points { x: 1 y: 1 z: 0.5 class_id: 7 } }"),
    "plan_formula": ("PlanRequest",
                     'session_id: "s1" formula: "F (objective_1 & F chair) & G !wall" '
                     "start { position { x: 0.2 y: 0.3 } } "
                     "options { connectivity: CONNECTIVITY_4 }"),
    "plan_lbt_cell": ("PlanRequest",
                      'session_id: "s1" formula: "& F p0 G ! p1" start { cell { col: 3 row: 2 } }'),
    "plan_instruction": ("PlanRequest",
                         'session_id: "s1" instruction: "go to the chair" '
                         "start { cell { col: 99 row: -1 } } "
                         "options { mode: TRANSLATE_MODE_DIRECT variant: PROMPT_VARIANT_NO_COMMENT }"),
    "translate": ("TranslateRequest",
                  'objects: "chair" objects: "tv" instruction: "visit the tv, then the chair" '
                  "samples: 3 start { position { x: inf y: 0 } }"),
    "execute_start": ("ExecuteRequest",
                      'start { session_id: "s1" formula: "F objective_1 U chair" '
                      "deviation_threshold_m: 0.5 }"),
    "execute_odometry": ("ExecuteRequest", "odometry { t: 1.5 x: 1.2 y: 3.4 yaw: 0.1 }"),
    # Regression: a max_range far below a voxel (OctoMap's cut ray ended in another voxel).
    "point_cloud_tiny_max_range": ("PointCloudChunk",
                                   'session_id: "s1" options { voxel_size: 0.25 max_range: 1e-33 '
                                   f"projection {{ {CLASSES} }} }} "
                                   "scans { origin { z: 1 } points { x: -2 y: -1 class_id: 1 } }"),
}


# fuzz_point_cloud's choice tables (keep in step with the .cc).
RESOLUTIONS = [0.05, 0.1, 0.25, 0.5, 1.0, 0.0, -1.0, "nan", 1e-5, 2e3]
NAMES = ["chair", "table", "null", "free", "unknown", "sofa", ""]


class PointCloudSeed:
    """FuzzedDataProvider consumes integers from the end of the input, most significant byte
    first; each value here takes one byte except a raw float (four)."""

    def __init__(self):
        self.consumed = []  # bytes in consumption order

    def byte(self, value, lo):
        assert 0 <= value - lo < 256
        self.consumed.append(value - lo)
        return self

    def coordinate(self, metres):
        """On the fuzzer's 5 cm lattice within +-4 m, else a raw float (NaN, inf, huge)."""
        lattice = round(metres / 0.05) if math.isfinite(metres) else None
        if lattice is not None and -80 <= lattice <= 80 and abs(lattice * 0.05 - metres) < 1e-9:
            return self.byte(1, 0).byte(lattice, -80)
        self.byte(0, 0)
        self.consumed.extend(struct.pack(">I", struct.unpack("<I", struct.pack("<f", metres))[0]))
        return self

    def options(self, resolution, classes, max_range, max_points, band=None, cell=None):
        self.byte(RESOLUTIONS.index(resolution), 0).byte(len(classes), 0)
        for cid, name, traversable, radius in classes:
            self.byte(cid, -1).byte(NAMES.index(name), 0).byte(int(traversable), 0)
            self.byte(round(radius / 0.25), 0)
        self.byte(max_range, -1).byte(max_points, 1)
        self.byte(int(band is not None), 0)
        if band:
            self.coordinate(band[0]).coordinate(band[1])
        self.byte(int(cell is not None), 0)
        if cell is not None:
            self.byte(RESOLUTIONS.index(cell), 0)
        return self

    def scan(self, origin, points):
        for v in origin:
            self.coordinate(v)
        self.byte(len(points), 0)
        for x, y, z, cid in points:
            self.coordinate(x).coordinate(y).coordinate(z).byte(cid, -1)
        return self

    def data(self) -> bytes:
        return bytes(reversed(self.consumed))


ROOM = [(1, "chair", False, 0.5), (2, "null", False, 0), (3, "table", False, 1.0)]
WALL = [(2.0, y * 0.1, 0.5, 1) for y in range(-3, 4)] + [(-1.5, 1.0, z * 0.25, 3) for z in (1, 2, 3)]
POINT_CLOUD_SEEDS = {
    # Two scans of a room: a chair wall, a table, an unlabelled (null) obstacle.
    "room_two_scans": PointCloudSeed().options(0.1, ROOM, 8, 64)
    .scan((0, 0, 1), WALL).scan((1, 1, 1), [(3, 1, 0.5, 1), (0, 3, 1.5, 2), (-1, -2, 0.2, 2)]),
    # Band and coarser cells given; range 2 m, so the far points only carve free space.
    "band_cell_range": PointCloudSeed().options(0.05, ROOM, 2, 64, band=(0.1, 1.5), cell=0.25)
    .scan((0, 0, 0.5), [(1, 0, 0.5, 1), (3.5, 0, 0.5, 3), (0, -3.9, 1.0, 2)]),
    # A NaN point: the scan is rejected whole, the next one is fused.
    "nan_point_rejected": PointCloudSeed().options(0.25, ROOM, 0, 64)
    .scan((0, 0, 1), [(1, 0, 0.5, 1), (float("nan"), 0, 0.5, 1)]).scan((0, 0, 1), [(1, 1, 1, 3)]),
    # 1e30 m: outside the octree (regression: OctoMap's int conversion overflowed on it).
    "huge_coordinate": PointCloudSeed().options(0.1, ROOM, 0, 64)
    .scan((0, 0, 1), [(1e30, 0, 0.5, 1)]).scan((1e30, 0, 0), [(1, 0, 0, 1)]),
    # Class 5 is not in the table; then an origin at infinity.
    "unknown_class_inf_origin": PointCloudSeed().options(0.5, ROOM, 4, 8)
    .scan((0, 0, 1), [(1, 0, 0.5, 5)]).scan((float("inf"), 0, 0), [(1, 0, 0.5, 1)]),
    # A ray across the octree (3.2 km at 5 cm voxels: more voxels than OctoMap's KeyRay holds).
    "long_ray_rejected": PointCloudSeed().options(0.05, ROOM, -1, 8)
    .scan((-1600, -1600, -1600), [(1600, 1600, 1600, 1)]),
    # Regression: coordinates of 1e-29 m on both sides of 0 (a ray whose float length underflows).
    "denormal_ray": PointCloudSeed().options(0.05, ROOM, 3, 8)
    .scan((-5.7e-29, -5.7e-29, -8.2e-29), [(-5.68e-29, 5.2e-41, -5.7e-29, 1)]),
    # A class table that cannot be valid (two classes named chair).
    "duplicate_class_names": PointCloudSeed().options(0.1, [(1, "chair", False, 0), (3, "chair", False, 0)], 0, 8)
    .scan((0, 0, 1), [(1, 0, 0.5, 1)]),
}


def main() -> None:
    pc = ROOT / "tests/fuzz/corpus/point_cloud"
    pc.mkdir(parents=True, exist_ok=True)
    for name, seed in POINT_CLOUD_SEEDS.items():
        (pc / name).write_bytes(seed.data())
    OUT.mkdir(parents=True, exist_ok=True)
    for name, (message, text) in SEEDS.items():
        wire = subprocess.run(
            ["protoc", f"-I{ROOT / 'proto'}", "-I/usr/include",
             f"--encode=ltlcodegen.v1.{message}", "ltlcodegen/v1/planner.proto"],
            input=text.encode(), capture_output=True, check=True).stdout
        (OUT / name).write_bytes(bytes([KINDS.index(message)]) + wire)


if __name__ == "__main__":
    main()
