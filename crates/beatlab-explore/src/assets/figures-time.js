// The figures of one run (/api/simulate): the time history x_i(t) with the
// beat envelope ±e_i(t) (#history), the energies (#energy: T, U, E, and the
// energy of each coordinate when the API gives it, which shows the exchange
// between coordinates), and the amplitude spectra with the natural
// frequencies of /api/modes and the peaks the library found (#spectrum).

import { Plot, extent } from "./plot.js";

/** At most this many coordinates are drawn as lines (the first ones). */
const SHOWN = 6;

function more(n) {
  return n > SHOWN ? ` (x of the first ${SHOWN} of ${n} coordinates)` : "";
}

/** The longest run drawn: at most ~2000 points a line (by striding samples). */
function stride(n) {
  return Math.max(1, Math.ceil(n / 2000));
}

function thin(a, k) {
  if (k === 1) return a;
  const out = [];
  for (let i = 0; i < a.length; i += k) out.push(a[i]);
  return out;
}

export function drawHistory(host, sim, model, cursor) {
  const k = stride(sim.time_s.length);
  const t = thin(sim.time_s, k);
  const xs = sim.x.slice(0, SHOWN).map((r) => thin(r, k));
  const env = Array.isArray(sim.envelope) ? sim.envelope.slice(0, SHOWN).map((r) => (r ? thin(r, k) : null)) : null;
  const unit = (model.coordinate_units && model.coordinate_units[0]) || "m";
  const envs = env ? env.filter(Boolean) : [];
  const range = extent([...xs, ...envs, ...envs.map((r) => r.map((v) => -v))]);
  const p = new Plot(host, { title: `Time history x_i(t)${envs.length ? " with the beat envelope" : ""}${more(sim.x.length)}`, x: [t[0], t[t.length - 1]], y: range, xLabel: "t (s)", yLabel: `x (${unit})` });
  xs.forEach((row, i) => {
    p.line(t, row, { color: p.color(i), label: sim.summary.coordinates ? sim.summary.coordinates[i] : model.coordinates[i], width: 1.2 });
    if (env && env[i]) {
      p.line(t, env[i], { color: p.color(i), dash: "5 3", width: 1, opacity: 0.9 });
      p.line(t, env[i].map((v) => -v), { color: p.color(i), dash: "5 3", width: 1, opacity: 0.9 });
    }
  });
  p.cursor(cursor);
  p.legend();
  return p;
}

export function drawEnergy(host, sim, cursor) {
  const k = stride(sim.time_s.length);
  const t = thin(sim.time_s, k);
  // E_i = ½ v_i (Mv)_i + ½ x_i (Kx)_i at each coordinate, Σ E_i = E = T + U.
  const all = Array.isArray(sim.coordinate_energy_j) ? sim.coordinate_energy_j.map((r) => thin(r, k)) : null;
  const T = all ? [] : thin(sim.kinetic_j || [], k);
  const U = all ? [] : thin(sim.potential_j || [], k);
  const E = all ? t.map((_, i) => all.reduce((a, r) => a + r[i], 0)) : T.map((v, i) => v + U[i]);
  const per = all ? all.slice(0, SHOWN) : null;
  const p = new Plot(host, { title: per ? `Energy exchange between coordinates${more(all.length)}` : "Kinetic, potential and total energy", x: [t[0], t[t.length - 1]], y: extent([E, T, U, ...(per || [])]), xLabel: "t (s)", yLabel: "energy (J)" });
  if (per) {
    per.forEach((row, i) => p.line(t, row, { color: p.color(i), label: `E(${sim.summary.coordinates[i]})` }));
  } else {
    p.line(t, T, { color: p.color(0), label: "T (kinetic)" });
    p.line(t, U, { color: p.color(1), label: "U (potential)" });
  }
  p.line(t, E, { color: p.colors.fg, label: "E = T + U", dash: "6 3" });
  p.cursor(cursor);
  p.legend();
  return p;
}

export function drawSpectrum(host, sim, modes) {
  const spectra = (sim.spectra || []).slice(0, SHOWN);
  const fs = spectra.length ? spectra[0].frequency_hz : [0, 1];
  const all = modes ? modes.modes.map((m) => m.frequency_hz).filter(Number.isFinite) : [];
  const fn = all.length <= 8 ? all : [];
  const top = all.length ? Math.max(...all) * 1.6 : 10;
  const fMax = Math.min(fs[fs.length - 1] || top, top);
  const cut = fs.findIndex((f) => f > fMax);
  const n = cut < 0 ? fs.length : cut;
  const amps = spectra.map((s) => s.amplitude.slice(0, n));
  const p = new Plot(host, { title: `Amplitude spectrum (FFT of x_i)${more((sim.spectra || []).length)}`, x: [0, fMax], y: [0, extent(amps, 0)[1] * 1.1 || 1], xLabel: "f (Hz)", yLabel: "amplitude" });
  fn.forEach((f, i) => p.vline(f, { label: `f${i + 1}`, dash: "4 3" }));
  spectra.forEach((s, i) => p.line(fs.slice(0, n), amps[i], { color: p.color(i), label: s.coordinate }));
  const names = new Set(spectra.map((q) => q.coordinate));
  const peaks = ((sim.summary && sim.summary.spectrum_peaks) || []).filter((q) => names.has(q.coordinate) && q.frequency_hz <= fMax);
  if (peaks.length) {
    p.points(peaks.map((q) => q.frequency_hz), peaks.map((q) => q.amplitude), { label: "peaks", r: 3.5 });
  }
  p.legend();
  return p;
}
