//! Subscript markup for every text the crate draws (titles, axis labels,
//! legend entries, annotation labels, colour-bar labels).
//!
//! Unicode has subscript digits but no subscript b, d or most letters, so a
//! label such as "T_b" is written in a small markup and drawn as runs:
//!
//! * `_x` makes the one character `x` after the underscore a subscript
//!   (`T_b`, `f_i`, `ω_2`);
//! * `_{…}` makes everything up to the matching `}` a subscript
//!   (`f_{d,1}`, `x_{12}`);
//! * `\_`, `\{`, `\}` and `\\` are a literal `_`, `{`, `}` and `\`
//!   ([`escape`] writes them, for names taken from a model file);
//! * a trailing `_`, or `_{` without its `}`, is literal text.
//!
//! A subscript run is drawn at [`SUB_SIZE`] of the surrounding size with
//! its baseline [`SUB_DROP`] of the surrounding size lower; its advance is
//! measured at that size, so a label's width is the sum of its runs'. Text
//! without markup is one normal run and is drawn exactly as before.

/// Size of a subscript as a fraction of the surrounding font size.
pub const SUB_SIZE: f64 = 0.7;

/// Drop of a subscript's baseline below the surrounding baseline, as a
/// fraction of the surrounding font size.
pub const SUB_DROP: f64 = 0.22;

/// Whether a run sits on the baseline or below it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    Normal,
    Sub,
}

/// A piece of text drawn at one level.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Run {
    pub text: String,
    pub level: Level,
}

/// Splits `s` into runs (adjacent runs of one level are merged; no run is
/// empty).
pub fn parse(s: &str) -> Vec<Run> {
    let mut runs: Vec<Run> = Vec::new();
    let mut push = |text: &str, level: Level| {
        if text.is_empty() {
            return;
        }
        match runs.last_mut() {
            Some(last) if last.level == level => last.text.push_str(text),
            _ => runs.push(Run {
                text: text.to_string(),
                level,
            }),
        }
    };
    let chars: Vec<char> = s.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let ch = chars[i];
        let next = chars.get(i + 1).copied();
        match (ch, next) {
            ('\\', Some(e @ ('_' | '{' | '}' | '\\'))) => {
                push(&e.to_string(), Level::Normal);
                i += 2;
            }
            ('_', Some('{')) => match chars[i + 2..].iter().position(|&c| c == '}') {
                Some(len) => {
                    let inner: String = chars[i + 2..i + 2 + len].iter().collect();
                    push(&inner, Level::Sub);
                    i += len + 3;
                }
                None => {
                    push("_{", Level::Normal);
                    i += 2;
                }
            },
            ('_', Some(c)) => {
                push(&c.to_string(), Level::Sub);
                i += 2;
            }
            _ => {
                push(&ch.to_string(), Level::Normal);
                i += 1;
            }
        }
    }
    runs
}

/// A run placed for drawing: its offset along the text from the start of
/// the label, the drop of its baseline (towards the bottom of the glyphs)
/// and its font size, all in the units of the size passed to [`layout`].
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    pub text: String,
    pub dx: f64,
    pub drop: f64,
    pub size: f64,
}

/// Places the runs of `s` at font size `size`; `width(text, size)` measures
/// a run. Returns the runs and the total advance.
///
/// # Errors
/// Whatever `width` returns.
pub fn layout<E>(
    s: &str,
    size: f64,
    mut width: impl FnMut(&str, f64) -> Result<f64, E>,
) -> Result<(Vec<Placed>, f64), E> {
    let mut x = 0.0;
    let mut out = Vec::new();
    for run in parse(s) {
        let (sz, drop) = match run.level {
            Level::Normal => (size, 0.0),
            Level::Sub => (SUB_SIZE * size, SUB_DROP * size),
        };
        let w = width(&run.text, sz)?;
        out.push(Placed {
            text: run.text,
            dx: x,
            drop,
            size: sz,
        });
        x += w;
    }
    Ok((out, x))
}

/// `s` with every markup character escaped, so that it is drawn literally.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        if matches!(ch, '_' | '{' | '}' | '\\') {
            out.push('\\');
        }
        out.push(ch);
    }
    out
}

/// Whether `s` contains markup (if not, it is one normal run equal to `s`).
pub fn is_plain(s: &str) -> bool {
    !s.contains(['_', '\\'])
}
