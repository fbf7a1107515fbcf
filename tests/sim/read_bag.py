#!/usr/bin/python3
"""An exported flight read by python3-rosbag, the ROS reference reader: topics, types, counts,
the Velodyne driver's point fields, stamps = epoch + the recording's times (exact, in integer
nanoseconds), none of them 0, and the IMU covariances from meta.yaml's noise densities.
usage: read_bag.py FLIGHT.bag FLIGHT_DIR [EPOCH_SECONDS [no-tf]] (the epoch as given to
`spanbench export --epoch`, default 1700000000); prints "ok: N scans, M IMU samples" or fails."""
import os
import struct
import sys

import rosbag
import yaml

bag_path, flight = sys.argv[1], sys.argv[2]
epoch_text = sys.argv[3] if len(sys.argv) > 3 else "1700000000"
with_tf = not (len(sys.argv) > 4 and sys.argv[4] == "no-tf")


def check(cond, what):
    if not cond:
        sys.exit("read_bag.py: " + what)


def rows(path, sep=None, skip=0):
    with open(path) as f:
        lines = [l for l in f.read().splitlines()[skip:] if l and not l.startswith("#")]
    return [l.split(sep) for l in lines]


def ns(text):
    """Decimal seconds as integer nanoseconds, exactly."""
    sign = -1 if text.startswith("-") else 1
    whole, _, frac = text.lstrip("-").partition(".")
    return sign * (int(whole) * 10**9 + int((frac + "000000000")[:9]))


epoch = ns(epoch_text)


