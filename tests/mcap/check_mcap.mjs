// Reads an MCAP recording with independent readers, as Foxglove Studio would: @mcap/core
// (streamed, CRCs checked, and indexed: the summary) and, per channel, its ros2msg schema
// parsed by @foxglove/rosmsg and its CDR messages decoded by @foxglove/rosmsg2-serialization.
//   node check_mcap.mjs FILE.mcap
// Prints one JSON object (profile, channels with their schema and message count, the first
// decoded message of each channel) and exits 0; exits 1 naming what could not be read.
import { readFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

function fail(what) {
  console.error(`check_mcap: ${what}`);
  process.exit(1);
}

const file = process.argv[2];
if (!file) fail("usage: node check_mcap.mjs FILE.mcap");
const bytes = new Uint8Array(await readFile(file));

// 1. Every record, streamed, with the CRCs the file carries checked.
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
let header;
let statistics;
const schemas = new Map();
const channels = new Map();
const readers = new Map(); // channel id -> MessageReader
const result = { profile: "", library: "", channels: {}, messages: 0, decoded: 0 };
try {
  for (let record; (record = stream.nextRecord()); ) {
    switch (record.type) {
      case "Header":
        header = record;
        break;
      case "Schema":
        schemas.set(record.id, record);
        break;
      case "Channel": {
        // Each channel comes twice: in the data, then again in the summary.
        if (channels.has(record.id)) {
          if (channels.get(record.id).topic !== record.topic) {
            fail(`channel ${record.id} is ${channels.get(record.id).topic} and ${record.topic}`);
          }
          break;
        }
        channels.set(record.id, record);
        const schema = schemas.get(record.schemaId);
        if (!schema) fail(`channel ${record.topic}: no schema ${record.schemaId} before it`);
        if (schema.encoding !== "ros2msg") fail(`${record.topic}: schema encoding ${schema.encoding}`);
        if (record.messageEncoding !== "cdr") {
          fail(`${record.topic}: message encoding ${record.messageEncoding}`);
        }
        const text = new TextDecoder().decode(schema.data);
        readers.set(record.id, new MessageReader(parse(text, { ros2: true })));
        result.channels[record.topic] = { schema: schema.name, messages: 0, first: null };
        break;
      }
      case "Message": {
        const channel = channels.get(record.channelId);
        if (!channel) fail(`a message on channel ${record.channelId}, which was never defined`);
        result.messages++;
        const entry = result.channels[channel.topic];
        let decoded;
        try {
          decoded = readers.get(record.channelId).readMessage(record.data);
        } catch (e) {
          fail(`${channel.topic}: message ${entry.messages} does not decode as ${entry.schema}: ${e}`);
        }
        if (record.publishTime === 0n || record.logTime === 0n) {
          fail(`${channel.topic}: a message without its times`);
        }
        entry.messages++;
        result.decoded++;
        if (entry.first === null) entry.first = decoded;
        break;
      }
      case "Statistics":
        statistics = record;
        break;
      default:
        break;
    }
  }
} catch (e) {
  fail(`${file}: ${e.message ?? e}`);
}
if (!stream.done()) fail(`${file}: ends before its footer and closing magic`);
if (!header) fail(`${file}: no header`);
result.profile = header.profile;
result.library = header.library;

// 2. The summary, as an indexed reader (Foxglove Studio on a seekable file) reads it first:
// the footer's summary CRC is checked, and it must list the same channels and counts.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
let indexed;
try {
  indexed = await McapIndexedReader.Initialize({ readable });
} catch (e) {
  fail(`${file}: the indexed reader refuses it: ${e.message ?? e}`);
}
const summaryTopics = [...indexed.channelsById.values()].map((c) => c.topic).sort();
const streamTopics = [...channels.values()].map((c) => c.topic).sort();
if (JSON.stringify(summaryTopics) !== JSON.stringify(streamTopics)) {
  fail(`the summary lists ${summaryTopics} but the data has ${streamTopics}`);
}
const stats = indexed.statistics ?? statistics;
if (!stats) fail("no statistics");
if (Number(stats.messageCount) !== result.messages) {
  fail(`statistics count ${stats.messageCount} messages, the data holds ${result.messages}`);
}
for (const [id, c] of channels) {
  const counted = Number(stats.channelMessageCounts.get(id) ?? 0n);
  if (counted !== result.channels[c.topic].messages) {
    fail(`${c.topic}: statistics count ${counted}, the data holds ${result.channels[c.topic].messages}`);
  }
}

const json = JSON.stringify(
  result,
  (_key, value) => {
    if (typeof value === "bigint") return Number(value);
    if (ArrayBuffer.isView(value)) return Array.from(value);
    return value;
  },
  1,
);
console.log(json);
