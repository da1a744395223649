// The update pipeline: a change asks its routes again (api.js coalesces and
// cancels), each answer redraws the figures that read it, and the page
// reports when every figure shows the latest state.
//
// Per route the version asked (`want`) and the version drawn (`have`);
// `body[data-state]` is "ready" when they agree everywhere, "loading" while
// not, and "error" when /api/modes refused the model (#check-status says
// why; the other figures keep their last drawing). `body[data-latency-ms]`
// is the time from the input event to the drawing of its last figure.

import { post, Read, Superseded, ApiError } from "./api.js";
import { body } from "./requests.js";

export class Pipeline {
  /**
   * `draw(route, answer)` draws what reads the answer; `fail(route, error)`
   * shows an error; `current()` gives { state, model, modes }.
   */
  constructor({ draw, fail, current }) {
    this.draw = draw;
    this.fail = fail;
    this.current = current;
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
    document.body.dataset.state = "loading";
    for (const route of routes) {
      this.want.set(route, v);
      const { state, model, modes } = this.current();
      const how = route === "/api/modes" ? Read.JsonRaw : Read.Json;
      post(route, body(route, state, model, modes), how).then(
        (answer) => this.settle(route, v, () => this.draw(route, answer)),
        (error) => {
          if (error instanceof Superseded) return;
          this.settle(route, v, () => this.fail(route, error instanceof ApiError ? error : new ApiError(route, 0, String(error))));
        },
      );
    }
  }

  settle(route, v, paint) {
    if (this.want.get(route) !== v) return;
    const t0 = performance.now();
    try {
      paint();
      performance.measure(`draw ${route}`, { start: t0, end: performance.now() });
    } catch (e) {
      this.fail(route, new ApiError(route, 0, `drawing failed: ${e.message}`));
      console.warn(e);
    }
    this.have.set(route, v);
    this.check();
  }

  /** True while `route` has an answer on its way for a newer version. */
  pending(route) {
    return this.want.has(route) && this.want.get(route) !== this.have.get(route);
  }

  /** Sets the page's state when every route asked has been drawn. */
  check() {
    for (const [route, v] of this.want) if (this.have.get(route) !== v) return;
    document.body.dataset.state = this.modelError ? "error" : "ready";
    document.body.dataset.latencyMs = (performance.now() - this.started).toFixed(1);
  }
}
