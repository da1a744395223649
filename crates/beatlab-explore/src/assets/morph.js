// Brings a live DOM subtree to the content of a freshly built one, writing
// only what differs: an attribute whose value changed, a text node whose
// text changed, a child of another kind (replaced by the fresh one), the
// children added or taken away. A figure or the modal table is built
// detached (cheap in script) and then morphed into the page: when a move
// leaves the axes, ticks, labels or a table cell as they were, the browser
// gets no write for them, so no style, layout or paint of what did not
// change. Each live child is matched with the fresh child at the same
// index (the figures keep their order), so the cost is one walk of both
// trees. Hand-written: ~40 lines, where a DOM-diffing library (morphdom)
// would be a vendored dependency for the same walk.

/** Morphs `live`'s attributes and children to `fresh`'s; returns `live`. */
export function morph(live, fresh) {
  const names = fresh.getAttributeNames();
  for (const name of names) {
    const value = fresh.getAttribute(name);
    if (live.getAttribute(name) !== value) live.setAttribute(name, value);
  }
  if (live.attributes.length !== names.length) {
    for (const name of live.getAttributeNames()) if (!fresh.hasAttribute(name)) live.removeAttribute(name);
  }
  return morphChildren(live, fresh);
}

/** Morphs `live`'s children to `fresh`'s (its own attributes kept); returns `live`. */
export function morphChildren(live, fresh) {
  const want = Array.from(fresh.childNodes);
  const have = Array.from(live.childNodes);
  want.forEach((f, i) => {
    const l = have[i];
    if (l === undefined) {
      live.appendChild(f);
    } else if (l.nodeType !== f.nodeType || l.nodeName !== f.nodeName || l.namespaceURI !== f.namespaceURI) {
      live.replaceChild(f, l);
    } else if (l.nodeType === Node.ELEMENT_NODE) {
      morph(l, f);
    } else if (l.nodeValue !== f.nodeValue) {
      l.nodeValue = f.nodeValue;
    }
  });
  for (let i = have.length - 1; i >= want.length; i -= 1) live.removeChild(have[i]);
  return live;
}

/** The child indices from `root` down to `node` (a descendant of `root`), or null. */
export function pathTo(root, node) {
  const path = [];
  for (let n = node; n !== root; n = n.parentNode) {
    if (!n || !n.parentNode) return null;
    path.push(Array.prototype.indexOf.call(n.parentNode.childNodes, n));
  }
  return path.reverse();
}

/** The node at `path` (from pathTo) under `root`, or null. */
export function atPath(root, path) {
  let n = root;
  for (const i of path || []) {
    n = n && n.childNodes[i];
  }
  return path ? n || null : null;
}