def stamp(s):
    """A stamp as the flight time it stands for, "%.9f" text."""
    t = s.secs * 10**9 + s.nsecs - epoch
    return "%s%d.%09d" % ("-" if t < 0 else "", abs(t) // 10**9, abs(t) % 10**9)



gt = rows(os.path.join(flight, "groundtruth.tum"))
imu = rows(os.path.join(flight, "imu.csv"), sep=",", skip=1)
bag = rosbag.Bag(bag_path)
info = bag.get_type_and_topic_info().topics
want = {"/velodyne_points": ("sensor_msgs/PointCloud2", len(gt)),
        "/imu": ("sensor_msgs/Imu", len(imu)),
        "/ground_truth": ("nav_msgs/Odometry", len(gt)),
        "/tf": ("tf2_msgs/TFMessage", len(gt)),
        "/tf_static": ("tf2_msgs/TFMessage", 1),
        "/spanbench/meta": ("std_msgs/String", 1)}
if not with_tf:
    del want["/tf"]
check(sorted(info) == sorted(want), "topics %s" % sorted(info))
for topic, (kind, count) in want.items():
    check(info[topic].msg_type == kind, "%s is %s" % (topic, info[topic].msg_type))
    check(info[topic].message_count == count, "%s: %d messages, expected %d"
          % (topic, info[topic].message_count, count))

# The Velodyne driver's PointcloudXYZIRT: x y z intensity float32, ring uint16, time float32.
layout = [("x", 0, 7), ("y", 4, 7), ("z", 8, 7), ("intensity", 12, 7), ("ring", 16, 4),
          ("time", 18, 7)]
k = 0
for _, m, _ in bag.read_messages(topics=["/velodyne_points"]):
    check([(f.name, f.offset, f.datatype) for f in m.fields] == layout, "fields %s" % m.fields)
    check(m.point_step == 22 and m.height == 1 and not m.is_bigendian, "point layout")
    check(m.header.frame_id == "velodyne", "cloud frame %s" % m.header.frame_id)
    check(stamp(m.header.stamp) == gt[k][0], "scan %d stamped %s, groundtruth.tum %s"
          % (k, stamp(m.header.stamp), gt[k][0]))
    with open(os.path.join(flight, "scans", "%06d.pcd" % k), "rb") as f:
        header = f.read(1024).split(b"\nDATA")[0].decode()
    points = int([l for l in header.splitlines() if l.startswith("POINTS")][0].split()[1])
    check(m.width == points, "scan %d: %d points, the PCD has %d" % (k, m.width, points))
    times = [struct.unpack_from("<f", m.data, i * 22 + 18)[0] for i in range(m.width)]
    check(0.0 <= min(times) and max(times) < 0.2, "scan %d: point times %g..%g"
          % (k, min(times), max(times)))
    k += 1
check(k == len(gt), "read %d scans" % k)

for i, (_, m, _) in enumerate(bag.read_messages(topics=["/imu"])):
    check(stamp(m.header.stamp) == imu[i][0], "IMU %d stamped %s, imu.csv %s"
          % (i, stamp(m.header.stamp), imu[i][0]))
    check(m.header.frame_id == "imu" and m.orientation_covariance[0] == -1.0, "IMU %d" % i)
    got = [m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z,
           m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z]
    check(got == [float(v) for v in imu[i][1:]], "IMU %d values %s" % (i, got))

for i, (_, m, _) in enumerate(bag.read_messages(topics=["/ground_truth"])):
    p, q = m.pose.pose.position, m.pose.pose.orientation
    check((m.header.frame_id, m.child_frame_id) == ("map", "velodyne"), "odometry frames")
    check(stamp(m.header.stamp) == gt[i][0], "ground truth %d stamp" % i)
    check([p.x, p.y, p.z, q.x, q.y, q.z, q.w] == [float(v) for v in gt[i][1:]],
          "ground truth %d pose" % i)
for _, m, _ in bag.read_messages(topics=["/tf"]):
    t = m.transforms[0]
    check((t.header.frame_id, t.child_frame_id) == ("map", "base_link"), "/tf frames")
for _, m, _ in bag.read_messages(topics=["/tf_static"]):
    check(sorted((t.header.frame_id, t.child_frame_id) for t in m.transforms)
          == [("base_link", "imu"), ("base_link", "velodyne")], "/tf_static frames")

# /spanbench/meta: meta.yaml byte for byte, then the epoch.
with open(os.path.join(flight, "meta.yaml")) as f:
    meta_yaml = f.read()
for _, m, _ in bag.read_messages(topics=["/spanbench/meta"]):
    head, _, last = m.data.rstrip("\n").rpartition("\n")
    check(head + "\n" == meta_yaml, "/spanbench/meta is not meta.yaml and one line")
    key, _, value = last.partition(": ")
    check(key == "bag_epoch_s" and ns(value) == epoch, "/spanbench/meta's last line %r" % last)

# The white noise's per-sample variance on the diagonals: (vibration x density)^2 x rate.
cfg = yaml.safe_load(meta_yaml)["imu"]
v, rate = cfg["vibration_multiplier"], cfg["rate_hz"]
g, a = v * cfg["gyroscope_noise_density"], v * cfg["accelerometer_noise_density"]
var_g, var_a = g * g * rate, a * a * rate
for i, (_, m, _) in enumerate(bag.read_messages(topics=["/imu"])):
    check(tuple(m.angular_velocity_covariance) == (var_g, 0, 0, 0, var_g, 0, 0, 0, var_g)
          and tuple(m.linear_acceleration_covariance) == (var_a, 0, 0, 0, var_a, 0, 0, 0, var_a),
          "IMU %d covariances %s %s, expected %r %r" % (i, m.angular_velocity_covariance,
                                                       m.linear_acceleration_covariance,
                                                       var_g, var_a))

# No stamp of 0 (ROS 1 tf reads it as "latest"): neither a record's time nor a header's.
if epoch > 0:
    for topic, m, t in bag.read_messages():
        check(t.to_nsec() > 0, "%s: a record at time 0" % topic)
        headers = [m.header] if hasattr(m, "header") else [
            x.header for x in getattr(m, "transforms", [])]
        check(all(h.stamp.to_nsec() > 0 for h in headers), "%s: a stamp of 0" % topic)
print("ok: %d scans, %d IMU samples" % (k, len(imu)))
