#!/usr/bin/python3
"""Reads every message of a bag with Debian's rosbag Python API and prints, for
tools/tests/io_bags.rs:
  DEF <topic> <type> ok|mismatch  -- connection md5sum/definition vs the installed genpy class
  MSG <line>                       -- one bag_lines.line per message
  COUNT <topic> <n>
Usage: bag_dump.py BAG"""
import collections
import os
import sys

import roslib.message
import rosbag

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bag_lines  # noqa: E402


def main(path):
    counts = collections.Counter()
    with rosbag.Bag(path) as bag:
        for c in bag._connections.values():
            cls = roslib.message.get_message_class(c.datatype)
            ok = (cls is not None and c.md5sum == cls._md5sum
                  and c.msg_def == cls._full_text)
            print('DEF\t%s\t%s\t%s' % (c.topic, c.datatype, 'ok' if ok else 'mismatch'))
        for topic, msg, _t in bag.read_messages():
            counts[topic] += 1
            print('MSG\t' + bag_lines.line(topic, msg))
    for topic, n in sorted(counts.items()):
        print('COUNT\t%s\t%d' % (topic, n))


if __name__ == '__main__':
    main(sys.argv[1])
