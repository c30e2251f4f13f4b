#!/usr/bin/python3
"""ROS helpers of scripts/test-ros (run with /usr/bin/python3 against a running master).

  rostool.py listen TOPIC OUT.tum       records geometry_msgs/PoseWithCovarianceStamped as TUM
                                        lines (flushed per message) until SIGINT; touches
                                        OUT.tum.ready once connected to the publisher
  rostool.py save_map SERVICE PATH      calls octoslam_ros/SaveMap; exit 1 unless success
  rostool.py load_map SERVICE PATH      calls octoslam_ros/LoadMap; exit 1 unless success
  rostool.py reset SERVICE              calls std_srvs/Trigger; exit 1 unless success
  rostool.py wait_service SERVICE [S]   waits up to S seconds (default 30) for a service
  rostool.py has_topic TOPIC [S]        waits up to S seconds for one message on a topic of
                                        any type (prints its type; a PointCloud2's points)
  rostool.py count TOPIC OUT            counts the messages of any type on TOPIC into OUT
                                        (rewritten per message) until SIGINT; touches
                                        OUT.ready once connected to the publisher
  rostool.py hector_probe               hector_mapping's interface of a running node: the
                                        dynamic_map service, map_metadata, pause_mapping
                                        on and off, then publishes
                                        /initialpose (0.5, -0.25, 0.3) and /syscommand "reset"
  rostool.py check_rviz FILE            parses an rviz configuration (YAML) and checks that it
                                        shows the map slice, the voxels, the pose and tf in
                                        the fixed frame map
"""
import math
import sys
import time

import rospy


def listen(topic, out_path):
    from geometry_msgs.msg import PoseWithCovarianceStamped

    out = open(out_path, "w")

    def on_pose(m):
        p, q = m.pose.pose.position, m.pose.pose.orientation
        out.write("%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n" % (
            m.header.stamp.to_sec(), p.x, p.y, p.z, q.x, q.y, q.z, q.w))
        out.flush()

    rospy.init_node("octoslam_test_listener", anonymous=True, disable_signals=False)
    sub = rospy.Subscriber(topic, PoseWithCovarianceStamped, on_pose, queue_size=1000)
    # Ready only once the connection to the publisher is up: the first poses are not lost.
    deadline = time.time() + 60.0
    while sub.get_num_connections() == 0 and time.time() < deadline and not rospy.is_shutdown():
        time.sleep(0.05)
    if sub.get_num_connections() == 0:
        sys.exit("listen: no publisher connected to %s within 60 s" % topic)
    open(out_path + ".ready", "w").close()
    rospy.spin()
    out.close()


def wait_connected(endpoint, what, seconds=60.0):
    deadline = time.time() + seconds
    while endpoint.get_num_connections() == 0 and time.time() < deadline and not rospy.is_shutdown():
        time.sleep(0.05)
    if endpoint.get_num_connections() == 0:
        sys.exit("no connection on %s within %g s" % (what, seconds))


def count(topic, out_path):
    n = [0]

    def on_msg(_):
        n[0] += 1
        with open(out_path, "w") as out:
            out.write("%d\n" % n[0])

    rospy.init_node("octoslam_test_counter", anonymous=True)
    with open(out_path, "w") as out:
        out.write("0\n")
    sub = rospy.Subscriber(topic, rospy.AnyMsg, on_msg, queue_size=1000)
    wait_connected(sub, topic)
    open(out_path + ".ready", "w").close()
    rospy.spin()


