#!/usr/bin/env node
// An independent reader of an MCAP file, for mvskel's tests: Foxglove's own TypeScript library
// (@mcap/core's McapIndexedReader, with @mcap/nodejs for the file) reads the summary (checking
// its CRC), then every message of every channel (checking every chunk's CRC), and the data
// section's CRC is recomputed here over the bytes before the DataEnd record. Prints one JSON
// object: header, schemas, channels, per-channel message counts, statistics, and whether the
// messages came in log-time order. Exits 1 with the library's message when the file is invalid.
//
// usage: node check.cjs FILE.mcap     (modules from $MVSKEL_NPM_DIR, default ~/.cache/mvskel/npm)
"use strict";
const path = require("path");
const os = require("os");
const fs = require("fs/promises");
const modules = path.join(process.env.MVSKEL_NPM_DIR || path.join(os.homedir(), ".cache/mvskel/npm"), "node_modules");
const { McapIndexedReader } = require(path.join(modules, "@mcap/core"));
const { FileHandleReadable } = require(path.join(modules, "@mcap/nodejs"));
const { crc32 } = require(path.join(modules, "@foxglove/crc"));

async function main(file) {
  const handle = await fs.open(file, "r");
  try {
    const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle) });
    const out = {
      profile: reader.header.profile,
      library: reader.header.library,
      schemas: [...reader.schemasById.values()].map((s) => ({ id: s.id, name: s.name, encoding: s.encoding, data: new TextDecoder().decode(s.data) })),
      channels: [...reader.channelsById.values()].map((c) => ({ id: c.id, topic: c.topic, schema_id: c.schemaId, message_encoding: c.messageEncoding, metadata: Object.fromEntries(c.metadata) })),
      chunks: reader.chunkIndexes.length,
      statistics: reader.statistics && {
        message_count: Number(reader.statistics.messageCount),
        channel_message_counts: Object.fromEntries([...reader.statistics.channelMessageCounts].map(([k, v]) => [k, Number(v)])),
      },
      message_counts: {},
      messages: 0,
      log_time_ordered: true,
      data_section_crc_ok: null,
    };
    let last = -1n;
    for await (const m of reader.readMessages({ validateCrcs: true })) {
      out.message_counts[m.channelId] = (out.message_counts[m.channelId] || 0) + 1;
      out.messages += 1;
      if (m.logTime < last) out.log_time_ordered = false;
      last = m.logTime;
    }
    // DataEnd (opcode, uint64 length 4, uint32 CRC: 13 bytes) ends the data section, just before
    // the summary; its CRC covers every byte before it, the leading magic included.
    if (reader.dataSectionCrc !== undefined && reader.footer.summaryStart > 0n) {
      const bytes = await fs.readFile(file);
      const end = Number(reader.footer.summaryStart) - 13;
      out.data_section_crc_ok = bytes[end] === 0x0f && crc32(bytes.subarray(0, end)) === reader.dataSectionCrc;
    }
    process.stdout.write(JSON.stringify(out) + "\n");
  } finally {
    await handle.close();
  }
}

main(process.argv[2]).catch((e) => {
  process.stderr.write(`mcap-check: ${process.argv[2]}: ${e.message}\n`);
  process.exit(1);
});
