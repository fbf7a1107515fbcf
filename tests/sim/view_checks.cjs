// The viewing topics of a spanbench MCAP export, decoded by @foxglove/rosmsg2-serialization,
// checked against their sources (read_mcap.cjs calls these): the wires' LINE_STRIPs lie on the
// map's fitted curves (map.yaml's coefficients, end points and curve ends, evaluated here as
// Sec. III-B defines the curve) within a millimetre, the towers' CUBEs are its boxes, a Path
// holds its TUM file's rows with their exact stamps, and each channel offers its QoS.
const fs = require("fs");
const path = require("path");

function fail(why) {
  console.log("FAIL: " + why);
  process.exit(1);
}

// "12.345000000" -> 12345000000n, exactly (the export's stamps are epoch + these).
function tumNs(t) {
  const neg = t.startsWith("-");
  const [s, frac = ""] = (neg ? t.slice(1) : t).split(".");
  const ns = BigInt(s) * 1000000000n + BigInt((frac + "000000000").slice(0, 9));
  return neg ? -ns : ns;
}

// estimate_secant_plus.tum -> secant_plus (what the export names its topic).
function estimateName(file) {
  let name = path.basename(file).replace(/\.[^.]*$/, "");
  if (name.startsWith("estimate_") && name.length > 9) name = name.slice(9);
  return name.replace(/[^A-Za-z0-9_]/g, "_");
}

// map.yaml as spanbench map writes it: each wire's numbers, each tower box.
function readMap(dir) {
  const text = fs.readFileSync(path.join(dir, "map.yaml"), "utf8");
  const list = (line) => JSON.parse(line.slice(line.indexOf("[")));
  const wires = [];
  const boxes = [];
  for (const line of text.split("\n")) {
    const key = line.trim().replace(/^- /, "").split(":")[0];
    if (key === "coefficients") wires.push({ coefficients: list(line) });
    else if (["end_a", "end_b", "curve_a", "curve_b"].includes(key)) wires[wires.length - 1][key] = list(line);
    const box = line.match(/min: (\[[^\]]*\]), max: (\[[^\]]*\])/);
    if (box) boxes.push({ min: JSON.parse(box[1]), max: JSON.parse(box[2]) });
  }
  return { wires, boxes };
}

// The wire's vertical plane (Eq. (1)-(2)): world (x, y) turned about z by its yaw.
function toPlane(yaw, x, y) {
  const c = Math.cos(yaw), s = Math.sin(yaw);
  return [c * x - s * y, s * x + c * y];
}

function checkWires(msg, mapDir) {
  const { wires } = readMap(mapDir);
  if (msg.markers.length !== wires.length) fail(`${msg.markers.length} wire markers, ${wires.length} wires in the map`);
  msg.markers.forEach((m, i) => {
    const w = wires[i];
    if (m.type !== 4 || m.action !== 0 || m.header.frame_id !== "map") fail(`wire ${i}: type ${m.type}, frame ${m.header.frame_id}`);
    if (!(m.scale.x > 0) || !(m.color.a > 0)) fail(`wire ${i}: width ${m.scale.x}, alpha ${m.color.a}`);
    const yaw = Math.atan2(w.end_b[0] - w.end_a[0], w.end_b[1] - w.end_a[1]);
    const lateral = 0.5 * (toPlane(yaw, w.end_a[0], w.end_a[1])[0] + toPlane(yaw, w.end_b[0], w.end_b[1])[0]);
    const [y0, y1] = [w.curve_a[0], w.curve_b[0]];
    let last = null;
    for (const p of m.points) {
      const [xr, yr] = toPlane(yaw, p.x, p.y);
      const u = (2 * yr - y0 - y1) / (y1 - y0);
      const z = w.coefficients.reduceRight((acc, a) => acc * u + a, 0);
      if (Math.abs(xr - lateral) > 1e-3 || Math.abs(p.z - z) > 1e-3) {
        fail(`wire ${i}: point (${p.x}, ${p.y}, ${p.z}) is ${Math.abs(xr - lateral)} m beside and ${Math.abs(p.z - z)} m above the curve`);
      }
      if (last !== null && !(yr - last > 0 && yr - last <= 2 + 1e-9)) fail(`wire ${i}: a step of ${yr - last} m along the curve`);
      last = yr;
    }
    const ends = [toPlane(yaw, m.points[0].x, m.points[0].y)[1], last];
    if (Math.abs(ends[0] - y0) > 1e-3 || Math.abs(ends[1] - y1) > 1e-3) fail(`wire ${i}: the strip spans ${ends}, the curve ${[y0, y1]}`);
  });
}

function checkTowers(msg, mapDir) {
  const { boxes } = readMap(mapDir);
  if (msg.markers.length !== boxes.length) fail(`${msg.markers.length} tower markers, ${boxes.length} boxes in the map`);
  msg.markers.forEach((m, i) => {
    const b = boxes[i];
    if (m.type !== 1 || m.header.frame_id !== "map") fail(`tower ${i}: type ${m.type}`);
    const c = [m.pose.position.x, m.pose.position.y, m.pose.position.z];
    const size = [m.scale.x, m.scale.y, m.scale.z];
    for (let k = 0; k < 3; ++k) {
      if (Math.abs(c[k] - 0.5 * (b.min[k] + b.max[k])) > 1e-4 || Math.abs(size[k] - (b.max[k] - b.min[k])) > 1e-4) {
        fail(`tower ${i}: centre ${c}, size ${size}, box ${JSON.stringify(b)}`);
      }
    }
  });
}

// A Path against its TUM file: a pose per row, the row's numbers, stamped epoch + its time.
function checkPath(msg, tum, epoch) {
  const rows = fs.readFileSync(tum, "utf8").split("\n").map((l) => l.trim()).filter((l) => l && !l.startsWith("#"));
  if (msg.header.frame_id !== "map") fail(`${tum}: path frame ${msg.header.frame_id}`);
  if (msg.poses.length !== rows.length) fail(`${tum}: ${msg.poses.length} poses, ${rows.length} rows`);
  msg.poses.forEach((p, i) => {
    const v = rows[i].split(/\s+/);
    const stamp = BigInt(p.header.stamp.sec) * 1000000000n + BigInt(p.header.stamp.nanosec);
    if (stamp !== epoch + tumNs(v[0])) fail(`${tum} row ${i}: stamped ${stamp}, want epoch + ${v[0]}`);
    const x = p.pose.position, q = p.pose.orientation;
    const dot = q.x * v[4] + q.y * v[5] + q.z * v[6] + q.w * v[7];
    if (x.x !== Number(v[1]) || x.y !== Number(v[2]) || x.z !== Number(v[3]) || Math.abs(Math.abs(dot) - 1) > 1e-8) {
      fail(`${tum} row ${i}: pose ${JSON.stringify(p.pose)} is not '${rows[i]}'`);
    }
  });
}

// The ros2 profile's offered_qos_profiles: transient_local (1) for what is written once.
function checkQos(ch) {
  const qos = ch.metadata.get("offered_qos_profiles") || "";
  const latched = /^\/(tf_static|spanbench\/meta|ground_truth\/path|map\/|estimate\/)/.test(ch.topic);
  if (!qos.includes("reliability: 1") || !qos.includes(`durability: ${latched ? 1 : 2}`)) {
    fail(`${ch.topic}: offered_qos_profiles '${qos}'`);
  }
}

module.exports = { fail, tumNs, estimateName, checkWires, checkTowers, checkPath, checkQos };
