#!/usr/bin/python3
"""Writes test bags with Debian's rosbag Python API (the other direction of tools/tests/io_bags.rs):
  bz2.bag        bz2-compressed chunks (small chunk threshold: many chunks)
  lz4.bag        lz4-compressed chunks
  unordered.bag  uncompressed, messages written out of stamp order, /scan on two connections
Each holds /scan (LaserScan), /imu/data (Imu), /altitude (Range), /odom (Odometry),
/ground_truth (PoseStamped) and /tf_static (base_link -> laser).
Usage: bag_make.py OUT_DIR"""
import math
import os
import random
import sys

import genpy
import rosbag
from geometry_msgs.msg import PoseStamped, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, LaserScan, Range
from tf2_msgs.msg import TFMessage

T0 = 1_600_000_000


def stamp(t):
    return genpy.Time(T0 + int(t), int(round((t - int(t)) * 1e9)) % 1_000_000_000)


def quat(roll, pitch, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def set_header(m, seq, t, frame):
    m.header.seq, m.header.stamp, m.header.frame_id = seq, stamp(t), frame


def scan(i):
    m = LaserScan()
    set_header(m, i, 0.1 * i, 'laser')
    n = 271
    m.angle_min, m.angle_increment = -2.35, 0.0175
    m.angle_max = m.angle_min + (n - 1) * m.angle_increment
    m.time_increment, m.scan_time, m.range_min, m.range_max = 1e-4, 0.1, 0.1, 30.0
    special = {0: math.inf, 1: -math.inf, 2: math.nan, 3: 45.0, 4: 0.05}
    m.ranges = [special.get(k, 1.0 + 0.01 * ((k * 7 + i) % 300)) for k in range(n)]
    m.intensities = [float(k % 5) for k in range(n)] if i % 2 else []
    return m


def imu(i):
    m = Imu()
    set_header(m, i, 0.05 * i, 'base_link')
    x, y, z, w = quat(0.1 * math.sin(0.1 * i), -0.05, 0.02 * i)
    m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = x, y, z, w
    m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = 0.01, -0.02, 0.4
    m.linear_acceleration.z = 9.81
    m.orientation_covariance[0] = 0.01 if i != 7 else -1.0  # one message without orientation
    m.orientation_covariance[8] = 0.02
    return m


def altitude(i):
    m = Range()
    set_header(m, i, 0.05 * i + 0.01, 'sonar')
    m.radiation_type, m.field_of_view, m.min_range, m.max_range = 0, 0.5, 0.02, 3.0
    m.range = math.inf if i % 10 == 3 else 0.5 + 0.01 * i
    return m


def odom(i):
    m = Odometry()
    set_header(m, i, 0.1 * i + 0.02, 'odom')
    m.child_frame_id = 'base_link'
    p = m.pose.pose
    p.position.x, p.position.y = 0.05 * i, 0.01 * i
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = quat(0, 0, 0.03 * i)
    m.twist.twist.linear.x, m.twist.twist.angular.z, m.pose.covariance[35] = 0.5, 0.3, 0.01
    return m


def truth(i):
    m = PoseStamped()
    set_header(m, i, 0.1 * i + 0.03, 'map')
    p = m.pose
    p.position.x, p.position.y, p.position.z = 0.05 * i, 0.01 * i, 1.0 + 0.01 * i
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = quat(0.01, 0.02, 0.03 * i)
    return m


def tf_static():
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp(0.0), 'base_link', 'laser'
    t.transform.translation.x, t.transform.translation.z = 0.1, 0.25
    r = t.transform.rotation
    r.x, r.y, r.z, r.w = quat(math.pi, 0.0, 0.3)  # upside-down laser, yawed
    return TFMessage(transforms=[t])


def messages():
    out = [('/tf_static', tf_static())]
    out += [('/scan', scan(i)) for i in range(40)]
    out += [('/imu/data', imu(i)) for i in range(80)]
    out += [('/altitude', altitude(i)) for i in range(80)]
    out += [('/odom', odom(i)) for i in range(40)]
    out += [('/ground_truth', truth(i)) for i in range(40)]
    return out


def time_of(msg):
    return msg.transforms[0].header.stamp if msg._type == 'tf2_msgs/TFMessage' else msg.header.stamp


def write(path, compression, shuffle=False):
    msgs = messages()
    if shuffle:
        msgs = msgs[:1] + random.Random(1).sample(msgs[1:], len(msgs) - 1)
    else:
        msgs.sort(key=lambda tm: time_of(tm[1]))
    with rosbag.Bag(path, 'w', compression=compression, chunk_threshold=16 * 1024) as bag:
        scans = 0
        for topic, msg in msgs:
            if shuffle and topic == '/scan':
                scans += 1
                if scans == 20:
                    # A second publisher on /scan: the Python API keeps one connection per topic,
                    # so drop its cache to get a second connection record, as `rosbag record` does.
                    del bag._topic_connections['/scan']
            header = None
            if shuffle and topic == '/scan' and scans >= 20:
                header = {'topic': topic, 'type': msg._type, 'md5sum': msg._md5sum,
                          'message_definition': msg._full_text, 'callerid': '/second_driver'}
            bag.write(topic, msg, time_of(msg), connection_header=header)


def main(out_dir):
    write(os.path.join(out_dir, 'bz2.bag'), rosbag.Compression.BZ2)
    write(os.path.join(out_dir, 'lz4.bag'), rosbag.Compression.LZ4)
    write(os.path.join(out_dir, 'unordered.bag'), rosbag.Compression.NONE, shuffle=True)


if __name__ == '__main__':
    main(sys.argv[1])
