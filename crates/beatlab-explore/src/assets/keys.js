// The keyboard: every control is a native element (Tab, arrows, Enter,
// Space work as usual; sliders move by one step per arrow, by 10 % with
// PageUp/PageDown). Outside text fields: Space or K plays/pauses, S or "."
// steps, U or Ctrl/Cmd+Z undoes, "?" shows this list (#keys). On the focused
// map, arrows move the current point by one cell (app.js).

function typing(target) {
  if (!target || !target.tagName) return false;
  const tag = target.tagName.toLowerCase();
  return tag === "textarea" || tag === "select" || (tag === "input" && !["range", "checkbox", "radio", "button"].includes(target.type));
}

export function installKeys({ play, step, undo }) {
  document.addEventListener("keydown", (e) => {
    if (typing(e.target) || e.altKey) return;
    const onControl = e.target && e.target.tagName && ["button", "input", "a", "summary"].includes(e.target.tagName.toLowerCase());
    if ((e.key === "z" || e.key === "Z") && (e.ctrlKey || e.metaKey)) {
      e.preventDefault();
      undo();
      return;
    }
    if (e.ctrlKey || e.metaKey) return;
    if ((e.key === " " && !onControl) || e.key === "k") {
      e.preventDefault();
      play();
    } else if (e.key === "s" || e.key === ".") {
      step();
    } else if (e.key === "u") {
      undo();
    } else if (e.key === "?") {
      const d = document.getElementById("keys");
      if (d) d.open = !d.open;
    }
  });
}
