// Exports, as downloads (no file-system path reaches the API): a figure as
// SVG (written at export time from the figure's data: its layers and its
// canvas's lines as paths, self-contained: colours are attributes, images
// are data URLs) or PNG (the same SVG drawn on a canvas at twice its size), the
// numbers of the view as JSON, and the model as TOML (/api/model.toml).

import { post, Read } from "./api.js";
import { plotOf } from "./plot.js";

/** Offers `blob` as a download named `name`. */
export function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.hidden = true;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

function svgText(svg) {
  const copy = svg.cloneNode(true);
  copy.setAttribute("xmlns", "http://www.w3.org/2000/svg");
  return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(copy)}\n`;
}

/** The figure `id` as one SVG element (made from its plot's data). */
function figureSvg(id) {
  const host = document.querySelector(`#${id} .plot`);
  const plot = host && plotOf(host);
  if (!plot) throw new Error(`figure ${id} has not been drawn yet`);
  return plot.toSvg();
}

/** The figure `id`'s SVG as a download. */
export function exportSvg(id) {
  const svg = figureSvg(id);
  download(`beatlab-${id}.svg`, new Blob([svgText(svg)], { type: "image/svg+xml" }));
}

/** The figure `id` as a PNG download (2× its SVG size). */
export async function exportPng(id) {
  const svg = figureSvg(id);
  const vb = svg.viewBox.baseVal;
  const url = URL.createObjectURL(new Blob([svgText(svg)], { type: "image/svg+xml" }));
  try {
    const img = new Image();
    img.src = url;
    await img.decode();
    const canvas = document.createElement("canvas");
    canvas.width = vb.width * 2;
    canvas.height = vb.height * 2;
    canvas.getContext("2d").drawImage(img, 0, 0, canvas.width, canvas.height);
    const blob = await new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error("PNG encoding failed"))), "image/png"));
    download(`beatlab-${id}.png`, blob);
  } finally {
    URL.revokeObjectURL(url);
  }
}

/** The numbers of the view (the API's answers) as one JSON download. */
export function exportJson(name, numbers) {
  download(`${name}-numbers.json`, new Blob([`${JSON.stringify(numbers, null, 2)}\n`], { type: "application/json" }));
}

/** The current model as TOML, written by the library. */
export async function exportToml(name, set) {
  const text = await post("/api/model.toml", { set }, Read.Text);
  download(`${name}.toml`, new Blob([text], { type: "application/toml" }));
}
