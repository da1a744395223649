// The update pipeline: a change marks its routes stale, and one request,
// POST /api/update, asks every stale route that a figure on screen reads
// (`needed`); a newer change supersedes the request in flight (api.js aborts
// it: a drag is coalesced into the latest state), and a figure scrolled into
// view asks its stale routes then (`reveal`). The answer's members are taken
// in (`accept`) and every figure they change that is on screen is drawn
// (`render`) at once, in the task that read the answer: one frame shows
// the whole update. Off-screen figures keep their last drawing until they
// come into view. The first load asks and draws everything (Scope.All).
//
// `body[data-state]` is "ready" when nothing on screen is stale or in
// flight, "loading" while something is (and `body[data-slow]` once loading
// lasts 250 ms: the figures dim), and "error" when /api/modes refused the
// model (#check-status says why; the other figures keep their last
// drawing). From the input event: `body[data-answer-ms]`, the time until
// the answer was read and parsed (the performance mark "answered": compute
// and transfer), and `body[data-latency-ms]`, until the drawing of the last
// figure (the mark "updated"; each drawing is a measure "draw <figure>",
// the parse of the answer the measure "parse update").

import { post, Read, Superseded, ApiError } from "./api.js";
import { body, ROUTES } from "./requests.js";

/** An update still loading after this long dims the figures (`body[data-slow]`). */
const SLOW_MS = 250;

/** The combined route. */
const UPDATE = "/api/update";

/** Which routes a request asks: the ones on screen, or all (the first load). */
export const Scope = Object.freeze({ Screen: "screen", All: "all" });

/** The member of /api/update that stands for `route` ("/api/modes" → "modes"). */
const member = (route) => route.slice("/api/".length);

export class Pipeline {
  /**
   * `accept(route, answer)` takes an answer in; `render(scope)` draws the
   * figures on screen (every figure for Scope.All) an accepted answer
   * changed; `fail(route, error)` shows an error; `current()` gives
   * { state, model, modes }; `needed(route)` is true when a figure on
   * screen reads the route; `available(route)` is false for a route the
   * model cannot be asked (a sweep, map or design of a model without
   * parameters): it is never marked stale, so never asked (default: all).
   */
  constructor({ accept, render, fail, current, needed, available = () => true }) {
    this.accept = accept;
    this.render = render;
    this.fail = fail;
    this.current = current;
    this.needed = needed;
    this.available = available;
    // Route → the version that last made it stale.
    this.stale = new Map();
    this.inflight = null;
    this.scope = Scope.Screen;
    this.slow = 0;
    this.version = 0;
    this.started = 0;
    this.modelError = null;
    this.waiters = [];
    this.settling = [];
  }

  /**
   * Resolves once none of `routes` is stale or on its way, their answers
   * taken in and drawn (`render` ran after them): asks the stale ones now
   * (an export of a figure that just came into view, before its update).
   */
  settle(routes) {
    if (!routes.some((r) => this.stale.has(r))) return Promise.resolve();
    return new Promise((resolve) => {
      this.settling.push({ routes, resolve });
      if (!this.inflight) {
        this.started = performance.now();
        this.loading();
        this.request(false);
      }
    });
  }

  /** Asks every stale route, on screen or not; resolves once all are drawn (an export of every number). */
  everything() {
    if (!this.stale.size && !this.inflight) return Promise.resolve();
    return new Promise((resolve) => {
      this.waiters.push(resolve);
      this.ask([], performance.now(), Scope.All);
    });
  }

  /** Marks `routes` stale for the current state and asks them; `t0` the input's time. */
  ask(routes, t0 = performance.now(), scope = Scope.Screen) {
    this.version += 1;
    this.started = t0;
    this.scope = scope;
    for (const r of routes) if (this.available(r)) this.stale.set(r, this.version);
    this.loading();
    this.request(true);
  }

  /** A figure came into view: asks what it reads that is stale. */
  reveal() {
    if (this.inflight || !this.wanted().length) return;
    this.started = performance.now();
    this.loading();
    this.request(false);
  }

  loading() {
    if (document.body.dataset.state !== "loading") document.body.dataset.state = "loading";
    if (!this.slow) {
      this.slow = setTimeout(() => {
        if (this.busy()) document.body.dataset.slow = "";
      }, SLOW_MS);
    }
  }

  /** The stale routes to ask now. */
  wanted() {
    return ROUTES.filter((r) => this.stale.has(r) && (this.scope === Scope.All || this.needed(r)));
  }

  /** One request for the wanted routes; `supersede`: replaces the one in flight. */
  request(supersede) {
    if (this.inflight && !supersede) return;
    const routes = this.wanted();
    if (!routes.length) {
      this.check();
      return;
    }
    const v = this.version;
    const { state, model, modes } = this.current();
    const asked = { set: { ...state.set } };
    for (const r of routes) {
      const { set, ...rest } = body(r, state, model, modes);
      void set;
      asked[member(r)] = rest;
    }
    const flight = { v, routes };
    this.inflight = flight;
    post(UPDATE, asked, Read.Parts).then(
      (parts) => this.arrive(flight, parts, null),
      (error) => {
        if (error instanceof Superseded) return;
        this.arrive(flight, null, error instanceof ApiError ? error : new ApiError(UPDATE, 0, String(error)));
      },
    );
  }

  /** Takes in an answer (or the update's failure) and draws it at once. */
  arrive(flight, parts, error) {
    if (this.inflight !== flight) return;
    this.inflight = null;
    performance.mark("answered");
    document.body.dataset.answerMs = (performance.now() - this.started).toFixed(1);
    for (const route of flight.routes) {
      // Unless a newer change made the route stale again (its request follows).
      if (this.stale.get(route) <= flight.v) this.stale.delete(route);
      const part = parts && parts[member(route)];
      try {
        if (error) this.fail(route, error);
        else if (part && typeof part.error === "string" && part.status >= 400) this.fail(route, new ApiError(route, part.status, part.error));
        else if (part === undefined) this.fail(route, new ApiError(route, 0, `${route}: not in the update's answer`));
        else this.accept(route, part);
      } catch (e) {
        this.fail(route, new ApiError(route, 0, `drawing failed: ${e.message}`));
        console.warn(e);
      }
    }
    this.render(this.scope);
    this.settling = this.settling.filter((w) => {
      if (w.routes.some((r) => this.stale.has(r))) return true;
      w.resolve();
      return false;
    });
    if (this.scope === Scope.All && !this.stale.size) this.scope = Scope.Screen;
    this.check();
    // What came into view meanwhile.
    if (this.wanted().length) this.request(false);
  }

  /** True while a route on screen is stale or an answer is on its way. */
  busy() {
    return Boolean(this.inflight) || this.wanted().length > 0;
  }

  /** True while `route`'s answer is older than the state. */
  pending(route) {
    return this.stale.has(route);
  }

  /** Sets the page's state when nothing on screen waits. */
  check() {
    if (this.busy()) return;
    const end = performance.now();
    performance.mark("updated");
    clearTimeout(this.slow);
    this.slow = 0;
    if ("slow" in document.body.dataset) delete document.body.dataset.slow;
    document.body.dataset.state = this.modelError ? "error" : "ready";
    document.body.dataset.latencyMs = (end - this.started).toFixed(1);
    if (this.onReady) this.onReady();
    if (!this.stale.size) for (const w of this.waiters.splice(0)) w();
  }
}
