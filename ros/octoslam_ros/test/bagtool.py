#!/usr/bin/python3
"""Bag helpers of scripts/test-ros (Debian's python3-rosbag; run with /usr/bin/python3).

  bagtool.py config BAG OUT.toml        octoslam TOML with [initial_pose] = the ground truth at
                                        the first scan (what `octoslam run
                                        --init-from-ground-truth` does), for both the node
                                        (~config_file) and `octoslam run --config`
  bagtool.py hostile IN.bag OUT.bag     a copy with NaN ranges, empty scans, a missing IMU
                                        stretch, an out-of-order scan and a stamp jump
  bagtool.py count BAG TOPIC            number of messages on TOPIC
  bagtool.py rmse BAG EST.tum [...]     position RMSE (m) of TUM trajectories against the bag's
                                        /ground_truth at the same stamps (unaligned)
"""
import bisect
import math
import sys

import rosbag
import rospy

SCAN, IMU, GT = "/scan", "/imu", "/ground_truth"


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def ground_truth(bag_path):
    """{stamp (s): (x, y, z, yaw)} of /ground_truth."""
    out = {}
    with rosbag.Bag(bag_path) as bag:
        for _, m, _ in bag.read_messages(topics=[GT]):
            p = m.pose.position
            out[m.header.stamp.to_sec()] = (p.x, p.y, p.z, yaw_of(m.pose.orientation))
    return out


def first_scan_stamp(bag_path):
    with rosbag.Bag(bag_path) as bag:
        for _, m, _ in bag.read_messages(topics=[SCAN]):
            return m.header.stamp.to_sec()
    raise SystemExit("no scan in " + bag_path)


def cmd_config(bag_path, out_path):
    gt, t0 = ground_truth(bag_path), first_scan_stamp(bag_path)
    stamp = min(gt, key=lambda s: abs(s - t0))
    if abs(stamp - t0) > 1e-3:
        raise SystemExit("no ground truth at the first scan")
    x, y, _, yaw = gt[stamp]
    with open(out_path, "w") as f:
        f.write("# written by bagtool.py config: the same file for the node and octoslam run\n")
        f.write('[map]\nmode = "3d"\nmap_resolution = 0.05\n\n')
        f.write("[initial_pose]\nx = %r\ny = %r\nyaw = %r\n" % (x, y, yaw))


def shifted(header, dt):
    header.stamp = rospy.Time.from_sec(header.stamp.to_sec() + dt)


def cmd_hostile(in_path, out_path):
    """Faults at fixed times after the first scan t0 (s): NaN ranges in [4, 6), empty scans in
    [7, 7.5), no IMU in [9, 11), one scan 0.5 s out of order at 13, and every header stamp
    from 15 on shifted by +5 s (the record times stay, so playback does not pause)."""
    t0 = first_scan_stamp(in_path)
    n_scan = 0
    with rosbag.Bag(in_path) as src, rosbag.Bag(out_path, "w") as dst:
        for topic, m, t in src.read_messages(raw=False):
            if not hasattr(m, "header"):
                dst.write(topic, m, t)  # /tf_static
                continue
            rel = m.header.stamp.to_sec() - t0
            if topic == IMU and 9.0 <= rel < 11.0:
                continue
            if topic == SCAN:
                n_scan += 1
                if 4.0 <= rel < 6.0:
                    m.ranges = [float("nan") if i % 3 == 0 else r for i, r in enumerate(m.ranges)]
                elif 7.0 <= rel < 7.5:
                    m.ranges, m.intensities = [], []
                elif 13.0 <= rel < 13.1:
                    shifted(m.header, -0.5)
            if rel >= 15.0:
                shifted(m.header, 5.0)
            dst.write(topic, m, t)
    print("%s: %d scans with faults" % (out_path, n_scan))


def cmd_count(bag_path, topic):
    with rosbag.Bag(bag_path) as bag:
        print(bag.get_message_count(topic_filters=[topic]))


def read_tum(path):
    out = []
    with open(path) as f:
        for line in f:
            v = line.split()
            if len(v) == 8 and not line.startswith("#"):
                out.append((float(v[0]), float(v[1]), float(v[2]), float(v[3])))
    return out


def rmse(gt, poses):
    stamps = sorted(gt)
    err, n = 0.0, 0
    for t, x, y, z in poses:
        near = nearest(stamps, t)
        if abs(near - t) > 1e-3:
            continue
        gx, gy, gz, _ = gt[near]
        err += (x - gx) ** 2 + (y - gy) ** 2 + (z - gz) ** 2
        n += 1
    return (math.sqrt(err / n) if n else float("nan")), n


def nearest(stamps, t):
    i = bisect.bisect_left(stamps, t)
    cands = stamps[max(0, i - 1):i + 1]
    return min(cands, key=lambda s: abs(s - t))


def cmd_rmse(bag_path, *tums):
    gt = ground_truth(bag_path)
    for path in tums:
        value, n = rmse(gt, read_tum(path))
        print("%s %.6f %d" % (path, value, n))


def main(argv):
    commands = {"config": cmd_config, "hostile": cmd_hostile, "count": cmd_count,
                "rmse": cmd_rmse}
    if len(argv) < 2 or argv[1] not in commands:
        raise SystemExit(__doc__)
    commands[argv[1]](*argv[2:])


if __name__ == "__main__":
    main(sys.argv)
