// Decodes the raw payloads that ddsbot-ros2-probe captured (one hex line per
// sample, encapsulation header included) with Foxglove's ROS 2 CDR reader and
// the ROS 2 Jazzy message definitions of @foxglove/rosmsg-msgs-common: code
// that shares nothing with Fast DDS, fastddsgen or the product, so that a
// payload which decodes here is what a ROS 2 tool would read.
//
//   node decode.mjs RAWFILE ROS_TYPE      e.g. raw_odom.txt nav_msgs/msg/Odometry
//
// Prints one JSON object per sample on stdout (bigints as numbers, typed
// arrays as plain arrays). Exits 1, with the reason on stderr, at the first
// sample that fails: not hex, not plain CDR, not decodable, or with bytes
// left over beyond the padding its encapsulation header declares.

import { readFileSync } from "node:fs";
import serialization from "@foxglove/rosmsg2-serialization";
import msgsCommon from "@foxglove/rosmsg-msgs-common";

const { MessageReader } = serialization;
const definitionsByName = msgsCommon.ros2jazzy;

// ROS 2 publishes plain CDR (XCDR1): CDR_BE 0x0000 or CDR_LE 0x0001. A ROS 2
// reader asks for XCDR1, so anything else would not reach it.
const PLAIN_CDR_KINDS = new Set([0x00, 0x01]);
const ENCAPSULATION_BYTES = 4;

function fail(message) {
  process.stderr.write(`decode.mjs: ${message}\n`);
  process.exit(1);
}

// "nav_msgs/msg/Odometry" (ROS 2 spelling) -> "nav_msgs/Odometry" (the key used here).
function definitionKey(rosType) {
  const parts = rosType.split("/");
  if (parts.length === 3 && parts[1] === "msg") {
    return `${parts[0]}/${parts[2]}`;
  }
  return rosType;
}

// The root definition first (MessageReader decodes the first one), then every
// other definition, which it looks up by name for nested fields.
function readerFor(rosType) {
  const root = definitionsByName[definitionKey(rosType)];
  if (root === undefined) {
    fail(`unknown type ${rosType} (not among the ROS 2 Jazzy common messages)`);
  }
  const others = Object.values(definitionsByName).filter((definition) => definition !== root);
  return new MessageReader([root, ...others]);
}

function bytesFromHex(hex, lineNumber) {
  if (hex.length % 2 !== 0 || !/^[0-9a-fA-F]*$/.test(hex)) {
    fail(`line ${lineNumber}: not an even run of hex digits`);
  }
  return Uint8Array.from(Buffer.from(hex, "hex"));
}

// Bytes 2-3 of the encapsulation header are its options; since XTypes 1.3 the
// two low bits count the padding bytes added at the end of the payload.
function checkEncapsulation(bytes, lineNumber) {
  if (bytes.length < ENCAPSULATION_BYTES) {
    fail(`line ${lineNumber}: ${bytes.length} bytes, shorter than an encapsulation header`);
  }
  const kind = (bytes[0] << 8) | bytes[1];
  if (!PLAIN_CDR_KINDS.has(kind)) {
    fail(`line ${lineNumber}: encapsulation 0x${kind.toString(16).padStart(4, "0")} is not plain CDR (XCDR1)`);
  }
  return bytes[3] & 0x03;
}

function toJson(message) {
  return JSON.stringify(message, (_key, value) => {
    if (typeof value === "bigint") {
      return Number(value);
    }
    if (ArrayBuffer.isView(value)) {
      return Array.from(value);
    }
    return value;
  });
}

function decodeLine(reader, hex, lineNumber) {
  const bytes = bytesFromHex(hex, lineNumber);
  const paddingBytes = checkEncapsulation(bytes, lineNumber);
  let message;
  try {
    message = reader.readMessage(bytes);
  } catch (error) {
    fail(`line ${lineNumber}: ${error.message}`);
  }
  const leftoverBytes = bytes.length - reader.lastReadByteLength();
  if (leftoverBytes !== paddingBytes) {
    fail(`line ${lineNumber}: ${bytes.length} bytes, decoded ${reader.lastReadByteLength()}, ` +
         `${leftoverBytes} left over where the header declares ${paddingBytes} bytes of padding`);
  }
  return message;
}

function main(args) {
  // A reader that stops early (| head) is not a decode failure.
  process.stdout.on("error", (error) => process.exit(error.code === "EPIPE" ? 0 : 1));
  if (args.length !== 2) {
    process.stderr.write("usage: node decode.mjs RAWFILE ROS_TYPE   (e.g. raw_odom.txt nav_msgs/msg/Odometry)\n");
    process.exit(2);
  }
  const [rawFile, rosType] = args;
  let text;
  try {
    text = readFileSync(rawFile, "utf8");
  } catch (error) {
    fail(`cannot read ${rawFile}: ${error.message}`);
  }
  const reader = readerFor(rosType);
  const lines = text.split("\n");
  lines.forEach((line, index) => {
    const hex = line.trim();
    if (hex !== "") {
      process.stdout.write(`${toJson(decodeLine(reader, hex, index + 1))}\n`);
    }
  });
}

main(process.argv.slice(2));