def hector_probe():
    from geometry_msgs.msg import PoseWithCovarianceStamped
    from nav_msgs.msg import MapMetaData
    from nav_msgs.srv import GetMap
    from std_msgs.msg import String

    rospy.init_node("octoslam_test_hector", anonymous=True)
    rospy.wait_for_service("/dynamic_map", timeout=30)
    grid = rospy.ServiceProxy("/dynamic_map", GetMap)().map
    if grid.info.width == 0 or grid.info.height == 0 or grid.header.frame_id != "map":
        sys.exit("dynamic_map: empty grid or frame %r" % grid.header.frame_id)
    known = sum(1 for c in grid.data if c >= 0)
    meta = rospy.wait_for_message("/map_metadata", MapMetaData, timeout=15)
    print("dynamic_map: %dx%d cells of %.3f m, %d known; map_metadata %dx%d" % (
        grid.info.width, grid.info.height, grid.info.resolution, known, meta.width, meta.height))
    pose = PoseWithCovarianceStamped()
    pose.header.frame_id = "map"
    pose.header.stamp = rospy.Time.now()
    pose.pose.pose.position.x, pose.pose.pose.position.y = 0.5, -0.25
    pose.pose.pose.orientation.z, pose.pose.pose.orientation.w = math.sin(0.15), math.cos(0.15)
    from std_srvs.srv import SetBool
    for pause in (True, False):
        res = rospy.ServiceProxy("/pause_mapping", SetBool)(data=pause)
        if not res.success:
            sys.exit("pause_mapping %s failed: %s" % (pause, res.message))
        print("pause_mapping %s: %s" % (pause, res.message))
    for topic, msg in (("/initialpose", pose), ("/syscommand", String(data="reset"))):
        pub = rospy.Publisher(topic, type(msg), queue_size=1, latch=True)
        wait_connected(pub, topic, 15.0)
        pub.publish(msg)
        time.sleep(0.5)  # the node handles it before the next one (its own queue)
        print("published %s" % topic)


def call(kind, service, *args):
    rospy.wait_for_service(service, timeout=30)
    if kind == "save_map":
        from octoslam_ros.srv import SaveMap
        res = rospy.ServiceProxy(service, SaveMap)(path=args[0])
    elif kind == "load_map":
        from octoslam_ros.srv import LoadMap
        res = rospy.ServiceProxy(service, LoadMap)(path=args[0])
    else:
        from std_srvs.srv import Trigger
        res = rospy.ServiceProxy(service, Trigger)()
    print("%s: success=%s message=%r" % (service, res.success, res.message))
    sys.exit(0 if res.success else 1)


def has_topic(topic, seconds="30"):
    import rostopic
    rospy.init_node("octoslam_test_probe", anonymous=True)
    msg_class, _, _ = rostopic.get_topic_class(topic, blocking=False)
    deadline = rospy.Time.now() + rospy.Duration(float(seconds))
    while msg_class is None and rospy.Time.now() < deadline:
        rospy.sleep(0.2)
        msg_class, _, _ = rostopic.get_topic_class(topic, blocking=False)
    if msg_class is None:
        sys.exit("%s: not advertised" % topic)
    m = rospy.wait_for_message(topic, msg_class, timeout=float(seconds))
    print("%s: %s" % (topic, m._type))
    if m._type == "sensor_msgs/PointCloud2":
        print("%s: %d points" % (topic, m.width * m.height))


# The displays of octoslam.rviz: class → the topic it must show (None: no topic).
RVIZ_DISPLAYS = {
    "rviz/Map": "/map",
    "rviz/PointCloud2": "/octomap_point_cloud_centers",
    "rviz/PoseWithCovariance": "/poseupdate",
    "rviz/TF": None,
}


def check_rviz(path):
    import yaml
    with open(path) as f:
        config = yaml.safe_load(f)
    manager = config["Visualization Manager"]
    frame = manager["Global Options"]["Fixed Frame"]
    if frame != "map":
        sys.exit("%s: fixed frame %r, expected map" % (path, frame))
    shown = {d["Class"]: d.get("Topic") for d in manager["Displays"] if d.get("Enabled", True)}
    for cls, topic in RVIZ_DISPLAYS.items():
        if cls not in shown:
            sys.exit("%s: no %s display" % (path, cls))
        if topic is not None and shown[cls] != topic:
            sys.exit("%s: %s shows %r, expected %s" % (path, cls, shown[cls], topic))
    print("%s: %d displays (%s), fixed frame %s" % (path, len(shown), ", ".join(sorted(shown)), frame))


def main(argv):
    if len(argv) == 2 and argv[1] == "hector_probe":
        return hector_probe()
    if len(argv) < 3:
        raise SystemExit(__doc__)
    cmd = argv[1]
    if cmd == "listen":
        listen(argv[2], argv[3])
    elif cmd in ("save_map", "load_map", "reset"):
        call(cmd, *argv[2:])
    elif cmd == "wait_service":
        rospy.wait_for_service(argv[2], timeout=float(argv[3]) if len(argv) > 3 else 30)
    elif cmd == "has_topic":
        has_topic(*argv[2:])
    elif cmd == "count":
        count(argv[2], argv[3])
    elif cmd == "check_rviz":
        check_rviz(argv[2])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
