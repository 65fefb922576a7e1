// Reads an MCAP file with the reference TypeScript implementation (@mcap/core) and prints
// JSON: {"indexed": bool, "messages": N, "per_topic": {topic: N}, "first_ns", "last_ns"}.
// Complete files are read with the indexed reader (which checks the summary, the chunk and
// message indexes and the CRCs); files without a footer with the stream reader.
//
//   node read_with_reference.js FILE [--stream]
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");

async function readIndexed(bytes) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  const perTopic = {};
  let count = 0;
  let first = null;
  let last = null;
  for await (const message of reader.readMessages()) {
    const topic = reader.channelsById.get(message.channelId).topic;
    perTopic[topic] = (perTopic[topic] || 0) + 1;
    count += 1;
    if (first === null || message.logTime < first) first = message.logTime;
    if (last === null || message.logTime > last) last = message.logTime;
  }
  const stats = reader.statistics;
  return {
    indexed: true,
    messages: count,
    statistics_messages: stats ? Number(stats.messageCount) : null,
    per_topic: perTopic,
    first_ns: first === null ? null : first.toString(),
    last_ns: last === null ? null : last.toString(),
  };
}

function readStream(bytes) {
  const reader = new McapStreamReader({ validateCrcs: true });
  reader.append(bytes);
  const channels = new Map();
  const perTopic = {};
  let count = 0;
  let first = null;
  let last = null;
  for (;;) {
    let record;
    try {
      record = reader.nextRecord();
    } catch (error) {
      break;  // a file cut short ends inside a record
    }
    if (record === undefined) break;
    if (record.type === "Channel") channels.set(record.id, record.topic);
    if (record.type === "Message") {
      const topic = channels.get(record.channelId);
      perTopic[topic] = (perTopic[topic] || 0) + 1;
      count += 1;
      if (first === null || record.logTime < first) first = record.logTime;
      if (last === null || record.logTime > last) last = record.logTime;
    }
  }
  return {
    indexed: false,
    messages: count,
    per_topic: perTopic,
    first_ns: first === null ? null : first.toString(),
    last_ns: last === null ? null : last.toString(),
  };
}

async function main() {
  const args = process.argv.slice(2);
  if (args.length === 0 || args.includes("--help")) {
    console.log("usage: node read_with_reference.js FILE [--stream]");
    process.exit(args.length === 0 ? 2 : 0);
  }
  const bytes = new Uint8Array(fs.readFileSync(args[0]));
  const result = args.includes("--stream") ? readStream(bytes) : await readIndexed(bytes);
  console.log(JSON.stringify(result));
}

main().catch((error) => {
  console.error(`read_with_reference: ${error.message}`);
  process.exit(1);
});
