//! Real input, as a user gives it: mouse events at viewport coordinates and
//! key events (`Input.dispatchMouseEvent`, `Input.dispatchKeyEvent`), which
//! the page receives as trusted events with their default actions (a range
//! input steps on ArrowRight, a button clicks).

use serde_json::{json, Value};

use super::cdp::Page;

/// An element's box in viewport CSS pixels.
#[derive(Debug, Clone, Copy)]
pub struct Rect {
    pub x: f64,
    pub y: f64,
    pub width: f64,
    pub height: f64,
}

impl Page {
    /// Scrolls the first element matching `selector` into the middle of the
    /// viewport and returns its box.
    ///
    /// # Errors
    /// When no element matches, or it has no size (hidden).
    pub fn rect(&mut self, selector: &str) -> Result<Rect, String> {
        let value = self.eval(&format!(
            "(() => {{ const e = document.querySelector({}); if (!e) return null; \
             e.scrollIntoView({{block: 'center', inline: 'center'}}); \
             const r = e.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; }})()",
            json!(selector)
        ))?;
        let numbers: Vec<f64> = value
            .as_array()
            .ok_or_else(|| format!("no element matches {selector}"))?
            .iter()
            .filter_map(Value::as_f64)
            .collect();
        let [x, y, width, height] = numbers[..] else {
            return Err(format!("{selector}: no box ({value})"));
        };
        if width <= 0.0 || height <= 0.0 {
            return Err(format!(
                "{selector} has no size ({width} × {height}): hidden?"
            ));
        }
        Ok(Rect {
            x,
            y,
            width,
            height,
        })
    }

    /// A left click at (`x`, `y`) in viewport CSS pixels: move, press,
    /// release.
    ///
    /// # Errors
    /// When a command fails.
    pub fn click_at(&mut self, x: f64, y: f64) -> Result<(), String> {
        self.call(
            "Input.dispatchMouseEvent",
            json!({"type": "mouseMoved", "x": x, "y": y}),
        )?;
        for kind in ["mousePressed", "mouseReleased"] {
            self.call(
                "Input.dispatchMouseEvent",
                json!({"type": kind, "x": x, "y": y, "button": "left", "buttons": 1,
                       "clickCount": 1}),
            )?;
        }
        Ok(())
    }

    /// A left click at the fractions (`fx`, `fy`) of the first element
    /// matching `selector` (0.5, 0.5 is its centre).
    ///
    /// # Errors
    /// As [`Page::rect`] and [`Page::click_at`].
    pub fn click_in(&mut self, selector: &str, fx: f64, fy: f64) -> Result<(), String> {
        let r = self.rect(selector)?;
        self.click_at(r.x + fx * r.width, r.y + fy * r.height)
    }

    /// A left click in the middle of the first element matching `selector`.
    ///
    /// # Errors
    /// As [`Page::click_in`].
    pub fn click(&mut self, selector: &str) -> Result<(), String> {
        self.click_in(selector, 0.5, 0.5)
    }

    /// Gives the keyboard focus to the first element matching `selector`.
    ///
    /// # Errors
    /// When no element matches.
    pub fn focus(&mut self, selector: &str) -> Result<(), String> {
        let found = self.eval(&format!(
            "(() => {{ const e = document.querySelector({}); if (!e) return false; \
             e.focus(); return document.activeElement === e; }})()",
            json!(selector)
        ))?;
        if found == true {
            Ok(())
        } else {
            Err(format!("{selector}: not found or not focusable"))
        }
    }

    /// Presses and releases `key` (a DOM key name: `ArrowRight`, `ArrowLeft`,
    /// `ArrowUp`, `ArrowDown`, `Home`, `End`, `PageUp`, `PageDown`, `Enter`,
    /// `Tab`, `Escape`, ` `) on the focused element.
    ///
    /// # Errors
    /// An unknown key, or a command that fails.
    pub fn press(&mut self, key: &str) -> Result<(), String> {
        let (code, virtual_key, text) = match key {
            "ArrowLeft" => ("ArrowLeft", 37, ""),
            "ArrowUp" => ("ArrowUp", 38, ""),
            "ArrowRight" => ("ArrowRight", 39, ""),
            "ArrowDown" => ("ArrowDown", 40, ""),
            "PageUp" => ("PageUp", 33, ""),
            "PageDown" => ("PageDown", 34, ""),
            "End" => ("End", 35, ""),
            "Home" => ("Home", 36, ""),
            "Enter" => ("Enter", 13, "\r"),
            "Tab" => ("Tab", 9, ""),
            "Escape" => ("Escape", 27, ""),
            " " => ("Space", 32, " "),
            _ => return Err(format!("press: no key code for {key:?}")),
        };
        let mut down = json!({"type": "keyDown", "key": key, "code": code,
                              "windowsVirtualKeyCode": virtual_key,
                              "nativeVirtualKeyCode": virtual_key});
        if !text.is_empty() {
            down["text"] = json!(text);
        }
        self.call("Input.dispatchKeyEvent", down)?;
        self.call(
            "Input.dispatchKeyEvent",
            json!({"type": "keyUp", "key": key, "code": code,
                   "windowsVirtualKeyCode": virtual_key, "nativeVirtualKeyCode": virtual_key}),
        )?;
        Ok(())
    }

    /// Types `text` into the focused element, as an input method would.
    ///
    /// # Errors
    /// When the command fails.
    pub fn type_text(&mut self, text: &str) -> Result<(), String> {
        self.call("Input.insertText", json!({"text": text}))
            .map(|_| ())
    }
}
