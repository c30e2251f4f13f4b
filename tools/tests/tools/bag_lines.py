"""One tab-separated text line per ROS message, shared by bag_dump.py and bag_make.py and
mirrored by tools/tests/io_bags.rs: key fields first (topic, stamp sec, stamp nsec, seq), then every
value the octoslam reader uses. Floats use repr (shortest round trip), so the Rust side can
compare them exactly."""
import math


def _pose(p):
    return [p.position.x, p.position.y, p.position.z,
            p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w]


def _ranges(values):
    finite = [v for v in values if math.isfinite(v)]
    return [len(values), math.fsum(finite), sum(1 for v in values if v == math.inf),
            sum(1 for v in values if v == -math.inf), sum(1 for v in values if math.isnan(v))]


def fields(topic, msg):
    t = msg._type
    if t == 'tf2_msgs/TFMessage':
        h = msg.transforms[0].header if msg.transforms else None
        out = [topic, h.stamp.secs, h.stamp.nsecs, h.seq] if h else [topic, 0, 0, 0]
        out.append(len(msg.transforms))
        for tr in msg.transforms:
            tt = tr.transform
            out += [tr.header.frame_id, tr.child_frame_id,
                    tt.translation.x, tt.translation.y, tt.translation.z,
                    tt.rotation.x, tt.rotation.y, tt.rotation.z, tt.rotation.w]
        return out
    h = msg.header
    out = [topic, h.stamp.secs, h.stamp.nsecs, h.seq, h.frame_id]
    if t == 'sensor_msgs/LaserScan':
        out += [msg.angle_min, msg.angle_max, msg.angle_increment, msg.time_increment,
                msg.scan_time, msg.range_min, msg.range_max]
        out += _ranges(list(msg.ranges)) + [len(msg.intensities), math.fsum(msg.intensities)]
    elif t == 'sensor_msgs/Imu':
        o, w, a = msg.orientation, msg.angular_velocity, msg.linear_acceleration
        out += [o.x, o.y, o.z, o.w, w.x, w.y, w.z, a.x, a.y, a.z,
                msg.orientation_covariance[0], msg.orientation_covariance[8],
                msg.angular_velocity_covariance[0]]
    elif t == 'sensor_msgs/Range':
        out += [msg.radiation_type, msg.field_of_view, msg.min_range, msg.max_range, msg.range]
    elif t == 'nav_msgs/Odometry':
        tw = msg.twist.twist
        out += [msg.child_frame_id] + _pose(msg.pose.pose)
        out += [tw.linear.x, tw.linear.y, tw.angular.z, msg.pose.covariance[35]]
    elif t == 'geometry_msgs/PoseStamped':
        out += _pose(msg.pose)
    else:
        raise ValueError('unexpected type ' + t)
    return out


def line(topic, msg):
    return '\t'.join(repr(v) if isinstance(v, float) else str(v) for v in fields(topic, msg))
