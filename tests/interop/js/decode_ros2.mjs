// decode_ros2.mjs MSG_DIR < samples.jsonl > decoded.jsonl
// An independent ROS 2 CDR decoder (Foxglove's, as Foxglove Studio and foxglove_bridge use):
// each input line {"ros_type": "pkg/msg/Name", "cdr": "<hex, with the 4-byte encapsulation>"}
// is decoded with the message definitions ROS 2 would use: ROS 2 Humble's standard messages
// for sensor_msgs, tf2_msgs, std_msgs, and the .msg files in MSG_DIR for package "taugait".
// Output: one line per input, {"ros_type": ..., "message": {...}}; 64-bit integers as strings,
// typed arrays as plain arrays, so that the test can compare them with `topic echo --json`.
import { readFileSync, readdirSync } from "node:fs";
import { join, basename } from "node:path";
import { createInterface } from "node:readline";
import { parse } from "@foxglove/rosmsg";
import { ros2humble } from "@foxglove/rosmsg-msgs-common";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

const msgDir = process.argv[2];
if (!msgDir) {
  console.error("usage: decode_ros2.mjs MSG_DIR < samples.jsonl");
  process.exit(2);
}

// The full text of a message definition with its dependencies, the way rosbag2 stores it:
// the type's own .msg, then a "MSG: taugait/Name" section for every taugait type it uses,
// directly or through another.
const ownTypes = new Map();
for (const f of readdirSync(msgDir).filter((f) => f.endsWith(".msg"))) {
  ownTypes.set(basename(f, ".msg"), readFileSync(join(msgDir, f), "utf8"));
}
function usedTypes(body) {
  const used = [];
  for (const line of body.split("\n")) {
    const type = line.replace(/#.*/, "").trim().split(/\s+/)[0]?.replace(/\[.*$/, "");
    if (type && ownTypes.has(type)) used.push(type);
  }
  return used;
}
function taugaitDefinitionText(name) {
  const root = ownTypes.get(name);
  if (root === undefined) throw new Error(`no ${name}.msg in ${msgDir}`);
  const seen = new Set();
  const pending = usedTypes(root);
  let text = root;
  while (pending.length > 0) {
    const dep = pending.shift();
    if (seen.has(dep)) continue;
    seen.add(dep);
    text += `\n${"=".repeat(80)}\nMSG: taugait/${dep}\n${ownTypes.get(dep)}`;
    pending.push(...usedTypes(ownTypes.get(dep)));
  }
  return text;
}

function readerFor(rosType) {
  const [pkg, , name] = rosType.split("/");
  if (pkg === "taugait") {
    // Nested taugait types are written without a package in the .msg files.
    return new MessageReader(parse(taugaitDefinitionText(name), { ros2: true }));
  }
  const key = `${pkg}/${name}`;
  const root = ros2humble[key];
  if (!root) throw new Error(`not a ROS 2 Humble common message: ${rosType}`);
  // The root first, then every common definition (the reader looks nested types up by name).
  const defs = [root, ...Object.values(ros2humble).filter((d) => d !== root)];
  return new MessageReader(defs);
}

function plain(value) {
  if (typeof value === "bigint") return value.toString();
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (value && typeof value === "object") {
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plain(v)]));
  }
  return value;
}

const readers = new Map();
for await (const line of createInterface({ input: process.stdin })) {
  if (!line.trim()) continue;
  const { ros_type: rosType, cdr } = JSON.parse(line);
  if (!readers.has(rosType)) readers.set(rosType, readerFor(rosType));
  const bytes = Uint8Array.from(Buffer.from(cdr, "hex"));
  const message = readers.get(rosType).readMessage(bytes);
  console.log(JSON.stringify({ ros_type: rosType, message: plain(message) }));
}
