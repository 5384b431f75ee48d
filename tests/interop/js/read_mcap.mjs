// read_mcap.mjs FILE.mcap > messages.jsonl
// An independent MCAP reader (Foxglove's @mcap/core, its indexed reader: it needs a valid footer,
// summary, chunk indexes and message indexes, and checks chunk CRCs) and ROS 2 CDR decoder
// (@foxglove/rosmsg2-serialization with the ros2msg schema stored in the file itself).
// Output: a first line {"statistics": ..., "channels": ...}, then one line per message in log
// time order: {"topic", "schema", "sequence", "log_time", "message"}.
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import zstd from "@foxglove/wasm-zstd";
import lz4 from "@foxglove/wasm-lz4";

const path = process.argv[2];
if (!path) {
  console.error("usage: read_mcap.mjs FILE.mcap");
  process.exit(2);
}
await zstd.isLoaded;
await lz4.isLoaded;
const handle = await open(path, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buffer = new Uint8Array(Number(size));
    await handle.read(buffer, 0, Number(size), Number(offset));
    return buffer;
  },
};
const reader = await McapIndexedReader.Initialize({
  readable,
  decompressHandlers: {
    zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
    lz4: (buffer, size) => lz4(buffer, Number(size)),
  },
});

function plain(value) {
  if (typeof value === "bigint") return value.toString();
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (value && typeof value === "object") return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plain(v)]));
  return value;
}

const channels = {};
for (const [id, ch] of reader.channelsById) {
  channels[id] = { topic: ch.topic, messageEncoding: ch.messageEncoding, schema: reader.schemasById.get(ch.schemaId)?.name, metadata: Object.fromEntries(ch.metadata) };
}
console.log(JSON.stringify({ profile: reader.header.profile, statistics: plain(reader.statistics), channels }));

const decoders = new Map();
for await (const m of reader.readMessages({ validateCrcs: true })) {
  const channel = reader.channelsById.get(m.channelId);
  const schema = reader.schemasById.get(channel.schemaId);
  if (!decoders.has(schema.id)) {
    if (schema.encoding !== "ros2msg") throw new Error(`schema ${schema.name}: encoding ${schema.encoding}`);
    decoders.set(schema.id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }
  const message = decoders.get(schema.id).readMessage(m.data);
  console.log(JSON.stringify({ topic: channel.topic, schema: schema.name, sequence: m.sequence, log_time: m.logTime.toString(), message: plain(message) }));
}
await handle.close();
