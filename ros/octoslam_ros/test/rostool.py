#!/usr/bin/python3
"""ROS helpers of scripts/test-ros (run with /usr/bin/python3 against a running master).

  rostool.py listen TOPIC OUT.tum       records geometry_msgs/PoseWithCovarianceStamped as TUM
                                        lines (flushed per message) until SIGINT; touches
                                        OUT.tum.ready once connected to the publisher
  rostool.py save_map SERVICE PATH      calls octoslam_ros/SaveMap; exit 1 unless success
  rostool.py reset SERVICE              calls std_srvs/Trigger; exit 1 unless success
  rostool.py wait_service SERVICE [S]   waits up to S seconds (default 30) for a service
  rostool.py has_topic TOPIC [S]        waits up to S seconds for one message on a topic of
                                        any type (prints its type; a PointCloud2's points)
"""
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


def call(kind, service, *args):
    rospy.wait_for_service(service, timeout=30)
    if kind == "save_map":
        from octoslam_ros.srv import SaveMap
        res = rospy.ServiceProxy(service, SaveMap)(path=args[0])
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


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    cmd = argv[1]
    if cmd == "listen":
        listen(argv[2], argv[3])
    elif cmd in ("save_map", "reset"):
        call(cmd, *argv[2:])
    elif cmd == "wait_service":
        rospy.wait_for_service(argv[2], timeout=float(argv[3]) if len(argv) > 3 else 30)
    elif cmd == "has_topic":
        has_topic(*argv[2:])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
