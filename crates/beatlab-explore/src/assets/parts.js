// The answer of POST /api/update: one JSON object whose members are the
// answers of the single routes, byte for byte, and the header
// `X-Beatlab-Parts: NAME=OFFSET+LENGTH,…` (bytes) that says where each
// member is. Each member is decoded and parsed on its own (`modes` keeping
// its number texts for the modal table, rawjson.js), after checking that
// its key stands just before it and that the parts fill the body as the
// server frames it (`{"a":…,"b":…}` and a newline).

import { parseKeepingRaw } from "./rawjson.js";

/** The header that locates the members. */
export const PARTS_HEADER = "X-Beatlab-Parts";

const decoder = new TextDecoder();
const encoder = new TextEncoder();

/**
 * The members of an update's answer: { name: value }, `raw` the names parsed
 * keeping their numbers' text. Throws a SyntaxError when the framing is not
 * the server's.
 */
export function readParts(bytes, header, raw = new Set()) {
  if (!header) throw new SyntaxError(`${PARTS_HEADER} is missing`);
  const out = {};
  let end = 1; // after "{"
  for (const entry of header.split(",")) {
    const m = /^([a-z]+)=([0-9]+)\+([0-9]+)$/.exec(entry);
    if (!m) throw new SyntaxError(`${PARTS_HEADER}: "${entry}"`);
    const [name, at, length] = [m[1], Number(m[2]), Number(m[3])];
    const key = encoder.encode(`${end > 1 ? "," : ""}"${name}":`);
    if (at - key.length !== end || !key.every((b, i) => bytes[end + i] === b)) {
      throw new SyntaxError(`${PARTS_HEADER}: ${name} is not at byte ${at}`);
    }
    end = at + length;
    if (end > bytes.length) throw new SyntaxError(`${PARTS_HEADER}: ${name} ends past the body`);
    const text = decoder.decode(bytes.subarray(at, end));
    out[name] = raw.has(name) ? parseKeepingRaw(text) : JSON.parse(text);
  }
  if (end + 2 !== bytes.length || bytes[end] !== 0x7d || bytes[end + 1] !== 0x0a) throw new SyntaxError(`${PARTS_HEADER}: the parts do not fill the body`);
  return out;
}
