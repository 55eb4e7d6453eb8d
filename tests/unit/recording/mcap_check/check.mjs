// Reads a recording written by sas::recording with @mcap/core and compares it with what the
// writer says it wrote (the expected JSON). Exits non-zero with a message on any difference.
// Usage: node check.mjs FILE.mcap EXPECTED.json
import { readFileSync } from "node:fs";
import { crc32 } from "@foxglove/crc";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";

const [file, expectedFile] = process.argv.slice(2);
const bytes = new Uint8Array(readFileSync(file));
const expected = JSON.parse(readFileSync(expectedFile, "utf8"));
const failures = [];
const check = (what, actual, wanted) => {
  const a = JSON.stringify(actual);
  const w = JSON.stringify(wanted);
  if (a !== w) failures.push(`${what}: @mcap/core reads ${a}, the writer wrote ${w}`);
};

// Indexed reading: footer, summary (CRC checked), chunk indexes, chunks (CRCs checked).
const readable = {
  size: async () => BigInt(bytes.byteLength),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
const reader = await McapIndexedReader.Initialize({ readable });
const topicOf = (channelId) => reader.channelsById.get(channelId).topic;
const indexedCounts = {};
let indexedCount = 0;
let lastLogTime = 0n;
for await (const message of reader.readMessages({ validateCrcs: true })) {
  if (message.logTime < lastLogTime) failures.push("readMessages is not in log-time order");
  lastLogTime = message.logTime;
  indexedCounts[topicOf(message.channelId)] = (indexedCounts[topicOf(message.channelId)] ?? 0) + 1;
  ++indexedCount;
}
const sorted = (values) => [...values].sort();
const sortedObject = (object) => Object.fromEntries(Object.entries(object).sort());
check("message count (indexed)", indexedCount, expected.messageCount);
check("Statistics.messageCount", Number(reader.statistics?.messageCount ?? -1), expected.messageCount);
check("Statistics.chunkCount", reader.statistics?.chunkCount, reader.chunkIndexes.length);
check("topics", sorted([...reader.channelsById.values()].map((c) => c.topic)), sorted(expected.topics));
check("schema names", sorted([...reader.schemasById.values()].map((s) => s.name)), sorted(expected.schemaNames));
// Our recordings: protobuf (sas::recording's fixture) or CDR with IDL schemas (voyage tools).
check("schema encodings", [...new Set([...reader.schemasById.values()].map((s) => s.encoding))],
  expected.schemaEncodings ?? ["protobuf"]);
check("message encodings", [...new Set([...reader.channelsById.values()].map((c) => c.messageEncoding))],
  expected.messageEncodings ?? ["protobuf"]);
// Self-describing: each schema's data holds its type (an IDL "struct X {" for omgidl).
for (const [name, text] of Object.entries(expected.schemaDataContains ?? {})) {
  const schema = [...reader.schemasById.values()].find((s) => s.name === name);
  const data = schema ? new TextDecoder().decode(schema.data) : "";
  if (!data.includes(text)) failures.push(`schema ${name}: its data does not contain ${JSON.stringify(text)}`);
}
check("per-topic counts (indexed)", sortedObject(indexedCounts), sortedObject(expected.topicMessageCounts));
check("header library", reader.header.library, "shipatsea");

// Streamed reading: every record in file order, chunk CRCs checked; the data section CRC is
// checked here with an independent CRC-32 (bytes from the start of the file to Data End).
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
let streamCount = 0;
let record;
while ((record = stream.nextRecord())) {
  if (record.type === "Message") ++streamCount;
  if (record.type === "DataEnd") {
    const dataEndOffset = findDataEnd();
    check("data section CRC", record.dataSectionCrc, crc32(bytes.subarray(0, dataEndOffset)));
  }
}
if (!stream.done()) failures.push("McapStreamReader did not reach the Footer and closing magic");
check("message count (streamed)", streamCount, expected.messageCount);

// The Data End record sits just before the summary the Footer points to.
function findDataEnd() {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const footer = bytes.byteLength - 8 - 29;
  const summaryStart = Number(view.getBigUint64(footer + 9, true));
  return (summaryStart !== 0 ? summaryStart : footer) - 13;
}

if (failures.length > 0) {
  for (const failure of failures) console.error(`mcap_check: FAILED: ${failure}`);
  process.exit(1);
}
console.log(
  `mcap_check: @mcap/core ${file}: ${indexedCount} messages, ${reader.channelsById.size} topics, ` +
    `${reader.schemasById.size} schemas, ${reader.chunkIndexes.length} chunks: all as written`,
);
