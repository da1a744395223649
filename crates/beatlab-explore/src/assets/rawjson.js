// JSON with the source text of its numbers kept.
//
// The modal table's `data-value` must be the number exactly as /api/modes
// sent it (the library's shortest round-trip text, e.g. "2.9685232154052503"),
// not JavaScript's re-printing of the parsed double (which can differ, e.g.
// "1e-7" for "1.0e-7", "2000" for "2000.0"). `parseKeepingRaw` parses with
// `JSON.parse`'s reviver `context.source` (Chromium ≥ 114, Firefox ≥ 135) and
// otherwise with a small tokenizer that walks the text in the same order.

const rawByHolder = new WeakMap();

function remember(holder, key, source) {
  let m = rawByHolder.get(holder);
  if (!m) {
    m = new Map();
    rawByHolder.set(holder, m);
  }
  m.set(key, source);
}

/** The source text of the number `holder[key]`, or undefined. */
export function rawOf(holder, key) {
  const m = rawByHolder.get(holder);
  return m ? m.get(key) : undefined;
}

let reviverHasSource = null;

function probeSource() {
  if (reviverHasSource === null) {
    let seen = false;
    JSON.parse("[1.0]", (k, v, ctx) => {
      if (k === "0" && ctx && ctx.source === "1.0") seen = true;
      return v;
    });
    reviverHasSource = seen;
  }
  return reviverHasSource;
}

/** `JSON.parse(text)`, keeping each number's source text (see `rawOf`). */
export function parseKeepingRaw(text) {
  if (probeSource()) {
    return JSON.parse(text, function (key, value, ctx) {
      if (typeof value === "number" && ctx && typeof ctx.source === "string") {
        remember(this, key, ctx.source);
      }
      return value;
    });
  }
  return new Tokenizer(text).document();
}

// The fallback: a strict recursive-descent JSON reader (RFC 8259).
const NUMBER = /-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?/y;
const WS = /[ \t\n\r]*/y;

class Tokenizer {
  constructor(text) {
    this.text = text;
    this.at = 0;
  }
  fail(what) {
    throw new SyntaxError(`JSON: ${what} at offset ${this.at}`);
  }
  ws() {
    WS.lastIndex = this.at;
    WS.exec(this.text);
    this.at = WS.lastIndex;
  }
  document() {
    const v = this.value(null, null);
    this.ws();
    if (this.at !== this.text.length) this.fail("trailing text");
    return v;
  }
  value(holder, key) {
    this.ws();
    const c = this.text[this.at];
    if (c === "{") return this.object();
    if (c === "[") return this.array();
    if (c === '"') return this.string();
    for (const [word, v] of [["true", true], ["false", false], ["null", null]]) {
      if (this.text.startsWith(word, this.at)) {
        this.at += word.length;
        return v;
      }
    }
    NUMBER.lastIndex = this.at;
    const m = NUMBER.exec(this.text);
    if (!m) this.fail("a value expected");
    this.at = NUMBER.lastIndex;
    if (holder !== null) remember(holder, key, m[0]);
    return Number(m[0]);
  }
  string() {
    const start = this.at;
    this.at += 1;
    while (this.at < this.text.length && this.text[this.at] !== '"') {
      this.at += this.text[this.at] === "\\" ? 2 : 1;
    }
    if (this.at >= this.text.length) this.fail("unterminated string");
    this.at += 1;
    return JSON.parse(this.text.slice(start, this.at));
  }
  expect(ch) {
    this.ws();
    if (this.text[this.at] !== ch) this.fail(`'${ch}' expected`);
    this.at += 1;
  }
  object() {
    const o = {};
    this.expect("{");
    this.ws();
    if (this.text[this.at] === "}") {
      this.at += 1;
      return o;
    }
    for (;;) {
      this.ws();
      const k = this.string();
      this.expect(":");
      o[k] = this.value(o, k);
      this.ws();
      if (this.text[this.at] === ",") this.at += 1;
      else break;
    }
    this.expect("}");
    return o;
  }
  array() {
    const a = [];
    this.expect("[");
    this.ws();
    if (this.text[this.at] === "]") {
      this.at += 1;
      return a;
    }
    for (;;) {
      a.push(this.value(a, String(a.length)));
      this.ws();
      if (this.text[this.at] === ",") this.at += 1;
      else break;
    }
    this.expect("]");
    return a;
  }
}
