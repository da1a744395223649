// The update pipeline: a change asks its routes again (api.js coalesces and
// cancels), the answers are taken in (`accept`) as they come and the
// figures that read them are drawn (`render`) once per animation frame:
// answers that arrive within one frame cost one drawing of each figure.
// The answer that completes an update is drawn at once, with whatever is
// still waiting for the next frame (nothing left to coalesce with), so an
// update is on screen at the first frame after its last answer.
//
// Per route the version asked (`want`) and the version drawn (`have`);
// `body[data-state]` is "ready" when they agree everywhere, "loading" while
// not (and `body[data-slow]` once loading lasts 250 ms: the figures dim),
// and "error" when /api/modes refused the model (#check-status says why;
// the other figures keep their last drawing). `body[data-latency-ms]`
// is the time from the input event to the drawing of its last figure (the
// performance mark "updated"; each drawing is a measure "draw <figure>").

import { post, Read, Superseded, ApiError } from "./api.js";
import { body } from "./requests.js";

/** An update still loading after this long dims the figures (`body[data-slow]`). */
const SLOW_MS = 250;

export class Pipeline {
  /**
   * `accept(route, answer)` takes an answer in; `render()` draws every
   * figure an accepted answer changed; `fail(route, error)` shows an error;
   * `current()` gives { state, model, modes }.
   */
  constructor({ accept, render, fail, current }) {
    this.accept = accept;
    this.render = render;
    this.fail = fail;
    this.current = current;
    this.queue = [];
    this.frame = 0;
    this.slow = 0;
    this.want = new Map();
    this.have = new Map();
    this.version = 0;
    this.started = 0;
    this.modelError = null;
  }

  /** Asks `routes` again for the current state; `t0` the input's time. */
  ask(routes, t0 = performance.now()) {
    this.version += 1;
    this.started = t0;
    const v = this.version;
    if (document.body.dataset.state !== "loading") document.body.dataset.state = "loading";
    if (!this.slow) {
      this.slow = setTimeout(() => {
        if (this.busy()) document.body.dataset.slow = "";
      }, SLOW_MS);
    }
    for (const route of routes) {
      this.want.set(route, v);
      const { state, model, modes } = this.current();
      const how = route === "/api/modes" ? Read.JsonRaw : Read.Json;
      post(route, body(route, state, model, modes), how).then(
        (answer) => this.settle(route, v, () => this.accept(route, answer)),
        (error) => {
          if (error instanceof Superseded) return;
          this.settle(route, v, () => this.fail(route, error instanceof ApiError ? error : new ApiError(route, 0, String(error))));
        },
      );
    }
    if (!routes.length) this.check();
  }

  /** Queues what an answer (or a failure) does; drawn at the next frame, or now when it completes the update. */
  settle(route, v, take) {
    if (this.want.get(route) !== v) return;
    this.queue.push({ route, v, take });
    const complete = [...this.want].every(([r, w]) => r === route || this.have.get(r) === w || this.queue.some((q) => q.route === r && q.v === w));
    if (complete) {
      if (this.frame) cancelAnimationFrame(this.frame);
      this.flush();
    } else if (!this.frame) {
      this.frame = requestAnimationFrame(() => this.flush());
    }
  }

  flush() {
    this.frame = 0;
    const queue = this.queue;
    this.queue = [];
    for (const { route, v, take } of queue) {
      if (this.want.get(route) !== v) continue;
      try {
        take();
      } catch (e) {
        this.fail(route, new ApiError(route, 0, `drawing failed: ${e.message}`));
        console.warn(e);
      }
      this.have.set(route, v);
    }
    this.render();
    this.check();
  }

  /** True while any route asked has not been drawn. */
  busy() {
    for (const [route, v] of this.want) if (this.have.get(route) !== v) return true;
    return false;
  }

  /** True while `route` has an answer on its way for a newer version. */
  pending(route) {
    return this.want.has(route) && this.want.get(route) !== this.have.get(route);
  }

  /** Sets the page's state when every route asked has been drawn. */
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
  }
}
