#!/usr/bin/env python3
"""Helpers of the dataset scripts (scripts/bench/datasets/*.sh): reading the
published layouts into what egotask takes, the table row of one run, and the
tiny samples of each layout built from `egotask synth` output for the
self-check. Standard library only.

  layout.py euroc-gt SEQ OUT.txt              EuRoC body ground truth -> cam0 TUM
  layout.py tum-mono SEQ OUT_DIR              monoVO images + times.txt -> rgb.txt, calib.json, gt
  layout.py tum-rgbd-calib SEQ OUT.json       published Kinect intrinsics by freiburg number
  layout.py egoseg-labels LABELS SEGMENT.json OUT.json   accuracy of segment.json on intervals
  layout.py row NAME LAYOUT REPORT_DIR EVAL.json|- LABEL_EVAL.json|- WALL_S   one table row
  layout.py sample KIND SYNTH_DIR OUT         tum-rgbd | tum-mono | euroc | egoseg | hyperlapse
  layout.py fov-check                         the FOV -> equidistant fit on known lenses
"""

import csv
import json
import math
import os
import re
import shutil
import sys
import zipfile

# --- Small geometry -----------------------------------------------------------


def quat_to_matrix(qx, qy, qz, qw):
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    qx, qy, qz, qw = qx / n, qy / n, qz / n, qw / n
    return [
        [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
        [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
        [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)],
    ]


def matrix_to_quat(r):
    """(qx, qy, qz, qw) of a rotation matrix, qw >= 0."""
    trace = r[0][0] + r[1][1] + r[2][2]
    if trace > 0:
        s = 2 * math.sqrt(trace + 1)
        q = ((r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, s / 4)
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = 2 * math.sqrt(1 + r[0][0] - r[1][1] - r[2][2])
        q = (s / 4, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s, (r[2][1] - r[1][2]) / s)
    elif r[1][1] > r[2][2]:
        s = 2 * math.sqrt(1 + r[1][1] - r[0][0] - r[2][2])
        q = ((r[0][1] + r[1][0]) / s, s / 4, (r[1][2] + r[2][1]) / s, (r[0][2] - r[2][0]) / s)
    else:
        s = 2 * math.sqrt(1 + r[2][2] - r[0][0] - r[1][1])
        q = ((r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4, (r[1][0] - r[0][1]) / s)
    return tuple(-x for x in q) if q[3] < 0 else q


def compose(a, b):
    """(R, t) of a * b for poses given as (R, t)."""
    ra, ta = a
    rb, tb = b
    r = [[sum(ra[i][k] * rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    t = [sum(ra[i][k] * tb[k] for k in range(3)) + ta[i] for i in range(3)]
    return r, t


def inverse(a):
    r, t = a
    rt = [[r[j][i] for j in range(3)] for i in range(3)]
    return rt, [-sum(rt[i][k] * t[k] for k in range(3)) for i in range(3)]


def read_tum(path):
    poses = []
    for line in open(path):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        values = [float(x) for x in fields[:8]]
        poses.append((values[0], (quat_to_matrix(*values[4:8]), values[1:4])))
    return poses


def tum_line(t, pose):
    r, p = pose
    q = matrix_to_quat(r)
    return "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n" % (t, p[0], p[1], p[2], *q)


def yaml_t_bs(sensor_yaml):
    """The 4x4 T_BS (body from sensor) of a EuRoC sensor.yaml as (R, t)."""
    text = open(sensor_yaml).read()
    m = re.search(r"T_BS:.*?data:\s*\[([^\]]*)\]", text, re.S)
    if not m:
        raise SystemExit(f"{sensor_yaml}: no T_BS data")
    v = [float(x) for x in m.group(1).replace("\n", " ").split(",")]
    if len(v) != 16:
        raise SystemExit(f"{sensor_yaml}: T_BS has {len(v)} numbers, expected 16")
    return [v[0:3], v[4:7], v[8:11]], [v[3], v[7], v[11]]


# --- Layouts ------------------------------------------------------------------


def euroc_gt(seq, out):
    """mav0/state_groundtruth_estimate0/data.csv (world_from_body) composed with
    cam0's T_BS into cam0 poses, TUM; else the groundtruth_cam0_tum.txt some
    samples ship. Prints the source used; exit 3 when there is none."""
    mav0 = seq if os.path.basename(os.path.normpath(seq)) == "mav0" else os.path.join(seq, "mav0")
    csv_path = os.path.join(mav0, "state_groundtruth_estimate0", "data.csv")
    if os.path.isfile(csv_path):
        body_from_cam = yaml_t_bs(os.path.join(mav0, "cam0", "sensor.yaml"))
        rows = 0
        with open(out, "w") as f:
            f.write("# cam0 from %s and cam0/sensor.yaml T_BS\n" % csv_path)
            for line in open(csv_path):
                if line.startswith("#") or not line.strip():
                    continue
                v = [float(x) for x in line.split(",")[:8]]
                world_from_body = (quat_to_matrix(v[5], v[6], v[7], v[4]), v[1:4])
                f.write(tum_line(v[0] * 1e-9, compose(world_from_body, body_from_cam)))
                rows += 1
        print(f"{csv_path} ({rows} poses, cam0 by T_BS)")
        return
    for name in ("groundtruth_cam0_tum.txt",):
        path = os.path.join(os.path.dirname(mav0), name)
        if os.path.isfile(path):
            shutil.copyfile(path, out)
            print(path)
            return
    sys.exit(3)


def fov_scale(omega):
    """Slope at the centre of the FOV model: the equidistant model has slope 1,
    so its focal length is the FOV model's times this."""
    return 2 * math.tan(omega / 2) / omega


def fov_to_equidistant(omega, theta_max):
    """k1..k4 of the equidistant model closest (least squares over the angle)
    to the FOV model r_d = atan(2 tan(theta) tan(omega / 2)) / omega, in units
    of the focal length scaled by fov_scale(omega)."""
    rows, rhs = [], []
    n = 200
    for i in range(1, n + 1):
        theta = theta_max * i / n
        target = math.atan(2 * math.tan(theta) * math.tan(omega / 2)) / omega / fov_scale(omega)
        rows.append([theta ** (2 * k + 3) for k in range(4)])
        rhs.append(target - theta)
    # Normal equations, 4x4, Gaussian elimination with partial pivoting.
    a = [[sum(r[i] * r[j] for r in rows) for j in range(4)] for i in range(4)]
    b = [sum(r[i] * y for r, y in zip(rows, rhs)) for i in range(4)]
    for c in range(4):
        p = max(range(c, 4), key=lambda i: abs(a[i][c]))
        a[c], a[p], b[c], b[p] = a[p], a[c], b[p], b[c]
        for i in range(c + 1, 4):
            f = a[i][c] / a[c][c]
            a[i] = [x - f * y for x, y in zip(a[i], a[c])]
            b[i] -= f * b[c]
    k = [0.0] * 4
    for i in reversed(range(4)):
        k[i] = (b[i] - sum(a[i][j] * k[j] for j in range(i + 1, 4))) / a[i][i]
    return k


def fov_calibration(camera_txt):
    """Our calibration JSON from a monoVO camera.txt (first line fx fy cx cy
    omega, relative to the size on the second line; the FOV model of Devernay
    and Faugeras): pinhole when omega is 0, else the closest equidistant model."""
    lines = [l.split() for l in open(camera_txt) if l.strip()]
    fx, fy, cx, cy = (float(x) for x in lines[0][:4])
    omega = float(lines[0][4]) if len(lines[0]) > 4 else 0.0
    width, height = int(lines[1][0]), int(lines[1][1])
    if fx < 2:  # relative to the image size (the published files)
        fx, fy, cx, cy = fx * width, fy * height, cx * width - 0.5, cy * height - 0.5
    calib = {"width": width, "height": height, "fx": fx, "fy": fy, "cx": cx, "cy": cy}
    if omega == 0:
        calib.update(model="pinhole", distortion=[])
    else:
        # The widest ray of the image: its corner, undistorted with the FOV model.
        r_d = max(math.hypot((x - cx) / fx, (y - cy) / fy) for x in (0, width) for y in (0, height))
        theta_max = math.atan(math.tan(r_d * omega) / (2 * math.tan(omega / 2)))
        scale = fov_scale(omega)
        calib.update(model="equidistant", fx=fx * scale, fy=fy * scale,
                     distortion=fov_to_equidistant(omega, theta_max),
                     note=f"fitted to the FOV model omega={omega} of {camera_txt}")
    return calib


def tum_mono(seq, out_dir):
    """A monoVO sequence (images/ or images.zip, times.txt, camera.txt) as a
    TUM folder egotask reads: rgb.txt with the times, the images linked (or
    unpacked), calib.json from camera.txt; groundtruth.txt from
    groundtruthSync.txt when present (rows with 8 finite numbers)."""
    os.makedirs(out_dir, exist_ok=True)
    images = os.path.join(seq, "images")
    link = os.path.join(out_dir, "images")
    if os.path.lexists(link):
        if os.path.islink(link):
            os.remove(link)
        else:
            shutil.rmtree(link)
    if os.path.isdir(images):
        os.symlink(os.path.abspath(images), link)
    elif os.path.isfile(images + ".zip"):
        with zipfile.ZipFile(images + ".zip") as z:
            z.extractall(out_dir + "/unzipped")
        found = [root for root, _, files in os.walk(out_dir + "/unzipped")
                 if any(f.lower().endswith((".jpg", ".png")) for f in files)]
        if not found:
            raise SystemExit(f"{images}.zip: no images")
        os.symlink(os.path.abspath(found[0]), link)
    else:
        raise SystemExit(f"{seq}: neither images/ nor images.zip")
    files = sorted(f for f in os.listdir(link) if f.lower().endswith((".jpg", ".png")))
    by_id = {os.path.splitext(f)[0]: f for f in files}
    times = []
    for line in open(os.path.join(seq, "times.txt")):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        times.append((fields[0], float(fields[1])))
    with open(os.path.join(out_dir, "rgb.txt"), "w") as f:
        f.write("# timestamp filename (from %s/times.txt)\n" % seq)
        listed = 0
        for frame_id, t in times:
            name = by_id.get(frame_id) or by_id.get(frame_id.zfill(5))
            if name:
                f.write("%.9f images/%s\n" % (t, name))
                listed += 1
    if listed == 0:
        raise SystemExit(f"{seq}: no image of times.txt found")
    with open(os.path.join(out_dir, "calib.json"), "w") as f:
        json.dump(fov_calibration(os.path.join(seq, "camera.txt")), f, indent=1)
    gt = os.path.join(seq, "groundtruthSync.txt")
    if os.path.isfile(gt):
        first, last = times[0][1], times[-1][1]
        rows = []
        for i, line in enumerate(l for l in open(gt) if l.strip() and not l.startswith("#")):
            try:
                v = [float(x) for x in line.split()[:8]]
            except ValueError:
                continue
            if len(v) == 8 and all(math.isfinite(x) for x in v):
                rows.append((i, v))
        with open(os.path.join(out_dir, "groundtruth.txt"), "w") as f:
            for i, v in rows:
                t = v[0]
                # Rows that are one a frame without a time of their own.
                if not first - 1 <= t <= last + 1 and i < len(times):
                    t = times[i][1]
                f.write("%.9f %s\n" % (t, " ".join("%.9f" % x for x in v[1:])))
    print(f"{listed} frames")


# The published intrinsics of the TUM RGB-D Kinects (colour camera, 640x480;
# the dataset's "file formats" page): fx fy cx cy d0..d4 (OpenCV order).
TUM_RGBD = {
    "1": [517.3, 516.5, 318.6, 255.3, 0.2624, -0.9531, -0.0054, 0.0026, 1.1633],
    "2": [520.9, 521.0, 325.1, 249.7, 0.2312, -0.7849, -0.0033, -0.0001, 0.9172],
    "3": [535.4, 539.2, 320.1, 247.6, 0.0, 0.0, 0.0, 0.0, 0.0],
}


def tum_rgbd_calib(seq, out):
    m = re.search(r"freiburg([123])", os.path.basename(os.path.normpath(seq)))
    if not m:
        sys.exit(3)
    v = TUM_RGBD[m.group(1)]
    calib = {"model": "radtan", "width": 640, "height": 480, "fx": v[0], "fy": v[1], "cx": v[2],
             "cy": v[3], "distortion": v[4:], "note": f"TUM RGB-D freiburg{m.group(1)} colour camera"}
    with open(out, "w") as f:
        json.dump(calib, f, indent=1)
    print(f"freiburg{m.group(1)}")


# EgoSeg classes (and ours) -> the segment task's classes.
EGOSEG_CLASSES = {
    "walking": "transit", "walk": "transit", "running": "transit", "run": "transit",
    "biking": "transit", "bike": "transit", "cycling": "transit", "driving": "transit",
    "car": "transit", "bus": "transit", "passenger": "transit", "riding": "transit",
    "horseback": "transit", "skiing": "transit", "sailing": "transit", "transit": "transit",
    "stairs": "transit",
    "standing": "stationary", "stand": "stationary", "sitting": "stationary", "sit": "stationary",
    "static": "stationary", "stationary": "stationary",
}


def read_intervals(path):
    """start,end,label rows (comma, tab or space separated; a header line and
    '#' comments allowed). A header naming frames (start_frame, ...) gives
    frame numbers, else seconds. Returns (rows, 'frames'|'seconds')."""
    rows, unit = [], "seconds"
    for line in open(path):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        fields = [f.strip() for f in re.split(r"[,\t ]+", line) if f.strip()]
        try:
            start, end = float(fields[0]), float(fields[1])
        except ValueError:
            if "frame" in line.lower():
                unit = "frames"
            continue
        rows.append((start, end, fields[2].lower() if len(fields) > 2 else ""))
    return rows, unit


def egoseg_labels(labels, segment_json, out):
    """Accuracy of segment.json on the labelled intervals (frames outside every
    interval, or of a class with no segment meaning, are not scored)."""
    rows, unit = read_intervals(labels)
    seg = json.load(open(segment_json))
    fps = seg.get("fps") or 30.0
    scored = correct = 0
    unknown = set()
    for frame in seg["frames"]:
        t = frame["index"] / fps if unit == "frames" else frame["t"]
        key = frame["index"] if unit == "frames" else t
        for start, end, label in rows:
            if start <= key < end or (unit == "frames" and start <= key <= end):
                cls = EGOSEG_CLASSES.get(label)
                if cls is None:
                    unknown.add(label)
                    break
                scored += 1
                correct += frame["label"] == cls
                break
    result = {"scored_frames": scored, "accuracy": correct / scored if scored else None,
              "unmapped_labels": sorted(unknown)}
    json.dump(result, open(out, "w"))
    print(json.dumps(result))


def fmt(value, spec):
    return "n/a" if value is None else format(value, spec)


def row(name, layout, report, eval_path, label_eval_path, wall):
    s = json.load(open(os.path.join(report, "trajectory.summary.json")))
    seg = json.load(open(os.path.join(report, "segment.json")))["frames"]
    st = json.load(open(os.path.join(report, "stairs.json")))["frames"]
    fixations = len(json.load(open(os.path.join(report, "gaze.json")))["fixations"])
    ff = len(json.load(open(os.path.join(report, "fastforward.json")))["selected_frames"])
    e = json.load(open(eval_path)) if eval_path != "-" else {}
    la = json.load(open(label_eval_path)) if label_eval_path != "-" else {}
    loops = s.get("loops")
    frames = s["frames"]
    wall = float(wall)
    rpe = e.get("rpe") or [{}]
    cells = [
        name, layout, str(frames), "%.1f" % s["duration_s"],
        "%.1f" % (100.0 * s["tracked"] / frames if frames else 0), str(s["breaks"]),
        str(loops["found"]) if loops else "—",
        fmt(e.get("completeness"), ".3f"), fmt(e.get("ate_percent"), ".3f"),
        fmt(e.get("rotation_rmse_deg"), ".3f"), fmt(rpe[0].get("rotation_deg_per_s"), ".3f"),
        "%.1f" % (100.0 * sum(f["label"] == "transit" for f in seg) / max(1, len(seg))),
        "%.1f" % (100.0 * sum(f["label"] == "stairs" for f in st) / max(1, len(st))),
        fmt(la.get("accuracy"), ".4f"), str(fixations), str(ff), "%.1f" % wall,
        "%.1f" % (frames / wall if wall > 0 else 0),
    ]
    print("| " + " | ".join(cells) + " |")


HEADER = ("| sequence | layout | frames | duration s | tracked % | breaks | loops closed | "
          "completeness | ATE % of path | rotation RMS deg | RPE 1 s deg/s | transit % | "
          "stairs % | segment accuracy | fixations | fast-forward frames | report wall s | "
          "frames/s |")


# --- Samples of the layouts from `egotask synth --png` output -----------------


def synth_frames(synth):
    meta = json.load(open(os.path.join(synth, "meta.json")))
    num, den = meta["fps_rational"]
    frames = sorted(os.listdir(os.path.join(synth, "frames")))
    return meta, [(i * den / num, os.path.join(synth, "frames", f)) for i, f in enumerate(frames)]


def intervals_of(labels_json):
    """Runs of one activity in labels.json as (start_s, end_s, activity)."""
    labels = json.load(open(labels_json))
    frames = labels["frames"]
    period = 1.0 / labels["fps"]
    runs = []
    for f in frames:
        if runs and runs[-1][2] == f["activity"]:
            runs[-1][1] = f["t"] + period
        else:
            runs.append([f["t"], f["t"] + period, f["activity"]])
    return runs


def sample(kind, synth, out):
    meta, frames = synth_frames(synth)
    calib = json.load(open(os.path.join(synth, "calib.json")))
    gt = read_tum(os.path.join(synth, "groundtruth.txt"))
    if os.path.exists(out):
        shutil.rmtree(out)
    if kind == "tum-rgbd":
        # rgbd_dataset_freiburgX_Y/: rgb/<t>.png, rgb.txt, groundtruth.txt.
        os.makedirs(os.path.join(out, "rgb"))
        with open(os.path.join(out, "rgb.txt"), "w") as f:
            f.write("# color images\n# file: 'sample'\n# timestamp filename\n")
            for t, png in frames:
                name = "rgb/%.6f.png" % (1e9 + t)
                shutil.copyfile(png, os.path.join(out, name))
                f.write("%.6f %s\n" % (1e9 + t, name))
        with open(os.path.join(out, "groundtruth.txt"), "w") as f:
            f.write("# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n")
            for t, pose in gt:
                f.write(tum_line(1e9 + t, pose))
    elif kind == "tum-mono":
        # sequence_XX/: images.zip of 00000.png..., times.txt, camera.txt, groundtruthSync.txt.
        if calib["model"] != "pinhole":
            raise SystemExit("tum-mono sample: render with --no-distortion")
        os.makedirs(out)
        with zipfile.ZipFile(os.path.join(out, "images.zip"), "w") as z:
            for i, (_, png) in enumerate(frames):
                z.write(png, "images/%05d.png" % i)
        with open(os.path.join(out, "times.txt"), "w") as f:
            for i, (t, _) in enumerate(frames):
                f.write("%05d %.9f 10.0\n" % (i, t))
        w, h = calib["width"], calib["height"]
        with open(os.path.join(out, "camera.txt"), "w") as f:
            f.write("%.12f %.12f %.12f %.12f 0\n%d %d\ncrop\n%d %d\n" % (
                calib["fx"] / w, calib["fy"] / h, (calib["cx"] + 0.5) / w, (calib["cy"] + 0.5) / h,
                w, h, w, h))
        with open(os.path.join(out, "groundtruthSync.txt"), "w") as f:
            for i, (t, pose) in enumerate(gt):
                # As published: ground truth only at the start and the end.
                f.write(tum_line(t, pose) if i < len(gt) // 3 or i >= 2 * len(gt) // 3
                        else "%.9f" % t + " nan" * 7 + "\n")
    elif kind == "euroc":
        # mav0/cam0/{data/<ns>.png,data.csv,sensor.yaml}, state_groundtruth_estimate0/data.csv.
        cam = os.path.join(out, "mav0", "cam0")
        os.makedirs(os.path.join(cam, "data"))
        with open(os.path.join(cam, "data.csv"), "w") as f:
            f.write("#timestamp [ns],filename\n")
            for t, png in frames:
                ns = 1403715273000000000 + round(t * 1e9)
                shutil.copyfile(png, os.path.join(cam, "data", "%d.png" % ns))
                f.write("%d,%d.png\n" % (ns, ns))
        # The real V1_01 cam0 extrinsic (body from cam0).
        t_bs = [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,
                0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,
                -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,
                0.0, 0.0, 0.0, 1.0]
        model = {"equidistant": "equidistant", "radtan": "radial-tangential"}.get(calib["model"])
        with open(os.path.join(cam, "sensor.yaml"), "w") as f:
            f.write("%YAML:1.0\nsensor_type: camera\ncomment: egotask synth sample\n")
            f.write("T_BS:\n  cols: 4\n  rows: 4\n  data: [%s]\n" % ", ".join(map(repr, t_bs)))
            f.write("rate_hz: %g\nresolution: [%d, %d]\ncamera_model: pinhole\n" % (
                meta["fps"], calib["width"], calib["height"]))
            f.write("intrinsics: [%r, %r, %r, %r]\n" % (calib["fx"], calib["fy"], calib["cx"],
                                                         calib["cy"]))
            if model:
                f.write("distortion_model: %s\ndistortion_coefficients: [%s]\n" % (
                    model, ", ".join(map(repr, calib["distortion"]))))
        body_from_cam = ([t_bs[0:3], t_bs[4:7], t_bs[8:11]], [t_bs[3], t_bs[7], t_bs[11]])
        gt_dir = os.path.join(out, "mav0", "state_groundtruth_estimate0")
        os.makedirs(gt_dir)
        with open(os.path.join(gt_dir, "data.csv"), "w") as f:
            f.write("#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], "
                    "q_RS_y [], q_RS_z []\n")
            for t, world_from_cam in gt:
                r, p = compose(world_from_cam, inverse(body_from_cam))
                qx, qy, qz, qw = matrix_to_quat(r)
                f.write("%d,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f\n" % (
                    1403715273000000000 + round(t * 1e9), *p, qw, qx, qy, qz))
    elif kind == "egoseg":
        # videos/<name>.mp4 and annotations/<name>.csv (start_s,end_s,class).
        os.makedirs(os.path.join(out, "videos"))
        os.makedirs(os.path.join(out, "annotations"))
        shutil.copyfile(os.path.join(synth, "video.mp4"), os.path.join(out, "videos", "Synth_1.mp4"))
        shutil.copyfile(os.path.join(synth, "calib.json"), os.path.join(out, "videos", "calib.json"))
        names = {"transit": "walking", "stationary": "standing", "stairs": "stairs"}
        with open(os.path.join(out, "annotations", "Synth_1.csv"), "w") as f:
            f.write("start_s,end_s,class\n")
            for start, end, activity in intervals_of(os.path.join(synth, "labels.json")):
                f.write("%.6f,%.6f,%s\n" % (start, end, names[activity]))
    elif kind == "hyperlapse":
        os.makedirs(out)
        shutil.copyfile(os.path.join(synth, "video.mp4"), os.path.join(out, "walk.mp4"))
        shutil.copyfile(os.path.join(synth, "calib.json"), os.path.join(out, "calib.json"))
    else:
        raise SystemExit(f"unknown sample kind {kind}")


def fov_check():
    """The fit reproduces the FOV model to well under a pixel: the monoVO
    lens (omega 0.9, f 686 px at 1280x1024, 63 degrees to the corner), and
    wider angles at f = 300 px."""
    worst = 0.0
    for omega, degrees, focal in ((0.9, 63, 686), (0.9, 75, 300), (0.5, 75, 300)):
        theta_max = math.radians(degrees)
        k = fov_to_equidistant(omega, theta_max)
        for i in range(1, 101):
            theta = theta_max * i / 100
            fov = math.atan(2 * math.tan(theta) * math.tan(omega / 2)) / omega
            kb = fov_scale(omega) * theta * (1 + sum(k[j] * theta ** (2 * j + 2) for j in range(4)))
            worst = max(worst, focal * abs(fov - kb))
    print(f"FOV -> equidistant fit: worst {worst:.3f} px")
    if worst > 0.5:
        sys.exit(1)


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return
    cmd, args = argv[1], argv[2:]
    if cmd == "euroc-gt":
        euroc_gt(*args)
    elif cmd == "tum-mono":
        tum_mono(*args)
    elif cmd == "tum-rgbd-calib":
        tum_rgbd_calib(*args)
    elif cmd == "egoseg-labels":
        egoseg_labels(*args)
    elif cmd == "row":
        row(*args)
    elif cmd == "header":
        print(HEADER)
        print("|" + "---|" * HEADER.count(" | ") + "---|")
    elif cmd == "sample":
        sample(*args)
    elif cmd == "fov-check":
        fov_check()
    else:
        raise SystemExit(f"layout.py: unknown command {cmd}")


if __name__ == "__main__":
    main(sys.argv)
