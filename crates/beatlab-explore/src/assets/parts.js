// The answer of POST /api/update: one JSON object whose members are the
// answers of the single routes, byte for byte, and the header
// `X-Beatlab-Parts: NAME=OFFSET+LENGTH,…` (bytes) that says where each
// member is. Each member is decoded and parsed on its own (`modes` keeping
// its number texts for the modal table, rawjson.js), after checking that
// its key stands just before it and that the parts fill the body as the
// server frames it (`{"a":…,"b":…}` and a newline).
//
// The parts are known from the header, before the body: `Parts` parses each
// member as soon as its bytes are in (`take` after every chunk of the body),
// so the parse of the first members overlaps the transfer of the others.

import { parseKeepingRaw } from "./rawjson.js";

/** The header that locates the members. */
export const PARTS_HEADER = "X-Beatlab-Parts";

const decoder = new TextDecoder();
const encoder = new TextEncoder();

/** The members of one answer, parsed as its bytes arrive. */
export class Parts {
  /**
   * `header` the answer's X-Beatlab-Parts, `raw` the names parsed keeping
   * their numbers' text. Throws a SyntaxError when the header is not the
   * server's.
   */
  constructor(header, raw = new Set()) {
    if (!header) throw new SyntaxError(`${PARTS_HEADER} is missing`);
    this.raw = raw;
    this.entries = [];
    let end = 1; // after "{"
    for (const entry of header.split(",")) {
      const m = /^([a-z]+)=([0-9]+)\+([0-9]+)$/.exec(entry);
      if (!m) throw new SyntaxError(`${PARTS_HEADER}: "${entry}"`);
      const [name, at, length] = [m[1], Number(m[2]), Number(m[3])];
      const key = encoder.encode(`${end > 1 ? "," : ""}"${name}":`);
      if (at - key.length !== end) throw new SyntaxError(`${PARTS_HEADER}: ${name} is not at byte ${at}`);
      this.entries.push({ name, at, end: at + length, key });
      end = at + length;
    }
    /** The body's length the parts frame: `{`, the members, `}` and a newline. */
    this.length = end + 2;
    this.next = 0;
    this.out = {};
  }

  /** Parses every member whose bytes are within the first `received` of `bytes`. */
  take(bytes, received) {
    while (this.next < this.entries.length && this.entries[this.next].end <= received) {
      const { name, at, end, key } = this.entries[this.next];
      if (!key.every((b, i) => bytes[at - key.length + i] === b)) {
        throw new SyntaxError(`${PARTS_HEADER}: ${name} is not at byte ${at}`);
      }
      const text = decoder.decode(bytes.subarray(at, end));
      this.out[name] = this.raw.has(name) ? parseKeepingRaw(text) : JSON.parse(text);
      this.next += 1;
    }
  }

  /** The members, once the whole body (`bytes`, all of it) is in. */
  finish(bytes) {
    if (bytes.length !== this.length) throw new SyntaxError(`${PARTS_HEADER}: the parts do not fill the body`);
    this.take(bytes, bytes.length);
    const end = this.length - 2;
    if (bytes[0] !== 0x7b || bytes[end] !== 0x7d || bytes[end + 1] !== 0x0a) throw new SyntaxError(`${PARTS_HEADER}: the parts do not fill the body`);
    return this.out;
  }
}
