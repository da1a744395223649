// JSON with the source text of its keyed numbers kept.
//
// The modal table's `data-value` must be the number exactly as /api/modes
// sent it (the library's shortest round-trip text, e.g. "2.9685232154052503"),
// not JavaScript's re-printing of the parsed double (which can differ, e.g.
// "1e-7" for "1.0e-7", "2000" for "2000.0"). `parseKeepingRaw` parses with
// `JSON.parse` and then reads the text of every number that is the value of
// a key: a key is `"name":` right after `{` or `,` (and white space; inside
// a string a quote is escaped, `\"`, so that pattern is always a key), and
// the number after it is that value's text.
// The library prints a double one way, so a key's texts are one per value
// wherever the key stands; a value met with two texts (JSON the server did
// not write) has none. This replaced a `JSON.parse` reviver with
// `context.source`, which costs a call and a source snapshot for every
// value: 48 against 7 ms for the 100-mass chain's 0.9 MB of modes (30 000
// numbers of shapes, of which the table reads 300).

const textsOf = new WeakMap();

const KEYED_NUMBER = /[{,]\s*"([^"\\]+)"\s*:\s*(-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?)(?=\s*[,}\]])/g;

/** `JSON.parse(text)`, keeping the text of each keyed number (see `rawOf`). */
export function parseKeepingRaw(text) {
  const root = JSON.parse(text);
  if (root === null || typeof root !== "object") return root;
  const byKey = new Map();
  for (const [, key, source] of text.matchAll(KEYED_NUMBER)) {
    let texts = byKey.get(key);
    if (!texts) {
      texts = new Map();
      byKey.set(key, texts);
    }
    const value = Number(source);
    const seen = texts.get(value);
    if (seen === undefined) texts.set(value, source);
    else if (seen !== source) texts.set(value, null);
  }
  textsOf.set(root, byKey);
  return root;
}

/**
 * The source text of the number `value` of key `key` in the document
 * `root` (from `parseKeepingRaw`), or undefined.
 */
export function rawOf(root, key, value) {
  // (null: the value was met with two texts)
  return textsOf.get(root)?.get(key)?.get(value) ?? undefined;
}
