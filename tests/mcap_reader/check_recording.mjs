// An independent reader of a ddsbot recording: Foxglove's MCAP reader
// (@mcap/core), OMG IDL parser and CDR decoder (@foxglove/omgidl-*), and a
// zstd decompressor (fzstd), none of them written here. It reads what the
// recorder wrote knowing nothing of ddsbot but the file, and prints one JSON
// line for the test to assert on.
//   node check_recording.mjs indexed FILE.mcap [TRACE_DIR]
//     the summary, every chunk, every message decoded from its schema; with
//     TRACE_DIR, the wheel states, commands and odometry compared with the
//     plant's, controllers' and odometry's CSV traces of the same run
//   node check_recording.mjs stream FILE.mcap
//     a cut file front to back with the stream reader: what is whole in it
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress } from "fzstd";
import { open, readFile } from "node:fs/promises";
import { compare } from "./traces.mjs";

const decompressHandlers = {
  zstd: (buffer, size) => decompress(buffer, new Uint8Array(Number(size))),
};

function readerFor(schema) {
  const text = new TextDecoder().decode(schema.data);
  if (schema.encoding !== "omgidl") throw new Error(`schema ${schema.name}: encoding ${schema.encoding}`);
  if (/^\s*#/m.test(text)) throw new Error(`schema ${schema.name} holds a preprocessor line`);
  return new MessageReader(schema.name, parseIDL(text));
}

async function indexed(file, traceDir) {
  const handle = await open(file, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, size) => {
      const buffer = new Uint8Array(Number(size));
      await handle.read(buffer, 0, Number(size), Number(offset));
      return buffer;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const readers = new Map();
  for (const [id, channel] of reader.channelsById) {
    readers.set(id, readerFor(reader.schemasById.get(channel.schemaId)));
  }
  const byTopic = {};
  const decoded = {};
  let messages = 0;
  for await (const m of reader.readMessages()) {
    const channel = reader.channelsById.get(m.channelId);
    const value = readers.get(m.channelId).readMessage(m.data);
    if (BigInt(value.header.seq) % 4294967296n !== BigInt(m.sequence)) {
      throw new Error(`${channel.topic}: MCAP sequence ${m.sequence}, header seq ${value.header.seq}`);
    }
    if (BigInt(value.header.stamp_ns) > 0n && BigInt(value.header.stamp_ns) !== m.publishTime) {
      throw new Error(`${channel.topic}: publish time ${m.publishTime}, stamp ${value.header.stamp_ns}`);
    }
    byTopic[channel.topic] = (byTopic[channel.topic] ?? 0) + 1;
    (decoded[channel.topic] ??= []).push(value);
    ++messages;
  }
  const stats = reader.statistics;
  const out = {
    messages,
    statistics_messages: Number(stats.messageCount),
    chunks: reader.chunkIndexes.length,
    statistics_chunks: stats.chunkCount,
    compression: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
    schemas: [...reader.schemasById.values()].map((s) => s.name).sort(),
    metadata: reader.metadataIndexes.map((m) => m.name).sort(),
    topics: byTopic,
    compared: {},
    mismatches: [],
  };
  if (traceDir) await compare(decoded, traceDir, out);
  await handle.close();
  return out;
}

async function stream(file) {
  const bytes = await readFile(file);
  const reader = new McapStreamReader({ decompressHandlers });
  reader.append(bytes);
  const out = { messages: 0, topics: {}, last_publish_ns: {}, last_log_ns: 0, complete: false, error: null };
  const topics = new Map();
  try {
    for (let record; (record = reader.nextRecord()); ) {
      if (record.type === "Channel") topics.set(record.id, record.topic);
      if (record.type === "Message") {
        const topic = topics.get(record.channelId);
        ++out.messages;
        out.topics[topic] = (out.topics[topic] ?? 0) + 1;
        out.last_publish_ns[topic] = Number(record.publishTime);
        if (Number(record.logTime) > out.last_log_ns) out.last_log_ns = Number(record.logTime);
      }
      if (record.type === "Footer") out.complete = true;
    }
  } catch (e) {
    out.error = String(e.message ?? e);
  }
  out.unread_bytes = reader.bytesRemaining();
  return out;
}

const [mode, file, traceDir] = process.argv.slice(2);
try {
  const result = mode === "stream" ? await stream(file) : await indexed(file, traceDir);
  console.log(JSON.stringify(result));
} catch (e) {
  console.log(JSON.stringify({ error: String(e.message ?? e) }));
  process.exit(1);
}
