// The explorer's API client: one coalescing channel per route.
//
// Per route at most one request is in flight and the latest state wins: a
// new request aborts the one in flight (AbortController) and the superseded
// caller's promise rejects with `Superseded`, which the app ignores. Every
// request carries `X-Beatlab-Token` when the page was opened with `?token=`
// (a server bound beyond loopback requires it). Errors are the server's
// `{"error": "...", "status": N}` bodies, raised as `ApiError`.

import { parseKeepingRaw } from "./rawjson.js";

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

/** How an answer is read: JSON, JSON keeping the numbers' text, or text. */
export const Read = Object.freeze({ Json: "json", JsonRaw: "json-raw", Text: "text" });

async function read(response, how) {
  const text = await response.text();
  if (how === Read.Text) return text;
  return how === Read.JsonRaw ? parseKeepingRaw(text) : JSON.parse(text);
}

/** GET `path` as JSON. */
export async function getJson(path) {
  const r = await fetch(path, { headers: headers(false), credentials: "same-origin" });
  if (!r.ok) throw await failure(path, r);
  return r.json();
}

const channels = new Map();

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
    try {
      const r = await fetch(route, {
        method: "POST",
        headers: headers(true),
        body: JSON.stringify(body),
        signal: controller.signal,
        credentials: "same-origin",
      });
      if (!r.ok) throw await failure(route, r);
      const value = await read(r, how);
      if (controller.signal.aborted) throw new Superseded(route);
      return value;
    } catch (e) {
      if (controller.signal.aborted || (e && e.name === "AbortError")) throw new Superseded(route);
      if (e instanceof ApiError) throw e;
      throw new ApiError(route, 0, `${route}: ${e && e.message ? e.message : e}`);
    } finally {
      done();
    }
  })();
}

/** True when a channel has nothing in flight (for the ready state). */
export function idle() {
  return channels.size === 0;
}
