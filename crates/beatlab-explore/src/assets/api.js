// The explorer's API client: one coalescing channel per route.
//
// Per route at most one request is in flight and the latest state wins: a
// new request aborts the one in flight (AbortController) and the superseded
// caller's promise rejects with `Superseded`, which the app ignores. Every
// request carries `X-Beatlab-Token` when the page was opened with `?token=`
// (a server bound beyond loopback requires it). Over all routes at most
// `setConcurrency(n)` requests run at once (the server's analysis limit). Errors are the server's
// `{"error": "...", "status": N}` bodies, raised as `ApiError`.

import { parseKeepingRaw } from "./rawjson.js";
import { Parts, PARTS_HEADER } from "./parts.js";

const TOKEN = new URLSearchParams(window.location.search).get("token");

/** A request replaced by a newer one on the same route. */
export class Superseded extends Error {
  constructor(route) {
    super(`${route}: superseded`);
    this.name = "Superseded";
  }
}

/** A 4xx/5xx answer (message: the server's `error`), or a network failure. */
export class ApiError extends Error {
  constructor(route, status, message) {
    super(message);
    this.name = "ApiError";
    this.route = route;
    this.status = status;
  }
}

function headers(json) {
  const h = {};
  if (json) h["Content-Type"] = "application/json";
  if (TOKEN) h["X-Beatlab-Token"] = TOKEN;
  return h;
}

async function failure(route, response) {
  const text = await response.text();
  let message = `${route}: HTTP ${response.status}`;
  try {
    const body = JSON.parse(text);
    if (body && typeof body.error === "string") message = body.error;
  } catch {
    if (text) message = `${message}: ${text.slice(0, 200)}`;
  }
  return new ApiError(route, response.status, message);
}

/** How an answer is read: JSON, JSON keeping the numbers' text, text, or an update's parts (parts.js). */
export const Read = Object.freeze({ Json: "json", JsonRaw: "json-raw", Text: "text", Parts: "parts" });

/** The members of an update's answer read keeping their numbers' text. */
const RAW_PARTS = new Set(["modes"]);

async function read(response, how) {
  if (how === Read.Parts) {
    const t = performance.now();
    const server = /analyses;dur=([0-9.]+)/.exec(response.headers.get("Server-Timing") || "");
    if (server) performance.measure("server update", { start: t, duration: Number(server[1]) });
    const parts = await readStreaming(response);
    performance.measure("read update", { start: t, end: performance.now() });
    return parts;
  }
  const text = await response.text();
  if (how === Read.Text) return text;
  return how === Read.JsonRaw ? parseKeepingRaw(text) : JSON.parse(text);
}

/**
 * An update's members, each parsed as soon as its bytes are in (parts.js):
 * the parse of the first members overlaps the transfer of the rest. The
 * time spent parsing is the measure "parse update".
 */
async function readStreaming(response) {
  const parts = new Parts(response.headers.get(PARTS_HEADER), RAW_PARTS);
  const bytes = new Uint8Array(parts.length);
  const reader = response.body.getReader();
  let received = 0;
  let parsing = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    if (received + value.length > bytes.length) throw new SyntaxError(`${PARTS_HEADER}: the body is longer than its parts`);
    bytes.set(value, received);
    received += value.length;
    const t = performance.now();
    parts.take(bytes, received);
    parsing += performance.now() - t;
  }
  const t = performance.now();
  const out = parts.finish(bytes.subarray(0, received));
  performance.measure("parse update", { start: t - parsing, end: performance.now() });
  return out;
}

/** GET `path` as JSON. */
export async function getJson(path) {
  const r = await fetch(path, { headers: headers(false), credentials: "same-origin" });
  if (!r.ok) throw await failure(path, r);
  return r.json();
}

const channels = new Map();

// At most `slots` requests in flight over all routes: the server runs at most
// `limits.max_analyses` analyses at once and answers 503 beyond them.
let slots = 2;
const waiting = [];

/** The number of requests the page keeps in flight at once (>= 1). */
export function setConcurrency(n) {
  if (Number.isInteger(n) && n >= 1) slots = n;
}

function acquire(signal) {
  if (slots > 0) {
    slots -= 1;
    return Promise.resolve();
  }
  return new Promise((resolve, reject) => {
    const entry = { resolve, reject };
    waiting.push(entry);
    signal.addEventListener("abort", () => {
      const i = waiting.indexOf(entry);
      if (i >= 0) waiting.splice(i, 1);
      reject(new DOMException("superseded", "AbortError"));
    }, { once: true });
  });
}

function release() {
  const next = waiting.shift();
  if (next) next.resolve();
  else slots += 1;
}

// A 503 (busy) is retried: an aborted request's analysis still holds its
// permit on the server until it finishes, so a newer one may find the pool
// full. Waits the answer's Retry-After (capped), at most BUSY_RETRIES times.
const BUSY_RETRIES = 40;
const BUSY_WAIT_MAX_MS = 250;

function pause(ms, signal) {
  return new Promise((resolve, reject) => {
    const t = setTimeout(resolve, ms);
    signal.addEventListener("abort", () => {
      clearTimeout(t);
      reject(new DOMException("superseded", "AbortError"));
    }, { once: true });
  });
}

async function fetchRetryingBusy(route, body, signal) {
  for (let attempt = 0; ; attempt += 1) {
    const r = await fetch(route, {
      method: "POST",
      headers: headers(true),
      body: JSON.stringify(body),
      signal,
      credentials: "same-origin",
    });
    if (r.status !== 503 || attempt >= BUSY_RETRIES) return r;
    await r.text();
    const after = Number(r.headers.get("Retry-After"));
    const ms = Math.min(BUSY_WAIT_MAX_MS, Number.isFinite(after) && after > 0 ? after * 1000 : 50);
    await pause(Math.max(10, ms * Math.min(1, (attempt + 1) / 8)), signal);
  }
}

/**
 * POST `body` to `route`, superseding the request in flight there.
 * Resolves with the answer read as `how`; rejects with `Superseded` when a
 * newer request on the route replaced it, `ApiError` otherwise.
 */
export function post(route, body, how = Read.Json) {
  const previous = channels.get(route);
  if (previous) previous.abort();
  const controller = new AbortController();
  channels.set(route, controller);
  const done = () => {
    if (channels.get(route) === controller) channels.delete(route);
  };
  return (async () => {
    let held = false;
    try {
      await acquire(controller.signal);
      held = true;
      const t = performance.now();
      const r = await fetchRetryingBusy(route, body, controller.signal);
      performance.measure(`fetch ${route.slice(5)}`, { start: t, end: performance.now() });
      if (!r.ok) throw await failure(route, r);
      const value = await read(r, how);
      if (controller.signal.aborted) throw new Superseded(route);
      return value;
    } catch (e) {
      if (controller.signal.aborted || (e && e.name === "AbortError")) throw new Superseded(route);
      if (e instanceof ApiError) throw e;
      throw new ApiError(route, 0, `${route}: ${e && e.message ? e.message : e}`);
    } finally {
      if (held) release();
      done();
    }
  })();
}

/** True when a channel has nothing in flight (for the ready state). */
export function idle() {
  return channels.size === 0;
}
