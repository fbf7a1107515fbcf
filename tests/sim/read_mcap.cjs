// An independent reader of a spanbench MCAP export: @mcap/core (the format's reference reader
// for TypeScript, CRCs validated) seeks through the summary, @foxglove/rosmsg parses the ros2msg
// schemas and @foxglove/rosmsg2-serialization decodes the CDR. Checks schemas, channels, their
// QoS, message counts, the PointCloud2 fields and the stamps against the flight folder; with
// --map, the MarkerArrays against the map's curves and boxes (view_checks.cjs); with --estimate,
// each Path against its TUM file.
//   node read_mcap.cjs FILE.mcap FLIGHT_DIR [--map DIR] [--estimate FILE.tum ...]
//   (NODE_PATH: where the packages are installed)
const fs = require("fs");
const path = require("path");
const { McapIndexedReader } = require("@mcap/core");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const view = require("./view_checks.cjs");

const fail = view.fail;

async function main() {
  const [file, flight, ...rest] = process.argv.slice(2);
  let mapDir = null;
  const estimates = [];
  for (let i = 0; i < rest.length; i += 2) {
    if (rest[i] === "--map") mapDir = rest[i + 1];
    else if (rest[i] === "--estimate") estimates.push(rest[i + 1]);
    else fail("unknown argument " + rest[i]);
  }
  const fd = fs.openSync(file, "r");
  const size = BigInt(fs.fstatSync(fd).size);
  const readable = {
    size: async () => size,
    read: async (offset, length) => {
      const buf = Buffer.alloc(Number(length));
      fs.readSync(fd, buf, 0, Number(length), Number(offset));
      return new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  if (reader.header.profile !== "ros2") fail("profile " + reader.header.profile);
  const want = {
    "/velodyne_points": "sensor_msgs/msg/PointCloud2",
    "/imu": "sensor_msgs/msg/Imu",
    "/ground_truth": "nav_msgs/msg/Odometry",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/tf_static": "tf2_msgs/msg/TFMessage",
    "/spanbench/meta": "std_msgs/msg/String",
    "/ground_truth/path": "nav_msgs/msg/Path",
  };
  if (mapDir) want["/map/wires"] = want["/map/towers"] = "visualization_msgs/msg/MarkerArray";
  for (const e of estimates) want["/estimate/" + view.estimateName(e)] = "nav_msgs/msg/Path";
  const decoders = new Map();
  const topics = new Map();
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    if (want[ch.topic] !== schema.name) fail(`${ch.topic} is ${schema.name}`);
    if (schema.encoding !== "ros2msg" || ch.messageEncoding !== "cdr") fail(ch.topic + " encoding");
    const text = new TextDecoder().decode(schema.data);
    decoders.set(id, new MessageReader(parse(text, { ros2: true })));
    topics.set(id, ch.topic);
    view.checkQos(ch);
  }
  if (topics.size !== Object.keys(want).length) fail(`${topics.size} channels`);
  const counts = {};
  const stats = reader.statistics;
  for (const [id, n] of stats.channelMessageCounts) counts[topics.get(id)] = Number(n);
  const gt = fs.readFileSync(path.join(flight, "groundtruth.tum"), "utf8").trim().split("\n");
  const imuLines = fs.readFileSync(path.join(flight, "imu.csv"), "utf8").trim().split("\n").length - 1;
  const expected = { "/velodyne_points": gt.length, "/ground_truth": gt.length, "/tf": gt.length,
                     "/imu": imuLines, "/tf_static": 1, "/spanbench/meta": 1 };
  for (const t in want) if (!(t in expected)) expected[t] = 1;  // the viewing messages
  for (const t in expected) {
    if (counts[t] !== expected[t]) fail(`${t}: ${counts[t]} messages in the statistics, want ${expected[t]}`);
  }
  const seen = {};
  let scans = 0;
  const epoch = 1700000000n * 1000000000n;
  for await (const m of reader.readMessages()) {
    const topic = topics.get(m.channelId);
    seen[topic] = (seen[topic] || 0) + 1;
    const msg = decoders.get(m.channelId).readMessage(m.data);
    if (topic === "/velodyne_points") {
      const names = msg.fields.map((f) => `${f.name}:${f.datatype}@${f.offset}`).join(" ");
      if (names !== "x:7@0 y:7@4 z:7@8 intensity:7@12 ring:4@16 time:7@18") fail("fields " + names);
      if (msg.point_step !== 22 || msg.data.length !== 22 * msg.width * msg.height) fail("layout");
      if (msg.header.frame_id !== "velodyne") fail("frame " + msg.header.frame_id);
      const stamp = BigInt(msg.header.stamp.sec) * 1000000000n + BigInt(msg.header.stamp.nanosec);
      const t = gt[scans].trim().split(/\s+/)[0];
      const [s, frac = ""] = t.split(".");
      const ns = BigInt(s) * 1000000000n + BigInt((frac + "000000000").slice(0, 9));
      if (stamp !== epoch + ns || m.logTime !== stamp) fail(`scan ${scans} stamped ${stamp}, want epoch + ${t}`);
      scans++;
    }
    if (topic === "/imu" && !(msg.angular_velocity_covariance[0] > 0)) fail("imu covariance");
    if (topic === "/spanbench/meta" && !msg.data.includes("bag_epoch_s: 1700000000.000000000")) fail("meta");
    if (topic === "/map/wires") view.checkWires(msg, mapDir);
    if (topic === "/map/towers") view.checkTowers(msg, mapDir);
    if (topic === "/ground_truth/path") view.checkPath(msg, path.join(flight, "groundtruth.tum"), epoch);
    if (topic.startsWith("/estimate/")) {
      view.checkPath(msg, estimates.find((e) => "/estimate/" + view.estimateName(e) === topic), epoch);
    }
    if (want[topic] === "nav_msgs/msg/Path" || want[topic].startsWith("visualization_msgs")) {
      const first = view.tumNs(gt[0].trim().split(/\s+/)[0]) + epoch;
      if (m.logTime !== first) fail(`${topic} logged at ${m.logTime}, not at the first scan's ${first}`);
    }
  }
  for (const t in expected) if (seen[t] !== expected[t]) fail(`${t}: read ${seen[t]}`);
  const extra = mapDir || estimates.length ? `, map and ${estimates.length} estimates` : "";
  console.log(`ok: ${scans} scans, ${seen["/imu"]} imu, ${reader.chunkIndexes.length} chunks${extra}`);
}
main().catch((e) => fail(e.message));
